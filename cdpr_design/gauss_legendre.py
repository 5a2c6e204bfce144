"""Gauss–Legendre quadrature rules: nodes and weights, the same bits on every machine.

The nodes are the roots of the Legendre polynomial ``P_n``, found by Newton's method from
Tricomi's estimate ``cos(π (i + 3/4) / (n + 1/2))``, with ``P_n`` and ``P_n'`` by the
three-term recurrence; the weights are ``2 / ((1 - x²) P_n'(x)²)``.  Only elementwise
numpy arithmetic: no LAPACK, unlike :func:`numpy.polynomial.legendre.leggauss` (the
eigenvalues of the Jacobi matrix), whose bits can depend on the machine's LAPACK.  The
nodes agree with leggauss's to one rounding, the weights to leggauss's own error: nearer
the exact ones than leggauss's (~1e-14 against ~1e-13 relative at 20 to 24 nodes).

numpy only: every floor of the package can use it (the exact tracer's loops, the WFW's
area, the limits' lenses).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["gauss_legendre"]


def _legendre(x: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """``P_n(x)`` and ``P_n'(x)`` by the three-term recurrence (``|x| < 1``)."""
    p0, p1 = np.ones_like(x), x.copy()
    for k in range(2, n + 1):
        p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
    return p1, n * (x * p1 - p0) / (x * x - 1)


def gauss_legendre(n: int, interval: tuple = (-1.0, 1.0)) -> tuple[np.ndarray, np.ndarray]:
    """The ``n``-node Gauss–Legendre rule on ``interval``: exact for polynomials of degree
    below ``2 n``.

    Parameters
    ----------
    n : int
        Number of nodes, at least 1.
    interval : (a, b)
        The interval the rule integrates over (default [-1, 1]).

    Returns
    -------
    x : (n,) array
        Nodes, increasing, C-contiguous (fresh arrays: the caller may keep or change them).
    w : (n,) array
        Weights: ``sum(w * f(x))`` approximates the integral of ``f`` over ``interval``.
    """
    if int(n) != n or n < 1:
        raise ValueError(f"gauss_legendre: n must be a positive integer, got {n!r}")
    n = int(n)
    x = np.array([math.cos(math.pi * (i + 0.75) / (n + 0.5)) for i in range(n)])
    for _ in range(100):
        p, dp = _legendre(x, n)
        step = p / dp
        x = x - step
        if np.abs(step).max() < 1e-16:
            break
    _, dp = _legendre(x, n)
    w = 2 / ((1 - x * x) * dp * dp)
    x, w = x[::-1].copy(), w[::-1].copy()
    a, b = interval
    if (a, b) != (-1.0, 1.0):
        x = a + (b - a) * (x + 1) / 2
        w = (b - a) / 2 * w
    return x, w
