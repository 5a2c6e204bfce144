"""Concurrent pencils: many curves through one point, taken as one structure.

The robot: CASPR's in-development XL_Laser, cable set ``darwin_model`` (12 cables,
``tests/data/peers``): a lower anchor (z = 0.08 m) and an upper one (z = 2.3 m) at
each corner of a 4 m frame.  Next to those posts many curves pass through one point:

* at z = 0.2 m, seven columns span only five dimensions at a point of the right side, and
  the seven curves of their 6-sets pass through it at angles down to 1e-7 rad;
* at z = 0.0145 m the lower attachments reach their anchors' level (a flat face): each
  lower cable has zero length at one point, through which C(11, 5) = 462 curves pass,
  and two lower cables of a side are collinear at one point of it (210 curves).

References that share no code with the tracer (:mod:`cdpr_design.testing.reference`):
the row-wise bisection (the null-space point test, cross-checked with Theorem 1), Theorem 1
in exact rational arithmetic at points beside the traced boundary, the rank of the
wrench matrix from numpy's SVD, and Monte Carlo with its error bar for the volume.
"""

from __future__ import annotations

import itertools
import logging
import math

import numpy as np
import pytest
from scipy.optimize import least_squares

from cdpr_design import evaluate_workspace, library, rpy, wrench_closure
from cdpr_design.errors import InputError
from cdpr_design.io import read_caspr_xml
from cdpr_design.section import candidates, default_prune, pencil, poly, trace_slice
from cdpr_design.section.clusters import special_points
from cdpr_design.section.curves import curve_coefficients
from cdpr_design.section.lines import Box
from cdpr_design.section.types import Component, SliceFrame
from cdpr_design.testing.checks import assert_row_area, check_loops
from cdpr_design.testing.reference import exact_inside
from cdpr_design.wrench import wrench_matrix
from tests.common import DATA

XL_LASER = (
    DATA
    / "peers"
    / "caspr"
    / "indev_models"
    / "CUHK"
    / "PoCaBot_family"
    / "XL_Laser"
    / "XL_Laser_cables.xml"
)
#: The heights where the lower (upper) attachments reach their anchors' level [m]: the
#: anchors' z minus (plus) the attachments' 0.0655 m.
LOWER_FACE, UPPER_FACE = 0.08 - 0.0655, 2.3 + 0.0655


@pytest.fixture(scope="module")
def xl_laser():
    robot = read_caspr_xml(XL_LASER, cable_set="darwin_model")
    assert robot.m == 12
    return robot


def _line(theta: float, offset: float = 0.0) -> np.ndarray:
    """The line through offset * normal with direction angle theta, as a (4, 4) polynomial."""
    C = np.zeros((4, 4))
    C[1, 0], C[0, 1] = -math.sin(theta), math.cos(theta)
    C[0, 0] = -offset
    return C


# ----------------------------------------------------------------------------------
# the pencil's point in the arrangement
# ----------------------------------------------------------------------------------
def _box():
    return Box(np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]))


def _special_points(lines):
    comps = [Component(C=poly.normalise(C), degree=1, sets=[(k,)]) for k, C in enumerate(lines)]
    pts, owners, _, strict = special_points(comps, [1] * len(comps), (-1.0, 1.0), _box())
    return pts, owners, strict


def test_lines_meeting_at_small_angles_in_one_point_give_one_special_point():
    """Four lines through (0.3, 0.2), three of them 2e-6 and 5e-6 rad apart and one at
    0.02 rad, each missing the point by up to 6e-14 (the curves' own rounding): the
    near-tangent pairs' intersections scatter along the common direction by ~3e-8, far
    more than their computed uncertainty (the evaluation's rounding over the sine of
    their angle), so the split by uncertainty keeps them apart; they are one point,
    owned by the four."""
    p = np.array([0.3, 0.2])
    lines = []
    for t, miss in ((0.4, 6e-14), (0.4 + 2e-6, -5e-14), (0.4 + 5e-6, 4e-14), (0.42, 0.0)):
        C = _line(t)
        C[0, 0] = -float(poly.evaluate(C, p[:1], p[1:])[0]) + miss
        lines.append(C)
    pts, owners, strict = _special_points(lines)
    near = np.flatnonzero(np.hypot(*(pts - p).T) < 1e-6)
    assert len(near) == 1, f"{len(near)} special points for one pencil: {pts[near] - p}"
    assert strict[near[0]] == {0, 1, 2, 3} and owners[near[0]] == {0, 1, 2, 3}


def test_curves_passing_near_one_point_across_each_other_give_one_special_point():
    """Three lines at 60 degrees to each other that miss a common point by 3e-9 (a
    triangle of that size, a pencil cut a little off its height) give one point."""
    lines = [
        _line(t, o)
        for t, o in ((0.1, 0.0), (0.1 + math.pi / 3, 3e-9), (0.1 + 2 * math.pi / 3, -2e-9))
    ]
    pts, _, strict = _special_points(lines)
    assert len(pts) == 1 and strict[0] == {0, 1, 2}


def test_a_triangle_beyond_the_pencil_reach_keeps_its_three_corners():
    """The same three lines 3e-7 off one point (one cluster of intersections, beyond
    ``PENCIL_REACH``): a real, small triangle."""
    lines = [
        _line(t, o)
        for t, o in ((0.1, 0.0), (0.1 + math.pi / 3, 3e-7), (0.1 + 2 * math.pi / 3, -3e-7))
    ]
    pts, _, _ = _special_points(lines)
    assert len(pts) == 3


def test_the_seven_curves_of_a_rank_five_seven_set_meet_in_one_traced_point(xl_laser):
    """XL_Laser at z = 0.2: the columns of cables {1, 2, 3, 4, 5, 7, 10} have rank 5 at one
    point of the right side (numpy's SVD, by least squares on the 6 x 6 determinants);
    the arrangement of their seven curves has one special point there, owned by all
    seven, although the curves meet at angles down to 1e-7 rad."""
    robot, z = xl_laser, 0.2
    U = [0, 1, 2, 3, 4, 6, 9]
    sets = list(itertools.combinations(U, 6))

    def dets(xy):
        W = wrench_matrix(
            robot, np.array([[xy[0], xy[1], z]]), np.eye(3), moment_scale=robot.platform_scale
        )[0]
        W = W / np.linalg.norm(W, axis=0)
        return [np.linalg.det(W[:, list(S)]) for S in sets]

    point = least_squares(dets, [3.838, 3.365], xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    W = wrench_matrix(
        robot, np.array([[*point, z]]), np.eye(3), moment_scale=robot.platform_scale
    )[0]
    sv = np.linalg.svd(W[:, U] / np.linalg.norm(W[:, U], axis=0), compute_uv=False)
    assert sv[5] < 1e-12 * sv[0] and sv[4] > 1e-2 * sv[0]  # rank 5

    frame = SliceFrame(centre=np.array([2.001, 2.0]), scale=2.06745, angle=0.6151, z=z)
    all_sets, C, zero, _, _ = curve_coefficients(robot, np.eye(3), frame)
    rows = [all_sets.index(S) for S in sets]
    comps = [
        Component(C=C[k], degree=int(poly.degree(C[k], 1e-8)), sets=[all_sets[k]]) for k in rows
    ]
    local = frame.to_local(point)
    g = np.column_stack(
        [
            poly.evaluate_grid(poly.d_du(C[rows]), local[:1], local[1:])[:, 0],
            poly.evaluate_grid(poly.d_dv(C[rows]), local[:1], local[1:])[:, 0],
        ]
    )
    angles = np.sort(np.arctan2(g[:, 1], g[:, 0]) % np.pi)
    assert np.min(np.diff(angles)) < 1e-6  # some of them nearly tangent
    box = Box(frame.to_local(np.array([[3.7, 3.2], [3.95, 3.2], [3.95, 3.5], [3.7, 3.5]])))
    degrees = list(poly.degrees_in_v(np.array([c.C for c in comps]), 1e-12))
    pts, _, _, strict = special_points(
        comps, degrees, (float(box.corners[:, 0].min()), float(box.corners[:, 0].max())), box
    )
    near = np.flatnonzero(np.hypot(*(pts - local).T) < 1e-6)
    assert len(near) == 1, f"{len(near)} points within 1e-6 of the pencil's point"
    assert strict[near[0]] == set(range(7))
    assert np.hypot(*(pts[near[0]] - local)) < 1e-9


# ----------------------------------------------------------------------------------
# the candidate curves at a pencil
# ----------------------------------------------------------------------------------
def test_separating_keeps_the_two_lines_that_bound_a_sector_of_a_pencil():
    """Sixty lines through one point; the region is the sector between the directions 0.3
    and 1.1 rad (and its opposite, through the point): on squares about the point only
    the two lines along those directions separate inside from outside."""
    rng = np.random.default_rng(3)
    p = np.array([0.1, -0.2])
    thetas = np.r_[0.3, 1.1, rng.uniform(0, np.pi, 58)]
    C = []
    for t in thetas:
        L = _line(t)
        L[0, 0] = -float(poly.evaluate(L, p[:1], p[1:])[0])
        C.append(L)
    C = np.array(C)

    def classify(q):
        a = np.arctan2(q[:, 1] - p[1], q[:, 0] - p[0]) % np.pi
        return (a > 0.3) & (a < 1.1)

    hit = pencil.separating(p[None], C, _box(), classify)
    assert np.flatnonzero(hit).tolist() == [0, 1]


def _lower_face(robot):
    """The cross-section at the lower face plus 1e-9 of the z bound's height (where the
    evaluator traces next to a flat face), traced by default."""
    return trace_slice(robot, LOWER_FACE + 1e-9 * 2.3506)


def test_xl_laser_at_its_lower_face_closes_its_loop_with_few_curves(xl_laser, caplog):
    """Hundreds of curves pass through each corner, 210 through a point of each side:
    the loop closes, fewer than ``COVER_CURVES`` curves are arranged, and nothing falls
    back on every curve."""
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = _lower_face(xl_laser)
    check_loops(s)
    assert len(s.loops) == 1 and s.area > 13
    assert len(s.arrangement.curves) < candidates.COVER_CURVES
    assert "fallback" not in caplog.text and "did not settle" not in caplog.text


def _beside(arc, at: int, d: float):
    """Points d [m] either side of an arc's polyline at its point ``at``: (inside, outside)."""
    p = arc.points
    t = p[min(at + 1, len(p) - 1)] - p[max(at - 1, 0)]
    n = np.array([-t[1], t[0]]) / np.hypot(*t)  # left of the travel direction: inside
    return tuple(p[at] + d * n), tuple(p[at] - d * n)


@pytest.mark.slow
def test_xl_laser_at_its_lower_face_agrees_with_exact_theorem_1_beside_its_arcs(xl_laser):
    """Exact rational Theorem 1 (the numeric point tests' margins vanish this close to
    the face) agrees with the traced loop 1e-6 m either side of the middle of its three
    longest arcs, and of the arcs next to the zero-length points of the lower cables
    (where 462 curves meet), 1e-4 m from the point."""
    robot = xl_laser
    s = _lower_face(robot)
    z = s.z
    arcs = s.loops[0].arcs
    length = [float(np.sum(np.hypot(*np.diff(a.points, axis=0).T))) for a in arcs]
    probes = [
        _beside(arcs[k], len(arcs[k].points) // 2, 1e-6) for k in np.argsort(length)[::-1][:3]
    ]
    for i in (1, 3, 5, 7):  # the lower cables (0-based)
        point = robot.base[i, :2] - robot.platform[i, :2]
        for a in arcs:
            for end, step in ((0, 1), (len(a.points) - 1, -1)):
                if np.hypot(*(a.points[end] - point)) < 1e-6:
                    far = np.cumsum(np.hypot(*np.diff(a.points[::step], axis=0).T))
                    if far[-1] > 2e-4:
                        at = int(np.searchsorted(far, 1e-4)) + 1
                        probes.append(
                            _beside(a, at if step == 1 else len(a.points) - 1 - at, 1e-6)
                        )
    assert len(probes) >= 5
    for inside, outside in probes:
        assert exact_inside(robot, inside, z) and not exact_inside(robot, outside, z)


@pytest.mark.slow
@pytest.mark.parametrize("z", [0.2, 1.19, UPPER_FACE - 1e-9 * 2.3506])
def test_xl_laser_cross_sections_match_the_row_wise_bisection(xl_laser, z):
    """The heights of the issue (0.2: a rank-5 seven-set's pencil on a side; 1.19) and the
    upper face's bracket, traced by default from candidate curves (12 cables), against
    the row-wise bisection of the point test."""
    s = trace_slice(xl_laser, z)
    check_loops(s)
    assert len(s.arrangement.curves) < candidates.COVER_CURVES
    if z < 2:
        assert_row_area(s, xl_laser, z, None)


@pytest.mark.slow
def test_xl_laser_volume_finishes_and_agrees_with_monte_carlo(xl_laser):
    """The volume at tol 1e-3 against 200,000 Monte Carlo samples of the null-space point
    test in the z bound's box (4 standard errors plus the tolerance), whose answers the LP
    test repeats on 2,000 of them."""
    w = evaluate_workspace(xl_laser, tol=1e-3, margin_samples=0)
    assert w.volume_error <= 1.5e-3 * w.volume
    rng = np.random.default_rng(11)
    lo = np.r_[xl_laser.base[:, :2].min(axis=0), LOWER_FACE]
    hi = np.r_[xl_laser.base[:, :2].max(axis=0), UPPER_FACE]
    n = 200_000
    p = lo + (hi - lo) * rng.random((n, 3))
    inside = wrench_closure(xl_laser, p)
    assert np.array_equal(wrench_closure(xl_laser, p[:2000], method="lp"), inside[:2000])
    frac = inside.mean()
    box = float(np.prod(hi - lo))
    mc, err = frac * box, box * math.sqrt(frac * (1 - frac) / n)
    assert abs(w.volume - mc) <= 4 * err + 1e-3 * w.volume, (
        f"traced {w.volume} vs Monte Carlo {mc} +- {err}"
    )


# ----------------------------------------------------------------------------------
# bounds: no round goes on towards the full arrangement
# ----------------------------------------------------------------------------------
def test_candidate_rounds_that_do_not_settle_keep_their_arrangement_at_twelve_cables(
    xl_laser, monkeypatch, caplog
):
    """With one round allowed, the 12-cable cross-section does not settle; it is kept as
    traced (logged) instead of arranging all 924 curves."""
    from cdpr_design.section import trace as trace_module

    arranged = []
    sweep = trace_module.sweep

    def counting(comps, *args, **kwargs):
        arranged.append(len(comps))
        return sweep(comps, *args, **kwargs)

    monkeypatch.setattr(candidates, "PRUNE_ROUNDS", 1)
    monkeypatch.setattr(trace_module, "sweep", counting)
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(xl_laser, 1.19)
    assert max(arranged) < candidates.FALLBACK_CURVES
    assert "kept as traced" in caplog.text
    assert s.area > 0


# ----------------------------------------------------------------------------------
# one default path
# ----------------------------------------------------------------------------------
def test_trace_slice_defaults_to_the_evaluators_candidate_curves():
    """From 8 cables (and for a stack of orientations) trace_slice arranges candidate
    curves by default, as evaluate_workspace does; exhaustive=True (or prune=False)
    arranges every curve, with the same area."""
    robot, z, R = library.load("IPAnema 2"), 2.5, rpy(5.0, -7.0, 12.0)
    seven = library.load("Example spatial basic_7_cables")
    assert default_prune(robot) and not default_prune(seven) and default_prune(seven, 2)
    default, pruned = trace_slice(robot, z, R), trace_slice(robot, z, R, prune=True)
    full, unpruned = (
        trace_slice(robot, z, R, exhaustive=True),
        trace_slice(robot, z, R, prune=False),
    )
    # the candidates' arrangement holds a few of the 28
    # curves, the exhaustive one all (and the bounds)
    assert len(default.arrangement.curves) == len(pruned.arrangement.curves) < 28
    assert len(full.arrangement.curves) == len(unpruned.arrangement.curves) == 28 + 4
    assert default.area == pruned.area and full.area == unpruned.area
    assert default.area == pytest.approx(full.area, rel=1e-10)
    assert len(trace_slice(seven, 0.5).arrangement.curves) == len(
        trace_slice(seven, 0.5, exhaustive=True).arrangement.curves
    )


def test_exhaustive_and_prune_together_is_an_input_error():
    with pytest.raises(InputError, match="exhaustive"):
        trace_slice(library.load("IPAnema 2"), 2.5, exhaustive=True, prune=True)
