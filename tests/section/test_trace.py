"""Validation of the exact cross-section tracer against computations
that share no code with it.

References (:mod:`cdpr_design.testing.reference`), from the point tests and numpy only:

* :func:`row_area`: row-wise bisection.  Rows along a generic direction (so that no flat
  side of a cross-section is parallel to them); on each row the inside intervals are
  found by sampling and every in/out transition is bisected to 1e-12 of the frame scale
  with the point test, giving the exact row length L(v); the area is the adaptive
  Gauss-Kronrod (7, 15) quadrature of L(v), with error bound ``sum |K15 - G7|`` plus the
  bisection tolerance.  The traced vertices and tangency points, and the traced arcs,
  are used only as *hints* (panel edges, extra sample points): every sample is
  classified by the point test.
* :func:`grid_bracket`: classification of the corners of a fine grid; cells whose four
  corners are inside give a lower bound, cells with mixed corners the error bar.
* closed forms: rectangles (IPAnema 2 / WDPSS / MACARM at identity), edges found by
  bisection along the two axes through the centre with Theorem 1.
* :func:`determinant`: the 6 x 6 determinants of the unnormalised columns
  ``[l_i ; (R b_i) x l_i]``, evaluated directly (not from the tracer's coefficients),
  in floating point and, where the first-order distance |f| / |grad f| is 0 / 0
  (double components, nodes), in exact rational arithmetic.

The checks built on them are :mod:`cdpr_design.testing.checks`; the references
themselves are tested first here.

The tracer classifies with the "nullspace" test at its default tolerance; the
references bisect with it at ``REF_TOL``, far below the default (the default tolerance
moves the decided boundary by about 1e-9 of the frame scale, and by much more next to
corners where the margin vanishes to second order), and every bracket they find is
cross-checked with Theorem 1 ("hyperplane", independent code).

The two-component and hole cases were found by a seeded offline search over library
and perturbed robots, orientations and heights (tracer reports >= 2 outer loops or a
hole), and are confirmed here by connected-component labelling of a grid
classification.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import ndimage

import cdpr_design
from cdpr_design import Robot, library, rpy, wrench_closure
from cdpr_design.errors import InputError
from cdpr_design.section import trace_slice
from cdpr_design.testing.checks import (
    assert_grid,
    assert_row_area,
    check_bound_arcs,
    check_curves,
    check_loops,
    check_sides,
    validate,
)
from cdpr_design.testing.reference import (
    GAUSS_W,
    KRONROD_W,
    KRONROD_X,
    determinant,
    exact_determinant,
    exact_distance_along,
    exact_inside,
    frame_scale,
    grid_bracket,
    grid_classification,
    inside,
    row_area,
)
from cdpr_design.testing.robots import HOLE_CASE, hole_robot, perturbed_ipanema2, robot_12
from tests.common import DATA, STUDIES

TILT = (5.0, -7.0, 12.0)


# ----------------------------------------------------------------------------------
# robots and cases
# ----------------------------------------------------------------------------------
def mid_height(robot):
    box = robot.frame_box
    return float(box[:, 2].mean())


def rotation(tilt):
    return rpy(*TILT) if tilt else None


def _id(name, tilt):
    return f"{name}-{'tilted' if tilt else 'identity'}"


# library robots, m = 7, 8, 9, at mid-height: identity and rpy TILT
LIBRARY = [
    "IPAnema 1 IROS_CASPR_2016",
    "COPacabana_Handling",
    "The Cable Robot Simulator",
    "Sample IPAnema 3",
    "Example spatial cross_8_cables",
    "EndlessZ-PaperIAK2013",
]


# ----------------------------------------------------------------------------------
# the references themselves
# ----------------------------------------------------------------------------------
def test_reference_quadrature_is_exact_on_polynomials():
    x = KRONROD_X
    for k in range(23):
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        assert KRONROD_W @ x**k == pytest.approx(exact, abs=1e-14)
    for k in range(14):
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        assert GAUSS_W @ x**k == pytest.approx(exact, abs=1e-14)


def test_reference_determinant_is_a_cubic_and_exact_agrees():
    """f_S is a polynomial of degree <= 3 along any line (the method's premise); the exact and
    the float evaluations agree."""
    robot = perturbed_ipanema2(0)
    R = rpy(*TILT)
    rng = np.random.default_rng(1)
    for S in [(1, 2, 3, 4, 5, 6), (2, 3, 5, 6, 7, 8), (1, 3, 4, 6, 7, 8)]:
        p0, d = rng.uniform(-2, 2, 2), rng.normal(size=2)
        t = np.linspace(-3, 3, 12)
        f = determinant(robot, R, S, p0 + t[:, None] * d, 3.0)
        fit = np.polynomial.polynomial.Polynomial.fit(t, f, 3)
        assert np.max(np.abs(fit(t) - f)) <= 1e-10 * np.max(np.abs(f))
        exact = float(exact_determinant(robot, R, S, p0, 3.0))
        assert exact == pytest.approx(determinant(robot, R, S, p0[None], 3.0)[0], rel=1e-9)


def test_reference_row_area_of_a_box():
    """With bounds inside a rectangular cross-section the reference integrates the box."""
    robot = library.load("IPAnema 2")
    bounds = (-1.0, 2.0, -1.5, 0.5)
    area, err = row_area(robot, 3.0, None, bounds)
    assert area == pytest.approx(6.0, rel=1e-10) and err < 1e-9


def test_references_detect_small_errors():
    """The checks bite: a 1e-8 relative area error, a boundary point 1e-8 m off its curve
    and a reversed loop are all caught."""
    import dataclasses

    robot, R = perturbed_ipanema2(1), rpy(*TILT)
    z = 3.0
    s = trace_slice(robot, z, R, exhaustive=True)
    with pytest.raises(AssertionError, match="row-wise"):
        assert_row_area(dataclasses.replace(s, area=s.area * (1 + 1e-8)), robot, z, R)
    lp = s.loops[0]
    arc = next(a for a in lp.arcs if a.kind != "bound" and len(a.points) > 4)
    pts = arc.points.copy()
    pts[2] += 1e-8 * np.array([0.6, 0.8])
    moved = dataclasses.replace(arc, points=pts)
    bad = dataclasses.replace(lp, arcs=tuple(moved if a is arc else a for a in lp.arcs))
    with pytest.raises(AssertionError, match="from its curve"):
        check_curves(dataclasses.replace(s, loops=(bad,) + s.loops[1:]), robot, z, R)
    flipped = dataclasses.replace(lp, points=lp.points[::-1].copy())
    with pytest.raises(AssertionError, match="counter-clockwise"):
        check_loops(dataclasses.replace(s, loops=(flipped,) + s.loops[1:]))


# ----------------------------------------------------------------------------------
# library robots, identity and tilted, at mid-height
# ----------------------------------------------------------------------------------
# EndlessZ-PaperIAK2013 at identity, z = 1.5: the float point tests mis-bisect the tip of
# the triangle's corner (-0.85, -1.732051): on a row 5e-7 m above it the null-space test
# puts the slanted edge at 6.1e-7 m from the vertical one, exact rational Theorem 1 at
# 9.0e-7 m, where the traced line is (test_endlessz_corner_tip_exact); the row-wise
# reference's own Theorem 1 cross-check then fails.
ENDLESSZ_REFERENCE = (
    "reference limit: the float row-wise reference mis-bisects the corner tip (-0.85, -1.732051) "
    "within 1e-6 m; test_endlessz_corner_tip_exact checks the traced corner exactly"
)


@pytest.mark.parametrize(
    "name, tilt",
    [
        pytest.param(
            n,
            t,
            id=_id(n, t),
            marks=[pytest.mark.xfail(strict=False, reason=ENDLESSZ_REFERENCE)]
            if (n, t) == ("EndlessZ-PaperIAK2013", False)
            else [],
        )
        for n in LIBRARY
        for t in (False, True)
    ],
)
def test_library_slice(name, tilt):
    robot, R = library.load(name), rotation(tilt)
    z = mid_height(robot)
    s = trace_slice(robot, z, R, exhaustive=True)
    assert not s.empty
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# closed forms: rectangles
# ----------------------------------------------------------------------------------
def _edge(robot, z, start, direction, reach):
    """Boundary along a ray from an inside point, by bisection with Theorem 1 [m along the ray]."""
    lo, hi = 0.0, reach
    assert inside(robot, start, z, None, method="hyperplane")[0]
    assert not inside(robot, start + reach * direction, z, None, method="hyperplane")[0]
    while hi - lo > 1e-14 * reach:
        mid = 0.5 * (lo + hi)
        if inside(robot, start + mid * direction, z, None, method="hyperplane")[0]:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# MACARM at 0.84: interior lines through the corners, where a chain of cells starts in a
# corner sliver (classified there, it leaves pieces dangling and the area short)
@pytest.mark.parametrize(
    "name, z",
    [("IPAnema 2", 3.0), ("WDPSS", 2.0), ("MACARM", 1.17), ("MACARM", 0.84), ("IPAnema 2", 4.6)],
)
def test_rectangle_closed_form(name, z):
    """IPAnema 2 / WDPSS / MACARM at identity: x = const, y = const sides."""
    robot = library.load(name)
    s = trace_slice(robot, z, exhaustive=True)
    box = robot.frame_box
    c = box.mean(axis=0)[:2]
    reach = float(np.max(box[1] - box[0]))
    xr = c[0] + _edge(robot, z, c, np.array([1.0, 0.0]), reach)
    xl = c[0] - _edge(robot, z, c, np.array([-1.0, 0.0]), reach)
    yt = c[1] + _edge(robot, z, c, np.array([0.0, 1.0]), reach)
    yb = c[1] - _edge(robot, z, c, np.array([0.0, -1.0]), reach)
    assert s.area == pytest.approx((xr - xl) * (yt - yb), rel=1e-9)
    assert len(s.loops) == 1 and not s.loops[0].hole
    p = s.loops[0].points
    on_side = np.min(
        np.abs(np.column_stack([p[:, 0] - xl, p[:, 0] - xr, p[:, 1] - yb, p[:, 1] - yt])), axis=1
    )
    assert on_side.max() <= 1e-9 * reach
    assert all(arc.kind == "line" for arc in s.loops[0].arcs)
    check_loops(s)
    check_curves(s, robot, z, None)
    check_sides(s, robot, z, None)


# ----------------------------------------------------------------------------------
# randomly perturbed robots (true cubics)
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("seed, tilt", [(0, False), (1, True), (2, True), (3, False)])
def test_perturbed_ipanema2(seed, tilt):
    robot, R = perturbed_ipanema2(seed), rotation(tilt)
    z = 3.0
    s = trace_slice(robot, z, R, exhaustive=True)
    assert any(arc.kind == "cubic" for lp in s.loops for arc in lp.arcs)
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# cable counts: 7, 8 (above), 10, 12
# ----------------------------------------------------------------------------------
#: The 7-cable library robots lose their whole WCW at rpy TILT (checked by grids in
#: the sweep); a smaller tilt keeps it.
TILT7 = (2.0, -3.0, 4.0)


@pytest.mark.parametrize(
    "name, angles, z, zoom",
    [
        ("Example spatial basic_7_cables", None, 0.5, False),
        ("spatial7cable (indev)", TILT7, 0.35, False),
        ("Example spatial alternative_7_cables", TILT7, 0.8, False),
        ("CDPR_7c_6Dof (indev)", TILT7, 2.0, False),
        ("CableMasterRobot", None, None, True),  # tiny (5.7e-5 m^2) cross-section with a sharp tip
        ("CableMasterRobot", (1.0, 1.0, 3.0), 0.45, True),  # ~1e-5 m^2
    ],
)
def test_seven_cables(name, angles, z, zoom):
    robot, R = library.load(name), (None if angles is None else rpy(*angles))
    assert robot.m == 7
    z = mid_height(robot) if z is None else z
    s = trace_slice(robot, z, R, exhaustive=True)
    assert not s.empty
    validate(s, robot, z, R, zoom=zoom)


def test_ten_cables_segesta():
    """m = 10, exhaustive (210 curves) and pruned, against the references."""
    robot = library.load("SEGESTA")
    assert robot.m == 10
    z, R = 0.5, rpy(*TILT)
    s = trace_slice(robot, z, R, exhaustive=True)
    validate(s, robot, z, R, grid=200)
    pruned = trace_slice(robot, z, R, prune=True)
    check_loops(pruned)
    assert pruned.area == pytest.approx(s.area, rel=1e-9)


@pytest.mark.slow
def test_twelve_cables():
    """m = 12 (924 curves), prune=True, against the references.  The exhaustive
    arrangement (~426,000 curve pairs) is too large to run here, and the pruned one is
    slow for the suite, hence ``slow``."""
    robot = robot_12()
    z = 3.2
    grid = np.array([[x, y, z] for x in np.linspace(-3, 3, 7) for y in np.linspace(-2, 2, 5)])
    assert wrench_closure(robot, grid, None, method="hyperplane").any(), (
        "the 12-cable robot must have a WCW"
    )
    s = trace_slice(robot, z, None, prune=True)
    validate(s, robot, z, None, grid=200)


# ----------------------------------------------------------------------------------
# empty cross-sections
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "name, z", [("CoGiRo", 2.5), ("HRPCables", 1.5), ("IPAnema 2", 6.0), ("IPAnema 2", 0.0)]
)
def test_empty(name, z):
    """A suspended robot below its anchors, and planes above / below a frame."""
    robot = library.load(name)
    s = trace_slice(robot, z, exhaustive=True)
    assert s.empty and s.area == 0.0 and not s.loops and s.n_components == 0 and s.dangling == 0
    c, _ = grid_classification(robot, z, None, s.bounds, 150)
    assert not c.any()


# ----------------------------------------------------------------------------------
# topology: several components, holes (found by a seeded offline search, see the
# module docstring; hard-coded here and confirmed by grid labelling)
# ----------------------------------------------------------------------------------
def grid_topology(robot, z, R, bounds, n):
    """Connected components of the inside cells and holes (outside components not
    touching the border) of an n x n grid classification, with their areas [m^2]."""
    xmin, xmax, ymin, ymax = bounds
    x, y = np.linspace(xmin, xmax, n), np.linspace(ymin, ymax, n)
    X, Y = np.meshgrid(x, y)
    ins = inside(
        robot, np.column_stack([X.ravel(), Y.ravel()]), z, R, tol=cdpr_design.closure.DEFAULT_TOL
    ).reshape(n, n)
    cell = (x[1] - x[0]) * (y[1] - y[0])
    lab, n_in = ndimage.label(ins)
    out, n_out = ndimage.label(~ins)
    border = set(np.unique(np.concatenate([out[0], out[-1], out[:, 0], out[:, -1]]))) - {0}
    comp = ndimage.sum(np.ones_like(ins), lab, range(1, n_in + 1)) * cell
    holes = [
        a * cell
        for i, a in enumerate(ndimage.sum(np.ones_like(ins), out, range(1, n_out + 1)), 1)
        if i not in border
    ]
    return sorted(comp, reverse=True), sorted(holes, reverse=True), lab, X, Y


TWO_COMPONENTS = [
    # (robot, rpy [deg], z [m])
    pytest.param(
        "IPAnema 2",
        (20.370550012418754, 34.89912234561929, -1.7014862139951248),
        3.2544114621350206,
        id="IPAnema2-rpy(20.4,34.9,-1.7)",
    ),
    pytest.param(
        "Sample IPAnema 3",
        (22.065525180424018, 16.099247430144544, -27.07565332323439),
        2.4900184229315725,
        id="SampleIPAnema3-rpy(22.1,16.1,-27.1)",
    ),
]


@pytest.mark.parametrize("name, angles, z", TWO_COMPONENTS)
def test_two_components(name, angles, z):
    robot, R = library.load(name), rpy(*angles)
    s = trace_slice(robot, z, R, exhaustive=True)
    assert s.n_components == 2 and s.n_holes == 0
    comp, holes, lab, X, Y = grid_topology(robot, z, R, s.bounds, 400)
    assert len(comp) == 2 and not holes
    # each traced loop contains the grid cells of exactly one grid component
    from matplotlib.path import Path

    pts = np.column_stack([X.ravel(), Y.ravel()])
    owners = []
    for lp in s.loops:
        inside = Path(lp.points).contains_points(pts).reshape(X.shape)
        labels = set(np.unique(lab[inside & (lab > 0)]))
        assert len(labels) == 1
        owners.append(labels.pop())
    assert len(set(owners)) == 2
    assert sorted((lp.area for lp in s.loops), reverse=True) == pytest.approx(comp, rel=2e-2)
    validate(s, robot, z, R)


def test_hole():
    """One outer loop (4.667 m^2) with a 0.026 m^2 hole near (1.75, 0.95)."""
    robot = hole_robot()
    R, z = rpy(*HOLE_CASE[0]), HOLE_CASE[1]
    s = trace_slice(robot, z, R, exhaustive=True)
    assert s.n_components == 1 and s.n_holes == 1
    hole = next(lp for lp in s.loops if lp.hole)
    outer = next(lp for lp in s.loops if not lp.hole)
    comp, holes, lab, X, Y = grid_topology(robot, z, R, s.bounds, 600)
    # the grid shows the hole (its largest enclosed outside component), the same size,
    # and every one of its cells is inside the traced hole
    assert holes and holes[0] == pytest.approx(-hole.area, rel=5e-2)
    from matplotlib.path import Path

    xmin, xmax, ymin, ymax = s.bounds
    xy = np.column_stack([X.ravel(), Y.ravel()])
    in_hole = Path(hole.points).contains_points(xy)
    grid_out = ~(lab.ravel() > 0)
    assert grid_out[in_hole].mean() > 0.9  # the traced hole is outside on the grid
    in_outer = Path(outer.points).contains_points(xy) & ~in_hole
    assert (~grid_out[in_outer]).mean() > 0.995  # the rest of the loop is inside
    assert comp[0] == pytest.approx(s.area, rel=1e-2)
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# bounds
# ----------------------------------------------------------------------------------
def test_bounds_inside_the_cross_section():
    """Bounds strictly inside IPAnema 2's rectangle: the result is the bounds box."""
    robot, z = library.load("IPAnema 2"), 3.0
    bounds = (-1.0, 2.0, -1.5, 0.5)
    s = trace_slice(robot, z, None, bounds, exhaustive=True)
    assert s.touches_bounds and s.bounds == bounds
    assert s.area == pytest.approx(6.0, rel=1e-12)
    assert len(s.loops) == 1 and all(arc.kind == "bound" for arc in s.loops[0].arcs)
    check_loops(s)
    check_bound_arcs(s)


def test_bounds_clip_a_rectangle():
    """Bounds across IPAnema 2's rectangle [-3.21, 3.21] x [-2.796875, 2.796875]."""
    robot, z = library.load("IPAnema 2"), 3.0
    full = trace_slice(robot, z, exhaustive=True)
    xs = [p for lp in full.loops for p in lp.points[:, 0]]
    ys = [p for lp in full.loops for p in lp.points[:, 1]]
    xr, yt = max(xs), max(ys)
    bounds = (2.0, 5.0, -1.0, 4.0)
    s = trace_slice(robot, z, None, bounds, exhaustive=True)
    assert s.touches_bounds
    assert s.area == pytest.approx((xr - 2.0) * (yt + 1.0), rel=1e-9)
    assert xr == pytest.approx(3.21, abs=1e-12) and yt == pytest.approx(2.796875, abs=1e-12)
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, None)
    assert_row_area(s, robot, z, None)


@pytest.mark.parametrize(
    "name, tilt, frac",
    [
        ("COPacabana_Handling", True, 0.6),
        ("The Cable Robot Simulator", False, 0.5),
        ("IPAnema 1 IROS_CASPR_2016", True, 0.45),
    ],
)
def test_bounds_clip_a_curved_cross_section(name, tilt, frac):
    robot, R = library.load(name), rotation(tilt)
    z = mid_height(robot)
    full = trace_slice(robot, z, R, exhaustive=True)
    pts = np.concatenate([lp.points for lp in full.loops])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, h = 0.5 * (lo + hi), 0.5 * frac * (hi - lo)
    bounds = (c[0] - h[0], c[0] + h[0] * 1.3, c[1] - h[1] * 0.8, c[1] + h[1])
    s = trace_slice(robot, z, R, bounds, exhaustive=True)
    assert s.touches_bounds and 0 < s.area < full.area
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    check_sides(s, robot, z, R)
    assert_grid(s, robot, z, R)
    assert_row_area(s, robot, z, R)


# ----------------------------------------------------------------------------------
# robustness sweep over the library
# ----------------------------------------------------------------------------------
SWEEP_ROBOTS = [e.name for e in library.entries() if not e.suspended and e.m <= 9]
SWEEP_HEIGHTS = (0.25, 0.5, 0.75)


@pytest.mark.parametrize("name", SWEEP_ROBOTS)
def test_library_sweep(name):
    """Every fully-constrained library robot (m <= 9; SEGESTA, m = 10, has its own test),
    2 orientations x 3 heights: no exception, closed loops, area within a 200 x 200 grid
    bracket."""
    robot = library.load(name)
    box = robot.frame_box
    failures = []
    for tilt in (False, True):
        R = rotation(tilt)
        for f in SWEEP_HEIGHTS:
            z = float(box[0, 2] + f * (box[1, 2] - box[0, 2]))
            try:
                s = trace_slice(robot, z, R, exhaustive=True)
                check_loops(s)
                lo, hi = grid_bracket(robot, z, R, s.bounds, 200)
                if hi == 0 and s.area > 0:
                    # smaller than the grid's cells: zoom on it (an independent grid still)
                    assert_grid(s, robot, z, R, n=200, zoom=True)
                else:
                    assert lo - 1e-9 <= s.area <= hi + 1e-9, (
                        f"traced {s.area!r} outside the grid bracket [{lo!r}, {hi!r}]"
                    )
            except Exception as e:  # collect every failing slice of this robot
                failures.append(
                    f"z={z!r}, rotation={'rpy' + str(TILT) if tilt else 'identity'}: "
                    f"{type(e).__name__}: {e}"
                )
    assert not failures, "\n".join(failures)


# ----------------------------------------------------------------------------------
# invariance
# ----------------------------------------------------------------------------------
def _vertices(s):
    return np.concatenate([arc.points[[0, -1]] for lp in s.loops for arc in lp.arcs])


def _same_vertices(a, b, tol):
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return max(d.min(axis=1).max(), d.min(axis=0).max()) <= tol


INVARIANCE = [
    pytest.param("COPacabana_Handling", True, id="COPacabana-tilted"),
    pytest.param("COPacabana_Handling", False, id="COPacabana-identity"),
    pytest.param("IPAnema 1 IROS_CASPR_2016", False, id="IPAnema1IROS-identity"),
    pytest.param("perturbed", True, id="perturbed-tilted"),
]


def _robot(name):
    return perturbed_ipanema2(5) if name == "perturbed" else library.load(name)


@pytest.mark.parametrize("name, tilt", INVARIANCE)
def test_translation_invariance(name, tilt):
    robot, R = _robot(name), rotation(tilt)
    z = mid_height(robot)
    d = np.array([12.5, -7.25, 3.125])
    moved = Robot(base=robot.base + d, platform=robot.platform)
    s = trace_slice(robot, z, R, exhaustive=True)
    t = trace_slice(moved, z + d[2], R, exhaustive=True)
    assert t.area == pytest.approx(s.area, rel=1e-9)
    assert len(t.loops) == len(s.loops) and t.n_holes == s.n_holes
    L = frame_scale(robot)
    assert _same_vertices(_vertices(s) + d[:2], _vertices(t), 1e-9 * L)
    for a, b in zip(sorted(lp.area for lp in s.loops), sorted(lp.area for lp in t.loops)):
        assert b == pytest.approx(a, rel=1e-9)


@pytest.mark.parametrize("name, tilt", INVARIANCE)
def test_mirror_invariance(name, tilt):
    """x -> -x on base and platform (cable order kept); the rotation is conjugated."""
    robot, R = _robot(name), rotation(tilt)
    z = mid_height(robot)
    M = np.diag([-1.0, 1.0, 1.0])
    mirrored = Robot(base=robot.base @ M, platform=robot.platform @ M)
    RM = None if R is None else M @ R @ M
    s = trace_slice(robot, z, R, exhaustive=True)
    t = trace_slice(mirrored, z, RM, exhaustive=True)
    assert t.area == pytest.approx(s.area, rel=1e-9)
    assert len(t.loops) == len(s.loops)
    L = frame_scale(robot)
    assert _same_vertices(_vertices(s) * [-1.0, 1.0], _vertices(t), 1e-9 * L)
    check_loops(t)


# ----------------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("z", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_z(z):
    with pytest.raises(InputError):
        trace_slice(library.load("IPAnema 2"), z)


@pytest.mark.parametrize(
    "bounds",
    [
        (1.0, 1.0, -1.0, 1.0),
        (2.0, 1.0, -1.0, 1.0),
        (-1.0, 1.0, 1.0, 1.0),
        (-1.0, 1.0, 2.0, -2.0),
        (-1.0, float("nan"), -1.0, 1.0),
        (-1.0, 1.0, -1.0, float("inf")),
        (-1.0, 1.0, -1.0),
    ],
)
def test_bad_bounds(bounds):
    with pytest.raises(InputError):
        trace_slice(library.load("IPAnema 2"), 3.0, None, bounds)


def test_exported_at_package_level():
    if hasattr(cdpr_design, "trace_slice"):
        assert cdpr_design.trace_slice is trace_slice


# ----------------------------------------------------------------------------------
# regression cases (open ones are xfail(strict): remove the mark when fixed)
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "name, angles, z",
    [
        # no curve of a degree group has a real asymptotic direction (all 7 conics are
        # ellipses): the reducibility test (curves._maybe_reducible) must not raise
        (
            "Example spatial basic_7_cables",
            (5.060242899812053, -3.1295978412690957, -34.37354524504528),
            0.515346208925724,
        ),
        (
            "IPAnema 1",
            (-1.9670022383699504, 2.3480050370388383, -27.643962644836236),
            1.2519927758925946,
        ),
        (
            "Example spatial basic_8_cables",
            (21.469428424653408, -7.36596504662289, -33.95094921371394),
            0.9615285408980443,
        ),
        (
            "Segesta (WireX)",
            (7.729595251713818, 17.68833070893475, 33.385740923308546),
            0.8762117156032526,
        ),
        (
            "CDPR_7c_6Dof (indev)",
            (-7.334159217295699, 24.0150749980465, 30.656904862133857),
            2.313873935596705,
        ),
    ],
)
def test_curves_without_a_real_asymptotic_direction_are_traced(name, angles, z):
    robot, R = library.load(name), rpy(*angles)
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    assert_grid(s, robot, z, R, n=200)


def test_a_chain_of_cells_is_classified_at_its_widest_cell_not_at_a_sliver():
    """A chain of inherited cells whose first cell is a sliver at a point where several
    curves meet is tested at its widest cell.  Classified in the sliver, loop 1 jumps
    1.16 m from (0.339, 3.819) (end of arc 2, S=(2,4,5,6,7,8)) to (0.864, 2.788) (start of
    arc 3, S=(3,4,5,6,7,8)) and the area falls below the grid bracket."""
    robot = library.load("Sample IPAnema 3")
    R, z = rpy(-20.435181259506855, 4.182083330287249, -15.422662942825362), -0.08203215679592801
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    assert_grid(s, robot, z, R, n=300)


# A symmetric posts design of the quickstart study's space at the height of its own flat
# face (four cables horizontal at z = 0.75104).  Two 6-sets with four of those cables
# vanish identically there; rounding leaves them as near-constant "lines" whose far-away
# roots, if followed, make one huge loop.  The face factor is divided out
# (section/minors.py) and components with no zero in the box are dropped (a proof,
# curves.no_zero_in_box).
QUICKSTART_BLOWUP = {
    "base0_h": 0.11827442586893322,
    "attach0_x": 0.6399210213275238,
    "attach0_y": 0.1433532874090464,
    "attach0_z": 0.9446689170495839,
    "base1_h": 0.5218483217500717,
    "attach1_x": 0.4146619399905236,
    "attach1_y": 0.26455561210462697,
    "attach1_z": 0.7742336894342167,
}


def _quickstart_design():
    from cdpr_design.design import StudyConfig

    config = StudyConfig.from_toml(STUDIES / "quickstart.toml")
    return config.designs[8].robot(QUICKSTART_BLOWUP)


@pytest.mark.parametrize("dz", [0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-4, -1e-4])
def test_minors_that_vanish_on_a_flat_face_trace_no_far_away_loop(dz):
    robot = _quickstart_design()
    z = 0.7510398584270692 + dz
    s = trace_slice(robot, z, exhaustive=True)
    validate(s, robot, z, None)


# IPAnema 2 at identity: four cables horizontal at z = 4.75 (top face) and z = 0.25
# (bottom face).  Within 1e-9 of a face the numeric point tests' margins vanish with the
# distance (the null-space test at its default tolerance calls z = 4.75 - 1e-9 empty);
# the tracer's sign test on the face-divided minors does not.  References: the row-wise
# bisection with Theorem 1 (validate), and the closed-form rectangle where it applies.
@pytest.mark.parametrize(
    "z, empty",
    [
        (4.75, True),
        (4.75 - 1e-9, False),
        (4.75 - 1e-6, False),
        (4.74999, False),
        (4.75 - 1e-3, False),
        (4.75 + 1e-9, True),
        (0.25, True),
        (0.25 + 1e-9, False),
        (0.25 + 1e-6, False),
        (0.25 + 1e-5, False),
        (0.25 + 1e-3, False),
        (0.25 - 1e-9, True),
    ],
)
def test_ipanema2_at_its_flat_faces(z, empty):
    robot = library.load("IPAnema 2")
    s = trace_slice(robot, z, exhaustive=True)
    check_loops(s)
    assert s.dangling == 0 and np.isfinite(s.area)
    if empty:
        assert s.empty and s.area == 0.0
        side = 1e-4 if z > 1 else -1e-4  # far enough from the face for the point test to decide
        x, y = np.meshgrid(np.linspace(-3.5, 3.5, 41), np.linspace(-2.5, 2.5, 31))
        assert not wrench_closure(
            robot, np.c_[x.ravel(), y.ravel(), np.full(x.size, z + side)]
        ).any()
        return
    # closed form: a rectangle about the centre.  The numeric point tests' margins vanish
    # with the distance to the face, so its sides are checked with Theorem 1 in exact
    # rational arithmetic (exact_inside), 1e-9 of the frame either side of the traced side.
    assert len(s.loops) == 1 and not s.loops[0].hole
    pts = np.abs(s.loops[0].points)
    a0, b0 = pts.max(axis=0)
    a = pts[pts[:, 1] < b0 / 2, 0].max()  # the sides' middles (vertices are merged clusters)
    b = pts[pts[:, 0] < a0 / 2, 1].max()
    assert s.area == pytest.approx(4 * a * b, rel=1e-10)
    d = 1e-9 * frame_scale(robot)
    for sign in (1, -1):
        assert exact_inside(robot, (sign * (a - d), 0.0), z) and not exact_inside(
            robot, (sign * (a + d), 0.0), z
        )
        assert exact_inside(robot, (0.0, sign * (b - d)), z) and not exact_inside(
            robot, (0.0, sign * (b + d)), z
        )


def test_endlessz_corner_tip_exact():
    """The traced triangle of EndlessZ at identity, z = 1.5, is right at its corner tip:
    exact rational Theorem 1 across its two sides 5e-7 m from the vertex."""
    robot = library.load("EndlessZ-PaperIAK2013")
    s = trace_slice(robot, 1.5, exhaustive=True)
    check_loops(s)
    assert len(s.loops) == 1 and [a.kind for a in s.loops[0].arcs] == ["line"] * 3
    pts = s.loops[0].points
    corner = pts[np.argmin(np.hypot(*(pts - [-0.85, -1.732051]).T))]
    assert np.hypot(*(corner - [-0.85, -1.732051])) < 1e-9
    y = corner[1] + 5e-7
    # the slanted side through the corner and (2.15, 0): its abscissa on the row y
    x_edge = corner[0] + (y - corner[1]) * (2.15 - corner[0]) / (0.0 - corner[1])
    d = 2e-8
    assert not exact_inside(robot, (corner[0] - d, y), 1.5)
    assert exact_inside(robot, (corner[0] + d, y), 1.5)
    assert exact_inside(robot, (x_edge - d, y), 1.5)
    assert not exact_inside(robot, (x_edge + d, y), 1.5)


# IPAnema 2 pitched 5° (an orientation of 'tilt:5'): every 6-set that contains the
# 5-set {2, 3, 6, 7, 8} passes through the points where those five columns are
# dependent, so three curves meet at one corner of the cross-section.  A line factor
# left after dividing out two far lines must lie on its curve: a little off it, it moves
# its intersection with a curve that meets it at a small angle, and a sliver arc on
# 1-2-3-6-7-8 comes and goes with the height (each change of type costs the evaluator a
# bracket).  The corner is found here by exact rational Newton-free bounds on the curves.
PITCHED_HEIGHTS = (4.6608934735565235, 4.663032496964507, 4.670926722473509, 4.68117306793237)


@pytest.mark.parametrize("z", PITCHED_HEIGHTS)
def test_three_curves_through_one_corner_make_one_vertex(z):
    robot, R = library.load("IPAnema 2"), rpy(0.0, 5.0, 0.0)
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    arcs = [a for lp in s.loops for a in lp.arcs]
    assert [a.combination for a in arcs].count((1, 2, 3, 6, 7, 8)) == 0  # no sliver
    # the corner between 2-3-4-6-7-8 and 2-3-5-6-7-8 lies on all three curves
    k = next(i for i, a in enumerate(arcs) if a.combination == (2, 3, 4, 6, 7, 8))
    assert arcs[(k + 1) % len(arcs)].combination == (2, 3, 5, 6, 7, 8)
    corner = arcs[k].points[-1]
    for S in [(2, 3, 4, 6, 7, 8), (1, 2, 3, 6, 7, 8), (2, 3, 5, 6, 7, 8)]:
        assert (
            min(
                exact_distance_along(robot, R, S, corner, nrm, z, 1e-6)
                for nrm in ((1.0, 0.0), (0.0, 1.0))
            )
            < 1e-11
        )


def test_a_vertical_tangent_next_to_a_complex_pair_of_roots_is_found():
    """A 10-cable design of the cable-count study's space at 2.7124 m: 2e-5 away from a
    fold in u, a curve's two roots in v are a complex pair, and the critical point's v must
    also be taken from its derivative's root there (a simple one), or the vertical
    tangent is lost and hundreds of pieces stay open, with every curve (210) arranged too.
    The exhaustive arrangement gives the same two loops (28.870616 and 0.258982 m^2, area
    equal to 2e-15)."""
    robot = Robot.from_toml(DATA / "cable_count_seed1_trial_189.toml")
    z, R = 2.712387367426766, np.eye(3)
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 2
    validate(s, robot, z, R, grid=200)


def test_two_crossings_at_nearly_one_abscissa_are_both_found():
    """The 7-cable height of
    ``test_loops_close_through_two_crossings_that_rounding_makes_a_complex_pair``: curves
    1-2-3-4-5-7 and 1-2-3-5-6-7 cross twice 2e-5 apart in u, on two branches.  Their
    resultant's rounding turns the pair of close roots into a complex pair; both crossings
    are still tried, and each lies on both curves by the exact determinant."""
    from cdpr_design.section import poly
    from cdpr_design.section.intersect import intersect_pairs

    robot = Robot.from_toml(DATA / "cable_count_trial_234.toml")
    z = 2.2798500597820466
    s = trace_slice(robot, z, exhaustive=True)
    frame = s.arrangement.frame
    sets = [(1, 2, 3, 4, 5, 7), (1, 2, 3, 5, 6, 7)]
    C = np.array(
        [
            next(c["coefficients"] for c in s.arrangement.curves if c["combinations"] == (S,))
            for S in sets
        ]
    )
    corners = frame.to_local(
        np.array([[s.bounds[i], s.bounds[j]] for i in (0, 1) for j in (2, 3)])
    )
    urange = (corners[:, 0].min(), corners[:, 0].max())
    pts, _, _ = intersect_pairs(C, poly.degrees_in_v(C, 1e-12), np.array([[0, 1]]), urange)
    close = pts[np.abs(pts[:, 0] - 0.63334) < 1e-4]
    close = close[np.argsort(close[:, 1])]
    close = close[np.r_[True, np.hypot(*np.diff(close, axis=0).T) > 1e-6]] if len(close) else close
    assert len(close) == 2 and abs(close[0, 1] - close[1, 1]) > 0.1
    for p in frame.to_world(close):
        for S in sets:
            assert (
                min(
                    exact_distance_along(robot, None, S, p, nrm, z, 1e-6)
                    for nrm in ((1.0, 0.0), (0.0, 1.0))
                )
                < 1e-10
            )


def test_curves_that_do_not_meet_give_no_intersection():
    """Pairs whose resultant has no root in the u-range (two parallel lines, and a line
    beside a circle): no point, and no error (a sampled overnight design's set
    cross-section, traced one orientation at a time in a box no curve crossed, raised
    there)."""
    from cdpr_design.section.intersect import intersect_pairs

    C = np.zeros((3, 4, 4))
    C[0, 0, 0], C[0, 0, 1] = -0.5, 1.0  # v = 0.5
    C[1, 0, 0], C[1, 0, 1] = 0.5, 1.0  # v = -0.5
    C[2, 0, 0], C[2, 2, 0], C[2, 0, 2] = -0.01, 1.0, 1.0  # u² + v² = 0.01
    pts, owner, residual = intersect_pairs(
        C, np.array([1, 1, 2]), np.array([[0, 1], [2, 0]]), (-1.0, 1.0)
    )
    assert pts.shape == (0, 2) and owner.shape == (0,) and residual.shape == (0,)


def test_a_cluster_of_thousands_of_intersections_is_split_in_bounded_memory():
    """Next to a post one merge cluster can hold tens of thousands of intersections, too
    many for a dense distance matrix.  Three chains of well-conditioned points (3e-10
    apart, uncertainty 1e-10: linked below 4e-10) separated by gaps of 1e-9, and
    tangential points each 2e-10 off one chain: three points, found with numpy's peak
    allocation far below one dense matrix."""
    import tracemalloc

    from cdpr_design.section.clusters import split_clusters

    n = 2000  # per chain
    chains = [
        np.column_stack([x0 + 3e-10 * np.arange(n), np.zeros(n)]) for x0 in (0.0, 7e-7, 1.4e-6)
    ]
    sure = np.concatenate(chains)
    tangential = sure[::50] + [0.0, 2e-10]
    pts = np.concatenate([sure, tangential])
    radius = np.r_[np.full(len(sure), 1e-10), np.full(len(tangential), 1e-7)]
    order = np.random.default_rng(0).permutation(len(pts))
    tracemalloc.start()
    label = split_clusters(np.zeros(len(pts), dtype=int), pts[order], radius[order])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    chain = np.r_[np.repeat([0, 1, 2], n), np.repeat([0, 1, 2], n // 50)][order]
    assert label.max() == 2
    assert all(len(set(label[chain == c])) == 1 for c in range(3))
    assert peak < len(pts) ** 2 * 8 / 4, f"peak {peak / 1e6:.0f} MB"


def test_an_arrangement_too_large_for_one_sweep_is_swept_in_runs(monkeypatch):
    """All 462 curves of an 11-cable design of the cable-count study's space next to a
    post (z = 0.985457 m) meet at hundreds of thousands of special points, too many to
    sweep at once in memory: the arrangement is swept in runs of slabs, with the same
    area as the candidate curves' to 1e-16.  Here a 9-cable library robot, arranged whole
    in runs of a few slabs (the 11-cable height is too slow for the suite): the runs'
    cells inherit their chains' classes across runs, the traced boundary passes the
    independent references, and numpy's peak allocation in the sweep is a fraction of one
    run's."""
    import tracemalloc

    from cdpr_design.section import arrangement, trace

    robot, z, R = library.load("EndlessZ-PaperIAK2013"), 1.8462, np.eye(3)
    swept = []

    def measured(*args, **kw):
        tracemalloc.start()
        sw = arrangement.sweep(*args, **kw)
        swept.append((sw, tracemalloc.get_traced_memory()[1]))
        tracemalloc.stop()
        return sw

    monkeypatch.setattr(trace, "sweep", measured)
    whole = trace_slice(robot, z, R, exhaustive=True)
    monkeypatch.setattr(arrangement, "CHUNK_PIECES", 500)
    s = trace_slice(robot, z, R, exhaustive=True)
    (one, one_peak), (sw, peak) = swept
    assert (
        one.complete and not sw.complete and sw.n_cells == one.n_cells > 20 * 500
    )  # tens of runs
    assert np.all(sw.below != sw.above) and len(sw.slab) == np.count_nonzero(
        one.below != one.above
    )
    assert peak < one_peak / 4, (
        f"peak {peak / 1e6:.2f} MB in runs, {one_peak / 1e6:.2f} MB at once"
    )
    assert (
        s.area == pytest.approx(whole.area, rel=1e-13, abs=0)
        and len(s.loops) == len(whole.loops) == 1
    )
    validate(s, robot, z, R, grid=200)


def test_an_11_cable_height_next_to_a_post_is_traced_from_few_curves():
    """The 11-cable height above (hundreds of curves through the post's point), traced as
    the evaluator does: from a dozen candidate curves, closed, and right by the
    independent references.  All 462 curves arranged give 0.30455297953342514 m^2, equal
    to 1e-16."""
    robot = Robot.from_toml(DATA / "cable_count_seed1_trial_286.toml")
    z, R = 0.985457355494035, np.eye(3)
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 1 and len(s.arrangement.curves) < 30
    assert s.area == pytest.approx(0.30455297953342514, rel=1e-12)
    validate(s, robot, z, R, grid=200)


def test_a_touching_vertex_split_in_three_by_rounding_is_joined_again():
    """Two loops touching at O (a figure eight), whose two arrivals at O ended on two
    special points 6e-11 apart and whose two departures start from a third (EndlessZ
    tilted 10° at z = 0.02605 m, one rounding away from this): the vertex two starts
    short takes both arrivals, and both loops close."""
    from cdpr_design.section.loops import Trace, _balance, chain_loops

    O, P1, P2, Q1, Q2 = (
        (0.0, 0.0),
        (0.2, 0.0),
        (0.1, 0.2),
        (-0.2, 0.0),
        (-0.1, -0.2),
    )  # lobes counter-clockwise

    def piece(a, b, ends):
        return Trace(0, np.array([a, b]), 0.0, ends)

    traces = [
        piece(P1, P2, (7, 9)),
        piece(P2, (0.0, 6e-11), (9, 5)),
        piece(O, P1, (5, 7)),
        piece(Q1, Q2, (3, 1)),
        piece(Q2, (0.0, -4e-11), (1, 5)),
        piece(O, Q1, (5, 3)),
    ]
    ids = np.array([[1, 2], [2, 11], [10, 1], [3, 4], [4, 12], [10, 3]])
    assert chain_loops(traces, ids)[1] > 0  # as split, pieces dangle
    joined = _balance(traces, ids)
    assert len(set(joined[[2, 5], 0]) | set(joined[[1, 4], 1])) == 1
    loops, dangling = chain_loops(traces, joined)
    assert dangling == 0 and sorted(len(lp.traces) for lp in loops) == [3, 3]


def test_loops_close_through_two_crossings_that_rounding_makes_a_complex_pair():
    """A 7-cable design of the cable-count study's space at 2.27985 m: two curves sharing
    five cables cross twice 2e-5 apart in u (on different branches), and the resultant's
    rounding makes that pair of close real roots a complex pair (imaginary part 1.2e-5 of
    the half-range).  Both crossings are still tried, or pieces dangle."""
    robot = Robot.from_toml(DATA / "cable_count_trial_234.toml")
    z = 2.2798500597820466
    s = trace_slice(robot, z, exhaustive=True)
    assert s.dangling == 0
    assert len(s.loops) == 2
    R = np.eye(3)
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    # the large loop ends in a needle of 1.1e-4 rad at the point where all 7 curves meet:
    # sides are checked 8e-9 m away, from 8e-4 m of the arc ends (the needle is 9e-8 wide there)
    check_sides(s, robot, z, R, rel_delta=1e-9, ends=1e5)
    assert_grid(s, robot, z, R, n=200)
    assert_row_area(s, robot, z, R)


def test_a_thin_window_is_traced_with_every_curve():
    """IPAnema 2 at z = 0.72184 m under the tilt:10 set's orientation 1, in a window
    6.2e-5 m wide and 5.6 m long about the set's sliver there: a line of the 6-set
    (3, ..., 8) crosses the window from one long side to the other and cuts off its last
    4.7 %.  The candidate lines, 1/65 of the window apart, each cross a piece of it as
    short as its width, and none crossed that line (the whole window, 4.9 % too much, up
    to windows 10x wider).  Bounds thinner than MIN_ASPECT are arranged with every curve.
    Reference: a 400 x 400 grid of the numeric point test."""
    from cdpr_design.orientations import orientation_set
    from cdpr_design.section.trace import MIN_ASPECT

    robot, R, z = library.load("IPAnema 2"), orientation_set("tilt:10")[1], 0.72184
    window = (
        -3.093456134892658e-05,
        3.093456135571876e-05,
        -2.817603096730647,
        2.8176030967306467,
    )
    assert (window[1] - window[0]) < MIN_ASPECT * (window[3] - window[2])
    s = trace_slice(robot, z, R, bounds=window, prune=True)
    check_loops(s)
    full = (window[1] - window[0]) * (window[3] - window[2])
    assert 0.9 * full < s.area < 0.97 * full  # the strip the line cuts off is there
    assert_grid(s, robot, z, R, n=400)


def _hadamard_ratio(robot, R, S, xy, z):
    """|det| of the 6 columns [l_i ; (R b_i) x l_i], i in S (1-based), over the product of
    their norms, at plane points (n, 2): 0 on the curve f_S = 0, ~1 far from it."""
    idx = np.asarray(S) - 1
    rb = robot.platform[idx] @ np.asarray(R).T
    p = np.column_stack([xy, np.full(len(xy), float(z))])
    l = robot.base[idx][None] - p[:, None, :] - rb[None]
    M = np.concatenate([l, np.cross(rb[None], l)], axis=2)
    return np.abs(np.linalg.det(M)) / np.prod(np.linalg.norm(M, axis=2), axis=1)


@pytest.mark.parametrize(
    "name, z, tilt",
    [
        ("SeGeSTA (cdpyr)", 0.0, None),
        ("IPAnema 1", 1.333, None),
        ("EndlessZ-PaperIAK2013", 1.0, None),
        ("Example spatial basic_8_cables", 0.5, None),
        ("MACARM", 1.0, None),
        ("SeGeSTA (cdpyr)", 0.1, "tilt:5"),
        ("EndlessZ-PaperIAK2013", 1.0, "tilt:5"),
    ],
)
def test_an_arc_lists_every_6_set_whose_curve_carries_it(name, z, tilt):
    """On symmetric robots one boundary line lies on up to 16 curves, of which the candidate
    curves keep a few (other ones at other heights).  Every (orientation, 6-set) an arc
    lists has its determinant, evaluated directly, vanish along the arc (Hadamard ratio
    <= 1e-12), every other one that does not vanish on the whole plane stays away from it
    somewhere on the arc (>= 1e-8); and the exhaustive arrangement lists the same (and so
    labels each arc by the same 6-set)."""
    from cdpr_design.orientations import orientation_set

    robot = library.load(name)
    Rs = orientation_set(tilt) if tilt else np.eye(3)[None]
    sl = trace_slice(robot, z, Rs if tilt else None, prune=True)
    rng = np.random.default_rng(0)
    b = sl.bounds
    plane = np.column_stack([rng.uniform(b[0], b[1], 16), rng.uniform(b[2], b[3], 16)])
    sets = list(itertools.combinations(range(1, robot.m + 1), 6))
    arcs = [a for lp in sl.loops for a in lp.arcs if a.kind != "bound"]
    assert arcs and any(len(a.combinations) > 1 for a in arcs)
    for a in arcs:
        pts = a.points[np.linspace(1, len(a.points) - 2, 9).round().astype(int)]
        listed = set(zip(a.orientations or (0,) * len(a.combinations), a.combinations))
        for o, R in enumerate(Rs):
            for S in sets:
                on_arc = _hadamard_ratio(robot, R, S, pts, z).max()
                if (o, S) in listed:
                    assert on_arc <= 1e-12, (a.combination, o, S, on_arc)
                elif _hadamard_ratio(robot, R, S, plane, z).max() > 1e-12:  # not zero on the plane
                    assert on_arc >= 1e-8, (a.combination, o, S, on_arc)
    if not tilt:
        full = trace_slice(robot, z, prune=False)
        assert sorted(a.combinations for lp in full.loops for a in lp.arcs) == sorted(
            a.combinations for lp in sl.loops for a in lp.arcs
        )
