"""The Gauss–Legendre rules (:mod:`cdpr_design.gauss_legendre`): closed forms, exactness on
polynomials, numpy's eigenvalue-based rule, the mapped interval."""

import math
from fractions import Fraction

import numpy as np
import pytest

from cdpr_design.gauss_legendre import gauss_legendre


def _closed_form(n: int):
    """The rules of 2 to 5 nodes in closed form (Abramowitz & Stegun, table 25.4)."""
    if n == 2:
        return [-1 / math.sqrt(3), 1 / math.sqrt(3)], [1.0, 1.0]
    if n == 3:
        return [-math.sqrt(0.6), 0.0, math.sqrt(0.6)], [5 / 9, 8 / 9, 5 / 9]
    if n == 4:
        r = 2 / 7 * math.sqrt(6 / 5)
        a, b = math.sqrt(3 / 7 - r), math.sqrt(3 / 7 + r)
        wa, wb = (18 + math.sqrt(30)) / 36, (18 - math.sqrt(30)) / 36
        return [-b, -a, a, b], [wb, wa, wa, wb]
    r = 2 * math.sqrt(10 / 7)
    a, b = math.sqrt(5 - r) / 3, math.sqrt(5 + r) / 3
    wa, wb = (322 + 13 * math.sqrt(70)) / 900, (322 - 13 * math.sqrt(70)) / 900
    return [-b, -a, 0.0, a, b], [wb, wa, 128 / 225, wa, wb]


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_the_small_rules_are_their_closed_forms(n):
    x, w = gauss_legendre(n)
    xe, we = _closed_form(n)
    assert np.allclose(x, xe, rtol=0, atol=4e-16)
    assert np.allclose(w, we, rtol=1e-15, atol=0)


@pytest.mark.parametrize("n", [1, 7, 10, 12, 20, 24, 48])
def test_a_rule_of_n_nodes_integrates_every_monomial_below_degree_2n(n):
    """sum w x^k against the exact 2 / (k + 1) (even k) or 0, the sum taken in fractions."""
    x, w = gauss_legendre(n)
    assert np.all(np.diff(x) > 0) and np.all(w > 0)
    assert x.flags.c_contiguous and w.flags.c_contiguous
    xs, ws = [Fraction(v) for v in x], [Fraction(v) for v in w]
    for k in range(2 * n):
        got = float(sum(wi * xi**k for wi, xi in zip(ws, xs)))
        exact = 2 / (k + 1) if k % 2 == 0 else 0.0
        assert abs(got - exact) <= 1e-14 * 2 / (k + 1), (n, k, got, exact)
    # degree 2n: short of the integral by the rule's error term 2^(2n+1) (n!)^4 / ((2n+1) (2n)!^2)
    got = float(sum(wi * xi ** (2 * n) for wi, xi in zip(ws, xs)))
    err = Fraction(
        2 ** (2 * n + 1) * math.factorial(n) ** 4, (2 * n + 1) * math.factorial(2 * n) ** 2
    )
    assert abs(got - float(Fraction(2, 2 * n + 1) - err)) <= 1e-14 * 2 / (2 * n + 1)


@pytest.mark.parametrize("n", [10, 12, 20, 24])
def test_the_rule_agrees_with_numpys_eigenvalue_rule(n):
    """numpy's leggauss (the Jacobi matrix's eigenvalues): nodes to one rounding; the weights
    to leggauss's own error (~1e-13 relative from 20 nodes)."""
    x, w = gauss_legendre(n)
    xr, wr = np.polynomial.legendre.leggauss(n)
    assert np.max(np.abs(x - xr)) <= 2.3e-16
    assert np.max(np.abs(w / wr - 1)) <= 2e-13


def test_the_rule_on_an_interval_is_the_mapped_one():
    x, w = gauss_legendre(20)
    u, v = gauss_legendre(20, (0.0, 1.0))
    assert np.array_equal(u, (x + 1) / 2) and np.array_equal(v, w / 2)
    u, v = gauss_legendre(6, (1.0, 4.0))  # ∫_1^4 t^5 dt
    assert math.isclose(float(v @ u**5), (4**6 - 1) / 6, rel_tol=1e-15)


def test_the_rule_is_fresh_and_the_same_bits_on_each_call():
    a, b = gauss_legendre(12), gauss_legendre(12)
    assert a[0] is not b[0] and np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


@pytest.mark.parametrize("n", [0, -3, 2.5])
def test_a_rule_needs_a_positive_integer(n):
    with pytest.raises(ValueError, match="positive integer"):
        gauss_legendre(n)
