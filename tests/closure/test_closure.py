"""Wrench closure: one contract suite over the three methods, properties, facts, real robots.

The three tests (null space, LP, Theorem 1) share no code; wherever the LP margin is
clearly non-zero (``|margin| > BOUNDARY``) they must agree.  Near the boundary every
test is decided by its tolerance, so such poses are skipped.
"""

from __future__ import annotations

from itertools import product

import clarabel
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cdpr_design import (
    InputError,
    Robot,
    closure_margin,
    library,
    rpy,
    wrench_closure,
    wrench_matrix,
)
from cdpr_design.closure import METHODS
from cdpr_design.closure import lp as lp_module
from cdpr_design.closure.hyperplane import hyperplane_closure
from cdpr_design.closure.lp import INFEASIBLE, lp_margin
from cdpr_design.closure.nullspace import nullspace_basis, nullspace_closure

#: |LP margin| below which a pose counts as on the boundary (Clarabel's accuracy ~1e-8).
BOUNDARY = 1e-6

CORNERS = np.array(list(product((-1.0, 1.0), repeat=3)))  # (8, 3)


def crossed_cube() -> Robot:
    """A symmetric crossed 8-cable robot: cube frame (+-1 m), box platform 0.4 x 0.2 x 0.2 m.

    Base corner c pulls the platform corner mirrored in z, ``(0.2 cx, 0.1 cy, -0.1 cz)``.
    The platform must not be a scaled copy of the base: with ``b = a c`` (or any copy
    mirrored or twisted alike) the moments about z vanish or are tied to the vertical
    force at the centre, and rank W = 5 there.
    """
    return Robot(base=CORNERS, platform=CORNERS * [0.2, 0.1, -0.1], name="crossed cube")


def antipodal_cube() -> Robot:
    """Each base corner pulls the antipodal platform corner: rank W = 3 at the centre."""
    return Robot(base=CORNERS, platform=-0.1 * CORNERS, name="antipodal cube")


def random_robot(rng: np.random.Generator, m: int, layout: str = "uniform") -> Robot:
    """Base anchors in the unit box, platform attachments within 0.2 m of P.

    ``layout="corners"`` puts the first 8 anchors near the box corners (jittered by
    0.1), which gives many wrench-closure poses; ``"uniform"`` draws all of them.
    """
    base = rng.uniform(0.0, 1.0, (m, 3))
    if layout == "corners":
        k = min(m, 8)
        base[:k] = np.clip((CORNERS[:k] + 1) / 2 + rng.uniform(-0.1, 0.1, (k, 3)), 0.0, 1.0)
        base = base[rng.permutation(m)]
    return Robot(base=base, platform=rng.uniform(-0.2, 0.2, (m, 3)), name=f"random m={m}")


def random_poses(rng: np.random.Generator, n: int) -> np.ndarray:
    """Positions in the central part [0.25, 0.75]^3 of the unit box [m]."""
    return rng.uniform(0.25, 0.75, (n, 3))


@st.composite
def scenes(draw, cables=st.integers(7, 12), poses: int = 6):
    """(robot, positions (n, 3), rotation (3, 3)) with reproducible random numbers."""
    m = draw(cables)
    layout = draw(st.sampled_from(["corners", "uniform"]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    angles = draw(st.tuples(*[st.floats(-25.0, 25.0)] * 3))
    return random_robot(rng, m, layout), random_poses(rng, poses), rpy(*angles)


def decided(robot, positions, rotation=None):
    """Null-space result, LP margin and the mask of poses away from the boundary."""
    margin = closure_margin(robot, positions, rotation)
    return wrench_closure(robot, positions, rotation), margin, np.abs(margin) > BOUNDARY


def grid(lo, hi, n: int) -> np.ndarray:
    """An n x n x n grid (n^3, 3) over the box [lo, hi], end points included."""
    axes = [np.linspace(lo[i], hi[i], n) for i in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


# -- contract suite: every method ----------------------------------------------------------
@pytest.fixture(params=METHODS)
def method(request):
    return request.param


class TestContract:
    def test_shape_and_dtype(self, method):
        robot = crossed_cube()
        p = np.array([[0.0, 0.0, 0.0], [0.3, -0.2, 0.1], [5.0, 0.0, 0.0]])
        out = wrench_closure(robot, p, method=method)
        assert out.shape == (3,) and out.dtype == bool
        assert wrench_closure(robot, [0.0, 0.0, 0.0], method=method).shape == (1,)
        assert wrench_closure(robot, np.zeros((0, 3)), method=method).shape == (0,)

    def test_centre_of_crossed_cube_is_inside(self, method):
        assert wrench_closure(crossed_cube(), [0.0, 0.0, 0.0], method=method).all()

    def test_rank_deficient_centre_is_outside(self, method):
        robot = antipodal_cube()
        W = wrench_matrix(robot, [0.0, 0.0, 0.0])[0]
        assert np.linalg.matrix_rank(W) == 3
        assert not wrench_closure(robot, [0.0, 0.0, 0.0], method=method).any()

    def test_outside_the_anchor_hull(self, method):
        # Farther from the hull than the platform's radius (0.245 m): every cable pulls
        # into one half-space.
        p = np.array([[0.0, 0.0, 1.3], [3.0, 0.0, 0.0], [-1.3, 1.3, -1.3], [0.0, -2.0, 0.5]])
        assert not wrench_closure(crossed_cube(), p, method=method).any()

    def test_same_answer_for_a_rotated_robot(self, method):
        rng = np.random.default_rng(1)
        robot = random_robot(rng, 8, "corners")
        p, R = random_poses(rng, 12), rpy(10.0, -5.0, 20.0)
        Q = rpy(33.0, -71.0, 128.0)
        turned = robot.replace(base=robot.base @ Q.T)
        expected, _, sure = decided(robot, p, R)
        got = wrench_closure(turned, p @ Q.T, Q @ R, method=method)
        np.testing.assert_array_equal(got[sure], expected[sure])

    def test_unknown_method(self):
        with pytest.raises(ValueError, match="method"):
            wrench_closure(crossed_cube(), [0.0, 0.0, 0.0], method="simplex")

    @pytest.mark.parametrize(
        "positions",
        [
            np.zeros((4, 2)),
            np.zeros((2, 3, 1)),
            [[np.nan, 0.0, 0.0]],
            [[0.0, np.inf, 0.0]],
            np.zeros(4),
        ],
        ids=["n-by-2", "3-d", "nan", "inf", "length-4"],
    )
    def test_bad_positions(self, method, positions):
        with pytest.raises(InputError):
            wrench_closure(crossed_cube(), positions, method=method)

    def test_bad_rotation(self, method):
        with pytest.raises(InputError):
            wrench_closure(crossed_cube(), [0.0, 0.0, 0.0], 2.0 * np.eye(3), method=method)
        with pytest.raises(InputError):
            wrench_closure(crossed_cube(), [0.0, 0.0, 0.0], np.eye(2), method=method)

    def test_position_on_an_anchor(self, method):
        robot = Robot(base=CORNERS, platform=np.zeros((8, 3)))
        with pytest.raises(InputError, match="anchor"):
            wrench_closure(robot, [1.0, 1.0, 1.0], method=method)


# -- properties -------------------------------------------------------------------------------
@given(scenes())
def test_three_methods_agree_away_from_the_boundary(scene):
    robot, p, R = scene
    fast, margin, sure = decided(robot, p, R)
    hyper = wrench_closure(robot, p, R, method="hyperplane")
    np.testing.assert_array_equal(fast[sure], margin[sure] > 0)
    np.testing.assert_array_equal(hyper[sure], margin[sure] > 0)


def test_agreement_sample_is_not_one_sided():
    """The property above sees both answers: a fixed sample with many inside poses."""
    rng = np.random.default_rng(2024)
    inside = total = 0
    for m in (7, 8, 9, 10, 12):
        for layout in ("corners", "uniform"):
            robot = random_robot(rng, m, layout)
            p = random_poses(rng, 16)
            fast, margin, sure = decided(robot, p)
            hyper = wrench_closure(robot, p, method="hyperplane")
            np.testing.assert_array_equal(fast[sure], margin[sure] > 0)
            np.testing.assert_array_equal(hyper[sure], margin[sure] > 0)
            inside, total = inside + fast[sure].sum(), total + sure.sum()
    assert 0.15 * total < inside < 0.85 * total


@given(scenes(poses=5))
def test_margin_range(scene):
    robot, p, R = scene
    fast, margin, sure = decided(robot, p, R)
    assert np.all(margin <= 1.0 + 1e-7)
    assert np.all(margin[fast & sure] > 0.0)
    assert np.all(margin[~fast & sure] < 0.0)


@given(scenes(poses=5), st.tuples(*[st.floats(-180.0, 180.0)] * 3))
def test_rigid_rotation_of_everything_changes_nothing(scene, angles):
    robot, p, R = scene
    Q = rpy(*angles)
    turned = robot.replace(base=robot.base @ Q.T)
    fast, margin, sure = decided(robot, p, R)
    fast_t, margin_t, _ = decided(turned, p @ Q.T, Q @ R)
    np.testing.assert_array_equal(fast_t[sure], fast[sure])
    np.testing.assert_allclose(margin_t, margin, atol=1e-6)


@given(scenes(poses=5), st.tuples(*[st.floats(-50.0, 50.0)] * 3))
def test_translation_invariance(scene, shift):
    robot, p, R = scene
    d = np.array(shift)
    moved = robot.replace(base=robot.base + d)
    fast, margin, sure = decided(robot, p, R)
    fast_m, margin_m, _ = decided(moved, p + d, R)
    np.testing.assert_array_equal(fast_m[sure], fast[sure])
    np.testing.assert_allclose(margin_m, margin, atol=1e-6)


@given(scenes(poses=5), st.sampled_from([1e-3, 0.05, 1.0, 20.0, 1e3]))
def test_moment_row_scaling_does_not_change_closure(scene, scale):
    robot, p, R = scene
    fast, _, sure = decided(robot, p, R)
    W = wrench_matrix(robot, p, R, moment_scale=scale)
    np.testing.assert_array_equal(nullspace_closure(W)[sure], fast[sure])
    np.testing.assert_array_equal(hyperplane_closure(W)[sure], fast[sure])
    if 0.01 <= scale <= 100:
        # The margin's value depends on the scaling, its sign does not; at extreme
        # scalings W t = 0 is only met to the solver's feasibility tolerance.
        margin = lp_margin(W)
        np.testing.assert_array_equal((margin > 0)[sure], fast[sure])


@given(scenes(cables=st.just(7), poses=40))
def test_seven_cables_is_the_sign_test_on_the_minors(scene):
    robot, p, R = scene
    W = wrench_matrix(robot, p, R, moment_scale=robot.platform_scale)
    W = W / np.linalg.norm(W, axis=1, keepdims=True)
    t = np.stack([(-1) ** i * np.linalg.det(np.delete(W, i, axis=2)) for i in range(7)], axis=1)
    clear = np.abs(t).min(axis=1) > 1e-9  # a minor near 0: on a boundary surface
    expected = np.all(t > 0, axis=1) | np.all(t < 0, axis=1)
    for method in METHODS:
        got = wrench_closure(robot, p, R, method=method)
        np.testing.assert_array_equal(got[clear], expected[clear], err_msg=method)


# -- facts ------------------------------------------------------------------------------------
def test_crossed_cube_centre():
    robot = crossed_cube()
    W = wrench_matrix(robot, [0.0, 0.0, 0.0], moment_scale=robot.platform_scale)
    assert np.linalg.matrix_rank(W[0]) == 6
    # By symmetry equal tensions balance: the margin takes its largest value, 1.
    np.testing.assert_allclose(closure_margin(robot, [0.0, 0.0, 0.0]), [1.0], atol=1e-6)


def test_crossed_cube_interior_and_exterior():
    robot = crossed_cube()
    inner = grid([-0.6] * 3, [0.6] * 3, 5)
    assert wrench_closure(robot, inner).all()
    outer = np.array([[0.0, 0.0, 1.3], [1.3, 0.0, 0.0], [0.0, -1.5, 0.0], [0.9, 0.9, 1.3]])
    for method in METHODS:
        assert not wrench_closure(robot, outer, method=method).any()
    assert np.all(closure_margin(robot, outer) <= 0.0)


def test_rank_deficient_margin_is_not_positive():
    # At the antipodal cube's centre equal tensions balance (m s* = 1) but rank W = 3.
    assert closure_margin(antipodal_cube(), [0.0, 0.0, 0.0])[0] == pytest.approx(0.0, abs=1e-9)


def eight_cable_margin(W: np.ndarray) -> np.ndarray:
    """The LP margin ``m s*`` of 6 x 8 wrench matrices in closed form, no LP solver.

    With unit columns and a null-space basis N (8 x 2, SVD), ``t = N λ`` and
    ``sum t = 1`` leave one parameter: ``t(u) = a + b u``.  ``min_i t_i(u)`` is concave
    and piecewise linear, so its maximum is at a crossing of two of the lines (the
    slopes sum to 0: it is bounded); ``m s*`` is 8 times that maximum.
    """
    out = []
    for Wi in np.asarray(W, dtype=float):
        Wi = Wi / np.linalg.norm(Wi, axis=0)
        N = np.linalg.svd(Wi)[2][6:].T
        c = N.sum(axis=0)
        a, b = N @ (c / (c @ c)), N @ (np.array([-c[1], c[0]]) / np.linalg.norm(c))
        i, j = np.triu_indices(8, 1)
        crossing = b[i] != b[j]
        u = (a[j] - a[i])[crossing] / (b[i] - b[j])[crossing]
        out.append(8 * np.max(np.min(a[:, None] + b[:, None] * u, axis=0)))
    return np.array(out)


#: A wrench matrix (unit columns) on which Clarabel 0.11 called through cvxpy ends with
#: OPTIMAL_INACCURATE (the direct form lp.py uses solves it accurately): a design of the
#: quickstart study's space at a margin sample of its lower face scan level, 1e-9 of the
#: height above the plane of its four lower cables (row 3: their z ~ 1e-9).
CLARABEL_INACCURATE = np.array(
    [
        [
            0.7714925325235489,
            -0.08105913295196829,
            0.5971740223836484,
            -0.00524559105223953,
            0.8525662934316409,
            0.005648232699917598,
            0.6826952145018187,
            0.0034014602789943227,
        ],
        [
            0.03893564601680081,
            0.7075291762641961,
            -0.46680922591438795,
            -0.7091852506636297,
            0.040173365354869414,
            0.06585673552532914,
            -0.5363079715030414,
            -0.6611962169039042,
        ],
        [
            -4.5551272686172517e-10,
            -8.277467497913507e-09,
            -3.52589760599734e-10,
            -5.356609164322956e-10,
            0.5083547424874884,
            0.8333527334171265,
            0.4070667027763975,
            0.5018589657524298,
        ],
        [
            -0.031871942287893466,
            -0.5791692543938465,
            0.38212070965997275,
            0.5805248830143555,
            0.05562757205114528,
            0.09119102340885708,
            0.12337368315068274,
            0.15210330052733473,
        ],
        [
            0.6315283797989909,
            -0.06635339206667322,
            0.48883472867895883,
            -0.004293936377495273,
            -0.04393041557451693,
            0.5394146751869942,
            -0.03517742223080698,
            0.32484454678752034,
        ],
        [
            -0.05864616383800258,
            -0.3911420251342285,
            -0.20123793101120682,
            0.40000148290629167,
            -0.08982184381274654,
            -0.043245982496332686,
            -0.25325715500335033,
            0.42694985385281364,
        ],
    ]
)


def test_a_nearly_degenerate_lp_gets_its_margin_without_a_warning(recwarn):
    margin = lp_margin(CLARABEL_INACCURATE)
    assert not recwarn.list, [str(w.message) for w in recwarn.list]
    expected = eight_cable_margin(CLARABEL_INACCURATE[None])
    assert 0 < expected[0] < 1e-8  # a pose just inside the boundary
    # The accuracy of Clarabel's accurate answers (~1e-8): here W t = 0 is met to the
    # solvers' feasibility tolerances, larger than the margin itself.
    np.testing.assert_allclose(margin, expected, atol=1e-8)


class _Inaccurate:
    """Stands in for clarabel.DefaultSolver: every solve reports an inaccurate optimum."""

    def __init__(self, *args):
        pass

    def solve(self):
        from types import SimpleNamespace

        return SimpleNamespace(status=clarabel.SolverStatus.AlmostSolved, x=np.array([np.nan]))


@pytest.mark.parametrize(
    "W, expected",
    [
        (CLARABEL_INACCURATE, eight_cable_margin(CLARABEL_INACCURATE[None])[0]),
        (
            np.concatenate([np.eye(6), np.eye(6)[:, :2]], axis=1),
            INFEASIBLE,
        ),  # no null vector sums to 1
    ],
)
def test_an_lp_clarabel_calls_inaccurate_is_solved_again_by_the_simplex(
    monkeypatch, recwarn, W, expected
):
    """Where Clarabel reports an inaccurate optimum (it did through cvxpy on the matrix
    above; found on none of 8,000 face-level poses of four library robots in the direct
    form), HiGHS's simplex decides: its margin, infeasibility included, and no warning."""
    monkeypatch.setattr(lp_module.clarabel, "DefaultSolver", _Inaccurate)
    margin = lp_margin(W)
    assert not recwarn.list, [str(w.message) for w in recwarn.list]
    np.testing.assert_allclose(margin, [expected], atol=1e-8)


@pytest.mark.parametrize("name", ["IPAnema 2", "Example spatial cross_8_cables", "CAROCA"])
def test_lp_margins_at_face_scan_levels_agree_with_the_closed_form_without_a_warning(
    name, recwarn
):
    """The evaluator's margin samples include its face scan levels (1e-9 of the height off
    a plane of 4 horizontal cables), where the LP is nearly degenerate."""
    robot = library.load(name)
    lo, hi = robot.base[:, 2].min(), robot.base[:, 2].max()
    rng = np.random.default_rng(1)
    xy = rng.uniform(robot.base[:, :2].min(axis=0), robot.base[:, :2].max(axis=0), (200, 2))
    z = np.where(rng.random(200) < 0.5, lo, hi) + np.where(rng.random(200) < 0.5, 1, -1) * 1e-9 * (
        hi - lo
    )
    W = wrench_matrix(robot, np.column_stack([xy, z]), moment_scale=robot.platform_scale)
    margin = lp_margin(W)
    assert not recwarn.list, [str(w.message) for w in recwarn.list]
    # To the LP's documented accuracy (lp.py: the sign is reliable where |margin| > 1e-6):
    # the rows of the cables' near-zero z forces are met to an absolute tolerance only.
    np.testing.assert_allclose(margin, eight_cable_margin(W), rtol=1e-6, atol=1e-6)


def test_lp_margin_of_an_infeasible_lp():
    # W = [I_6 | e_1 | e_2]: every null vector sums to 0, so no t with sum(t) = 1 exists.
    W = np.concatenate([np.eye(6), np.eye(6)[:, :2]], axis=1)
    assert lp_margin(W[None])[0] == INFEASIBLE
    assert not nullspace_closure(W[None])[0] and not hyperplane_closure(W[None])[0]


def test_nullspace_basis():
    rng = np.random.default_rng(3)
    for m in (7, 8, 10, 12):
        k = m - 6
        W = rng.standard_normal((50, 6, m))
        N, full_rank = nullspace_basis(W)
        assert N.shape == (50, m, k) and full_rank.all()
        assert np.abs(W @ N).max() < 1e-10
        # The rows of the free columns form the identity.
        unit = np.all(N[:, :, None, :] == np.eye(k)[None, None], axis=3)  # (n, m, k)
        assert unit.any(axis=1).all()
        W[0] = np.outer(rng.standard_normal(6), rng.standard_normal(m))  # rank 1
        assert not nullspace_basis(W)[1][0]
        assert not nullspace_closure(W)[0]


def test_wrench_matrix_layout_path_matches_per_pose_path():
    rng = np.random.default_rng(4)
    robot = random_robot(rng, 9)
    p, R = random_poses(rng, 20), rpy(5.0, 10.0, -15.0)
    W = wrench_matrix(robot, p, R, moment_scale=0.3)
    W_each = wrench_matrix(robot, p, np.broadcast_to(R, (20, 3, 3)), moment_scale=0.3)
    assert W.shape == W_each.shape == (20, 6, 9)
    np.testing.assert_allclose(W, W_each, rtol=0, atol=1e-14)


# -- real robots --------------------------------------------------------------------------------
def frame_centre(robot: Robot) -> np.ndarray:
    return robot.frame_box.mean(axis=0)


@pytest.mark.parametrize("name", ["IPAnema 1", "IPAnema 2", "Example spatial cross_8_cables"])
def test_centre_of_real_robots_is_inside(name, method):
    robot = library.load(name)
    assert wrench_closure(robot, frame_centre(robot), method=method).all()
    assert closure_margin(robot, frame_centre(robot))[0] > 0.1


def suspended_grid(robot: Robot, n: int = 7) -> np.ndarray:
    """An n^3 grid over the frame box; a flat box (planar anchors) is given depth below them.

    The depth is half the largest frame edge, as in the TSV spot check ("grid placed
    below the anchors").
    """
    lo, hi = robot.frame_box.astype(float)
    size = float((hi - lo).max())
    if hi[2] - lo[2] < 1e-3 * size:
        lo[2], hi[2] = lo[2] - size / 2, lo[2] - size / (2 * n)
    return grid(lo, hi, n)


SUSPENDED = [e.name for e in library.entries() if e.suspended]
WITH_WORKSPACE = [e.name for e in library.entries() if not e.suspended]


@pytest.mark.parametrize("name", WITH_WORKSPACE)
def test_points_beyond_the_anchor_box_are_outside(name):
    robot = library.load(name)
    lo, hi = robot.base.min(axis=0), robot.base.max(axis=0)
    centre, gap = (lo + hi) / 2, 1.5 * robot.platform_scale + 1e-3 * robot.length_scale
    p = np.array([centre] * 6)
    for axis in range(3):
        p[2 * axis, axis], p[2 * axis + 1, axis] = lo[axis] - gap, hi[axis] + gap
    for method in ("nullspace", "hyperplane"):
        assert not wrench_closure(robot, p, method=method).any()


@pytest.mark.parametrize("name", SUSPENDED)
def test_suspended_robots_have_no_wrench_closure_pose(name):
    robot = library.load(name)
    p = suspended_grid(robot)
    assert not wrench_closure(robot, p).any()
    assert not wrench_closure(robot, p, method="hyperplane").any()


def test_caroca_closure_only_in_the_anchor_plane():
    """CAROCA's anchors are coplanar: its frame box is the anchor plane, and there the
    platform's attachments straddle the cables' plane; a thin WCW slab (|dz| < ~1e-4 m)
    exists, nothing below it.  Marked suspended, its WCW is not strictly empty."""
    robot = library.load("CAROCA")
    z0 = robot.base[0, 2]
    in_plane = np.array([[-1.106, 0.0, z0]])
    assert wrench_closure(robot, in_plane).all()
    assert closure_margin(robot, in_plane)[0] > 0.3
    below = in_plane - [0.0, 0.0, 1e-2]
    for method in METHODS:
        assert not wrench_closure(robot, below, method=method).any()


# Wrench-closure poses on a 9x9x9 grid over the central 60% of the anchors' bounding box,
# identity orientation: the sanity-check comments of shared/robots/peer_geometries.tsv
# (LP W t = 0, t >= 1, rank W = 6, scipy HiGHS), robot names of the bundled library.
TSV_COUNTS = {
    "IPAnema 1": 729,
    "IPAnema 1 IROS_CASPR_2016": 469,
    "IPAnema 2 IROS_CASPR_2016": 469,
    "SEGESTA": 729,
    "The Cable Robot Simulator": 686,
    "Example spatial basic_7_cables": 271,
    "Example spatial alternative_7_cables": 299,
    "CDPR_7c_6Dof (indev)": 235,
    "COPacabana_Handling": 667,
    "COPacabana_Inspection": 461,
    "EndlessZ-PaperIAK2013": 397,
    "Cable Robot Simulator (WiPy3 script, commented-out block)": 713,
    "CableMasterRobot": 0,
    "Segesta (WireX)": 0,
}


def central_grid(robot: Robot) -> np.ndarray:
    lo, hi = robot.base.min(axis=0), robot.base.max(axis=0)
    centre, half = (lo + hi) / 2, 0.3 * (hi - lo)
    return grid(centre - half, centre + half, 9)


@pytest.mark.parametrize("name", list(TSV_COUNTS))
def test_tsv_counts_fast_and_hyperplane(name):
    robot = library.load(name)
    p = central_grid(robot)
    assert wrench_closure(robot, p).sum() == TSV_COUNTS[name]
    assert wrench_closure(robot, p, method="hyperplane").sum() == TSV_COUNTS[name]


@pytest.mark.parametrize(
    "name",
    ["Example spatial basic_7_cables", "IPAnema 1 IROS_CASPR_2016", "EndlessZ-PaperIAK2013"],
)
def test_tsv_counts_lp(name):
    robot = library.load(name)
    margin = closure_margin(robot, central_grid(robot))
    assert (margin > 0).sum() == TSV_COUNTS[name]
