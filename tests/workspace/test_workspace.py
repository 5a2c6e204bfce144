"""evaluate_workspace against references that share no code with the tracer.

Every expected value here comes from the point test (``wrench_closure``, null-space
form) applied to samples, grids or bisections -- never from the evaluator's
or the tracer's own output:

* Monte Carlo: uniform samples in the box of the points ``A_i - R b_i`` (the WCW lies
  in their convex hull), with the binomial error bar ``sigma = V_box sqrt(p(1-p)/N)``;
* a 3-D midpoint grid at h and h/2 with Richardson extrapolation;
* a closed form: MACARM at identity is a box (rectangular cross-sections of constant
  area), whose edges are bisected with the point test along axes through its centre;
* z-extents bisected on "some point of a 2-D grid at this height is inside";
* task-box scales bisected on "every sampled point of the box's faces is inside";
* 3-D connected components of a grid (scipy.ndimage.label).

Evaluations are cached per module and most run at tol 1e-3 or 1e-4 to keep the file
quick.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

import numpy as np
import pandas as pd
import pytest

import cdpr_design as cd
from cdpr_design import Robot, Workspace, evaluate_workspace, library, rpy, wrench_closure
from cdpr_design.errors import InputError
from cdpr_design.orientations import orientation_set
from cdpr_design.testing.robots import perturbed_robot
from cdpr_design.workspace.events import loop_cycle, loop_type, signature
from cdpr_design.workspace.records import record
from tests.common import STUDIES

IDENTITY = (0.0, 0.0, 0.0)
TILTED = (5.0, -4.0, 8.0)  # roll, pitch, yaw [deg]: no symmetry left, cubic curves


# -- robots ---------------------------------------------------------------------------
@lru_cache(maxsize=None)
def robot(name: str) -> Robot:
    return perturbed_robot() if name == "perturbed" else library.load(name)


@lru_cache(maxsize=None)
def workspace(name: str, angles=IDENTITY, tol: float = 1e-4, **kw) -> Workspace:
    """One cached evaluation per (robot, orientation, tol, options)."""
    orientations = kw.pop("orientations", None)
    R = orientation_set(orientations) if orientations is not None else rpy(*angles)
    return evaluate_workspace(robot(name), R, tol=tol, margin_samples=0, **dict(kw))


def hull_box(rob: Robot, rotations) -> tuple[np.ndarray, np.ndarray]:
    """Box containing the WCW of every rotation: the WCW lies in hull(A_i - R b_i)."""
    boxes = [rob.base - rob.platform @ R.T for R in rotations]
    lo = np.max([b.min(axis=0) for b in boxes], axis=0)  # the set lies in every hull
    hi = np.min([b.max(axis=0) for b in boxes], axis=0)
    return lo, hi


def inside_all(rob: Robot, points: np.ndarray, rotations) -> np.ndarray:
    ok = np.ones(len(points), dtype=bool)
    for R in rotations:
        idx = np.flatnonzero(ok)
        ok[idx] = wrench_closure(rob, points[idx], R)
    return ok


@lru_cache(maxsize=None)
def monte_carlo(name: str, angles=IDENTITY, n: int = 1_000_000, seed: int = 1, orientations=None):
    """(volume, sigma, inside samples, box volume) of the WCW (or of an orientation set)."""
    rob = robot(name)
    Rs = orientation_set(orientations) if orientations is not None else rpy(*angles)[None]
    lo, hi = hull_box(rob, Rs)
    if np.any(hi <= lo):
        return 0.0, 0.0, np.zeros((0, 3)), 0.0
    p = np.random.default_rng(seed).uniform(lo, hi, size=(n, 3))
    inside = inside_all(rob, p, Rs)
    box = float(np.prod(hi - lo))
    frac = inside.mean()
    return frac * box, box * math.sqrt(frac * (1 - frac) / n), p[inside], box


def midpoint_grid(rob: Robot, R: np.ndarray, n: int):
    """Inside flags (n, n, n) of the cell centres of an
    n^3 grid over the hull box, and the cell (3,)."""
    lo, hi = hull_box(rob, [R])
    h = (hi - lo) / n
    axes = [lo[k] + h[k] * (np.arange(n) + 0.5) for k in range(3)]
    X, Y = np.meshgrid(axes[0], axes[1], indexing="ij")
    xy = np.column_stack([X.ravel(), Y.ravel()])
    planes = [
        wrench_closure(rob, np.column_stack([xy, np.full(len(xy), z)]), R).reshape(n, n)
        for z in axes[2]
    ]
    return np.stack(planes, axis=2), h, axes


def plane_nonempty(rob: Robot, R: np.ndarray, z: float, n: int = 100) -> bool:
    """Whether some point of an n x n midpoint grid over the hull box at height z is inside."""
    lo, hi = hull_box(rob, [R])
    x = lo[0] + (hi[0] - lo[0]) / n * (np.arange(n) + 0.5)
    y = lo[1] + (hi[1] - lo[1]) / n * (np.arange(n) + 0.5)
    X, Y = np.meshgrid(x, y, indexing="ij")
    return bool(
        wrench_closure(rob, np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)]), R).any()
    )


def grid_z_extent(
    rob: Robot, R: np.ndarray, n: int = 100, dz: float = 1e-7
) -> tuple[float, float]:
    """Lowest and highest non-empty heights (2-D grid
    test), bisected to dz from a 21-level scan."""
    lo, hi = hull_box(rob, [R])
    levels = np.linspace(lo[2], hi[2], 21)
    full = np.flatnonzero([plane_nonempty(rob, R, z, n) for z in levels])
    assert full.size, "the grid finds no inside point"
    ends = []
    for k, step in ((full[0], -1), (full[-1], 1)):
        z_in = levels[k]
        z_out = levels[k + step] if 0 <= k + step < len(levels) else (lo[2] if step < 0 else hi[2])
        while abs(z_in - z_out) > dz:
            mid = 0.5 * (z_in + z_out)
            if plane_nonempty(rob, R, mid, n):
                z_in = mid
            else:
                z_out = mid
        ends.append(z_in)
    return ends[0], ends[1]


def box_faces(centre, half, scale: float, k: int = 15) -> np.ndarray:
    """k x k points on each of the six faces of the box centre ± scale * half."""
    u = np.linspace(-1.0, 1.0, k)
    A, B = (g.ravel() for g in np.meshgrid(u, u, indexing="ij"))
    faces = []
    for axis in range(3):
        a, b = (i for i in range(3) if i != axis)
        for sign in (-1.0, 1.0):
            P = np.empty((len(A), 3))
            P[:, axis], P[:, a], P[:, b] = sign, A, B
            faces.append(P)
    return np.asarray(centre) + scale * np.asarray(half) * np.vstack(faces)


def task_box_scale_bisected(
    rob: Robot, R: np.ndarray, box, k: int = 15, eps: float = 1e-6
) -> float:
    """Largest scale about the box's centre with every sampled face point inside."""
    box = np.asarray(box, dtype=float)
    centre, half = (box[0::2] + box[1::2]) / 2, (box[1::2] - box[0::2]) / 2

    def fits(s):
        return bool(wrench_closure(rob, box_faces(centre, half, s, k), R).all())

    a, b = 0.0, 1.0
    while fits(b):
        a, b = b, 2 * b
    while b - a > eps:
        m = 0.5 * (a + b)
        a, b = (m, b) if fits(m) else (a, m)
    return a


def bisect_axis(
    rob: Robot,
    R,
    centre: np.ndarray,
    axis: int,
    sign: float,
    reach: float,
    eps: float,
    tol: float = 1e-13,
) -> float:
    """Coordinate where the ray from the (inside) centre along ±axis leaves the WCW.

    The point test decides at ``tol``, far below its default (1e-9), which moves the
    decided boundary inwards by about 1e-9 of the frame scale: on MACARM's box that
    shrinks the area by 3.3e-9 relative (3.3e-13 at tol 1e-13).
    """

    def inside(t):
        p = centre.copy()
        p[axis] += sign * t
        return bool(wrench_closure(rob, p, R, tol=tol)[0])

    assert inside(0.0)
    a, b = 0.0, reach
    assert not inside(b)
    while b - a > eps:
        m = 0.5 * (a + b)
        a, b = (m, b) if inside(m) else (a, m)
    return centre[axis] + sign * 0.5 * (a + b)


# -- 1. volume against Monte Carlo ------------------------------------------------------
MC_CASES = [
    ("IPAnema 2", IDENTITY),
    ("SeGeSTA (cdpyr)", IDENTITY),
    ("Example spatial cross_8_cables", IDENTITY),
    ("MACARM", IDENTITY),
    ("Example spatial cross_8_cables", TILTED),
    ("IPAnema 2", (5.0, 0.0, 0.0)),  # slanted top and bottom faces: A(z) has kinks near both ends
    ("perturbed", IDENTITY),
]


@pytest.mark.parametrize("name, angles", MC_CASES)
def test_volume_matches_monte_carlo(name, angles):
    tol = 1e-4
    ws = workspace(name, angles, tol)
    v_mc, sigma, _, _ = monte_carlo(name, angles)
    assert ws.volume > 0
    assert abs(ws.volume - v_mc) <= 4 * sigma + tol * ws.volume, (ws.volume, v_mc, sigma)


def test_perturbed_robot_has_cubic_boundary():
    sl = cd.trace_slice(robot("perturbed"), 0.5, exhaustive=True)
    kinds = {a.kind for lp in sl.loops for a in lp.arcs}
    assert kinds == {"cubic"}


# -- 2. 3-D grid with Richardson extrapolation ------------------------------------------
def test_volume_matches_richardson_grid():
    """Midpoint cells at h and h/2 (64^3 and 128^3) on the perturbed (cubic) robot.

    The count of an indicator converges erratically (its error is not a smooth power of
    h), so the Richardson value V_R = (4 V_{h/2} - V_h) / 3 is trusted only to
    |V_{h/2} - V_h|, three times Richardson's own error estimate.
    """
    rob, R = robot("perturbed"), np.eye(3)
    vols = []
    for n in (64, 128):
        inside, h, _ = midpoint_grid(rob, R, n)
        vols.append(inside.sum() * float(np.prod(h)))
    v_h, v_h2 = vols
    v_rich = (4 * v_h2 - v_h) / 3
    ws = workspace("perturbed", IDENTITY, 1e-4)
    assert abs(ws.volume - v_rich) <= abs(v_h2 - v_h) + 1e-4 * ws.volume, (
        ws.volume,
        v_h,
        v_h2,
        v_rich,
    )


# -- 3. closed form: a box ------------------------------------------------------------------
@pytest.fixture(scope="module")
def macarm_box():
    """MACARM at identity by bisection with the point test: the box's min and max corners.

    The anchors are the corners of a cube and the attachments those of a smaller box with
    the same orientation, so the WCW is the box of the points A_i - b_i; check it: the
    faces shrunk by 1e-4 of the size are inside, grown by 1e-6 outside.  (Closer than
    ~1e-5 to two faces at once, the null-space entries of two cables are both below
    the point test's tolerance: its decision, not the workspace, changes there.)
    """
    rob = robot("MACARM")
    lo, hi = hull_box(rob, [np.eye(3)])
    centre = (lo + hi) / 2
    reach = float(np.max(hi - lo))
    eps = 1e-10 * reach
    box_lo = np.array([bisect_axis(rob, None, centre, k, -1.0, reach, eps) for k in range(3)])
    box_hi = np.array([bisect_axis(rob, None, centre, k, 1.0, reach, eps) for k in range(3)])
    half = (box_hi - box_lo) / 2
    mid = (box_lo + box_hi) / 2
    assert wrench_closure(rob, box_faces(mid, half, 1 - 1e-4, k=21)).all()
    faces = box_faces(mid, half, 1 + 1e-6, k=21)
    assert not wrench_closure(rob, faces).any()
    return box_lo, box_hi


def test_box_workspace_volume_closed_form(macarm_box):
    """V = A x height to 1e-6 relative at tol 1e-7."""
    lo, hi = macarm_box
    area = (hi[0] - lo[0]) * (hi[1] - lo[1])
    v_exact = area * (hi[2] - lo[2])
    ws = workspace("MACARM", IDENTITY, 1e-7)
    assert abs(ws.volume - v_exact) <= 1e-6 * v_exact, (ws.volume, v_exact, ws.volume_error)
    # every cross-section is the rectangle
    inner = ws.profile["area"][1:-1]
    np.testing.assert_allclose(inner, area, rtol=1e-9)


def test_box_workspace_monte_carlo_is_the_box(macarm_box):
    """Every Monte Carlo sample in the hull box is inside: the box is the workspace."""
    lo, hi = macarm_box
    v_mc, sigma, pts, box = monte_carlo("MACARM")
    assert sigma == 0 and v_mc == box
    # the bisected edges sit within the point test's decision tolerance of the hull's
    np.testing.assert_allclose(box, np.prod(hi - lo), rtol=1e-7)


# -- 4. tol honoured ---------------------------------------------------------------------
@pytest.mark.parametrize(
    "name, angles",
    [
        ("IPAnema 2", IDENTITY),
        ("Example spatial cross_8_cables", TILTED),
    ],
)
def test_tolerance_is_honoured(name, angles):
    coarse, fine = workspace(name, angles, 1e-3), workspace(name, angles, 1e-6)
    # slack: the 1e-6 run's own error, at most 2e-6 V (asserted next)
    assert abs(coarse.volume - fine.volume) <= coarse.volume_error + 2e-6 * fine.volume, (
        coarse.volume,
        coarse.volume_error,
        fine.volume,
    )
    # the estimate includes the area at each end times the z-bisection step: factor 2
    assert fine.volume_error <= 2 * 1e-6 * fine.volume
    assert coarse.volume_error <= 2 * 1e-3 * coarse.volume


# -- 5. z-extent --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "name, angles", [("IPAnema 2", IDENTITY), ("Example spatial cross_8_cables", IDENTITY)]
)
def test_z_range_matches_grid_bisection_flat_ends(name, angles):
    """Flat top and bottom faces: the 2-D grid sees
    the face at once, so both agree to tol x height."""
    tol = 1e-4
    ws = workspace(name, angles, tol)
    rob, R = robot(name), rpy(*angles)
    lo, hi = hull_box(rob, [R])
    height = hi[2] - lo[2]
    z_lo, z_hi = grid_z_extent(rob, R, n=100, dz=1e-7 * height)
    assert ws.z_range is not None
    assert abs(ws.z_range[0] - z_lo) <= tol * height + 1e-7 * height
    assert abs(ws.z_range[1] - z_hi) <= tol * height + 1e-7 * height
    assert ws.orientation_z_ranges[0] == pytest.approx(ws.z_range, abs=tol * height)


def test_z_range_contains_grid_extent_tapered_ends():
    """Tilted crossed robot: the workspace ends in thin tips, which a grid of cell c only sees
    once they are wider than c; the grid's extent must lie within the evaluator's, and
    approach it from inside as the grid is refined."""
    tol, name, angles = 1e-4, "Example spatial cross_8_cables", TILTED
    ws = workspace(name, angles, tol)
    rob, R = robot(name), rpy(*angles)
    lo, hi = hull_box(rob, [R])
    height = hi[2] - lo[2]
    gaps = []
    for n in (50, 200):
        z_lo, z_hi = grid_z_extent(rob, R, n=n, dz=1e-6 * height)
        assert ws.z_range[0] <= z_lo + tol * height
        assert ws.z_range[1] >= z_hi - tol * height
        gaps.append(max(z_lo - ws.z_range[0], ws.z_range[1] - z_hi))
    assert gaps[1] < gaps[0]


# -- 6. orientation sets -----------------------------------------------------------------
TILT = "tilt:5"


@pytest.fixture(scope="module")
def tilt_set_ws():
    """'tilt:5' on IPAnema 2 at tol 1e-3 with each
    orientation's own volume too (two worker processes)."""
    return workspace("IPAnema 2", tol=1e-3, orientations=TILT, workers=2, orientation_volumes=True)


def test_orientation_set_volume_needs_only_the_set(tilt_set_ws):
    """Without ``orientation_volumes`` only the set's own cross-sections are traced: the
    same set volume (within the tolerances), no per-orientation records or volumes."""
    ws = workspace("IPAnema 2", tol=1e-3, orientations=TILT)
    assert ws.volume == pytest.approx(tilt_set_ws.volume, rel=2e-3)
    assert np.all(np.isnan(ws.orientation_volumes)) and ws.orientation_z_ranges == [None] * 7
    assert {r.orientation_id for r in ws.slices} == {-1}
    assert ws.evaluations < tilt_set_ws.evaluations / 3
    assert ws.summary()["orientation_volumes"] == [None] * 7


def test_orientation_set_volumes_match_single_evaluations(tilt_set_ws):
    ws = tilt_set_ws
    Rs = orientation_set(TILT)
    assert len(ws.orientation_volumes) == len(Rs) == 7
    np.testing.assert_allclose(ws.orientations, Rs, atol=1e-15)
    for j, R in enumerate(Rs):
        single = evaluate_workspace(robot("IPAnema 2"), R, tol=1e-3, margin_samples=0)
        # both are within tol x V of the true volume
        assert abs(ws.orientation_volumes[j] - single.volume) <= 2e-3 * single.volume, (
            j,
            ws.orientation_volumes[j],
            single.volume,
        )
        assert ws.orientation_z_ranges[j] == pytest.approx(single.z_range, abs=1e-3 * 4.5)


def test_orientation_set_volume_at_most_each(tilt_set_ws):
    ws = tilt_set_ws
    assert 0 < ws.volume <= ws.orientation_volumes.min() * (1 + 1e-3)


def test_orientation_set_volume_matches_monte_carlo(tilt_set_ws):
    """A sample is inside iff inside for all 7 orientations.  The set's cross-sections are
    traced exactly (arcs of the union of the curves): tolerance 4 sigma + tol V."""
    ws = tilt_set_ws
    v_mc, sigma, _, _ = monte_carlo("IPAnema 2", n=500_000, seed=3, orientations=TILT)
    assert abs(ws.volume - v_mc) <= 4 * sigma + 1e-3 * ws.volume, (ws.volume, v_mc, sigma)


# -- 7. shape descriptors ----------------------------------------------------------------
SHAPE_CASES = [("IPAnema 2", IDENTITY), ("Example spatial cross_8_cables", TILTED)]


@pytest.mark.parametrize("name, angles", SHAPE_CASES)
def test_centroid_matches_monte_carlo(name, angles):
    tol = 1e-4
    ws = workspace(name, angles, tol)
    _, _, pts, _ = monte_carlo(name, angles)
    mean, sigma = pts.mean(axis=0), pts.std(axis=0) / math.sqrt(len(pts))
    size = np.ptp(pts, axis=0)
    assert np.all(np.abs(ws.centroid - mean) <= 4 * sigma + tol * size), (ws.centroid, mean, sigma)


def test_bbox_contains_samples_and_grid_and_is_tight():
    """IPAnema 2 (flat faces): the bbox holds every Monte Carlo and grid inside point and
    lies within two cells of the grid's extreme inside cell centres."""
    tol, name = 1e-4, "IPAnema 2"
    ws = workspace(name, IDENTITY, tol)
    _, _, pts, _ = monte_carlo(name, IDENTITY)
    slack = tol * (ws.bbox[1] - ws.bbox[0])
    assert np.all(pts >= ws.bbox[0] - slack) and np.all(pts <= ws.bbox[1] + slack)
    inside, h, axes = midpoint_grid(robot(name), np.eye(3), 80)
    idx = np.argwhere(inside)
    g_lo = np.array([axes[k][idx[:, k].min()] for k in range(3)])
    g_hi = np.array([axes[k][idx[:, k].max()] for k in range(3)])
    assert np.all(g_lo >= ws.bbox[0] - slack) and np.all(g_hi <= ws.bbox[1] + slack)
    assert np.all(ws.bbox[0] >= g_lo - 2 * h) and np.all(ws.bbox[1] <= g_hi + 2 * h), (
        ws.bbox,
        g_lo,
        g_hi,
        h,
    )


def test_bbox_tilted_crossed_contains_samples_and_is_tight():
    """Tilted crossed robot, whose thin tips a grid misses: every Monte Carlo inside sample
    is in the bbox, and each of its six faces is touched: within 1e-3 of the size of the
    face's extreme boundary point (found in the slices) a point test finds inside points."""
    tol, (name, angles) = 1e-4, ("Example spatial cross_8_cables", TILTED)
    ws = workspace(name, angles, tol)
    rob, R = robot(name), rpy(*angles)
    _, _, pts, _ = monte_carlo(name, angles)
    size = ws.bbox[1] - ws.bbox[0]
    assert np.all(pts >= ws.bbox[0] - tol * size) and np.all(pts <= ws.bbox[1] + tol * size)
    boundary = np.concatenate(
        [
            np.column_stack([p, np.full(len(p), rec.z)])
            for rec in ws.slices
            if rec.area > 0
            for p, _, _ in rec.loops
        ]
    )
    # 20,000 seeded samples of the cube of half-size 1e-3 size about each extreme: the lower
    # tip ends in a cross-section of 4e-8 m² (the z-extent's end is closed within 0.8 dz),
    # which a 9 x 9 x 9 grid of the cube steps over; 1406 of 200,000 samples are inside
    cube = np.random.default_rng(7).uniform(-1.0, 1.0, (20_000, 3)) * (1e-3 * size)
    for axis in range(3):
        for end, pick in ((0, np.argmin), (1, np.argmax)):
            q = boundary[pick(boundary[:, axis])]
            assert q[axis] == pytest.approx(ws.bbox[end, axis], abs=1e-12 * size[axis])
            assert wrench_closure(rob, q + cube, R).any(), (axis, end, q)


@pytest.mark.parametrize("name", ["IPAnema 2", "Example spatial cross_8_cables", "MACARM"])
def test_one_component_on_convex_like_workspaces(name):
    ws = workspace(name, IDENTITY, 1e-4)
    assert ws.components == 1
    assert ws.holes == 0


def test_components_match_grid_labelling_tilted_crossed():
    """A tilted crossed robot whose workspace ends in thin tips: still one piece on a grid."""
    from scipy import ndimage

    name, angles = "Example spatial cross_8_cables", TILTED
    inside, _, _ = midpoint_grid(robot(name), rpy(*angles), 80)
    _, n_grid = ndimage.label(inside, structure=np.ones((3, 3, 3)))
    ws = workspace(name, angles, 1e-4)
    assert n_grid == 1
    assert ws.components == n_grid


INNER_BOX = (-1.0, 1.0, -1.0, 1.0, 2.0, 3.0)
OUTER_BOX = (2.0, 4.0, -1.0, 1.0, 2.0, 3.0)  # x up to 4 m; the workspace ends near 3.35 m
LARGE_BOX = (-3.0, 3.0, -2.5, 2.5, 0.5, 4.5)


@pytest.mark.parametrize(
    "box, fits",
    [
        (INNER_BOX, True),
        (OUTER_BOX, False),
        (LARGE_BOX, True),
    ],
)
def test_task_box_scale_matches_face_bisection(box, fits):
    """Scale compared with a bisection on 15 x 15 points per face (41 x 41 gives the same on
    this robot, whose cross-sections are convex quadrilaterals).  Relative 1e-2."""
    ws = workspace("IPAnema 2", IDENTITY, 1e-3, task_box=box)
    assert ws.task_box_fits is fits
    assert (ws.task_box_scale > 1) is fits
    ref = task_box_scale_bisected(robot("IPAnema 2"), np.eye(3), box)
    assert abs(ws.task_box_scale - ref) <= 1e-2 * ref, (ws.task_box_scale, ref)


def test_task_box_just_too_large_does_not_fit():
    """LARGE_BOX grown by 0.8% about its centre: some points of its faces are outside."""
    box = np.asarray(LARGE_BOX)
    centre, half = (box[0::2] + box[1::2]) / 2, (box[1::2] - box[0::2]) / 2 * 1.008
    grown = tuple(np.ravel(np.column_stack([centre - half, centre + half])))
    rob = robot("IPAnema 2")
    outside = ~wrench_closure(rob, box_faces(centre, half, 1.0, k=41))
    assert outside.any()
    ws = workspace("IPAnema 2", IDENTITY, 1e-3, task_box=grown)
    assert ws.task_box_fits is False, (ws.task_box_scale, int(outside.sum()))


# -- 8. suspended robots and empty workspaces ----------------------------------------------
@pytest.mark.parametrize("name", ["CoGiRo", "CAROCA", "HRPCables"])
def test_suspended_robot_matches_monte_carlo(name):
    """Suspended designs: the exact computation finds a thin layer near the anchors for
    some of them (confirmed by LP/hyperplane at samples): compare, don't assume zero."""
    tol = 1e-3
    ws = workspace(name, IDENTITY, tol)
    v_mc, sigma, _, _ = monte_carlo(name)
    assert abs(ws.volume - v_mc) <= 4 * sigma + tol * ws.volume, (ws.volume, v_mc, sigma)
    assert (ws.z_range is None) == (ws.volume == 0)


def point_platform_robot() -> Robot:
    """All attachments at the platform's origin: rank W <= 3 everywhere, no WCW."""
    return Robot(
        base=robot("Example spatial cross_8_cables").base,
        platform=np.zeros((8, 3)),
        name="point platform",
    )


def flat_robot() -> Robot:
    """Every A_i - b_i in the plane z = 1: the WCW's hull is flat (zero height)."""
    rng = np.random.default_rng(0)
    b = np.column_stack([rng.uniform(-0.1, 0.1, (8, 2)), np.zeros(8)])
    a = robot("Example spatial cross_8_cables").base.copy()
    a[:, 2] = 1.0
    return Robot(base=a + b, platform=b, name="flat")


@pytest.mark.parametrize(
    "make",
    [point_platform_robot, flat_robot, lambda: library.load("Segesta (WireX)")],
    ids=["point platform", "flat", "Segesta (WireX)"],
)
def test_empty_workspace(make):
    rob = make()
    lo, hi = hull_box(rob, [np.eye(3)])
    if np.all(hi > lo):
        p = np.random.default_rng(0).uniform(lo, hi, (300_000, 3))
        assert not wrench_closure(rob, p).any(), (
            "Monte Carlo finds inside samples: not an empty workspace"
        )
    ws = evaluate_workspace(rob, tol=1e-3)
    assert ws.volume == 0 and ws.empty
    assert ws.z_range is None and ws.centroid is None and ws.bbox is None
    assert ws.components == 0 and ws.holes == 0 and ws.mean_margin is None
    assert ws.summary()["volume"] == 0


# -- 9. parquet round trip ----------------------------------------------------------------
COLUMNS = {
    "orientation_id": "int32",
    "z": "float64",
    "loop_id": "int32",
    "hole": "bool",
    "point_index": "int32",
    "x": "float64",
    "y": "float64",
    "combination": "string",
}


@pytest.mark.parametrize("which", ["single", "set"])
def test_parquet_round_trip(which, tmp_path, tilt_set_ws):
    ws = workspace("IPAnema 2", IDENTITY, 1e-4) if which == "single" else tilt_set_ws
    frame = ws.slices_frame()
    assert list(frame.columns) == list(COLUMNS)
    assert {c: str(t) for c, t in frame.dtypes.items()} == COLUMNS
    assert len(frame) > 0
    if which == "set":
        assert set(frame["orientation_id"]) == {-1, *range(7)}
        # the set's arcs: six cables and the orientation
        # whose curve carries them, e.g. "1-2-3-4-5-7@3"
        labels = set(frame.loc[frame["orientation_id"] == -1, "combination"])
        assert labels and all(
            c == "bound" or re.fullmatch(r"\d+(-\d+){5}@[0-6]", c) for c in labels
        ), labels
    path = tmp_path / "ws.parquet"
    ws.to_parquet(path)
    pd.testing.assert_frame_equal(pd.read_parquet(path), frame)
    back = Workspace.from_parquet(path)
    # no loss; the row order follows the slice order (see test_slices_sorted_as_documented)
    keys = ["orientation_id", "z", "loop_id", "point_index"]
    pd.testing.assert_frame_equal(
        back.slices_frame().sort_values(keys, ignore_index=True),
        frame.sort_values(keys, ignore_index=True),
    )
    assert back.volume == ws.volume and back.volume_error == ws.volume_error
    assert back.z_range == ws.z_range
    np.testing.assert_array_equal(back.orientation_volumes, ws.orientation_volumes)
    assert back.orientation_z_ranges == ws.orientation_z_ranges
    np.testing.assert_array_equal(back.orientations, ws.orientations)
    np.testing.assert_array_equal(back.centroid, ws.centroid)
    np.testing.assert_array_equal(back.bbox, ws.bbox)
    assert (back.components, back.holes) == (ws.components, ws.holes)
    key = lambda r: (r.orientation_id, r.z)  # noqa: E731
    assert sorted((r.orientation_id, r.z, r.area) for r in back.slices) == sorted(
        (r.orientation_id, r.z, r.area) for r in ws.slices
    )
    assert back.summary() == ws.summary()
    assert [key(r) for r in back.slices] == sorted(key(r) for r in back.slices)


def test_slices_sorted_as_documented(tilt_set_ws):
    """Workspace.slices: 'SliceRecord, sorted by
    (orientation_id, z)' -- as from_parquet gives them."""
    keys = [(r.orientation_id, r.z) for r in tilt_set_ws.slices]
    assert keys == sorted(keys)


def test_from_parquet_rejects_other_files(tmp_path):
    path = tmp_path / "plain.parquet"
    pd.DataFrame({"x": [1.0]}).to_parquet(path)
    with pytest.raises(InputError, match="plain.parquet"):
        Workspace.from_parquet(path)


# -- 10. workers ---------------------------------------------------------------------------
def test_workers_give_identical_results():
    rob = robot("IPAnema 2")
    one = evaluate_workspace(rob, rpy(3, 0, 0), tol=1e-3, margin_samples=0, workers=1)
    two = evaluate_workspace(rob, rpy(3, 0, 0), tol=1e-3, margin_samples=0, workers=2)
    assert one.volume == two.volume and one.volume_error == two.volume_error
    assert one.z_range == two.z_range and one.evaluations == two.evaluations
    assert len(one.slices) == len(two.slices)
    for a, b in zip(one.slices, two.slices):
        assert (a.orientation_id, a.z, a.area) == (b.orientation_id, b.z, b.area)
        assert len(a.loops) == len(b.loops)
        for (pa, ha, ca), (pb, hb, cb) in zip(a.loops, b.loops):
            np.testing.assert_array_equal(pa, pb)
            assert ha == hb and list(ca) == list(cb)


def test_summary_counts_slices_for_one_orientation():
    ws = workspace("IPAnema 2", IDENTITY, 1e-4)
    assert ws.summary()["slices"] == len(ws.profile["z"]) > 0


# -- 11. bad input -----------------------------------------------------------------------
@pytest.mark.parametrize(
    "kwargs",
    [
        {"tol": 0.0},
        {"tol": -1e-3},
        {"tol": 1.0},
        {"tol": 2.0},
        {"tol": float("nan")},
        {"workers": 0},
        {"workers": -1},
        {"workers": 1.5},
        {"task_box": (0, 1, 0, 1, 0)},
        {"task_box": (1, 0, 0, 1, 0, 1)},
        {"task_box": (0, 1, 0, 1, 0, float("nan"))},
        {"z_range": (2.0, 1.0)},
        {"z_range": (0.0,)},
        {"z_range": (0.0, float("inf"))},
        {"z_range": 3.0},
        {"z_range": ("low", 1.0)},
        {"orientations": "wobble:5"},
        {"orientations": "tilt:abc"},
        {"orientations": {"spin": 3}},
        {"orientations": {"rpy": [[1, 2]]}},
        {"orientations": np.ones((2, 2))},
    ],
)
def test_bad_input_raises_input_error(kwargs):
    with pytest.raises(InputError):
        evaluate_workspace(robot("IPAnema 2"), **kwargs)


def test_unknown_orientation_file_raises_input_error(tmp_path):
    bad = tmp_path / "o.toml"
    bad.write_text("tilt = 'ten'\n")
    with pytest.raises(InputError, match="o.toml"):
        evaluate_workspace(robot("IPAnema 2"), str(bad))
    with pytest.raises(InputError, match="missing.toml"):
        evaluate_workspace(robot("IPAnema 2"), str(tmp_path / "missing.toml"))


def _half_side(robot, z, axis, reach):
    """Half-side [m] of IPAnema 2's rectangular cross-section along an axis, by bisection
    with Theorem 1 (hyperplane test, tolerance 1e-13)."""
    lo, hi = 0.0, reach
    d = np.eye(3)[axis]
    while hi - lo > 1e-13 * reach:
        mid = 0.5 * (lo + hi)
        p = np.array([0.0, 0.0, z]) + mid * d
        lo, hi = (
            (mid, hi)
            if wrench_closure(robot, p[None], method="hyperplane", tol=1e-13)[0]
            else (lo, mid)
        )
    return 0.5 * (lo + hi)


@pytest.fixture(scope="module")
def ipanema2_closed_form():
    """IPAnema 2's volume [m³] at identity: Gauss–Legendre (48 nodes, exact for the smooth
    A(z) between its faces z = 0.25 and 4.75) of the bisected rectangles 4 a(z) b(z)."""
    robot = library.load("IPAnema 2")
    x, w = np.polynomial.legendre.leggauss(48)
    zs = 2.5 + 2.25 * x
    areas = np.array([4 * _half_side(robot, h, 0, 5.0) * _half_side(robot, h, 1, 4.0) for h in zs])
    return 2.25 * float(w @ areas)


def test_flat_faces_are_scanned_and_the_volume_matches_the_closed_form(ipanema2_closed_form):
    """IPAnema 2 at identity: four cables horizontal at z = 0.25 and 4.75 (its flat bottom and
    top faces), which the evaluator scans as events.  The volume equals the closed form."""
    ws = evaluate_workspace(library.load("IPAnema 2"), None, tol=1e-6)
    assert ws.z_range[0] == pytest.approx(0.25, abs=1e-6) and ws.z_range[1] == pytest.approx(
        4.75, abs=1e-6
    )
    reference = ipanema2_closed_form
    assert abs(ws.volume - reference) <= max(ws.volume_error, 1e-6 * reference)


@pytest.mark.parametrize("tol", [1e-2, 1e-3])
def test_a_face_at_an_end_of_the_z_bound_ends_the_z_extent_without_bisection(
    tol, ipanema2_closed_form
):
    """IPAnema 2's faces are also the ends of its z bound (the anchors' planes), where its
    WCW stops at full area.  They are scanned as events like the faces inside the bound:
    the z-extent ends 1e-9 of the height inside them at any tol, with no bisection.  Left
    to the bisection on emptiness, which stops tol/4 of the height inside, they would take
    the faces' area times that off the volume, beyond the estimate at coarse tol."""
    ws = evaluate_workspace(library.load("IPAnema 2"), None, tol=tol, margin_samples=0)
    assert abs(ws.z_range[0] - 0.25) <= 1e-8 and abs(ws.z_range[1] - 4.75) <= 1e-8
    reference = ipanema2_closed_form
    assert abs(ws.volume - reference) <= min(ws.volume_error, 0.1 * tol * reference), (
        ws.volume,
        reference,
    )


def test_trapezoid_gaps_never_span_a_jump():
    """The gaps the quadrature bridges with the trapezoid join only where the chord stays
    within the jump allowance of every inner value: in a set evaluation of 'tilt:5',
    joining the narrow gaps of one orientation into one chord from 1.09 m to 4.76 m would
    cross the end of another orientation's z-extent (4.75 m) and lose much of the volume."""
    from cdpr_design.workspace.events import join as _join

    def area(z):  # one orientation ends at 4.752 (area 36 below), the other is linear
        return np.array([36.0 * (z <= 4.752), 2.0 + z])

    edges = np.linspace(4.70, 4.80, 21)
    parts = list(zip(edges[:-1], edges[1:]))
    gaps, flat = parts[::2], parts[1::2]
    out = _join(gaps, flat, area, np.array([1e-3, 1e-3]))
    assert out[0][0] == 4.70 and out[-1][1] == pytest.approx(4.80)
    # the part with the end stays alone, one chord either side (the areas are linear there)
    assert [(round(a, 9), round(b, 9)) for a, b in out] == [
        (4.70, 4.75),
        (4.75, 4.755),
        (4.755, 4.80),
    ]
    for a, b in out:  # each chord within the allowance of the values it skips
        for z in edges[(edges > a) & (edges < b)]:
            chord = area(a) + (area(b) - area(a)) * (z - a) / (b - a)
            assert np.all(np.abs(area(z) - chord) * (b - a) <= 1e-3)


def test_the_quadrature_honours_tol_across_kinks_of_the_second_derivative():
    """A(z) = 1 + sum_k c_k max(0, z - z_k)^2 on [0, 1] (exact integral in closed form):
    each z_k is where a curve starts cutting a corner, A'' jumps by 2 c_k there (two of
    them 1e-4 apart).  With the kinks named (``kind``: how many z_k lie below z), the
    segments across them count twice their Simpson difference: the estimated error
    bounds the true one at every tol and stays within it (here the true error is 1/10 to
    1/50 of the estimate, against 1/2 to 1/5 with Richardson's 1/15 across the kinks)."""
    from cdpr_design.workspace.quadrature import simpson

    kinks = np.array([0.1234, 0.3141, 0.3142, 0.5772, 0.8660])
    c = np.array([3.0, -5.0, 4.0, 2.5, -1.5])
    exact = 1.0 + float(np.sum(c * (1 - kinks) ** 3 / 3))

    class Nothing:
        def get(self, tasks):
            return []

    def area(z):
        return np.array([1.0 + float(np.sum(c * np.maximum(0.0, z - kinks) ** 2))])

    for tol in (1e-4, 1e-6, 1e-8):
        total, err, _ = simpson(
            Nothing(), [0], [(0.0, 1.0)], tol, area, kind=lambda z: int(np.sum(z > kinks))
        )
        assert abs(total[0] - exact) <= err[0] <= 2 * tol * abs(exact), (
            tol,
            total[0] - exact,
            err[0],
        )


@pytest.mark.parametrize("name", ["face", "closing", "vertex"])
def test_the_quadrature_takes_boole_s_rule_where_the_area_is_smooth(name):
    """Smooth pieces of A(z) with closed-form integrals, shaped like the workspace's: a
    flat face at both ends (A > 0 there), a workspace closing at both ends
    (A ~ sqrt(d), here sqrt(z(1 - z))(1 + z²), on which the cosine map's trapezoid is
    exact from 5 nodes and Romberg's deepest column must not be trusted), a vertex at
    one end (A ~ d^1.5, where a segment's Simpson pair can cancel and under-estimate the
    error).  Named smooth (one ``kind``), at tol 1e-6 to 1e-10 the estimate bounds the
    true error and meets tol, with at most 60, 110 and 230 nodes (Simpson's rule alone,
    as without ``kind``, needs more)."""
    from cdpr_design.workspace import quadrature

    area, exact = {
        "face": (lambda z: 2 + np.cos(3 * z) + z**3, 2 + np.sin(3.0) / 3 + 0.25),
        "closing": (lambda z: np.sqrt(max(z * (1 - z), 0.0)) * (1 + z * z), 21 * np.pi / 128),
        "vertex": (lambda z: z**1.5 * (2 - z), 0.8 - 2 / 7),
    }[name]

    class Nothing:
        def get(self, tasks):
            return []

    for tol, most in ((1e-6, 60), (1e-8, 110), (1e-10, 230)):
        total, err, nodes = quadrature.simpson(
            Nothing(), [0], [(0.0, 1.0)], tol, lambda z: np.array([area(z)]), kind=lambda z: 0
        )  # one type throughout: smooth
        assert abs(total[0] - exact) <= err[0] <= tol * exact, (tol, total[0] - exact, err[0])
        assert len(nodes) <= most, (tol, len(nodes))


@pytest.mark.parametrize("name", ["curvature jump", "slope jump", "lens"])
def test_the_estimate_across_a_change_of_arcs_holds_at_most_heights_and_within_20x(name):
    """Across a change of arcs A(z) is not smooth: A'' jumps (a curve cuts a corner), A'
    jumps (a loop shrinks to a point and grows again with its arcs in reverse order), or
    a lens ~d^1.5 opens (a curve crosses an arc it touched).  With the change at 97
    heights of a piece, at tol 1e-3 and 1e-5 (194 runs), what the estimate promises: it
    bounds the true error on all but at most 10 runs, and is never short by more than 20x
    (two Simpson values that agree by accident can end the refinement early).  Flooring a
    half's estimate by its parent's / 8 would hold on every run, at about twice the
    cross-sections on sampled designs (a known limitation)."""
    from cdpr_design.workspace import quadrature

    area, exact = {
        "curvature jump": (
            lambda z, c: 1 + z + 3 * max(z - c, 0.0) ** 2,
            lambda c: 1.5 + (1 - c) ** 3,
        ),
        "slope jump": (lambda z, c: 0.2 + abs(z - c), lambda c: 0.2 + (c * c + (1 - c) ** 2) / 2),
        "lens": (lambda z, c: 1 + 2 * max(z - c, 0.0) ** 1.5, lambda c: 1 + 0.8 * (1 - c) ** 2.5),
    }[name]

    class Nothing:
        def get(self, tasks):
            return []

    ratios = []
    for c in np.linspace(0.013, 0.987, 97):
        for tol in (1e-3, 1e-5):
            total, err, _ = quadrature.simpson(
                Nothing(),
                [0],
                [(0.0, 1.0)],
                tol,
                lambda z: np.array([area(z, c)]),
                kind=lambda z: z > c,
            )  # the arcs change at c
            assert err[0] <= tol * exact(c), (c, tol, err[0])
            ratios.append(abs(total[0] - exact(c)) / err[0])
    ratios = np.array(ratios)
    assert np.count_nonzero(ratios > 1) <= 10, np.sort(ratios)[-12:]
    assert ratios.max() <= 20, ratios.max()


def test_a_loop_s_type_is_its_arcs_around_it_from_any_start_not_their_reverse():
    """The points' arc labels of one loop, read from another start, give the same cycle;
    the same arcs in reverse order (a loop that pinched) give another, and their set
    (``loop_type``) is the same; a hole is not the outer loop of the same arcs."""
    labels = ["P", "P", "Q", "Q", "R", "S", "S", "P"]  # the loop closes on P: arcs P, Q, R, S
    turned = labels[3:] + labels[:3]
    reverse = ["P", "S", "S", "R", "Q", "Q", "P"]
    assert loop_cycle(False, labels) == loop_cycle(False, turned) == (False, ("P", "Q", "R", "S"))
    assert loop_cycle(False, reverse) == (False, ("P", "S", "R", "Q")) != loop_cycle(False, labels)
    assert loop_type(False, reverse) == loop_type(False, labels)
    assert loop_cycle(True, labels) != loop_cycle(False, labels)
    assert loop_cycle(False, ["P", "P"]) == (False, ("P",))


def test_the_volume_error_estimate_holds_on_sampled_quickstart_designs():
    """Designs the quickstart study samples (numpy seed 7; the 1st, 2nd, 5th, 6th and 7th
    with a workspace) at its tol 1e-3: each volume lies within its estimated error of
    the value at tol 1e-8 (Boole's rule on a whole piece of 9 nodes would estimate too
    little on three of them).  The 7th's
    workspace pinches at z = 1.06035 m: its one loop, four arcs, shrinks almost to a point
    and grows again with the arcs in reverse order, A(z) a V there.  Its reference is
    Gauss-Legendre (12 to 32 points agree to 1e-15) on the two sides of the pinch, located
    by bisecting the arcs' order (no code shared with the quadrature).  Comparing a loop's
    arcs as a set would not see the pinch, and the volume would be off by more than its
    estimate."""
    from cdpr_design.design import StudyConfig

    reference = {
        0: 57.429893609128435,
        1: 89.96182325569455,
        4: 54.28503994633283,
        5: 53.55864228678812,
        6: 29.84848505164,
    }
    space = StudyConfig.from_toml(STUDIES / "quickstart.toml").design_for_trial(0)
    rng = np.random.default_rng(7)
    found = []
    while len(found) <= max(reference):
        params = {p.name: float(rng.uniform(p.low, p.high)) for p in space.parameters}
        try:
            robot, rotations = space.robot(params), space.rotations(params)
        except InputError:
            continue
        w = evaluate_workspace(robot, rotations, tol=1e-3, margin_samples=0)
        if w.volume > 0:
            found.append((w, robot, rotations))
    for k, volume in reference.items():
        w = found[k][0]
        assert abs(w.volume - volume) <= w.volume_error <= 1e-3 * volume, (k, w.volume - volume)
    _, robot, rotations = found[6]
    below, above = (
        record(0, cd.trace_slice(robot, z, rotations[0], prune=True)) for z in (1.0545, 1.0689)
    )
    assert len(below.loops) == len(above.loops) == 1
    assert signature(below) != signature(
        above
    )  # the arcs' order tells the sides of the pinch apart,
    assert loop_type(*below.loops[0][1:]) == loop_type(*above.loops[0][1:])  # their set does not


def test_a_later_quadrature_round_reuses_the_nodes_of_the_pieces_it_keeps():
    """When a round finds a new change of type, the pieces are cut at its bracket and the
    quadrature runs again: the segments of the earlier round that lie inside the new
    pieces keep their nodes (on a 9-cable design, a third of the traced cross-sections
    were nodes of a round thrown away).  A(z) = sqrt(z) on [0, 0.4] and sqrt(1 - z) + 1
    on [0.41, 1] (closed forms): the second run over the two pieces, carrying the first
    run's segments over [0, 1], meets tol with 40 new nodes where a fresh run takes 82
    (asked: at most 60 %), and the ends of the first run's segments inside the pieces are among its
    nodes."""
    from cdpr_design.workspace.quadrature import simpson

    class Count:
        def __init__(self):
            self.zs = set()

        def get(self, tasks):
            self.zs |= {z for _, z in tasks}
            return []

    def area(z):
        return np.array([np.sqrt(z) if z <= 0.4 else np.sqrt(max(1 - z, 0.0)) + 1.0])

    pieces = [(0.0, 0.4), (0.41, 1.0)]
    exact = 2 / 3 * 0.4**1.5 + 2 / 3 * 0.59**1.5 + 0.59
    tol = 1e-6
    first, carry = Count(), []
    simpson(first, [0], [(0.0, 1.0)], tol, area, carry=carry)
    assert carry and all(len(s) == 4 for s in carry)

    def ends(seg):  # z of a segment's ends: t in [ta, tb] of the map of [a, b]
        a, b, ta, tb = seg
        return [a + (b - a) * (1 - np.cos(np.pi * t)) / 2 for t in (ta, tb)]

    inside = [
        z
        for s in carry
        for z in ends(s)
        if any(lo <= min(ends(s)) and max(ends(s)) <= hi for lo, hi in pieces)
    ]
    fresh = Count()
    total_f, err_f, _ = simpson(fresh, [0], pieces, tol, area)
    again = Count()
    total, err, nodes2 = simpson(again, [0], pieces, tol, area, carry=carry)
    for t, e in ((total_f, err_f), (total, err)):
        assert abs(t[0] - exact) <= max(e[0], 1e-15) and e[0] <= tol * exact
    new = again.zs - first.zs
    assert len(new) <= 0.6 * len(fresh.zs), (len(new), len(fresh.zs))
    assert len(inside) > 10 and set(inside) <= set(nodes2)


@pytest.mark.parametrize(
    "power, curvature", [(1.0, 0.0), (1.0, 5.0), (1.5, -1.0), (2.0, 0.0), (2.0, 5.0)]
)
def test_an_end_of_the_z_extent_is_bracketed_to_dz_about_its_closed_form(power, curvature):
    """A(z) = 2 d^p + c d^(p+1), d the distance past a known end z0 (a lens or sliver
    closing, p = 1; an edge, 3/2; a vertex, 2), scanned at 13 levels as the evaluator
    does: the one bracket between empty and non-empty heights contains z0 and is at most
    dz wide, from either side and at three widths; over the 24 cases, the estimates of the
    end take fewer heights than bisection would (ceil(log2(step / dz)) each)."""
    from cdpr_design.workspace.events import resolve

    heights = bisection = 0
    for z0, side in ((0.1234567, 1), (0.377777, -1), (0.7, 1), (0.0411, -1)):
        for dz in (0.25e-3, 0.25e-5, 0.25e-7):

            def area(z):
                d = (z - z0) * side
                return 2 * d**power + curvature * d ** (power + 1) if d > 0 else 0.0

            def probe(zs):
                return [(((False,),) if area(z) > 0 else (), area(z)) for z in zs]

            known = dict(zip(np.linspace(0, 1, 13), probe(np.linspace(0, 1, 13))))
            brackets = []
            resolve(known, brackets, probe, dz, 0.0)
            ends = [(a, b) for a, b in brackets if bool(known[a][0]) != bool(known[b][0])]
            assert (
                len(ends) == 1 and ends[0][0] <= z0 <= ends[0][1] and ends[0][1] - ends[0][0] <= dz
            ), (z0, dz, ends)
            heights += len(known) - 13
            bisection += math.ceil(math.log2((1 / 12) / dz))
    assert heights < bisection, (heights, bisection)
