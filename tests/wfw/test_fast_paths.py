"""The WFW's fast paths against references that share no code with them.

* The facet normals through a basis of 6 columns (:func:`cdpr_design.wfw.terms.basis_tables`)
  against numpy determinants of the 5 x 5 minors, and the least term against the
  numpy hyperplane-shifting margin (:func:`cdpr_design.wfw.zonotope_margin` with
  ``compiled=False``).
* The Lipschitz bound in 3-D, on which the volume's reuse of the cover's values between
  heights (:class:`cdpr_design.wfw.trace.CoverMemo`) rests, against the numpy margin
  at random pairs of points.
* The volume with that reuse against the same quadrature with every cell evaluated
  afresh, and its cross-sections against the row-wise reference.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
import pytest
from numba import njit

from cdpr_design import library, rpy, wrench_matrix
from cdpr_design.testing.robots import perturbed_robot
from cdpr_design.wfw import WrenchSet, tension_limits, wfw_volume, zonotope_margin
from cdpr_design.wfw import trace as wfw_trace
from cdpr_design.wfw.capacity import margin_inputs
from cdpr_design.wfw.section import trace_wfw_slice
from cdpr_design.wfw.terms import (
    _basis_minors,
    _columns0,
    _minors,
    basis_tables,
    values,
    wedge_tables,
)
from cdpr_design.wfw.trace import lipschitz
from tests.common import EXAMPLES

EXAMPLE = EXAMPLES / "wrench_set.toml"


@njit(cache=False)
def _both_minors(C, B, xs, ys, tables, t2, t3, t4, t5, Dm, Db, ok):
    m = C.shape[0]
    W = np.empty((6, m))
    norms = np.empty(m)
    for i in range(xs.shape[0]):
        _columns0(C, B, xs[i], ys[i], W, norms)
        _minors(W, t2, t3, t4, t5, Dm[i])
        ok[i] = _basis_minors(W, tables[0], tables[1], tables[2], tables[3], tables[4], Db[i])


@njit(cache=False)
def _all_terms(P, sc, xs, ys, out_basis, out_minors):
    for i in range(xs.shape[0]):
        args = (P[0], P[1], P[2], P[12], P[3], P[4], P[5], P[6], sc[0], sc[1])
        rest = (P[7], P[8], P[9], P[10], P[11], sc[2], xs[i], ys[i])
        values(*args, *rest, out_basis[i], P[13])
        values(*args, *rest, out_minors[i], None)


def _plane(robot, z, R, ws):
    return trace_wfw_slice(robot, z, R, ws, cover=0).context


CASES = [
    ("IPAnema 2", 3.0, None),
    ("IPAnema 2", 1.2, None),
    ("perturbed", 0.5, (4.0, -3.0, 8.0)),
    ("Example spatial basic_7_cables", None, (2.0, 1.0, -3.0)),
]


def _robot(name):
    return perturbed_robot() if name == "perturbed" else library.load(name)


@pytest.mark.parametrize("name,z,angles", CASES)
def test_basis_minors_equal_numpy_determinants(name, z, angles):
    robot = _robot(name)
    R = rpy(*angles) if angles else np.eye(3)
    a = robot.base - robot.platform @ R.T
    z = float(0.5 * (a[:, 2].min() + a[:, 2].max())) if z is None else z
    m = robot.m
    C = np.ascontiguousarray(a - np.array([0.0, 0.0, z]))
    B = np.ascontiguousarray((robot.platform @ R.T) / robot.platform_scale)
    rng = np.random.default_rng(3)
    lo, hi = robot.frame_box
    xs = rng.uniform(lo[0], hi[0], 300)
    ys = rng.uniform(lo[1], hi[1], 300)
    K = len(list(combinations(range(m), 5)))
    Dm, Db = np.zeros((300, 6, K)), np.zeros((300, 6, K))
    ok = np.zeros(300, dtype=np.bool_)
    _both_minors(C, B, xs, ys, basis_tables(m), *wedge_tables(m), Dm, Db, ok)
    assert ok.mean() > 0.9, "the basis path serves almost every pose"
    # the reference: numpy determinants of W without row k on the columns S
    for i in range(0, 300, 15):
        if not ok[i]:
            continue
        W = wrench_matrix(robot, np.array([[xs[i], ys[i], z]]), R, robot.platform_scale)[0]
        ref = np.array(
            [
                [
                    np.linalg.det(np.delete(W, k, axis=0)[:, list(S)])
                    for S in combinations(range(m), 5)
                ]
                for k in range(6)
            ]
        )
        np.testing.assert_allclose(Db[i], ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Db[ok], Dm[ok], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name,z,angles", CASES[:3])
def test_least_term_equals_the_numpy_margin(name, z, angles):
    robot = _robot(name)
    R = rpy(*angles) if angles else None
    t = float(tension_limits(robot, WrenchSet(), None)[1].max())
    ws = (
        WrenchSet.from_toml(EXAMPLE)
        if name == "IPAnema 2"
        else WrenchSet(force=[[-0.05 * t, 0.05 * t]] * 3, moment=[[-0.005 * t, 0.005 * t]] * 3)
    )
    plane = _plane(robot, z, R, ws)
    b = plane.bounds
    rng = np.random.default_rng(5)
    xs = rng.uniform(b[0], b[1], 400)
    ys = rng.uniform(b[2], b[3], 400)
    out_b = np.empty((400, plane.nf + 4))
    out_m = np.empty_like(out_b)
    _all_terms(plane.P, plane.sc, xs, ys, out_b, out_m)
    fin = np.isfinite(out_m)
    assert np.array_equal(np.isfinite(out_b), fin)
    np.testing.assert_allclose(out_b[fin], out_m[fin], rtol=0, atol=1e-12 * t)
    t_min, t_max, centre, half, L = margin_inputs(robot, ws, None, None, None, None)
    W = wrench_matrix(robot, np.column_stack([xs, ys, np.full(400, z)]), R, moment_scale=L)
    ref, _ = zonotope_margin(W, t_min, t_max, centre, half, compiled=False)
    least = np.min(out_b[:, : plane.nf], axis=1)
    np.testing.assert_allclose(least, ref - plane.sc[0], rtol=0, atol=1e-9 * t)


def test_duplicated_cable_takes_the_minors():
    robot = library.load("IPAnema 2")
    base, plat = robot.base.copy(), robot.platform.copy()
    base[1], plat[1] = base[0], plat[0]  # cable 2 on cable 1: no basis of 6 holds both
    C = np.ascontiguousarray(base - plat - np.array([0.0, 0.0, 3.0]))
    B = np.ascontiguousarray(plat / robot.platform_scale)
    W, norms, D = np.empty((6, 8)), np.empty(8), np.empty((6, 56))
    _columns0(C, B, 0.3, -0.2, W, norms)
    # rank 6 still (seven distinct columns): a basis exists and misses the copy
    assert _basis_minors(W, *basis_tables(8), D)
    ref = np.empty((6, 56))
    _minors(W, *wedge_tables(8), ref)
    np.testing.assert_allclose(D, ref, rtol=0, atol=1e-12)
    W[:, 2:] = W[:, :1]  # rank 2: no basis, the caller falls back to the minors
    assert not _basis_minors(W, *basis_tables(8), D)


@pytest.mark.parametrize("R", [None, "tilt"])
def test_lipschitz_bound_in_3d_holds_against_the_numpy_margin(R):
    robot = library.load("IPAnema 2")
    ws = WrenchSet.from_toml(EXAMPLE)
    Rm = rpy(6.0, -4.0, 10.0) if R else np.eye(3)
    z0, dz = 2.5, 0.3
    plane = _plane(robot, z0, Rm, ws)
    t_min, t_max, centre, half, L = margin_inputs(robot, ws, None, None, None, None)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(40):
        cx, cy = rng.uniform(-3.0, 3.0, 2)
        hx, hy = rng.uniform(0.02, 0.4, 2)
        Lc = float(lipschitz(plane, [cx], [cy], [hx], [hy], dz)[0])
        p = np.column_stack(
            [
                cx + hx * rng.uniform(-1, 1, 30),
                cy + hy * rng.uniform(-1, 1, 30),
                z0 + dz * rng.uniform(-1, 1, 30),
            ]
        )
        f, _ = zonotope_margin(
            wrench_matrix(robot, p, Rm, moment_scale=L), t_min, t_max, centre, half, compiled=False
        )
        d = np.linalg.norm(p[:, None] - p[None], axis=2)
        ratio = np.abs(f[:, None] - f[None]) / np.where(d > 0, d, np.inf)
        worst = max(worst, float(ratio.max() / Lc))
    assert 0.0 < worst <= 1.0


def test_volume_with_reused_cover_values_equals_fresh_cover(monkeypatch):
    robot = library.load("IPAnema 2")
    ws = WrenchSet.from_toml(EXAMPLE)
    reused = wfw_volume(robot, None, ws, tol=1e-3)
    spared = sum(s.cover["cells"] - s.cover["evaluated"] for s in reused.slices.values())
    assert spared > 0.2 * sum(s.cover["cells"] for s in reused.slices.values())
    monkeypatch.setattr(wfw_trace, "MEMO_HEIGHTS", 0)  # every cell evaluated at its height
    fresh = wfw_volume(robot, None, ws, tol=1e-3)
    assert all(s.cover["cells"] == s.cover["evaluated"] for s in fresh.slices.values())
    assert sorted(fresh.slices) == sorted(reused.slices)
    for z, s in fresh.slices.items():
        assert reused.slices[z].area == pytest.approx(s.area, rel=1e-12, abs=1e-12)
        assert reused.slices[z].cover["missed"] == s.cover["missed"] == 0
    assert reused.volume == pytest.approx(fresh.volume, rel=1e-12)
    assert reused.unclosed == fresh.unclosed == 0


def test_volume_nodes_against_the_row_wise_reference():
    robot = library.load("IPAnema 2")
    ws = WrenchSet.from_toml(EXAMPLE)
    w = wfw_volume(robot, None, ws, tol=1e-2)
    zs = sorted(z for z, s in w.slices.items() if s.area > 0)
    for z in (zs[len(zs) // 4], zs[len(zs) // 2]):
        rows = trace_wfw_slice(robot, z, None, ws, method="rows", tol=1e-9)
        assert w.slices[z].area == pytest.approx(rows.area, rel=1e-8)
