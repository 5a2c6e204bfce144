"""Candidate curves equal the exhaustive arrangement (benchmarks/candidates.py runs more).

200 single-orientation cases of the robustness harness (designs of the three studies'
spaces, every library robot with m <= 9, perturbed robots m = 7..9, at flat faces, the
ends of the z bound and of the z-extent, and uniform heights): ``prune=True`` must give
the exhaustive arrangement's area (1e-10 relative) and loops.  Cases with m = 10..12,
whose exhaustive arrangements are too slow for the suite, against their recorded results.
Orientation sets: tests/section/test_set_section.py.
"""

import functools
import json
from itertools import combinations

import numpy as np
import pytest
import shapely

from cdpr_design import rpy
from cdpr_design.testing.cases import cases, extent_end_cases, large_cases
from cdpr_design.testing.checks import assert_grid, check_loops
from cdpr_design.testing.harness import compare, differences
from cdpr_design.testing.reference import reference_area
from cdpr_design.testing.robots import generic_robot, sampled_designs
from tests.common import DATA

CASES = cases(200, seed=23)

#: Cases where the candidate curves and the exhaustive arrangement differ (relative area
#: difference), all within ~1e-6 m of a flat face or at the 1e-9 ends of a z-extent next
#: to one: families of nearly coincident curves meet at small angles there, and the
#: arrangement's microscopic corner arcs follow its rounding.
KNOWN = {
    ("IPAnema", 1.862645149230957e-09): 2e-09,
    ("Example spatial basic_8_cables", 0.9499999995054678): 5e-10,
    ("quickstart design 3", 2.946016013753194): 7e-11,
    ("MACARM", 2.3149999977099998): 3e-09,
    ("IPAnema 1", 3.862645149230957e-09): 2e-09,
    ("IPAnema 2 IROS_CASPR_2016", 0.25000000255648047): 1e-11,
    ("Example spatial basic_8_cables", 0.949999999): 1e-09,
    # 4e-10 m below the face at 4.75 m: two arrivals and two departures of one vertex,
    # split by rounding, are joined again (loops._balance); at the joined vertex the
    # nearly coincident arcs leave in directions the clockwise rule cannot tell apart
    ("IPAnema 2 IROS_CASPR_2016", 4.749999999622814): 3e-11,
    # 1e-9 and 2.4e-9 m below MACARM's face at 2.39 m: the rectangle's bottom edge is
    # carried by curves 1e-9 apart, and which of them the lines see depends on rounding
    # (here, on the order in which the line roots' coefficients are summed)
    ("MACARM (WireX)", 2.3899999989999996): 5e-10,
    ("MACARM (WireX)", 2.3899999976099995): 1.1e-09,
    # EndlessZ 2.5e-9 m above its anchors' plane, and at a z-extent end of its tilted set
    ("EndlessZ-PaperIAK2013", 2.5e-09): 2e-10,
    ("EndlessZ-PaperIAK2013", 2.489029617327704): 1e-09,
}


def _param(c):
    known = KNOWN.get((c.robot.name, c.z))
    marks = (
        [pytest.mark.xfail(strict=False, reason=f"next to a flat face: areas differ by {known:g}")]
        if known
        else []
    )
    return pytest.param(c, id=f"{c.robot.name}-{c.kind}-{c.z:.12g}", marks=marks)


def test_the_cases_cover_m_7_to_9_and_the_probed_heights():
    assert len(CASES) == 200
    assert {c.robot.m for c in CASES} == {7, 8, 9}
    assert {"face", "end", "extent", "uniform"} <= {c.kind for c in CASES}


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_candidates_equal_the_exhaustive_arrangement(case):
    assert compare(case.robot, case.z, rpy(*case.rpy)) == []


def _grid_about(robot, z, R, points, n):
    """The numeric point test's grid area [m^2] and error bound about these points (world
    (k, 2)), padded by 5 % of their extent (``reference_area``)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = 0.05 * float(np.max(hi - lo))
    return reference_area(robot, z, R, (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad), n=n)


#: The first 8 cases of ``large_cases`` (m = 10..12: SEGESTA and perturbed IPAnema-like
#: robots, identity and tilted, at heights drawn in the z bound) and the two z-extent ends
#: of the first, traced once with every curve (``prune=False``, too slow to repeat here):
#: their ``cdpr_design.testing.harness.summary`` (area, loops, the arcs longer than
#: ``SHORT`` of the bounds, each polyline thinned to 33 of its points).
EXHAUSTIVE_M10_12 = json.loads((DATA / "exhaustive_m10_12.json").read_text())


#: Recorded cases where the candidate curves' arcs differ from the exhaustive ones, and why.
KNOWN_M10_12 = {
    # 2.6e-9 m below the top of SEGESTA's z-extent at 1.042 m: the exhaustive arrangement
    # splits the 0.72 m edges along x = +-0.7025 m into arcs of cubics that cross the
    # edge's line within rounding (up to 6 mm long), the candidates trace the line; the
    # areas agree to 2e-12
    (
        "ends",
        1,
    ): (
        "next to the end of a z-extent: cubics within rounding of an edge's line carry 6 "
        "arcs of it"
    ),
}


@functools.lru_cache(maxsize=None)
def _large(which: str) -> list:
    return large_cases(8) if which == "large" else extent_end_cases(1)


@pytest.mark.parametrize(
    "ref", EXHAUSTIVE_M10_12, ids=lambda r: f"{r['robot']}-{r['cases']}-{r['z']:.12g}"
)
def test_candidates_equal_the_recorded_exhaustive_arrangement_for_m_10_to_12(ref):
    from cdpr_design import trace_slice

    _, robot, R, z = _large(ref["cases"])[ref["index"]]
    assert (robot.name, robot.m) == (
        ref["robot"],
        ref["m"],
    )  # the case recorded; traced where it was
    assert z == pytest.approx(ref["z"], abs=1e-12) and np.allclose(
        R, ref["rotation"], rtol=0, atol=1e-14
    )
    s = trace_slice(robot, ref["z"], np.array(ref["rotation"]), prune=True)
    assert s.area == pytest.approx(ref["exhaustive"]["area"], rel=1e-10)
    # and the numeric point test on a grid about the loops, which shares no code with either
    loops = np.concatenate([lp.points for lp in s.loops])
    grid, error = _grid_about(robot, ref["z"], np.array(ref["rotation"]), loops, 200)
    assert abs(s.area - grid) <= error
    found = differences(s, ref["exhaustive"])
    known = KNOWN_M10_12.get((ref["cases"], ref["index"]))
    if known and found and all(d.startswith("arc:") for d in found):
        pytest.xfail(known)  # the area and loops agree; which curve carries an arc does not
    assert found == []


def test_the_known_differences_are_small_and_next_to_faces():
    """The listed differences stay what they are: areas within 1e-7 relative."""
    from cdpr_design import trace_slice

    known = [c for c in CASES if (c.robot.name, c.z) in KNOWN]
    assert len(known) == len(KNOWN)
    for c in known:
        a, b = (
            trace_slice(c.robot, c.z, rpy(*c.rpy), prune=True),
            trace_slice(c.robot, c.z, rpy(*c.rpy), exhaustive=True),
        )
        assert abs(a.area - b.area) <= 1e-7 * b.area


def test_an_open_loop_gains_the_curves_through_its_ends(caplog):
    """Perturbed m = 12 at z = 4.62708: the lines' candidates leave six loops open; the
    curves through their open ends close them, without arranging all 924 curves.
    Checked against a grid of the numeric point test."""
    import logging

    from cdpr_design.section import trace_slice

    robot, R, z = generic_robot(12), rpy(4.0, -3.0, 8.0), 4.62708
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(robot, z, R, prune=True)
    assert "did not settle" not in caplog.text
    check_loops(s)
    assert_grid(s, robot, z, R, n=150)


def sampled_design(m: int, k: int):
    """The k-th (1-based) design of ``m`` cables drawn at random (numpy's default_rng(0),
    uniform in every parameter, those breaking min_anchor_distance skipped) from
    studies/compare_cable_counts.toml's space: posts of IPAnema 2's frame, attachments
    free in its platform box.  benchmarks/cable_count_trials.py draws the same."""
    return sampled_designs(m, k, seed=0)[-1]


#: Sampled 10-cable cross-sections (design k, z [m]) where a loop stayed open, the area
#: of their exhaustive arrangement [m^2] and what was wrong.
OPEN_LOOPS = [
    (2, 1.355933, 12.186352159662915, "the open ends were hidden"),
    (3, 2.239895, 7.19813297657684, "the open ends were hidden"),
    (5, 3.666881, 1.5654501833977632, "window"),
    (5, 3.1273, 7.947240663513952, "window"),
    (1, 3.4049564223025666, 15.535964487922115, "double root"),
]


@pytest.mark.parametrize("k, z, area, why", OPEN_LOOPS)
def test_an_open_loop_of_a_sampled_10_cable_design_closes_on_few_curves(k, z, area, why, caplog):
    """Sampled 10-cable designs where the lines miss a short arc and a loop stays open:
    the loop closes on a few more curves, without arranging every curve (210; 462 in the
    11-cable case of the kind, too many to arrange in memory).

    "the open ends were hidden": the vertex polish must not treat an open loop's last
    and first pieces as meeting and move them together, or no open end is left to look
    at.  "window": the loop's ends lie next to a post, where a hundred curves pass
    within 0.1 m (every 6-set holding a cable whose length vanishes there); the curves
    crossing a 1e-3 window about the ends close it.  Against the area of the exhaustive
    arrangement (``area``, too slow to repeat here) and the grid of the numeric point
    test.  "double root": a curve's vertical tangent sits on a slab boundary, and a double
    root there polished away from it leaves the two branch ends apart, every curve
    arranged or not
    (tests/section/test_kernels.py::test_a_double_root_stays_where_the_closed_form_puts_it)."""
    import logging

    from cdpr_design.section import trace_slice

    robot = sampled_design(10, k)
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(robot, z, prune=True)
    assert "did not settle" not in caplog.text
    check_loops(s)
    assert s.area == pytest.approx(area, rel=1e-10)
    assert_grid(s, robot, z, None, n=150)


@pytest.mark.parametrize("k, z, area", [case[:3] for case in OPEN_LOOPS])
def test_a_hint_does_not_change_the_cross_section(k, z, area):
    """The evaluator starts each cross-section from a neighbouring height's boundary
    curves (``trace_slice(..., hint=...)``).  On the sampled 10-cable cases above, a hint
    from 0.02 m above, one from 0.02 m below and one of 40 curves drawn at random give
    the exhaustive arrangement's area (1e-10) and closed loops: the checks decide."""
    from cdpr_design.section import trace_slice

    robot = sampled_design(10, k)
    rng = np.random.default_rng(k)
    sets = list(combinations(range(10), 6))
    hints = [trace_slice(robot, z + dz, prune=True).boundary_curves for dz in (0.02, -0.02)]
    hints.append({(0, sets[i]) for i in rng.choice(len(sets), 40, replace=False)})
    for hint in hints:
        s = trace_slice(robot, z, prune=True, hint=hint)
        check_loops(s)
        assert s.area == pytest.approx(area, rel=1e-10)


def test_a_loop_of_fewer_than_three_points_is_not_part_of_the_answer():
    """Perturbed m = 12 at z = 4.81694: a sub-resolution loop of two one-point arcs (whose
    Green integral, 1e-8 m², was rounding) was kept and broke the centroid."""
    from cdpr_design.section import trace_slice
    from cdpr_design.workspace.records import geometry, record

    s = trace_slice(generic_robot(12), 4.816940174685639, rpy(4.0, -3.0, 8.0), prune=True)
    assert all(len(lp.points) >= 3 for lp in s.loops)
    assert s.area == 0.0 or not geometry(record(0, s)).centroid.is_empty


def test_a_small_11_cable_cross_section_keeps_its_second_piece():
    """At the top of a perturbed 11-cable robot's z-extent (1e-9 of the z bound below its
    end) the cross-section is two pieces, 0.0165 and 0.0076 m^2, 0.3 m apart.  The
    candidate lines alone miss the second piece whole (31 % of the area); the cover finds
    it.  The exhaustive arrangement (462 curves) does not fit in memory here, so the
    reference is the numeric point test on a grid zoomed onto each piece, and the whole
    box, which must hold nothing else."""
    from cdpr_design.section import trace_slice

    _, robot, R, _ = large_cases(8, seed=1)[1]
    z = 4.736327870254443
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 2 and not any(lp.hole for lp in s.loops)
    for lp in s.loops:
        area, error = _grid_about(robot, z, R, lp.points, 400)
        assert abs(lp.area - area) <= error
    area, error = reference_area(robot, z, R, s.bounds, n=600)
    assert abs(s.area - area) <= error


def test_a_large_10_cable_cross_section_keeps_its_island():
    """A 10-cable design drawn in the cable-count study's space (benchmarks/
    cable_count_trials.py --m 10, design 3) at 1.698 m: 2.0879 m^2 and an island of
    1.05e-4 m^2 between every candidate line, which only the cover of large
    cross-sections finds.  The exhaustive arrangement (210 curves) gives 2.0880465100 m^2,
    the island included; the reference here is the numeric point test on grids zoomed
    onto each piece."""
    from cdpr_design import Robot
    from cdpr_design.section import trace_slice

    robot = Robot.from_toml(DATA / "cable_count_sampled_m10_3.toml")
    z, R = 1.6981627379773347, np.eye(3)
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 2 and not any(lp.hole for lp in s.loops)
    assert min(lp.area for lp in s.loops) > 1e-4
    for lp in s.loops:
        area, error = _grid_about(robot, z, R, lp.points, 400)
        assert abs(lp.area - area) <= error


def test_next_to_a_post_the_cover_does_not_arrange_hundreds_of_curves(caplog):
    """An 11-cable design of the cable-count study's space at 0.68 m, next to a post
    where cable lengths vanish: the cover finds a place of the point test outside the
    (empty) loops, and the curves crossing a 1e-3 window about it are 253, too many to
    arrange in memory.  The windows stop at 160 kept curves and the result is kept,
    logged; nothing is arranged beyond that, so the trace stays quick."""
    import logging
    import time

    from cdpr_design import Robot
    from cdpr_design.section import trace_slice

    robot = Robot.from_toml(DATA / "cable_count_trial_34.toml")
    t0 = time.perf_counter()
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(robot, 0.6800890361581575, prune=True)
    assert time.perf_counter() - t0 < 20
    assert s.dangling == 0
    assert "kept as traced" in caplog.text and "fallback" not in caplog.text
    assert len(s.arrangement.curves) <= 2 * 160 + 4  # the kept curves (factored) and the bounds


@pytest.mark.parametrize(
    "z, near, area",
    [
        (3.986697217732, 3.991016868263994, 0.017452978266330195),
        (2.005237640306, 2.01972783181734, 11.077085443764789),
    ],
)
def test_an_island_beyond_the_first_arrangement_s_box_is_traced(z, near, area):
    """Candidate curves are arranged first in a box about the points the lines found
    inside (``trace._sub_bounds``).  The first 12-cable design drawn in the cable-count
    study's space has an island between every line, 6 m (at 3.9867 m, 9.1e-4 m^2) and
    2 m (at 2.0052 m, 2.0e-6 m^2) from its main piece.  From the hint the evaluator gave
    (the boundary curves of the height ``near``, where the island is not), the cover
    finds the island but no new curve, and its lines' inside points lie beyond the box:
    the curves are arranged again in a box that holds them, or the island is lost.
    Against the area of the exhaustive arrangement (``area``, 924 curves, too slow to
    repeat here) and the numeric point test on a grid zoomed onto each piece."""
    from cdpr_design.section import trace_slice

    robot = sampled_design(12, 1)
    s = trace_slice(
        robot, z, prune=True, hint=trace_slice(robot, near, prune=True).boundary_curves
    )
    assert s.dangling == 0 and len(s.loops) == 2 and not any(lp.hole for lp in s.loops)
    assert s.area == pytest.approx(area, rel=1e-10)
    for lp in s.loops:
        area, error = _grid_about(robot, z, np.eye(3), lp.points, 400)
        assert abs(lp.area - area) <= error


@pytest.mark.parametrize(
    "m, k, z, area, arcs",
    [
        (12, 2, 0.903590316008, 1.2112649460920953e-05, 12),
        (11, 1, 4.09022582719, 3.3051010926822444e-06, 7),
    ],
)
def test_a_vertex_joined_across_a_gap_gains_the_curves_through_its_ends(m, k, z, area, arcs):
    """Near the end of a z-extent, arranging too few curves can leave a loop open by a
    missing arc, and the vertex clustering (``loops._balance``, which joins ends up to
    ``BALANCE_TOL`` apart on a slab boundary where rounding keeps them from their special
    point) can close it across the gap: a vertex that is no intersection of its two arcs'
    curves (the polish leaves it), so the loop passes every check.  The second 12-cable
    design drawn in the cable-count study's space at 0.9036 m, joined so, is one loop of
    4 arcs and 2.0e-6 m^2 across 1.8 mm; the first 11-cable design at 4.0902 m, 2 arcs
    and 6.0e-7 m^2.  Such joins are open ends: the curves through them, then those
    crossing growing windows about them, are added.  Against the exhaustive arrangement
    (``area`` and its arc count; 924 and 462 curves, too slow to repeat here) and the
    numeric point test on a grid zoomed onto the loop."""
    from cdpr_design.section import trace_slice

    robot = sampled_design(m, k)
    s = trace_slice(robot, z, prune=True)
    check_loops(s)  # consecutive arcs meet
    assert len(s.loops) == 1 and len(s.loops[0].arcs) == arcs
    assert s.area == pytest.approx(area, rel=1e-10)
    grid, error = _grid_about(robot, z, np.eye(3), s.loops[0].points, 400)
    assert abs(s.area - grid) <= error


def test_a_sliver_narrower_than_the_cover_s_finest_square_is_traced():
    """At the top of a perturbed IPAnema 2's z bound (the robustness harness at seed 5,
    4.764042959684552 m, rpy (-3.10, -0.22, -1.22) deg) the cross-section is a sliver
    0.32 mm long and 13 um wide, 3.66e-9 m^2: between every line, and narrower than the
    cover's finest square (``cover.FINEST``), whose squares about it stay unresolved.
    Lines through those squares find its curves; without them, the candidates trace
    nothing.  Against the exhaustive arrangement (28 curves, traced here) and the numeric
    point test at points of the traced sliver (a grid's error bound would exceed its
    area)."""
    from cdpr_design import wrench_closure
    from cdpr_design.section import trace_slice

    case = next(c for c in cases(300, seed=5) if c.z == 4.764042959684552)
    assert case.robot.name == "perturbed IPAnema 2 (m=8)"
    R = rpy(*case.rpy)
    s, full = (
        trace_slice(case.robot, case.z, R, prune=True),
        trace_slice(case.robot, case.z, R, exhaustive=True),
    )
    assert full.area == pytest.approx(3.6559e-9, rel=1e-4)
    assert s.area == pytest.approx(full.area, rel=1e-10) and len(s.loops) == 1
    assert differences(s, full) == []
    # the point test agrees inside it: the sliver is there, the candidates see it
    sliver = shapely.Polygon(s.loops[0].points)
    lo, hi = s.loops[0].points.min(axis=0), s.loops[0].points.max(axis=0)
    X, Y = np.meshgrid(
        np.linspace(lo[0], hi[0], 200), np.linspace(lo[1], hi[1], 200), indexing="ij"
    )
    inside = shapely.contains_xy(sliver.buffer(-1e-7), X.ravel(), Y.ravel())
    assert inside.sum() > 1000
    pts = np.column_stack([X.ravel()[inside], Y.ravel()[inside], np.full(inside.sum(), case.z)])
    assert wrench_closure(case.robot, pts, R, tol=1e-13).all()
