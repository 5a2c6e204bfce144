"""The compiled kernels (:mod:`cdpr_design.section.kernels`) against the pure-numpy path.

Point tests on real robots (IPAnema 2 under a tilt set, SEGESTA with 10 cables,
EndlessZ with 9) and a perturbed 12-cable robot, the incremental line test against the
test at every middle (with a root left out and one counted twice, which it must
detect), the closed-form roots, the resultants' Aberth roots and Sylvester
determinants and the line refinement; then whole cross-sections traced both ways.  The compiled
point test is also checked against the numeric wrench-closure test of :mod:`cdpr_design.closure`,
which shares no code with it.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr_design import library, rpy, wrench_closure
from cdpr_design.orientations import orientation_set
from cdpr_design.section import default_bounds, kernels, poly, trace_slice
from cdpr_design.section.classify import PointTest
from cdpr_design.section.curves import SliceFrame, _refine_line, curve_coefficients
from cdpr_design.testing.robots import generic_robot

CASES = {
    "IPAnema 2, tilt:5, z = 2.0": (
        lambda: library.load("IPAnema 2"),
        lambda: orientation_set("tilt:5"),
        2.0,
    ),
    "SEGESTA, identity": (lambda: library.load("SEGESTA"), lambda: np.eye(3)[None], None),
    "EndlessZ, rolled 3°": (
        lambda: library.load("EndlessZ-PaperIAK2013"),
        lambda: rpy(3.0, 0.0, 0.0)[None],
        None,
    ),
    "perturbed m = 12": (lambda: generic_robot(12), lambda: rpy(4.0, -3.0, 8.0)[None], 3.0),
}


def _plane(name):
    """(robot, frame, PointTest pair (compiled, numpy)) for a case's plane."""
    make_robot, make_R, z = CASES[name]
    robot, Rs = make_robot(), make_R()
    if z is None:  # the middle of the anchors' heights
        z = float(np.mean(robot.base[:, 2]))
    b = default_bounds(robot, Rs)
    frame = SliceFrame(
        centre=np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2]),
        scale=max(b[1] - b[0], b[3] - b[2]) / 2,
        angle=0.4711,
        z=z,
    )
    fits = [curve_coefficients(robot, R, frame) for R in Rs]
    C, sign = np.stack([f[1] for f in fits]), np.stack([f[4] for f in fits])
    return (
        robot,
        Rs,
        frame,
        PointTest(C, sign, robot.m, compiled=True),
        PointTest(C, sign, robot.m, compiled=False),
    )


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
    clear = np.abs(
        np.einsum("osij,ni,nj->nos", fast.C, poly.powers(pts[:, 0]), poly.powers(pts[:, 1]))
    )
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


def _numpy_roots_on_lines(C, lines, transpose, box, window):
    """(line, curve, w) of every real root (|imag| < 1e-7) in the box (pad 1e-9) and window, by
    numpy.roots on each line's restriction evaluated with numpy.polyval (no code of the
    tracer's)."""
    out = []
    for k, x in enumerate(lines):
        for c in range(len(C)):
            A = C[c].T if transpose else C[c]
            a = np.array([np.polyval(A[::-1, j], x) for j in range(4)])
            nz = np.flatnonzero(np.abs(a) > 1e-12 * np.abs(C[c]).max())
            if not nz.size or nz.max() == 0:
                continue
            for r in np.roots(a[: nz.max() + 1][::-1]):
                p = np.array([[r.real, x]] if transpose else [[x, r.real]])
                if (
                    abs(r.imag) < 1e-7
                    and box(p, 1e-9)[0]
                    and window[k, 0] <= r.real <= window[k, 1]
                ):
                    out.append((k, c, r.real))
    return sorted(out)


@pytest.mark.parametrize("name", ["SEGESTA, identity", "perturbed m = 12"])
def test_compiled_line_roots_equal_numpy_and_numpy_roots(name, monkeypatch):
    """The candidate lines' roots: the compiled pass (which skips a curve on a line where
    it proves no root is near) returns what the numpy path returns, and both what
    numpy.roots finds, on a turned box, across it, with windows, and on lines that
    miss it."""
    from cdpr_design.section.lines import Box, line_roots

    _, _, _, fast, _ = _plane(name)
    C = fast.C[0][fast.sign[0] != 0]
    turn = np.array([[np.cos(0.3), -np.sin(0.3)], [np.sin(0.3), np.cos(0.3)]])
    box = Box(np.array([[-0.9, -0.8], [0.9, -0.8], [0.9, 0.8], [-0.9, 0.8]]) @ turn.T)
    lines = np.r_[np.linspace(-1.3, 1.3, 23), 1.45]
    rng = np.random.default_rng(2)
    for transpose in (False, True):
        for window in (None, np.sort(rng.uniform(-1, 1, (len(lines), 2)), axis=1)):
            got = {}
            for compiled in (True, False):
                monkeypatch.setattr(kernels, "COMPILED", compiled)
                got[compiled] = line_roots(C, lines, transpose, box, window)
            for a, b in zip(got[True][:2], got[False][:2]):
                np.testing.assert_array_equal(a, b)
            np.testing.assert_allclose(got[True][2], got[False][2], rtol=0, atol=1e-12)
            s, c, w = got[True]
            assert np.all(np.diff(s) >= 0) and np.all(
                np.diff(w)[np.diff(s) == 0] >= 0
            )  # by line, then w
            full = np.tile([-np.inf, np.inf], (len(lines), 1)) if window is None else window
            want = _numpy_roots_on_lines(C[:60], lines, transpose, box, full)
            mine = sorted((k, j, x) for k, j, x in zip(s, c, w) if j < 60)
            assert [(k, j) for k, j, _ in mine] == [(k, j) for k, j, _ in want]
            np.testing.assert_allclose([x for *_, x in mine], [x for *_, x in want], atol=1e-9)


def test_a_curve_is_skipped_on_a_segment_only_without_a_root_near_it():
    """kernels.real_roots._root_free against numpy.roots on random cubics, many with a root (or a
    complex pair) near the segment's ends: never True with a root within reach."""
    rng = np.random.default_rng(11)
    lo, hi, reach = -0.7, 0.9, 1e-6
    skipped = 0
    for k in range(20000):
        r = rng.uniform(-1.5, 1.5, 3)
        if k % 3 == 0:
            r[0] = rng.choice([lo, hi]) + rng.normal(0, 1e-5)
        roots = r.astype(complex)
        if k % 4 == 0:  # a complex pair, some just off the real axis
            roots[1:] = r[1] + np.array([1j, -1j]) * 10.0 ** rng.uniform(-9, 0)
        a = np.real(np.poly(roots))[::-1] * rng.uniform(0.1, 10)
        free = kernels.real_roots._root_free(np.ascontiguousarray(a), lo, hi, reach)
        near = [z for z in roots if abs(z.imag) <= reach and lo - reach <= z.real <= hi + reach]
        assert not (free and near), (a, roots)
        skipped += free
    assert skipped > 2000  # it does skip


def test_a_turned_fit_equals_the_fit_in_the_turned_frame():
    """trace._turned (the coefficients rotated) against curve_coefficients refitted in the
    turned frame: the sweep tries further angles without fitting again."""
    from cdpr_design.section.trace import _turned

    robot, Rs, frame, _, _ = _plane("perturbed m = 12")
    fit = curve_coefficients(robot, Rs[0], frame)
    for angle in (0.2903, 0.6151, 0.1337):
        other = SliceFrame(centre=frame.centre, scale=frame.scale, angle=angle, z=frame.z)
        want = curve_coefficients(robot, Rs[0], other)
        got = _turned(fit, angle - frame.angle)
        np.testing.assert_allclose(got[1], want[1], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(got[4], want[4])
        np.testing.assert_array_equal(got[2], want[2])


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
    np.testing.assert_allclose(
        got[ok], want[ok], rtol=0, atol=1e-11 * (1 + np.abs(want[ok])).max()
    )


@pytest.mark.parametrize("compiled", [True, False])
def test_a_double_root_stays_where_the_closed_form_puts_it(compiled, monkeypatch):
    """The cubic of a curve at its vertical tangent (a sampled 10-cable design at
    z = 3.40496): Cardano gives the double root to rounding, where f' is rounding too, so
    a Newton step of f / f' can throw it far off and leave boundary pieces dangling, every
    curve arranged or not.  A step is taken only where it lowers |f|.  Against numpy's
    companion-matrix roots, and random double roots (x - r)^2 (x - s) and (x - r)^2."""
    monkeypatch.setattr(kernels, "COMPILED", compiled)
    a = np.array([-0.014955441732744948, 0.19540503491970837, 0.9505834396316798, 1.0])
    got = np.sort_complex(poly.roots_from_coefficients(a[None], 3)[0])
    want = np.sort_complex(np.roots(a[::-1]))
    np.testing.assert_allclose(got, want, atol=1e-7)
    rng = np.random.default_rng(5)
    r, t = rng.uniform(-1, 1, size=(2, 2000))
    cubic = np.column_stack([-r * r * t, r * r + 2 * r * t, -(2 * r + t), np.ones_like(r)])
    quadratic = np.column_stack([r * r, -2 * r, np.ones_like(r)])
    for coeffs, d, roots in (
        (cubic, 3, np.column_stack([r, r, t])),
        (quadratic, 2, np.column_stack([r, r])),
    ):
        got = np.sort(poly.roots_from_coefficients(coeffs, d).real, axis=1)
        # a double root is known to sqrt(rounding): 1e-7 of the coefficients' size
        np.testing.assert_allclose(got, np.sort(roots, axis=1), atol=1e-7)


@pytest.mark.parametrize("compiled", [True, False])
def test_a_small_real_root_beside_a_complex_pair_leaves_the_pair_complex(compiled, monkeypatch):
    """SEGESTA's curve 35 on the line u = 0 of a turned box: 0.0385 w^3 + w - 2.3e-17, a
    real root at 2.3e-17 and a pair at +-5.1i.  Dividing by the tiny root (backward
    deflation) would turn the pair into fake real roots (at 0.17 and 152), and a real
    root of 0 would leave the quadratic x^2 + b x: the quadratic comes from the top when
    the real root is the smaller.  Against numpy's companion-matrix roots, with random
    cubics of a tiny or zero real root and a complex pair, and random cubics with three
    real roots."""
    monkeypatch.setattr(kernels, "COMPILED", compiled)
    rng = np.random.default_rng(8)
    n = 3000
    small = rng.choice([0.0, 1.0], n) * 10.0 ** rng.uniform(-18, -3, n) * rng.choice([-1, 1], n)
    centre, spread = rng.uniform(-2, 2, n), 10.0 ** rng.uniform(-2, 1, n)
    cases = [
        np.column_stack([small, centre + 1j * spread, centre - 1j * spread]),
        rng.uniform(-3, 3, (n, 3)).astype(complex),
    ]
    for roots in cases:
        a = np.array([np.real(np.poly(r))[::-1] for r in roots]) * rng.uniform(0.01, 30, (n, 1))
        got = np.sort_complex(poly.roots_from_coefficients(a, 3))
        want = np.sort_complex(np.array([np.roots(row[::-1]) for row in a]))
        scale = 1 + np.abs(roots).max(axis=1, keepdims=True)
        np.testing.assert_allclose(got.real, want.real, atol=1e-9 * scale.max(), rtol=0)
        np.testing.assert_allclose(
            np.abs(got.imag), np.abs(want.imag), atol=1e-9 * scale.max(), rtol=0
        )
    a = np.array([[-2.32854224e-17, 1.0, 0.0, 3.84588827e-02]])
    r = poly.roots_from_coefficients(a, 3)[0]
    assert np.sum(np.abs(r.imag) < 1e-7) == 1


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
    np.testing.assert_allclose(
        np.abs(got[:, :, None] - want[:, None, :]).min(axis=2)[50:], 0, atol=1e-12
    )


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


def test_compiled_polish_equals_numpy(monkeypatch):
    """Newton on pairs of random cubics from starts near and far from their common
    points (some leave the basin, some are singular): the same operations, the same bits;
    the converged ones lie on both curves."""
    from cdpr_design.section.intersect import newton_polish

    rng = np.random.default_rng(5)
    n = 4000
    F, G = rng.normal(size=(n, 4, 4)), rng.normal(size=(n, 4, 4))
    F[:, 3, 1:] = G[:, 3, 1:] = F[:, 2, 2:] = G[:, 2, 2:] = F[:, 1, 3] = G[:, 1, 3] = 0.0  # cubics
    target = rng.uniform(-1, 1, (n, 2))
    for P in (F, G):  # through the target point
        P[:, 0, 0] -= poly.evaluate_rows(P, target[:, 0], target[:, 1])
    G[:50] = F[:50]  # singular Jacobian all along
    start = target + rng.normal(size=(n, 2)) * np.logspace(-12, 0, n)[:, None]
    monkeypatch.setattr(kernels, "COMPILED", True)
    fast = newton_polish(F, G, start)
    monkeypatch.setattr(kernels, "COMPILED", False)
    ref = newton_polish(F, G, start)
    np.testing.assert_array_equal(fast[0], ref[0])
    np.testing.assert_array_equal(fast[1], ref[1])
    done = fast[1] < 1e-12
    assert done.sum() > n / 2
    for P in (F, G):
        assert np.all(
            np.abs(poly.evaluate_rows(P[done], fast[0][done, 0], fast[0][done, 1])) < 1e-12
        )


def test_compiled_cluster_split_equals_numpy(monkeypatch):
    """Merge clusters of points at 1e-10 to 1e-8 with uncertainties either side of
    CERTAIN, split by their own uncertainty: the same labels either way; 2,000 points
    in three chains, linked only within a chain, stay three."""
    from cdpr_design.section.clusters import split_clusters

    rng = np.random.default_rng(6)
    cases = []
    for _ in range(400):
        n = int(rng.integers(1, 60))
        label = np.unique(rng.integers(0, int(rng.integers(1, 8)), n), return_inverse=True)[1]
        pts = rng.normal(0, 1e-9, (n, 2)) + rng.integers(0, 3, (n, 1)) * 1e-8
        radius = np.where(
            rng.random(n) < 0.6, 10 ** rng.uniform(-11, -10, n), 10 ** rng.uniform(-10, -7, n)
        )
        cases.append((label, pts, radius))
    chains = np.concatenate(
        [np.column_stack([x0 + 3e-10 * np.arange(700), np.zeros(700)]) for x0 in (0, 7e-7, 1.4e-6)]
    )
    cases.append((np.zeros(len(chains), dtype=int), chains, np.full(len(chains), 1e-10)))
    split = 0
    for label, pts, radius in cases:
        monkeypatch.setattr(kernels, "COMPILED", True)
        fast = split_clusters(label, pts, radius)
        monkeypatch.setattr(kernels, "COMPILED", False)
        np.testing.assert_array_equal(fast, split_clusters(label, pts, radius))
        split += fast.max() > label.max()
    assert split > 300 and fast.max() == 2  # most cases split; the chains are three


@pytest.mark.parametrize(
    "name, prune",
    [
        ("IPAnema 2, tilt:5, z = 2.0", True),
        ("SEGESTA, identity", True),
        ("perturbed m = 12", True),
        ("EndlessZ, rolled 3°", False),
    ],
)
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
