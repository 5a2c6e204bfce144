"""Orientation-set cross-sections traced exactly: ``trace_slice(robot, z, stack)``.

The set's cross-section (positions in the WCW at every orientation of the stack) is
bounded by arcs of the union of the orientations' curves, classified by the AND of
their point tests.  References that share no code with the tracer: the row-wise
bisection and the grid with the AND of the orientations' numeric point tests
(:mod:`cdpr_design.testing.reference`), and the exhaustive arrangement of the union against the
pruned one (candidate curves).
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr_design import Robot, library, rpy
from cdpr_design.orientations import orientation_set
from cdpr_design.section import default_bounds, trace_slice
from cdpr_design.testing.checks import assert_grid, assert_row_area, check_loops
from cdpr_design.testing.robots import perturbed_ipanema2
from tests.common import STUDIES


def _labels(s) -> list:
    """Per loop: whether a hole and its arcs' (orientation, 6-set) labels, as a sorted tuple."""
    return sorted(
        (lp.hole, tuple(sorted((a.kind, a.orientations[:1], a.combinations[:1]) for a in lp.arcs)))
        for lp in s.loops
    )


def _same(a, b):
    assert a.area == pytest.approx(b.area, rel=1e-10, abs=1e-14)
    assert len(a.loops) == len(b.loops)
    assert [lp.hole for lp in a.loops] == [lp.hole for lp in b.loops]


@pytest.mark.slow
@pytest.mark.parametrize("z", [0.494392, 0.494235, 2.0, 4.65792])
def test_ipanema2_tilt5_pruned_equals_exhaustive(z):
    """The candidate curves give the exhaustive arrangement's cross-section (7 orientations,
    196 curves; the boundary uses ~10).  0.494 m are ends of the set's z-extent: a strip
    7.7 mm wide between two parallel lines of a symmetric pair of tilts, closed by caps
    that no line of the first pass crosses."""
    robot = library.load("IPAnema 2")
    Rs = orientation_set("tilt:5")
    pruned, full = (
        trace_slice(robot, z, Rs, prune=True),
        trace_slice(robot, z, Rs, exhaustive=True),
    )
    check_loops(pruned)
    assert pruned.dangling == 0 and full.dangling == 0
    _same(pruned, full)
    assert _labels(pruned) == _labels(full)
    # the boundary uses ~10 curves; small cross-sections arrange every orientation's own
    # boundary curves (~50), which hold the set's
    assert len(pruned.arrangement.curves) < len(full.arrangement.curves) / 3


@pytest.mark.parametrize("z", [2.0, 3.5])
def test_ipanema2_tilt5_against_the_row_wise_and_test(z):
    """Area against the row-wise bisection with the AND of the 7 numeric point tests."""
    robot = library.load("IPAnema 2")
    Rs = orientation_set("tilt:5")
    s = trace_slice(robot, z, Rs, prune=True)
    check_loops(s)
    assert s.area > 1.0
    assert_row_area(s, robot, z, Rs)
    # every arc names an orientation of the set and one of its 6-sets
    for lp in s.loops:
        for a in lp.arcs:
            assert a.kind == "bound" or (
                len(a.orientations) == len(a.combinations) and 0 <= a.orientations[0] < 7
            )


@pytest.mark.parametrize("seed, z", [(0, 2.3), (1, 3.1), (2, 1.2)])
def test_perturbed_robot_three_orientations(seed, z):
    """A generic 8-cable robot and three orientations: pruned = exhaustive, and both inside
    the grid bracket of the AND test; the set's area is below each orientation's."""
    robot = perturbed_ipanema2(seed)
    Rs = np.stack([rpy(0, 0, 0), rpy(6, -4, 0), rpy(-3, 5, 10)])
    pruned, full = (
        trace_slice(robot, z, Rs, prune=True),
        trace_slice(robot, z, Rs, exhaustive=True),
    )
    check_loops(pruned)
    _same(pruned, full)
    assert_grid(pruned, robot, z, Rs, n=200)
    singles = [trace_slice(robot, z, R, exhaustive=True).area for R in Rs]
    assert pruned.area <= min(singles) * (1 + 1e-12)


def test_a_repeated_orientation_is_the_orientation():
    """A stack of one rotation twice has the curves of one (merged): the same cross-section."""
    robot = library.load("IPAnema 2")
    R = rpy(3, -2, 7)
    one = trace_slice(robot, 2.5, R, exhaustive=True)
    twice = trace_slice(robot, 2.5, np.stack([R, R]), exhaustive=True)
    assert twice.area == pytest.approx(one.area, rel=1e-12)
    assert len(twice.arrangement.curves) == len(one.arrangement.curves)
    assert all(
        set(a.orientations) == {0, 1} for lp in twice.loops for a in lp.arcs if a.kind != "bound"
    )


def test_orientations_whose_hulls_do_not_overlap_give_an_empty_section():
    """Bounds are the intersection of the orientations' hull boxes; disjoint boxes: empty."""
    robot = library.load("IPAnema 2")
    far = Robot(base=robot.base, platform=robot.platform + [[40.0, 0.0, 0.0]], name="shifted")
    Rs = np.stack([np.eye(3), rpy(0, 0, 180)])
    b = default_bounds(far, Rs)
    assert b[0] >= b[1]
    s = trace_slice(far, 2.0, Rs, exhaustive=True)
    assert s.empty and s.area == 0.0 and s.rotation.shape == (2, 3, 3)


def test_a_small_set_section_whose_own_boundaries_leave_a_loop_open(caplog):
    """A design of the orientation study's space (studies/orientation_front.toml: tilt
    21.06°, mounting yaw -17.80°) at z = 3.6479: two slivers of 0.0033 m² at opposite
    corners.  The arrangement of its orientations' own boundary curves leaves pieces
    open; a loop left open falls back on every curve, without a warning."""
    import logging

    from cdpr_design.closure import wrench_closure
    from cdpr_design.design import StudyConfig

    config = StudyConfig.from_toml(STUDIES / "orientation_front.toml")
    design = config.designs[8]
    params = {
        "base0_h": 0.7264610225597709,
        "attach0_x": 0.557364635795037,
        "attach0_y": 0.7052819393669683,
        "attach0_z": 0.1574255940938909,
        "base1_h": 0.907250682352516,
        "attach1_x": 0.15697092320883899,
        "attach1_y": 0.6445241865422617,
        "attach1_z": 0.599197651374689,
        "tilt": 21.062728153086088,
        "mount_yaw": -17.796167398916037,
    }
    robot, Rs, z = design.robot(params), design.rotations(params), 3.6479043256756745
    with caplog.at_level(logging.WARNING, logger="cdpr_design"):
        sl = trace_slice(robot, z, Rs, prune=True)
    assert not [r for r in caplog.records if r.levelno >= logging.WARNING]
    assert len(sl.loops) == 2 and not any(lp.hole for lp in sl.loops)
    # each sliver: the exhaustive arrangement about it, and the AND of the orientations'
    # null-space tests on a fine grid
    total = 0.0
    for lp in sl.loops:
        lo, hi = lp.points.min(axis=0) - 0.01, lp.points.max(axis=0) + 0.01
        alone = trace_slice(robot, z, Rs, bounds=(lo[0], hi[0], lo[1], hi[1]), prune=False)
        assert len(alone.loops) == 1 and alone.area == pytest.approx(lp.area, rel=1e-9)
        X, Y = np.meshgrid(np.linspace(lo[0], hi[0], 600), np.linspace(lo[1], hi[1], 400))
        P = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
        inside = np.all([wrench_closure(robot, P, R) for R in Rs], axis=0)
        total += inside.mean() * np.prod(hi - lo)
    assert sl.area == pytest.approx(total, rel=0.02)


def _overnight_design():
    """The sixth design drawn (numpy seed 1) from the overnight study's space: 8 cables on
    IPAnema 2's side faces, free attachments, the +-10 deg set (7 orientations): a design
    the optimiser samples, whose set workspace is ~1 m³ between z = 2.32 and 3.91 m."""
    from cdpr_design.design import StudyConfig

    config = StudyConfig.from_toml(STUDIES / "overnight_anchor_layout.toml")
    space = config.design_for_trial(0)
    rng = np.random.default_rng(1)
    for _ in range(6):
        params = {p.name: float(rng.uniform(p.low, p.high)) for p in space.parameters}
    return space.robot(params), space.rotations(params)


@pytest.mark.slow
@pytest.mark.parametrize(
    "case, z",
    [("overnight", 3.7677), ("ipanema2", 0.72184), ("ipanema2", 4.55063), ("ipanema2", 4.5507)],
)
def test_small_set_sections_equal_the_exhaustive_arrangement(case, z):
    """Small set cross-sections (the ends of the set's z-extent: two slivers of 0.04 m²
    in all, 1.8e-4 and 4.6e-8 m², and none at 4.5507 m where every orientation's own is
    7 m² or more), traced from the union's candidate curves and proved by the cover of
    the stack's point test.  References: the exhaustive arrangement of the union of every
    orientation's curves in the full bounds (area to 1e-10, same loops; the overnight
    design has 196 cubics), and each loop's area inside the bracket of a
    150 x 150 grid about it classified by the AND of the orientations' numeric point
    tests."""
    robot, Rs = (
        _overnight_design()
        if case == "overnight"
        else (library.load("IPAnema 2"), orientation_set("tilt:10"))
    )
    fast, ref = trace_slice(robot, z, Rs, prune=True), trace_slice(robot, z, Rs, prune=False)
    _same(fast, ref)
    assert fast.area < 0.05 and not fast.dangling and not ref.dangling
    for lp in fast.loops:
        lo, hi = lp.points.min(axis=0), lp.points.max(axis=0)
        pad = 0.2 * (hi - lo)
        window = (lo[0] - pad[0], hi[0] + pad[0], lo[1] - pad[1], hi[1] + pad[1])
        alone = trace_slice(robot, z, Rs, bounds=window, prune=True)
        assert len(alone.loops) == 1 and alone.area == pytest.approx(lp.area, rel=1e-9)
        assert_grid(alone, robot, z, Rs, n=150)
