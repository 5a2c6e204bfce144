"""Candidate curves equal the exhaustive arrangement (benchmarks/candidates.py runs more).

200 single-orientation cases of the robustness harness (designs of the three studies'
spaces, every library robot with m <= 9, perturbed robots m = 7..9, at flat faces, the
ends of the z bound and of the z-extent, and uniform heights): ``prune=True`` must give
the exhaustive arrangement's area (1e-10 relative) and loops.  Orientation sets:
tests/test_set_section.py.
"""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import candidates  # noqa: E402
import robustness  # noqa: E402

from cdpr_design import rpy  # noqa: E402

CASES = robustness.cases(200, seed=23)

#: Cases where the candidate curves and the exhaustive arrangement differ (relative area
#: difference).  All lie within ~1e-6 m of a flat face or at the 1e-9 ends of a z-extent
#: next to one, where families of nearly coincident curves make sub-millimetre corner
#: arcs whose presence depends on the arrangement's rounding (README, known limits):
#: the areas differ by 1e-11 .. 5e-8, not by a missed arc of the cross-section.
KNOWN = {
    ("IPAnema", 1.862645149230957e-09): 2e-09,
    ("EndlessZ-PaperIAK2013", 2.4999999999999998e-06): 1e-11,
    ("Example spatial basic_8_cables", 0.9499999995054678): 5e-10,
    ("quickstart design 3", 2.946016013753194): 7e-11,
    ("MACARM", 2.3149999977099998): 3e-09,
    ("IPAnema 1", 3.862645149230957e-09): 2e-09,
    ("EndlessZ-PaperIAK2013", 2.489029617327704): 9e-10,
    ("IPAnema 2 IROS_CASPR_2016", 0.25000000255648047): 1e-11,
    ("EndlessZ-PaperIAK2013", 2.5e-09): 3e-10,
    ("Example spatial basic_8_cables", 0.949999999): 1e-09,
    ("IPAnema 2 IROS_CASPR_2016", 4.749999): 5e-08,
    # 4e-10 m below the face at 4.75 m: two arrivals and two departures of one vertex,
    # split by rounding, are joined again (loops._balance); at the joined vertex the
    # nearly coincident arcs leave in directions the clockwise rule cannot tell apart
    ("IPAnema 2 IROS_CASPR_2016", 4.749999999622814): 3e-11,
}


def _param(c):
    known = KNOWN.get((c.robot.name, c.z))
    marks = [pytest.mark.xfail(strict=False, reason=f"next to a flat face: areas differ by {known:g}")] if known else []
    return pytest.param(c, id=f"{c.robot.name}-{c.kind}-{c.z:.12g}", marks=marks)


def test_the_cases_cover_m_7_to_9_and_the_probed_heights():
    assert len(CASES) == 200
    assert {c.robot.m for c in CASES} == {7, 8, 9}
    assert {"face", "end", "extent", "uniform"} <= {c.kind for c in CASES}


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_candidates_equal_the_exhaustive_arrangement(case):
    assert candidates.compare(case.robot, case.z, rpy(*case.rpy)) == []


def test_the_known_differences_are_small_and_next_to_faces():
    """The listed differences stay what they are: areas within 1e-7 relative."""
    from cdpr_design import trace_slice

    known = [c for c in CASES if (c.robot.name, c.z) in KNOWN]
    assert len(known) == len(KNOWN)
    for c in known:
        a, b = trace_slice(c.robot, c.z, rpy(*c.rpy), prune=True), trace_slice(c.robot, c.z, rpy(*c.rpy))
        assert abs(a.area - b.area) <= 1e-7 * b.area


def test_an_open_loop_gains_the_curves_through_its_ends(caplog):
    """Perturbed m = 12 at z = 4.62708: the lines' candidates leave six loops open; the
    curves through their open ends close them (before, the exhaustive arrangement of 924
    curves took minutes).  Checked against a grid of the numeric point test."""
    import logging

    from bench_slice import generic_robot

    from cdpr_design.section import trace_slice
    from test_trace import assert_grid, check_loops

    robot, R, z = generic_robot(12), rpy(4.0, -3.0, 8.0), 4.62708
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(robot, z, R, prune=True)
    assert "did not settle" not in caplog.text
    check_loops(s)
    assert_grid(s, robot, z, R, n=150)


#: A 10-cable design drawn at random from studies/compare_cable_counts.toml's space (posts
#: of IPAnema 2's frame, attachments free in its platform box) [m].
SAMPLED_10 = dict(
    base=[[4, 3, 4.030915381233166], [-4, 3, 2.658623397422683], [-4, -3, 1.4597305331236208],
          [4, -3, 1.0588252198614772], [4, 3, 1.5950560489299916], [-4, 3, 2.9199516952313287],
          [-4, -3, 2.0645210891691703], [4, -3, 1.1620428447537385], [4, 3, 3.8768790913069613],
          [-4, 3, 4.716416883188025]],
    platform=[[-0.003865956768571488, 0.007328040049192602, 0.6428928503569038],
              [0.3517253576830941, 0.05278571949743746, 0.7160298433066892],
              [0.34352267561446403, 0.10685598215613998, 0.7339630949623233],
              [0.5454601353683637, 0.12029876001658607, 0.7286050898054818],
              [0.7089432207344324, 0.09748388893013016, 0.6611869137715352],
              [-0.40144062054104424, 0.07547014467957697, 0.7117650798917348],
              [0.058401611433280376, -0.014311792756367125, 0.7155086579905775],
              [0.3480092934848411, 0.02859331173724916, 0.26418268255676053],
              [-0.726012405714642, 0.06448775058910702, 0.506379361631039],
              [-0.6508762549138879, 0.08532931990309581, 0.2833450043835507]])


def test_a_missed_arc_away_from_the_open_ends_is_found_in_a_window_about_them(caplog):
    """A sampled 10-cable design at z = 1.355933: the lines miss a 4 mm arc of
    (1, 2, 3, 5, 7, 8) at a point where many curves meet, and the loop's open end lies
    0.16 m from it, so no curve through the end is the missing one.  The curves crossing
    a window about the ends close the loop; before, every curve was arranged (36 s, and
    the 11-cable case of the same kind ran out of memory).  Against the grid of the
    numeric point test, and the area of the exhaustive arrangement (12.186352159662915 m²,
    36 s, not repeated here)."""
    import logging

    from cdpr_design import Robot
    from cdpr_design.section import trace_slice
    from test_trace import assert_grid, check_loops

    robot, z = Robot(base=np.array(SAMPLED_10["base"], dtype=float), platform=np.array(SAMPLED_10["platform"])), 1.355933
    with caplog.at_level(logging.INFO, logger="cdpr_design.section.trace"):
        s = trace_slice(robot, z, prune=True)
    assert "did not settle" not in caplog.text
    check_loops(s)
    assert s.area == pytest.approx(12.186352159662915, rel=1e-10)
    assert any((1, 2, 3, 5, 7, 8) in a.combinations for lp in s.loops for a in lp.arcs)
    assert_grid(s, robot, z, None, n=150)


def test_a_loop_of_fewer_than_three_points_is_not_part_of_the_answer():
    """Perturbed m = 12 at z = 4.81694: a sub-resolution loop of two one-point arcs (whose
    Green integral, 1e-8 m², was rounding) was kept and broke the centroid."""
    from bench_slice import generic_robot

    from cdpr_design.section import trace_slice
    from cdpr_design.workspace.records import geometry, record

    s = trace_slice(generic_robot(12), 4.816940174685639, rpy(4.0, -3.0, 8.0), prune=True)
    assert all(len(lp.points) >= 3 for lp in s.loops)
    assert s.area == 0.0 or not geometry(record(0, s)).centroid.is_empty
