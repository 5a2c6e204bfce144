"""The wrench-feasible workspace: point test, cross-sections, volume, files and CLI.

References that share no code with what they check: the LP (cvxpy + Clarabel) for the
point test, a closed form for IPAnema 2's payload on its symmetry axis, the exact WCW
tracer for the zero-wrench limit, Monte Carlo with its error bar for areas and volumes.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from cdpr_design import Robot, RobotFileError, library, trace_slice, wrench_matrix
from cdpr_design.closure.lp import lp_tension_margin
from cdpr_design.errors import WrenchSetFileError
from cdpr_design.wfw import WrenchSet, feasibility, wrench_feasible, zonotope_margin
from cdpr_design.wfw.section import trace_wfw_slice
from tests.common import EXAMPLES, assert_bad_input
from tests.common import run_cli as run

EXAMPLE = EXAMPLES / "wrench_set.toml"
ROBOTS = ["IPAnema 2", "Example spatial cross_8_cables", "Example spatial basic_7_cables"]


def box(f, m):
    return WrenchSet(force=[[-f, f]] * 3, moment=[[-m, m]] * 3)


def lp_reference(robot, positions, ws, L):
    """The LP's tension slack at every pose for the box's 64 vertices (scaled like the test)."""
    t = robot.tension_limits
    W = wrench_matrix(robot, positions, None, moment_scale=L)
    V = ws.vertices(robot) * np.array([1, 1, 1, 1 / L, 1 / L, 1 / L])
    return lp_tension_margin(W, t[:, 0], t[:, 1], V)


# -- the point test against the LP ----------------------------------------------------------
@pytest.mark.parametrize("name", ROBOTS)
def test_point_test_matches_lp_on_random_and_boundary_poses(name):
    robot = library.load(name)
    scale = robot.length_scale
    ws = box(
        0.06 * robot.tension_limits[:, 1].max(), 0.006 * robot.tension_limits[:, 1].max() * scale
    )
    rng = np.random.default_rng(7)
    lo, hi = robot.frame_box
    p = lo + (hi - lo) * (0.1 + 0.8 * rng.random((40, 3)))
    f = feasibility(robot, p, None, ws)
    s = lp_reference(robot, p, ws, f.moment_scale)
    clear = np.abs(s) > 1e-6 * robot.tension_limits[:, 1].max()
    assert clear.sum() >= 35
    assert np.array_equal(f.feasible[clear], s[clear] > 0)
    assert f.feasible.any() and (~f.feasible).any(), "the sample must see both sides"
    # poses next to the boundary: bisect the margin between a feasible and an infeasible pose
    ins, outs = p[f.feasible][:6], p[~f.feasible][:6]
    a, b = np.repeat(ins, len(outs), axis=0)[:12], np.tile(outs, (len(ins), 1))[:12]
    for _ in range(50):
        mid = 0.5 * (a + b)
        inside = wrench_feasible(robot, mid, None, ws)
        a, b = np.where(inside[:, None], mid, a), np.where(inside[:, None], b, mid)
    d = (b - a) / np.linalg.norm(b - a, axis=1, keepdims=True)
    near = np.concatenate([a - 1e-4 * scale * d, b + 1e-4 * scale * d])
    expect = np.concatenate([np.ones(len(a), bool), np.zeros(len(b), bool)])
    assert np.array_equal(wrench_feasible(robot, near, None, ws), expect)
    s = lp_reference(robot, near, ws, f.moment_scale)
    assert np.array_equal(s > 0, expect), s


def test_compiled_and_numpy_margins_agree_with_parallel_columns():
    """Duplicate and parallel columns (rank-deficient 5-subsets) against the LP too."""
    robot = library.load("IPAnema 2")
    rng = np.random.default_rng(3)
    p = rng.uniform([-2, -1.5, 2], [2, 1.5, 4], (30, 3))
    W = wrench_matrix(robot, p, None, moment_scale=robot.platform_scale)
    W = np.concatenate(
        [W, W[:, :, :1], 0.5 * W[:, :, 1:2]], axis=2
    )  # cable 1 twice, cable 2 halved
    t_min, t_max = np.zeros(10), np.full(10, 200.0)
    centre, half = np.array([0, 0, 50.0, 0, 0, 0]), np.array([20, 20, 20, 2, 2, 2.0])
    a, sa = zonotope_margin(W, t_min, t_max, centre, half, compiled=True)
    b, sb = zonotope_margin(W, t_min, t_max, centre, half, compiled=False)
    assert np.allclose(a, b, rtol=0, atol=1e-9) and np.all(np.isfinite(a))
    corners = np.array(np.meshgrid(*[[-1, 1]] * 6, indexing="ij")).reshape(6, -1).T * half + centre
    s = lp_tension_margin(W, t_min, t_max, corners)
    clear = np.abs(s) > 1e-4
    assert clear.sum() >= 25 and np.array_equal(a[clear] > 1e-7, s[clear] > 0)


def test_rank_deficient_wrench_matrix_has_no_positive_margin():
    W = np.zeros((1, 6, 8))
    W[0, :3, :] = np.random.default_rng(0).normal(size=(3, 8))  # forces only: rank 3
    m, subset = zonotope_margin(W, np.zeros(8), np.ones(8), np.zeros(6), np.zeros(6))
    assert m[0] == -np.inf and subset[0] == -1
    W[0, 3:5, :] = np.random.default_rng(1).normal(size=(2, 8))  # rank 5
    m, _ = zonotope_margin(W, np.zeros(8), np.ones(8), np.zeros(6), np.full(6, 0.1))
    assert m[0] < 0


# -- a closed form: IPAnema 2's payload on its symmetry axis ---------------------------------
@pytest.mark.parametrize("z", [2.0, 3.0, 4.2])
def test_payload_on_the_symmetry_axis_matches_the_closed_form(z):
    """IPAnema 2 is symmetric under the mirrors x -> -x and y -> -y, which exchange its top
    cables (1-4) and its bottom cables (5-8) among themselves.  On the axis, averaging an
    optimal tension vector over the mirrors keeps it optimal, and symmetric tensions give
    the wrench (0, 0, 4 t_top u_top,z + 4 t_bot u_bot,z, 0, 0, 0): the largest vertical
    force is F = 4 t_max u_top,z + 4 t_min u_bot,z, so the largest mass held is F / g and,
    with a vertical force range ±f, F - f (and symmetrically the smallest)."""
    robot = library.load("IPAnema 2")
    p = np.array([0.0, 0.0, z])
    u = robot.base - p - robot.platform
    uz = u[:, 2] / np.linalg.norm(u, axis=1)
    t_min, t_max = robot.tension_limits[0]
    F = 4 * t_max * uz[0] + 4 * t_min * uz[4]
    g = 9.81
    for f in (0.0, 30.0):
        ws = WrenchSet(force=[[0, 0], [0, 0], [-f, f]])
        m_star = (F - f) / g
        hold = [
            wrench_feasible(robot, p, None, ws, mass=m_star * k)[0] for k in (1 - 1e-6, 1 + 1e-6)
        ]
        assert hold == [True, False]
    F_min = 4 * t_min * uz[0] + 4 * t_max * uz[4]  # < 0: the most the cables can pull down
    ws = WrenchSet(force=[[0, 0], [0, 0], [0, -F_min * (1 - 1e-6)]])  # an upward external force
    assert wrench_feasible(robot, p, None, ws)[0]
    ws = WrenchSet(force=[[0, 0], [0, 0], [0, -F_min * (1 + 1e-6)]])
    assert not wrench_feasible(robot, p, None, ws)[0]


# -- cross-sections --------------------------------------------------------------------------
def monte_carlo_area(robot, z, ws, bounds, n, seed=1, rotation=None, **kw):
    rng = np.random.default_rng(seed)
    x = rng.uniform(bounds[0], bounds[1], n)
    y = rng.uniform(bounds[2], bounds[3], n)
    hit = wrench_feasible(robot, np.column_stack([x, y, np.full(n, z)]), rotation, ws, **kw)
    frac = hit.mean()
    cell = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2])
    return frac * cell, np.sqrt(frac * (1 - frac) / n) * cell


@pytest.mark.parametrize(
    "name, z, angles, force, moment",
    [
        ("IPAnema 2", 3.0, (0, 0, 0), 50.0, 5.0),
        ("IPAnema 2", 3.0, (0, 0, 10), 50.0, 5.0),
        ("Example spatial cross_8_cables", 0.5, (0, 0, 0), 5.0, 0.2),
        ("Example spatial cross_8_cables", 0.5, (10, 10, 0), 5.0, 0.2),
        ("Example spatial basic_7_cables", 0.5, (0, 0, 0), 2.0, 0.1),
    ],
)
def test_cross_section_area_against_monte_carlo_and_inside_the_wcw(name, z, angles, force, moment):
    from cdpr_design import rpy

    robot = library.load(name)
    R = rpy(*angles)
    ws = box(force, moment)
    wcw = trace_slice(robot, z, R, exhaustive=True)
    sl = trace_wfw_slice(robot, z, R, ws, wcw=wcw, tol=1e-5, method="rows")
    assert sl.seed == "wcw" and 0 < sl.area < wcw.area
    assert sl.area_error < 1e-5 * sl.area
    xs, ys = sl.geometry.bounds[0::2], sl.geometry.bounds[1::2]
    pad = 0.02 * (xs[1] - xs[0])
    bounds = (xs[0] - pad, xs[1] + pad, ys[0] - pad, ys[1] + pad)
    mc, err = monte_carlo_area(robot, z, ws, bounds, 100_000, rotation=R)
    assert abs(sl.area - mc) < 4 * err, (sl.area, mc, err)
    from cdpr_design.workspace.records import geometry, record

    outside = sl.geometry.difference(geometry(record(0, wcw))).area
    assert outside < 1e-9 * sl.area
    # row ends are on the boundary: feasible just inside, infeasible just outside
    y = sorted(sl.rows)[len(sl.rows) // 2]
    iv = sl.rows[y]
    eps = 1e-7 * robot.length_scale
    pts = [
        [iv[0, 0] + eps, y, z],
        [iv[-1, 1] - eps, y, z],
        [iv[0, 0] - eps, y, z],
        [iv[-1, 1] + eps, y, z],
    ]
    assert wrench_feasible(robot, pts, R, ws).tolist() == [True, True, False, False]


def test_orientation_set_cross_section_is_the_and_of_its_orientations():
    """The set's WFW: feasible at every orientation; against Monte Carlo of the AND of the
    single-orientation point tests, and inside each orientation's own cross-section."""
    from cdpr_design.orientations import orientation_set

    robot = library.load("IPAnema 2")
    Rs = orientation_set("tilt:5")
    ws = box(50.0, 5.0)
    sl = trace_wfw_slice(robot, 3.0, Rs, ws, tol=1e-5)
    assert sl.seed == "wcw" and sl.area > 0
    own = [trace_wfw_slice(robot, 3.0, R, ws, tol=1e-5) for R in Rs[[0, 1, 3]]]
    for o in own:
        assert (
            sl.area < o.area
            and sl.dense_geometry().difference(o.dense_geometry()).area < 1e-6 * sl.area
        )
    x0, y0, x1, y1 = sl.geometry.bounds
    b = (x0 - 0.05, x1 + 0.05, y0 - 0.05, y1 + 0.05)
    rng = np.random.default_rng(4)
    n = 60_000
    p = np.column_stack([rng.uniform(b[0], b[1], n), rng.uniform(b[2], b[3], n), np.full(n, 3.0)])
    hit = np.all([wrench_feasible(robot, p, R, ws) for R in Rs], axis=0)
    frac, cell = hit.mean(), (b[1] - b[0]) * (b[3] - b[2])
    mc, err = frac * cell, np.sqrt(frac * (1 - frac) / n) * cell
    assert abs(sl.area - mc) < 4 * err, (sl.area, mc, err)


def test_zero_wrench_with_zero_minimum_tension_is_the_wcw():
    """t_min = 0 and no required wrench: Z contains a ball about 0 exactly inside the WCW,
    so the WFW is the WCW, whose exact area the cubic tracer gives."""
    for name, z in (("IPAnema 2", 3.0), ("Example spatial cross_8_cables", 0.5)):
        robot = library.load(name)
        wcw = trace_slice(robot, z, exhaustive=True)
        sl = trace_wfw_slice(robot, z, None, WrenchSet(), wcw=wcw, tension=(0.0, 300.0), tol=1e-7)
        assert abs(sl.area - wcw.area) < 1e-6 * wcw.area, (name, sl.area, wcw.area)


def test_huge_tension_limit_tends_to_the_wcw_and_boxes_shrink_it():
    robot = library.load("Example spatial cross_8_cables")  # t_min = 5 N
    z = 0.5
    wcw = trace_slice(robot, z, exhaustive=True)
    areas = [
        trace_wfw_slice(robot, z, None, WrenchSet(), wcw=wcw, tension=(5.0, t), tol=1e-7).area
        for t in (300.0, 3e4, 3e7)
    ]
    assert areas[0] < areas[1] < areas[2] <= wcw.area * (1 + 1e-7)
    assert wcw.area - areas[2] < 1e-5 * wcw.area
    # a growing box: the cross-sections shrink and nest
    slices = [
        trace_wfw_slice(robot, z, None, box(k * 5.0, k * 0.2), wcw=wcw, tol=1e-6)
        for k in (0.5, 1.0, 2.0)
    ]
    assert slices[0].area > slices[1].area > slices[2].area > 0
    for big, small in zip(slices[:-1], slices[1:]):
        assert small.geometry.difference(big.geometry).area < 1e-6 * small.area


def test_required_set_beyond_the_weight_is_seeded_from_the_bounds():
    """Only the weight: the WFW can leave the WCW (suspended robots hold a weight); the
    rows then span the bounds rectangle."""
    robot = library.load("IPAnema 2")
    sl = trace_wfw_slice(robot, 3.0, None, WrenchSet(), mass=20.0, tol=1e-5)
    assert sl.seed == "bounds" and sl.area > 0
    b = sl.bounds
    mc, err = monte_carlo_area(robot, 3.0, WrenchSet(), b, 100_000, mass=20.0)
    assert abs(sl.area - mc) < 4 * err


# -- files -----------------------------------------------------------------------------------
def test_wrench_set_file_errors_name_the_file_and_key(tmp_path):
    cases = {
        "force = [[-1, 1], [-1, 1]]": "key 'force'",
        "moment = [[1, -1], [0, 0], [0, 0]]": "key 'moment'",
        "mass = -3": "key 'mass'",
        "tension = [10, 5]": "key 'tension'",
        "torque = 1": "unknown key 'torque'",
        "force = [[0, 'a'], [0, 0], [0, 0]]": "key 'force'",
    }
    for text, fragment in cases.items():
        path = tmp_path / "set.toml"
        path.write_text(text)
        with pytest.raises(WrenchSetFileError) as exc:
            WrenchSet.from_toml(path)
        assert str(path) in str(exc.value) and fragment in str(exc.value)
    ws = WrenchSet.from_toml(EXAMPLE)
    assert ws.mass == 5.0 and ws.force[2].tolist() == [-100.0, 100.0]


def test_robot_mass_and_gravity_round_trip_and_errors(tmp_path):
    robot = library.load("IPAnema 2").replace(mass=12.5, gravity=9.8)
    path = tmp_path / "r.toml"
    robot.to_toml(path)
    again = Robot.from_toml(path)
    assert again.mass == 12.5 and again.gravity == 9.8 and again == robot
    text = path.read_text().replace("mass = 12.5", "mass = -1")
    path.write_text(text)
    with pytest.raises(RobotFileError, match="field 'mass'"):
        Robot.from_toml(path)
    # the robot's mass comes before the wrench set's
    ws = WrenchSet(mass=1.0)
    centre, _ = ws.cable_box(robot)
    assert centre[2] == pytest.approx(12.5 * 9.8)


# -- CLI -------------------------------------------------------------------------------------
def test_cli_check_slice_and_bad_files(capsys, tmp_path):
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--pose", 0, 0, 3, "--wrench-set", EXAMPLE, "--json"
    )
    data = json.loads(out)
    assert code == 0 and data["wrench_feasible"] is True and data["capacity_margin"] > 0
    poses = tmp_path / "p.csv"
    poses.write_text("x,y,z\n0,0,3\n3,2.5,3\n")
    code, out, _ = run(capsys, "check", "IPAnema-2", "--poses", poses, "--wrench-set", EXAMPLE)
    lines = out.strip().splitlines()
    assert lines[0] == "x,y,z,wrench_closure,margin,wrench_feasible,capacity_margin"
    assert lines[1].split(",")[5] == "true" and lines[2].split(",")[5] == "false"
    png = tmp_path / "s.png"
    code, out, _ = run(
        capsys,
        "slice",
        "Example spatial cross_8_cables",
        "--z",
        0.5,
        "--wrench-set",
        EXAMPLE,
        "--json",
        "--plot",
        png,
        "--wfw-tol",
        1e-4,
    )
    data = json.loads(out)
    assert (
        code == 0
        and 0 < data["wrench_feasible_area"] < data["area"]
        and png.read_bytes()[:4] == b"\x89PNG"
    )
    bad = tmp_path / "bad.toml"
    bad.write_text("moment = 3")
    out_png = tmp_path / "never.png"
    code, out, err = run(
        capsys, "slice", "IPAnema-2", "--z", 3, "--wrench-set", bad, "--plot", out_png
    )
    assert code == 2 and "Traceback" not in err and str(bad) in err and "key 'moment'" in err
    assert not out_png.exists()
    code, _, err = run(capsys, "volume", "IPAnema-2", "--wrench-set", tmp_path / "missing.toml")
    assert code == 2 and "missing.toml" in err


def test_cli_volume_json_against_monte_carlo(capsys):
    """`volume --wrench-set --json`: the WFW volume of IPAnema 2 between two heights, against
    Monte Carlo with its error bar."""
    code, out, _ = run(
        capsys,
        "volume",
        "IPAnema-2",
        "--tol",
        1e-3,
        "--z-range",
        2.9,
        3.1,
        "--wrench-set",
        EXAMPLE,
        "--json",
        "--margin-samples",
        0,
    )
    data = json.loads(out)
    assert code == 0 and 0 < data["wrench_feasible_volume"] < data["volume"]
    volume, error = data["wrench_feasible_volume"], data["wrench_feasible_volume_error"]
    assert error < 1e-3 * volume
    robot, ws = library.load("IPAnema 2"), WrenchSet.from_toml(EXAMPLE)
    rng = np.random.default_rng(5)
    n = 200_000
    lo, hi = np.array([-2.0, -2.0, 2.9]), np.array([2.0, 2.0, 3.1])
    p = lo + (hi - lo) * rng.random((n, 3))
    frac = wrench_feasible(robot, p, None, ws).mean()
    cell = np.prod(hi - lo)
    mc, err = frac * cell, np.sqrt(frac * (1 - frac) / n) * cell
    assert abs(volume - mc) < 4 * err + 2 * error, (volume, mc, err)


@pytest.mark.parametrize("z_range", [(2.0, 1.0), (0.0,), (0.0, float("inf")), 3.0])
def test_wfw_volume_rejects_a_bad_z_range(z_range):
    from cdpr_design.errors import InputError
    from cdpr_design.wfw import wfw_volume

    with pytest.raises(InputError, match="z_range"):
        wfw_volume(library.load("IPAnema 2"), z_range=z_range)


# -- bad input and degenerate cables ---------------------------------------------------------
BAD_WRENCH_SETS = {
    "tension = [10.0, 5.0]": "key 'tension'",
    "mass = -3.0": "key 'mass'",
    "force = [[1.0, -1.0], [0.0, 0.0], [0.0, 0.0]]": "key 'force'",
    "torque = [[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]": "unknown key 'torque'",
}


@pytest.mark.parametrize("text", BAD_WRENCH_SETS)
def test_cli_bad_wrench_set_exits_2_with_one_line_and_writes_nothing(capsys, tmp_path, text):
    """t_min > t_max, a negative mass, a box with lo > hi, a key that does not exist: one
    line naming the file and the key, exit 2, no plot and no pose file written."""
    bad = tmp_path / "set.toml"
    bad.write_text(text + "\n")
    png, out_csv = tmp_path / "never.png", tmp_path / "never.csv"
    poses = tmp_path / "poses.csv"
    poses.write_text("x,y,z\n0,0,3\n")
    for argv in (
        ("slice", "IPAnema-2", "--z", 3, "--plot", png),
        ("volume", "IPAnema-2", "--tol", 1e-2, "--json"),
        ("check", "IPAnema-2", "--poses", poses, "--out", out_csv),
    ):
        code, out, err = run(capsys, *argv, "--wrench-set", bad)
        assert_bad_input(code, out, err, str(bad), BAD_WRENCH_SETS[text])
        assert out == ""
    assert not png.exists() and not out_csv.exists()


@pytest.mark.parametrize("text", list(BAD_WRENCH_SETS)[:3])
def test_study_with_a_bad_wrench_set_exits_2_and_writes_nothing(capsys, tmp_path, text):
    """The same keys in a study's [limits.wrench_set]: exit 2 before any trial, naming the
    study file and the table, and no results folder."""
    study = tmp_path / "study.toml"
    source = (Path(__file__).parents[2] / "studies" / "interference_free_wfw.toml").read_text()
    head, _, _ = source.partition("[limits.wrench_set]")
    tail = source.partition("[optimiser]")[2]
    study.write_text(f"{head}[limits.wrench_set]\n{text}\n\n[optimiser]{tail}")
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "optimise", study, "--trials", 1, "--out", out_dir)
    assert_bad_input(code, out, err, str(study), "limits.wrench_set")
    assert not out_dir.exists()


def test_duplicated_cable_is_one_cable_with_doubled_limits():
    """Two identical cables pull as one cable whose tension range is [2 t_min, 2 t_max].  The
    robot refuses an exact duplicate; a copy moved by 1 nm (every 5-subset holding both is
    rank-deficient to rounding) traces the WFW cross-section of IPAnema 2 with cable 1's
    limits doubled, computed row-wise."""
    robot = library.load("IPAnema 2")
    limits = np.tile([10.0, 1500.0], (robot.m, 1))
    doubled = robot.replace(
        base=np.vstack([robot.base, robot.base[:1] + [1e-9, 0.0, 0.0]]),
        platform=np.vstack([robot.platform, robot.platform[:1] + [1e-9, 0.0, 0.0]]),
        cable_names=None,
        tension_limits=np.vstack([limits, limits[:1]]),
    )
    limits_one = limits.copy()
    limits_one[0] *= 2.0
    single = robot.replace(tension_limits=limits_one)
    ws = WrenchSet.from_toml(EXAMPLE)
    arcs = trace_wfw_slice(doubled, 3.0, None, ws)
    rows = trace_wfw_slice(single, 3.0, None, ws, method="rows", tol=1e-9)
    assert arcs.unclosed == 0 and arcs.area > 0
    with pytest.raises(RobotFileError, match="cable 9 is identical to cable 1"):
        doubled.replace(
            base=np.vstack([robot.base, robot.base[:1]]),
            platform=np.vstack([robot.platform, robot.platform[:1]]),
        )
    assert abs(arcs.area - rows.area) < 1e-7 * rows.area + rows.area_error, (
        arcs.area,
        rows.area,
    )


@pytest.mark.parametrize("z", [3.25, 1.2027])
def test_arcs_where_the_rows_miss_slivers_parallel_to_them(z):
    """IPAnema 2 at z = 3.25 and 1.2027 m: boundary stretches at nearly constant y, which
    the rows resolve only to their spacing (the areas differ by ~1e-6).  Where the two
    regions differ, the LP (no shared code with either) sides with the arcs: feasible in
    what only the arcs hold, not feasible in what only the rows hold.  At 1.2027 seeds
    next to a fast-moving kink used to trace the one loop three times (3x the area)."""
    from cdpr_design.testing.wfw_cases import lp_slack

    robot, ws = library.load("IPAnema 2"), WrenchSet.from_toml(EXAMPLE)
    arcs = trace_wfw_slice(robot, z, None, ws)
    rows = trace_wfw_slice(robot, z, None, ws, method="rows", tol=1e-9)
    assert len(arcs.loops) == 1 and arcs.unclosed == 0
    assert arcs.area == pytest.approx(rows.area, rel=1e-5)
    exact = arcs.dense_geometry(1e-9 * robot.length_scale)
    rng = np.random.default_rng(0)
    for region, feasible in ((exact.difference(rows.geometry), True),
                             (rows.geometry.difference(exact), False)):  # fmt: skip
        parts = sorted(getattr(region, "geoms", [region]), key=lambda g: -g.area)[:2]
        assert parts and parts[0].area > 1e-8
        for part in parts:
            points = _points_in(part, 6, rng)
            slack = lp_slack(robot, ws, z, np.eye(3), points)
            assert ((slack > 0) if feasible else (slack < 0)).all(), (feasible, slack)


def _points_in(polygon, n: int, rng) -> np.ndarray:
    """n random points (n, 2) inside a shapely polygon, by rejection from its bounds."""
    import shapely

    x0, y0, x1, y1 = polygon.bounds
    points = []
    while len(points) < n:
        p = rng.uniform([x0, y0], [x1, y1])
        if polygon.contains(shapely.Point(*p)):
            points.append(p)
    return np.array(points)


@pytest.mark.parametrize("z", [3.3253, 3.32536])
def test_facet_curves_crossing_twice_at_a_small_angle(z):
    """IPAnema 2 just below z = 3.3254, where two facet curves of the boundary cross at
    0.6 degrees and cross again a few centimetres on (the sliver between them vanishes at
    the type change).  A first step from the corner past the second crossing brackets
    both; the corner the piece starts at is not taken again, so the loop is traced (it was
    missed whole: area 0).  Checked against the row-wise path."""
    robot, ws = library.load("IPAnema 2"), WrenchSet.from_toml(EXAMPLE)
    arcs = trace_wfw_slice(robot, z, None, ws)
    rows = trace_wfw_slice(robot, z, None, ws, method="rows", tol=1e-9)
    assert rows.area > 1.4 and arcs.unclosed == 0
    assert arcs.area == pytest.approx(rows.area, rel=1e-8)


#: A 7-cable design of the cable-count study (sampled in its design space): base anchors
#: and platform attachments [m].
STUDY_7 = (
    [[4.0, 3.0, 2.683513620781393], [-4.0, 3.0, 3.4944689744933695],
     [-4.0, -3.0, 1.5753010890836938], [4.0, -3.0, 1.5470691392708522],
     [4.0, 3.0, 3.7572069477207366], [-4.0, 3.0, 2.0949246809335853],
     [-4.0, -3.0, 1.96761188458854]],
    [[-0.18244592938701798, -0.0952587093963706, 0.4634788020199437],
     [-0.18380485270134894, 0.05212487082167727, 0.3654610476891385],
     [0.3733497667327297, 0.04218203244051372, 0.46468534664738126],
     [0.24552560899346576, 0.06248893748155357, 0.331971326603913],
     [-0.2165443704273211, 0.10377965372242076, 0.6257698438041956],
     [0.657039479456706, -0.11869181097384138, 0.3424120072391991],
     [0.3481201250548265, 0.00654200762540538, 0.48218770394703314]],
)  # fmt: skip


@pytest.mark.parametrize("which", ["CAROCA tilted", "study design"])
def test_terms_through_one_point_that_cut_the_pieces_next_to_it(which):
    """Six terms through one point of the boundary, each case near the top or bottom of its
    z bound holding 51 kg.  CAROCA tilted by (5, -5, 5) degrees: one of them is negative
    along the last centimetre of the piece that reaches the point (a kink there), so it cut
    that piece first.  A 7-cable design of the cable-count study: one is negative just
    after the point along the piece the corner's two terms give, so another piece leaves
    it (read off a small circle).  The arcs took in the notches between, where the LP sided
    with the rows; now, where arcs and rows differ, it sides with the arcs."""
    from cdpr_design.rotation import rpy
    from cdpr_design.testing.wfw_cases import ROW_TOL, Case, second_opinion

    if which == "CAROCA tilted":
        robot, angles, z, tension = (
            library.load("CAROCA"),
            (5.0, -5.0, 5.0),
            3.0933379857960968,
            None,
        )
    else:
        robot = Robot(base=STUDY_7[0], platform=STUDY_7[1], name="study design")
        angles, z, tension = (0.0, 0.0, 0.0), 1.1106157444571338, (0.0, 1000.0)
    case = Case("test", robot, angles, z, "end", "weight", tension, 0.5 * 1000.0 / 9.81)
    R = rpy(*case.rpy)
    arcs = trace_wfw_slice(robot, case.z, R, case.wrench_set, **case.options())
    rows = trace_wfw_slice(
        robot, case.z, R, case.wrench_set, method="rows", tol=ROW_TOL, **case.options()
    )
    assert arcs.unclosed == 0
    assert arcs.area == pytest.approx(rows.area, rel=1e-5)
    assert second_opinion(case, arcs, rows) == "arcs"


def test_components_beside_traced_ones_where_the_cover_runs_out():
    """ExpoRight near the top of its z bound, holding a mass of 51 kg: two small components
    (about 5 and 1 cm across) lie a few centimetres from the two traced ones, between the
    centres of cells the cover's budget leaves undecided.  They are found by climbing from
    those cells near the traced boundary.  Each component holds points the LP finds
    feasible, and the area holds the row-wise one's (whose rows step over the smallest
    component)."""
    from cdpr_design.testing.wfw_cases import lp_slack

    robot, z = library.load("ExpoRight"), 5.858425239999999
    ws, options = WrenchSet(), {"tension": (0.0, 1000.0), "mass": 0.5 * 1000.0 / 9.81}
    arcs = trace_wfw_slice(robot, z, None, ws, **options)
    assert len(arcs.loops) == 4 and arcs.unclosed == 0 and not any(lp.hole for lp in arcs.loops)
    rng = np.random.default_rng(0)
    exact = arcs.dense_geometry(1e-9 * robot.length_scale)
    for part in getattr(exact, "geoms", [exact]):
        slack = lp_slack(robot, ws, z, np.eye(3), _points_in(part, 3, rng), **options)
        assert (slack > 0).all(), (part.bounds, slack)
    rows = trace_wfw_slice(robot, z, None, ws, method="rows", tol=1e-8, **options)
    smallest = min(lp.area for lp in arcs.loops)
    assert 1e-5 < smallest < 1e-4
    assert arcs.area == pytest.approx(rows.area + smallest, rel=1e-6)
