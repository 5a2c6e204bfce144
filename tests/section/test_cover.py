"""The certified discs and the cover (:mod:`cdpr_design.section.cover`).

A disc of :func:`certified_radius` must hold one answer of the numeric wrench-closure
test of :mod:`cdpr_design.closure` (which shares no code with the tracer); the cover
must find the pieces of real cross-sections that traced loops leave out (an island
at the end of a perturbed 9-cable robot's z-extent, a 10-micrometre sliver of
CableMasterRobot's), and nothing when the loops are the exhaustive arrangement's.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from cdpr_design import Robot, library, rpy, trace_slice, wrench_closure
from cdpr_design.orientations import orientation_set
from cdpr_design.section import default_bounds
from cdpr_design.section.candidates import COARSE_BUDGET, COARSE_NEAR
from cdpr_design.section.classify import PointTest
from cdpr_design.section.cover import certified_radius, disagreements
from cdpr_design.section.curves import SliceFrame, curve_coefficients
from cdpr_design.section.lines import Box
from cdpr_design.testing.cases import cases as harness_cases
from cdpr_design.testing.robots import generic_robot
from tests.common import DATA


def _plane(robot, R, z):
    """(frame, PointTest, corners, Box) of the plane z
    in the default bounds, as trace_slice sets it up."""
    b = default_bounds(robot, R)
    frame = SliceFrame(
        centre=np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2]),
        scale=max(b[1] - b[0], b[3] - b[2]) / 2,
        angle=0.4711,
        z=z,
    )
    _, C, _, _, sign = curve_coefficients(robot, R, frame)
    corners = frame.to_local(np.array([[b[0], b[2]], [b[1], b[2]], [b[1], b[3]], [b[0], b[3]]]))
    return frame, PointTest(C[None], sign[None], robot.m), corners, Box(corners)


def _case(name: str, z: float):
    """A case of the robustness harness
    (tests/section/test_candidates.py's 200) by robot and height."""
    found = [
        c for c in harness_cases(200, seed=23) if c.robot.name == name and abs(c.z - z) < 1e-6
    ]
    assert len(found) == 1
    return found[0].robot, rpy(*found[0].rpy), found[0].z


PLANES = {
    "IPAnema 2 (flat faces, lines)": (lambda: (library.load("IPAnema 2"), np.eye(3), 2.0)),
    "SEGESTA (m = 10)": (lambda: (library.load("SEGESTA"), rpy(3.0, -2.0, 5.0), 0.6)),
    "EndlessZ (m = 9), rolled": (
        lambda: (library.load("EndlessZ-PaperIAK2013"), rpy(10.0, -10.0, 10.0), 2.0)
    ),
    "perturbed m = 12": (lambda: (generic_robot(12), rpy(4.0, -3.0, 8.0), 3.0)),
}


@pytest.mark.parametrize("name", list(PLANES))
def test_a_certified_disc_holds_one_answer_of_the_numeric_test(name):
    robot, R, z = PLANES[name]()
    frame, test, corners, _ = _plane(robot, R, z)
    rng = np.random.default_rng(5)
    p = rng.uniform(corners.min(axis=0), corners.max(axis=0), (600, 2))
    inside, r = certified_radius(test, p, 0.25, float(np.max(np.abs(corners))) + 0.5)
    np.testing.assert_array_equal(inside, test(p))  # the answer at the centre is the point test's
    assert np.mean(r > 1e-3) > 0.5  # not vacuous: most of the plane lies in discs
    use = r > 1e-3
    p, r, inside = p[use], r[use], inside[use]
    angles = rng.uniform(0, 2 * np.pi, (len(p), 24))
    reach = r[:, None] * np.r_[np.full(16, 0.95), rng.uniform(0, 0.95, 8)][None, :]
    q = p[:, None, :] + reach[..., None] * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    numeric = wrench_closure(robot, frame.to_world3(q.reshape(-1, 2)), R).reshape(q.shape[:2])
    # at 5 % of the radius from the disc's edge, the numeric test is far from its tolerance
    assert np.array_equal(numeric, np.repeat(inside[:, None], q.shape[1], axis=1))
    assert inside.any() and not inside.all()


def _local_rings(sl, frame):
    return [frame.to_local(lp.points) for lp in sl.loops]


@pytest.mark.parametrize(
    "name, z, missed",
    [
        # an island of 2.8e-4 m^2, 0.3 m from the main piece, between every candidate line
        ("perturbed IPAnema 2 (m=9)", 4.744080242387653, "the smaller"),
        # a sliver 0.13 m long and 1e-5 m wide: the whole cross-section
        ("CableMasterRobot", 1.2929549999999999, "the only"),
    ],
)
def test_the_cover_finds_the_piece_the_loops_leave_out(name, z, missed):
    robot, R, z = _case(name, z)
    frame, test, corners, box = _plane(robot, R, z)
    full = trace_slice(robot, z, R, exhaustive=True)
    rings = _local_rings(full, frame)
    order = np.argsort([abs(lp.area) for lp in full.loops])
    left_out = rings[order[0]]
    wrong, _ = disagreements(test, corners, box, [rings[i] for i in order[1:]])
    assert len(wrong)
    world = frame.to_world3(wrong)
    assert wrench_closure(robot, world, R).all()  # the places are in the WCW ...
    piece = shapely.polygons(left_out).buffer(1e-9)
    assert shapely.contains_xy(piece, wrong[:, 0], wrong[:, 1]).all()  # ... in the piece left out
    assert len(disagreements(test, corners, box, rings)[0]) == 0  # and with it, nothing is


def test_the_cover_finds_nothing_on_small_exhaustive_cross_sections():
    """Small cross-sections of the 200 cases (the z-extent ends), traced exhaustively."""
    cases = [
        c for c in harness_cases(200, seed=23) if c.kind in ("extent", "end") and c.robot.m >= 8
    ][:40]
    checked = 0
    for c in cases:
        R = rpy(*c.rpy)
        full = trace_slice(c.robot, c.z, R, exhaustive=True)
        frame, test, corners, box = _plane(c.robot, R, c.z)
        if not full.loops or full.area > 2e-3 * (full.bounds[1] - full.bounds[0]) * (
            full.bounds[3] - full.bounds[2]
        ):
            continue
        wrong, _ = disagreements(test, corners, box, _local_rings(full, frame))
        assert len(wrong) == 0, (c.robot.name, c.z)
        checked += 1
    assert checked >= 5


def test_the_coarse_cover_finds_an_island_beside_a_large_cross_section():
    """A 7-cable design of the cable-count study at 2.28 m: a piece of 0.67 m^2 and an
    island of 0.0024 m^2 about 6 m from it.  The coarse cover of large cross-sections
    finds the island when the loops leave it out, and nothing when they do not."""
    robot = Robot.from_toml(DATA / "cable_count_trial_234.toml")
    z = 2.2798500597820466
    frame, test, corners, box = _plane(robot, np.eye(3), z)
    full = trace_slice(robot, z, exhaustive=True)
    rings = _local_rings(full, frame)
    big, island = np.argsort([-abs(lp.area) for lp in full.loops])
    assert full.loops[island].area < 0.005 * full.loops[big].area
    coarse = dict(near=COARSE_NEAR, budget=COARSE_BUDGET)
    wrong, _ = disagreements(test, corners, box, [rings[big]], **coarse)
    assert len(wrong)
    assert wrench_closure(robot, frame.to_world3(wrong), np.eye(3)).all()
    piece = shapely.polygons(rings[island]).buffer(1e-9)
    assert shapely.contains_xy(piece, wrong[:, 0], wrong[:, 1]).all()
    wrong, unresolved = disagreements(test, corners, box, rings, **coarse)
    assert len(wrong) == 0 and len(unresolved) == 0


def test_the_coarse_cover_finds_nothing_on_large_exhaustive_cross_sections():
    """Large cross-sections of the 200 cases at m <= 10 (the middle of the z-extent,
    flat faces, changes of type), traced exhaustively."""
    cases = [c for c in harness_cases(200, seed=23) if c.robot.m <= 10]
    checked = 0
    for c in cases:
        R = rpy(*c.rpy)
        full = trace_slice(c.robot, c.z, R, exhaustive=True)
        if full.area <= 2e-3 * (full.bounds[1] - full.bounds[0]) * (
            full.bounds[3] - full.bounds[2]
        ):
            continue
        frame, test, corners, box = _plane(c.robot, R, c.z)
        wrong, _ = disagreements(
            test, corners, box, _local_rings(full, frame), near=COARSE_NEAR, budget=COARSE_BUDGET
        )
        assert len(wrong) == 0, (c.robot.name, c.rpy, c.z)
        checked += 1
        if checked == 30:
            break
    assert checked == 30


@pytest.mark.parametrize("name", list(PLANES))
def test_the_compiled_radius_equals_the_numpy_path(name):
    robot, R, z = PLANES[name]()
    _, test, corners, _ = _plane(robot, R, z)
    ref = PointTest(test.C, test.sign, robot.m, compiled=False)
    p = np.random.default_rng(8).uniform(corners.min(axis=0), corners.max(axis=0), (3000, 2))
    extent = float(np.max(np.abs(corners))) + 0.5
    (a, ra), (b, rb) = (
        certified_radius(test, p, 0.25, extent),
        certified_radius(ref, p, 0.25, extent),
    )
    np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(ra, rb, rtol=1e-9, atol=1e-15)  # the values' sums in another order


@pytest.mark.parametrize("z", [0.7225, 2.5, 4.3])
def test_the_compiled_radius_of_an_orientation_set_equals_the_numpy_path(z):
    """The AND of IPAnema 2's tilt:10 stack (7 orientations): the compiled kernel computes
    only the radii the answer needs, the numpy path every orientation's."""
    robot, Rs = library.load("IPAnema 2"), orientation_set("tilt:10")
    frame, _, corners, _ = _plane(robot, Rs[0], z)
    fits = [curve_coefficients(robot, R, frame) for R in Rs]
    C, sign = np.array([f[1] for f in fits]), np.array([f[4] for f in fits])
    test, ref = PointTest(C, sign, robot.m), PointTest(C, sign, robot.m, compiled=False)
    p = np.random.default_rng(9).uniform(corners.min(axis=0), corners.max(axis=0), (3000, 2))
    extent = float(np.max(np.abs(corners))) + 0.5
    (a, ra), (b, rb) = (
        certified_radius(test, p, 0.25, extent),
        certified_radius(ref, p, 0.25, extent),
    )
    assert 0 < np.count_nonzero(a) < len(p)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(ra, rb, rtol=1e-9, atol=1e-15)
