"""The compiled kernels (:mod:`cdpr_design.section.kernels`) against the pure-numpy path.

Point tests on real robots (IPAnema 2 under a tilt set, SEGESTA with 10 cables,
EndlessZ with 9) and a perturbed 12-cable robot, the incremental line test against the
test at every middle (with a root left out and one counted twice, which it must
detect), the closed-form roots, the resultants' Aberth roots and Sylvester
determinants and the line refinement; then whole cross-sections traced both ways.  The compiled point test is also checked against the numeric
wrench-closure test of :mod:`cdpr_design.closure`, which shares no code with it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from cdpr_design import Robot, rpy, wrench_closure
from cdpr_design.orientations import orientation_set
from cdpr_design.section import default_bounds, kernels, poly, trace_slice
from cdpr_design.section.classify import PointTest
from cdpr_design.section.curves import SliceFrame, _refine_line, curve_coefficients

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from bench_slice import generic_robot  # noqa: E402

CASES = {
    "IPAnema 2, tilt:5, z = 2.0": (lambda: Robot.named("IPAnema 2"), lambda: orientation_set("tilt:5"), 2.0),
    "SEGESTA, identity": (lambda: Robot.named("SEGESTA"), lambda: np.eye(3)[None], None),
    "EndlessZ, rolled 3°": (lambda: Robot.named("EndlessZ-PaperIAK2013"), lambda: rpy(3.0, 0.0, 0.0)[None], None),
    "perturbed m = 12": (lambda: generic_robot(12), lambda: rpy(4.0, -3.0, 8.0)[None], 3.0),
}


def _plane(name):
    """(robot, frame, PointTest pair (compiled, numpy)) for a case's plane."""
    make_robot, make_R, z = CASES[name]
    robot, Rs = make_robot(), make_R()
    if z is None:  # the middle of the anchors' heights
        z = float(np.mean(robot.base[:, 2]))
    b = default_bounds(robot, Rs)
    frame = SliceFrame(centre=np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2]),
                       scale=max(b[1] - b[0], b[3] - b[2]) / 2, angle=0.4711, z=z)
    fits = [curve_coefficients(robot, R, frame) for R in Rs]
    C, sign = np.stack([f[1] for f in fits]), np.stack([f[4] for f in fits])
    return robot, Rs, frame, PointTest(C, sign, robot.m, compiled=True), PointTest(C, sign, robot.m, compiled=False)


@pytest.mark.parametrize("name", list(CASES))
def test_compiled_point_test_equals_numpy(name):
    _, _, _, fast, ref = _plane(name)
    pts = np.random.default_rng(3).uniform(-1.2, 1.2, (20000, 2))
    got, want = fast(pts), ref(pts)
    assert 0.05 < want.mean() < 0.95  # both sides are sampled
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("name", ["SEGESTA, identity", "perturbed m = 12"])
def test_compiled_point_test_agrees_with_the_numeric_closure_test(name):
    """Away from the curves (where the numeric test's margin is decided by rounding)."""
    robot, Rs, frame, fast, _ = _plane(name)
    pts = np.random.default_rng(5).uniform(-1.0, 1.0, (3000, 2))
    clear = np.abs(np.einsum("osij,ni,nj->nos", fast.C, poly.powers(pts[:, 0]), poly.powers(pts[:, 1])))
    clear = np.where(fast.sign[None] != 0, clear, np.inf).min(axis=(1, 2)) > 1e-6
    want = wrench_closure(robot, frame.to_world3(pts[clear]), Rs[0])
    np.testing.assert_array_equal(fast(pts[clear]), want)
    assert clear.mean() > 0.95 and 0.05 < want.mean() < 0.95


def _line_middles(test, lines, drop=None, twice=None):
    """Middles between consecutive real roots of every curve on the lines u = lines[k],
    with each middle's line start and the (orientation, 6-set) of the root before it
    (roots found by numpy.roots, independently of the tracer)."""
    pts, first, oo, ss = [], [], [], []
    for u in lines:
        roots = []
        for o in range(test.C.shape[0]):
            for s in np.flatnonzero(test.sign[o] != 0):
                a = np.array([np.polyval(test.C[o, s, ::-1, j], u) for j in range(4)])  # a_j(u)
                for r in np.roots(a[::-1]) if np.abs(a).max() > 0 else []:
                    if abs(r.imag) < 1e-9 and abs(r.real) < 1.5:
                        roots.append((r.real, o, s))
        roots.sort()
        if drop is not None and len(roots) > 4:
            roots.pop(drop)
        if twice is not None and len(roots) > 4:
            roots.insert(twice, roots[twice])
        for k in range(1, len(roots)):
            pts.append((u, 0.5 * (roots[k - 1][0] + roots[k][0])))
            first.append(k == 1)
            oo.append(roots[k - 1][1])
            ss.append(roots[k - 1][2])
    return np.array(pts), np.array(first), np.array(oo), np.array(ss)


@pytest.mark.parametrize("name", ["IPAnema 2, tilt:5, z = 2.0", "perturbed m = 12"])
@pytest.mark.parametrize("edit", [{}, {"drop": 3}, {"twice": 2}])
def test_incremental_line_test_equals_the_test_at_every_middle(name, edit):
    """A root left out (a sign that changes unannounced) is caught at the line's end and
    the line classified point by point; a root counted twice is re-evaluated."""
    _, _, _, fast, ref = _plane(name)
    pts, first, oo, ss = _line_middles(fast, np.linspace(-0.9, 0.9, 7), **edit)
    got = fast.along_lines(pts, first, oo, ss)
    want = ref(pts)
    assert want.any() and not want.all()
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(ref.along_lines(pts, first, oo, ss), want)


@pytest.mark.parametrize("d", [1, 2, 3])
def test_compiled_roots_equal_numpy(d, monkeypatch):
    rng = np.random.default_rng(d)
    a = rng.normal(size=(20000, 4))
    a[:50, d] = 0.0  # no leading coefficient: nan
    if d == 3:
        a[50:100] = [-1.0, 3.0, -3.0, 1.0]  # (x - 1)^3
        a[100:150] = [0.0, 0.0, 0.0, 2.0]  # 2 x^3
    monkeypatch.setattr(kernels, "COMPILED", True)
    got = poly.roots_from_coefficients(a, d)
    monkeypatch.setattr(kernels, "COMPILED", False)
    want = poly.roots_from_coefficients(a, d)
    np.testing.assert_array_equal(np.isfinite(got), np.isfinite(want))
    ok = np.isfinite(want)
    assert (~ok).sum() == 50 * d
    np.testing.assert_allclose(got[ok], want[ok], rtol=0, atol=1e-11 * (1 + np.abs(want[ok])).max())


@pytest.mark.parametrize("compiled", [True, False])
def test_a_double_root_stays_where_the_closed_form_puts_it(compiled, monkeypatch):
    """The cubic of a curve at its vertical tangent (a sampled 10-cable design at
    z = 3.40496, where 17 boundary pieces dangled even with every curve arranged):
    Cardano gives the double root to rounding, where f' is rounding too, and a Newton
    step of f / f' threw it 9e-3 away (the next steps crept back to 2e-3).  A step is
    now taken only where it lowers |f|.  Against numpy's companion-matrix roots, and
    random double roots (x - r)^2 (x - s) and (x - r)^2."""
    monkeypatch.setattr(kernels, "COMPILED", compiled)
    a = np.array([-0.014955441732744948, 0.19540503491970837, 0.9505834396316798, 1.0])
    got = np.sort_complex(poly.roots_from_coefficients(a[None], 3)[0])
    want = np.sort_complex(np.roots(a[::-1]))
    np.testing.assert_allclose(got, want, atol=1e-7)
    rng = np.random.default_rng(5)
    r, t = rng.uniform(-1, 1, size=(2, 2000))
    cubic = np.column_stack([-r * r * t, r * r + 2 * r * t, -(2 * r + t), np.ones_like(r)])
    quadratic = np.column_stack([r * r, -2 * r, np.ones_like(r)])
    for coeffs, d, roots in ((cubic, 3, np.column_stack([r, r, t])), (quadratic, 2, np.column_stack([r, r]))):
        got = np.sort(poly.roots_from_coefficients(coeffs, d).real, axis=1)
        # a double root is known to sqrt(rounding): 1e-7 of the coefficients' size
        np.testing.assert_allclose(got, np.sort(roots, axis=1), atol=1e-7)


@pytest.mark.parametrize("n", [2, 4, 6, 9])
def test_compiled_chebyshev_roots_equal_numpy(n, monkeypatch):
    """Aberth–Ehrlich on random Chebyshev series of degree n (the resultants' degrees),
    both paths against the roots of numpy's companion matrix (which share no code with
    either), and on series with a double root at 0.3 (a tangency), found to the
    accuracy the stopping rule allows (the 2-D Newton polish that follows settles it;
    at n = 9 the companion matrix itself is 1.3e-6 off)."""
    from numpy.polynomial import chebyshev

    from cdpr_design.section.intersect import _chebyshev_roots

    rng = np.random.default_rng(n)
    c = rng.normal(size=(400, n + 1))
    double = chebyshev.chebfromroots([0.3, 0.3] + list(rng.uniform(-1, 1, n - 2)))
    c[:50] = double * rng.uniform(0.5, 2.0, (50, 1))
    monkeypatch.setattr(kernels, "COMPILED", True)
    got = _chebyshev_roots(c)
    monkeypatch.setattr(kernels, "COMPILED", False)
    want = _chebyshev_roots(c)
    companion = np.array([chebyshev.chebroots(row) for row in c[50:]])
    for roots in (got, want):
        far = np.abs(roots[50:, :, None] - companion[:, None, :]).min(axis=2)
        assert far.max() < 1e-9 * (1 + np.abs(companion).max())
        assert np.sort(np.abs(roots[:50] - 0.3), axis=1)[:, :2].max() < (1e-5 if n == 9 else 2e-7)
    np.testing.assert_allclose(np.abs(got[:, :, None] - want[:, None, :]).min(axis=2)[50:], 0, atol=1e-12)


@pytest.mark.parametrize("n", [2, 4, 6])
def test_compiled_determinants_equal_numpy(n, monkeypatch):
    """The same elimination in the same order: the same bits; and LAPACK's value to rounding."""
    M = np.random.default_rng(n).normal(size=(3000, n, n))
    M[:20, 1] = M[:20, 0]  # singular
    monkeypatch.setattr(kernels, "COMPILED", True)
    got = poly.det(M)
    monkeypatch.setattr(kernels, "COMPILED", False)
    want = poly.det(M)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_allclose(got, np.linalg.det(M), rtol=1e-9, atol=1e-12)


def test_compiled_line_refinement_equals_numpy(monkeypatch):
    """A line of a reducible cubic (line times conic), from a start 1e-3 off."""
    L = np.zeros((4, 4))
    L[0, 0], L[1, 0], L[0, 1] = -0.3, np.cos(0.7), np.sin(0.7)
    Q = np.zeros((4, 4))
    Q[0, 0], Q[2, 0], Q[0, 2], Q[1, 1] = -0.5, 1.0, 2.0, 0.3
    C = np.zeros((4, 4))
    for (i, j), a in np.ndenumerate(L):
        for (k, m), b in np.ndenumerate(Q):
            if a and b:
                C[i + k, j + m] += a * b
    C = poly.normalise(C)
    monkeypatch.setattr(kernels, "COMPILED", True)
    fast = _refine_line(C, 0.701, 0.299)
    monkeypatch.setattr(kernels, "COMPILED", False)
    ref = _refine_line(C, 0.701, 0.299)
    np.testing.assert_allclose(fast[:2], (0.7, 0.3), atol=1e-12)
    np.testing.assert_allclose(fast[:2], ref[:2], atol=1e-12)
    assert fast[2] < 1e-13 and ref[2] < 1e-13


@pytest.mark.parametrize("name, prune", [("IPAnema 2, tilt:5, z = 2.0", True), ("SEGESTA, identity", True),
                                         ("perturbed m = 12", True), ("EndlessZ, rolled 3°", False)])
def test_cross_sections_traced_with_either_path_agree(name, prune, monkeypatch):
    make_robot, make_R, z = CASES[name]
    robot, Rs = make_robot(), make_R()
    z = float(np.mean(robot.base[:, 2])) if z is None else z
    R = Rs if len(Rs) > 1 else Rs[0]
    monkeypatch.setattr(kernels, "COMPILED", True)
    fast = trace_slice(robot, z, R, prune=prune)
    monkeypatch.setattr(kernels, "COMPILED", False)
    ref = trace_slice(robot, z, R, prune=prune)
    assert fast.area > 0
    assert fast.area == pytest.approx(ref.area, rel=1e-10)
    assert sorted(lp.hole for lp in fast.loops) == sorted(lp.hole for lp in ref.loops)
    assert sorted(len(lp.arcs) for lp in fast.loops) == sorted(len(lp.arcs) for lp in ref.loops)
