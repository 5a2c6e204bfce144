"""Real files from the command line: cable sets, conventions, time limits, reasons, notes.

``--cable-set`` (and ``FILE.xml#SET``), ``robots FILE``, ``--euler``, ``slice``'s one
default path (``--exhaustive`` for every curve), ``--time-limit`` (exit 3, what was done,
no output file), the reasons given with degenerate answers and the notes on what an
import simplified.  Bad input exits 2 with one line naming the flag or the file.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from cdpr_design import library
from cdpr_design.cli import main
from cdpr_design.io import load_robot, open_robot, read_caspr_xml
from cdpr_design.robot import suspended_layout
from cdpr_design.rotation import euler, matrix_to_euler
from tests.common import DATA, REPO

PEERS = DATA / "peers"
CASPR = PEERS / "caspr"
WIREX = PEERS / "wirex" / "config" / "robots"
XL = CASPR / "indev_models" / "CUHK" / "PoCaBot_family" / "XL_Laser" / "XL_Laser_cables.xml"
CAROCA = CASPR / "models" / "SCDM" / "spatial_manipulators" / "CAROCA" / "CAROCA_cables.xml"
IPANEMA2 = (
    CASPR / "models" / "SCDM" / "spatial_manipulators" / "IPAnema_2" / "IPAnema_2_cables.xml"
)
X52 = CASPR / "models" / "HCDM" / "SpiderBot_X52" / "SpiderBot_X52_cables.xml"
SCDM = CASPR / "test_models" / "SCDM" / "test_SCDM_cables.xml"
FAST = "Example spatial cross_8_cables"


def run(capsys, *argv):
    """(exit code, stdout, stderr) of ``cdpr-design ARGV`` in-process."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code, out, err, *fragments):
    assert code == 2, (code, err)
    assert "Traceback" not in err and "Traceback" not in out
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    for f in fragments:
        assert f in lines[0], (f, lines[0])


def several_sets_without_default(tmp_path) -> Path:
    """A copy of XL_Laser's cables file without its default_cable_set."""
    path = tmp_path / "XL_Laser_cables.xml"
    path.write_text(
        XL.read_text(encoding="utf-8").replace(
            ' default_cable_set="box_endeffector_frame4by4by23_improvedjoint_middle"', ""
        ),
        encoding="utf-8",
    )
    return path


# -- cable sets ------------------------------------------------------------------------------
def test_cable_set_flag_and_hash_spec_read_the_same_set(capsys):
    code, out, _ = run(
        capsys, "check", XL, "--cable-set", "darwin_model", "--pose", 2, 2, 1.2, "--json"
    )
    a = json.loads(out)
    code2, out2, _ = run(capsys, "check", f"{XL}#darwin_model", "--pose", 2, 2, 1.2, "--json")
    assert code == code2 == 0 and json.loads(out2) == a
    assert a["robot"] == "XL Laser darwin_model"
    assert load_robot(f"{XL}#darwin_model").m == 12 == load_robot(XL, cable_set="darwin_model").m


def test_a_file_of_several_sets_without_default_lists_them_with_cable_counts(capsys, tmp_path):
    path = several_sets_without_default(tmp_path)
    for command in (
        ["check", path, "--pose", 0, 0, 1],
        ["slice", path, "--z", 1],
        ["volume", path],
    ):
        code, out, err = run(capsys, *command)
        assert_one_line_error(
            code,
            out,
            err,
            str(path),
            "--cable-set",
            "'darwin_model' (12 cables)",
            "'point_mass' (8 cables)",
        )
        assert "cable_set=" not in err


@pytest.mark.parametrize(
    "argv, fragments",
    [
        (
            ["check", XL, "--cable-set", "nope", "--pose", 0, 0, 1],
            ["'nope'", "'darwin_model' (12 cables)"],
        ),
        (["check", f"{XL}#nope", "--pose", 0, 0, 1], ["'nope'", "'expo_model' (8 cables)"]),
        (
            ["check", f"{XL}#expo_model", "--cable-set", "point_mass", "--pose", 0, 0, 1],
            ["'expo_model'", "'point_mass'"],
        ),
        (["check", XL, "--cable-set", "", "--pose", 0, 0, 1], ["--cable-set"]),
        (
            ["check", "IPAnema 2", "--cable-set", "original", "--pose", 0, 0, 1],
            ["IPAnema 2", "cable set"],
        ),
        (
            ["check", WIREX / "WDPSS.wcrfx", "--cable-set", "x", "--pose", 0, 0, 1],
            ["WDPSS.wcrfx", "no cable sets"],
        ),
        (["slice", XL, "--cable-set", "nope", "--z", 1], ["'nope'"]),
        (["volume", XL, "--cable-set", "nope"], ["'nope'"]),
        (["demo", XL, "--cable-set", "nope"], ["'nope'"]),
        (
            ["check", WIREX / "2DIPAnema2.wcrfx", "--pose", 0, 0, 1],
            ["2DIPAnema2.wcrfx", "4 cables"],
        ),
    ],
)
def test_bad_cable_sets_exit_2_with_one_line(capsys, tmp_path, monkeypatch, argv, fragments):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *argv)
    assert_one_line_error(code, out, err, *fragments)
    assert list(tmp_path.iterdir()) == []


def test_robots_file_lists_cable_sets_and_their_cable_counts(capsys):
    code, out, _ = run(capsys, "robots", XL)
    assert code == 0
    assert "5 cable set(s)" in out and "--cable-set" in out
    line = next(ln for ln in out.splitlines() if "darwin_model" in ln)
    assert " 12 " in line
    assert "default" in next(ln for ln in out.splitlines() if "box_endeffector" in ln)
    code, out, _ = run(capsys, "robots", XL, "--json")
    sets = {s["name"]: s for s in json.loads(out)["cable_sets"]}
    assert (
        sets["darwin_model"]["m"] == 12
        and sets["box_endeffector_frame4by4by23_improvedjoint_middle"]["default"]
    )
    code, out, _ = run(capsys, "robots", CAROCA, "--json")
    assert {s["name"]: s["pulleys"] for s in json.loads(out)["cable_sets"]}[
        "with_rotating_pulleys"
    ] == 8
    multi = CASPR / "models" / "HCDM" / "SpiderBot_UR3_Test" / "SpiderBot_UR3_Test_cables.xml"
    code, out, _ = run(capsys, "robots", multi, "--json")
    problems = {s["name"]: s["problem"] for s in json.loads(out)["cable_sets"]}
    assert problems["CUcablerobot"] is None and "fewer than 7" in problems["singleCableTest"]


def test_robots_file_lists_a_wirex_files_robots(capsys):
    code, out, _ = run(capsys, "robots", WIREX / "WDPSS.wcrfx", "--json")
    (robot,) = json.loads(out)["robots"]
    assert code == 0 and robot == {
        "name": "WDPSS (inner name IPAnema 2)",
        "inner_name": "IPAnema 2",
        "m": 8,
        "motion_pattern": "3R3T",
        "usable": True,
    }
    code, out, err = run(capsys, "robots", WIREX / "missing.wcrfx")
    assert_one_line_error(code, out, err, "missing.wcrfx")


# -- names, notes, classification -------------------------------------------------------------
@pytest.mark.parametrize(
    "stem, name",
    [
        ("COPacabana_Handling", "COPacabana_Handling (inner name IPAnema)"),
        ("COPacabana_Inspection", "COPacabana_Inspection (inner name IPAnema)"),
        ("IPAnema", "IPAnema"),
        ("WDPSS", "WDPSS (inner name IPAnema 2)"),
        ("IPAnema2", "IPAnema2"),
        ("Segesta", "SEGESTA"),
        ("CableMasterRobot", "Cable master robot"),
    ],
)
def test_wirex_robots_are_named_after_their_file_when_the_inner_name_is_another(stem, name):
    assert load_robot(WIREX / f"{stem}.wcrfx").name == name


def test_rotating_pulleys_are_stated_with_the_displacement_they_neglect(capsys):
    code, out, err = run(
        capsys,
        "check",
        CAROCA,
        "--cable-set",
        "with_rotating_pulleys",
        "--pose",
        0,
        0,
        3.1,
        "--json",
    )
    notes = [ln for ln in err.splitlines() if ln.startswith("note: ")]
    assert code == 0 and len(notes) == 1
    assert "rotating pulleys" in notes[0] and "fixed anchors" in notes[0] and "0.09 m" in notes[0]
    assert json.loads(out)["notes"] == [notes[0].removeprefix("note: ")]
    code, out, err = run(
        capsys, "check", CAROCA, "--pose", 0, 0, 3.1, "--json"
    )  # the set without pulleys
    assert (
        not [ln for ln in err.splitlines() if ln.startswith("note: ")]
        and json.loads(out)["notes"] == []
    )
    wirex = open_robot(WIREX / "IPAnema.wcrfx")
    assert len(wirex.notes) == 1 and "pulleys" in wirex.notes[0] and "0.2 m" in wirex.notes[0]


def test_an_arm_carried_by_the_platform_is_stated(capsys):
    code, out, err = run(capsys, "slice", X52, "--z", 1.0, "--json")
    assert code == 0
    notes = json.loads(out)["notes"]
    assert len(notes) == 1 and "only the cable platform" in notes[0] and "'X52 base'" in notes[0]
    assert f"note: {notes[0]}" in err.splitlines()


def test_notes_are_not_python_warnings(recwarn):
    open_robot(CAROCA, cable_set="with_rotating_pulleys")
    open_robot(X52)
    assert not recwarn.list


def test_the_suspended_rule_reproduces_the_library_and_classifies_imports():
    for name in library.names():
        robot = library.load(name)
        assert suspended_layout(robot.base, robot.platform) is robot.suspended, name
    for path, cable_set in [
        (CAROCA, None),
        (CAROCA, "with_rotating_pulleys"),
        (WIREX / "CoGiRo.wcrfx", None),
        (WIREX / "HRPCables.wcrfx", None),
        (WIREX / "ExpoLeft.wcrfx", None),
    ]:
        assert load_robot(path, cable_set=cable_set).suspended is True
    for path in (IPANEMA2, WIREX / "IPAnema2.wcrfx", WIREX / "Segesta.wcrfx"):
        assert load_robot(path).suspended is False
    np.testing.assert_array_equal(read_caspr_xml(CAROCA).base, library.load("CAROCA").base)


# -- reasons --------------------------------------------------------------------------------------
def test_rank_deficient_answers_say_why(capsys):
    code, out, _ = run(capsys, "check", f"{XL}#point_mass", "--pose", 2, 2, 1.2)
    assert code == 0 and "outside" in out
    why = next(ln for ln in out.splitlines() if ln.strip().startswith("why:"))
    assert "rank 3" in why and "one platform point" in why
    code, out, _ = run(capsys, "slice", SCDM, "--z", 1.0, "--json")
    data = json.loads(out)
    assert data["empty"] and "rank 3" in data["reason"] and "meet in one point" in data["reason"]
    # at another orientation the same cables are no longer concurrent
    code, out, _ = run(capsys, "check", SCDM, "--pose", 0, 0, 1, "--rpy", 20, 0, 0, "--json")
    assert json.loads(out)["reason"] is None or "rank 3" not in json.loads(out)["reason"]


def test_a_suspended_designs_layer_says_so(capsys):
    code, out, _ = run(capsys, "slice", CAROCA, "--z", 3.2, "--json")
    data = json.loads(out)
    assert code == 0 and data["suspended"] is True and "suspended design" in data["reason"]
    assert ("thin layer" in data["reason"]) is (not data["empty"])


# -- the convention flag --------------------------------------------------------------------------
@pytest.mark.parametrize("convention", ["xyz", "zyx", "wirex-py"])
def test_euler_flag_gives_the_rotation_of_its_convention(capsys, convention):
    angles = [12.0, -8.0, 25.0]
    rpy_deg = matrix_to_euler(euler(angles, convention), "rpy")
    code, out, _ = run(
        capsys,
        "check",
        "IPAnema 2",
        "--pose",
        0.5,
        0.2,
        2.5,
        "--rpy",
        *angles,
        "--euler",
        convention,
        "--json",
    )
    a = json.loads(out)
    code2, out2, _ = run(
        capsys, "check", "IPAnema 2", "--pose", 0.5, 0.2, 2.5, "--rpy", *rpy_deg, "--json"
    )
    b = json.loads(out2)
    assert code == code2 == 0
    assert a["euler"] == convention and a["angles"] == angles
    np.testing.assert_allclose(a["rpy"], rpy_deg, atol=1e-9)
    assert a["wrench_closure"] == b["wrench_closure"] and a["margin"] == pytest.approx(
        b["margin"], abs=1e-7
    )
    code, out, _ = run(
        capsys, "slice", FAST, "--z", 0.5, "--rpy", *angles, "--euler", convention, "--json"
    )
    code2, out2, _ = run(capsys, "slice", FAST, "--z", 0.5, "--rpy", *rpy_deg, "--json")
    assert json.loads(out)["area"] == pytest.approx(json.loads(out2)["area"], rel=1e-9)
    code, out, _ = run(capsys, "slice", FAST, "--z", 0.5, "--rpy", *angles, "--euler", convention)
    assert f"euler {convention} (12.0, -8.0, 25.0) deg [R = " in out.splitlines()[0]


def test_euler_flag_reads_the_angle_columns_of_a_poses_file(capsys, tmp_path):
    poses = tmp_path / "poses.csv"
    poses.write_text("x,y,z,roll,pitch,yaw\n0.5,0.2,2.5,12,-8,25\n", encoding="utf-8")
    code, out, err = run(capsys, "check", "IPAnema 2", "--poses", poses, "--euler", "xyz")
    margin = float(next(iter(__import__("csv").DictReader(out.splitlines())))["margin"])
    rpy_deg = matrix_to_euler(euler([12, -8, 25], "xyz"), "rpy")
    code2, out2, _ = run(
        capsys, "check", "IPAnema 2", "--pose", 0.5, 0.2, 2.5, "--rpy", *rpy_deg, "--json"
    )
    assert code == code2 == 0 and "--euler xyz" in err
    assert margin == pytest.approx(json.loads(out2)["margin"], abs=1e-7)


def test_an_orientation_file_names_its_convention(capsys, tmp_path):
    f = tmp_path / "o.toml"
    f.write_text('euler = "xyz"\nrpy = [[10, -10, 10]]\n', encoding="utf-8")
    code, out, err = run(
        capsys,
        "volume",
        FAST,
        "--orientations",
        f,
        "--tol",
        "1e-2",
        "--margin-samples",
        0,
        "--json",
    )
    rpy_deg = matrix_to_euler(euler([10, -10, 10], "xyz"), "rpy")
    code2, out2, _ = run(
        capsys, "volume", FAST, "--rpy", *rpy_deg, "--tol", "1e-2", "--margin-samples", 0, "--json"
    )
    assert code == code2 == 0, err
    assert json.loads(out)["volume"] == pytest.approx(json.loads(out2)["volume"], rel=1e-9)


@pytest.mark.parametrize(
    "argv, fragments",
    [
        (
            ["check", "IPAnema 2", "--pose", 0, 0, 2.5, "--rpy", 1, 2, 3, "--euler", "XYZ"],
            ["--euler", "'XYZ'", "lower case"],
        ),
        (["check", "IPAnema 2", "--pose", 0, 0, 2.5, "--euler", "xyz"], ["--euler", "--rpy"]),
        (
            ["slice", "IPAnema 2", "--z", 2.5, "--rpy", 1, 2, 3, "--euler", "caspr"],
            ["--euler", "rpy, xyz, zyx, wirex-py"],
        ),
        (
            ["volume", "IPAnema 2", "--euler", "xyz", "--orientations", "o.toml"],
            ["--euler", "euler = NAME"],
        ),
        (
            ["slice", "IPAnema 2", "--z", 2.5, "--exhaustive", "--prune"],
            ["--exhaustive", "--prune"],
        ),
        (["slice", "IPAnema 2", "--z", 2.5, "--time-limit", 0], ["--time-limit", "> 0"]),
        (["volume", "IPAnema 2", "--time-limit", -3], ["--time-limit"]),
        (["check", "IPAnema 2", "--pose", 0, 0, 2.5, "--time-limit", "nan"], ["--time-limit"]),
        (["demo", "IPAnema 2", "--time-limit", "inf"], ["--time-limit"]),
    ],
)
def test_bad_new_flags_exit_2_with_one_line(capsys, tmp_path, monkeypatch, argv, fragments):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *argv)
    assert_one_line_error(code, out, err, *fragments)
    assert list(tmp_path.iterdir()) == []


# -- one default path
# ------------------------------------------------------------------------------
def test_slice_traces_the_candidate_curves_by_default_and_every_curve_on_request(capsys):
    code, out, _ = run(capsys, "slice", "IPAnema 2", "--z", 2.5, "--rpy", 0, 0, 3, "--json")
    default = json.loads(out)
    code2, out2, _ = run(
        capsys, "slice", "IPAnema 2", "--z", 2.5, "--rpy", 0, 0, 3, "--exhaustive", "--json"
    )
    exhaustive = json.loads(out2)
    code3, out3, _ = run(
        capsys, "slice", "IPAnema 2", "--z", 2.5, "--rpy", 0, 0, 3, "--prune", "--json"
    )
    assert code == code2 == code3 == 0
    assert (
        default["candidates"] is True
        and exhaustive["candidates"] is False
        and json.loads(out3)["candidates"]
    )
    assert default["area"] == pytest.approx(exhaustive["area"], rel=1e-9)
    assert default["curves"] <= exhaustive["curves"]
    # a plane whose curves factor into few components is arranged with every curve by
    # default, and the output says so
    code, out, _ = run(capsys, "slice", "SeGeSTA (cdpyr)", "--z", 0.5, "--json")
    few = json.loads(out)
    assert code == 0 and few["candidates"] is False


# -- time limits ----------------------------------------------------------------------------------
def test_volume_past_its_time_limit_exits_3_with_the_heights_done_and_no_file(capsys, tmp_path):
    files = [tmp_path / n for n in ("s.parquet", "w.png", "w.stl")]
    tilt = tmp_path / "tilt.toml"
    tilt.write_text("tilt = 10\n", encoding="utf-8")
    code, out, err = run(
        capsys,
        "volume",
        "IPAnema 2",
        "--orientations",
        tilt,
        "--tol",
        "1e-7",
        "--time-limit",
        5,
        "--json",
        "--slices-out",
        files[0],
        "--plot",
        files[1],
        "--mesh",
        files[2],
    )
    assert code == 3, err  # 7 orientations at tol 1e-7 take minutes
    data = json.loads(out)
    assert (
        data["complete"] is False
        and data["volume"] is None
        and "time limit of 5 s" in data["reason"]
    )
    assert data["heights"] and all(len(h) == 2 and h[1] >= 0 for h in data["heights"])
    lo, hi = data["volume_bounds"]
    assert lo <= data["volume_estimate"] <= hi and data["volume_error"] >= 0
    assert not any(f.exists() for f in files) and sorted(tmp_path.iterdir()) == [tilt]
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cdpr-design: time limit of 5 s reached")
    assert f"{len(data['heights'])} heights traced" in lines[0]
    code, out, err = run(
        capsys, "volume", "IPAnema 2", "--orientations", tilt, "--tol", "1e-7", "--time-limit", 2
    )
    assert code == 3 and "incomplete" in out and len(err.strip().splitlines()) == 1


def test_past_the_time_limit_after_the_volume_the_volume_is_kept_and_no_file_written(
    capsys, tmp_path, monkeypatch
):
    """Stopped while the surface mesh is computed: the volume is what the command had."""
    import cdpr_design.workspace.mesh as mesh
    from cdpr_design.errors import TimeLimitReached

    def slow_mesh(*args, **kwargs):
        raise TimeLimitReached("time limit reached inside a computation")

    monkeypatch.setattr(mesh, "surface_mesh", slow_mesh)
    stl, pq = tmp_path / "w.stl", tmp_path / "s.parquet"
    code, out, err = run(
        capsys,
        "volume",
        FAST,
        "--tol",
        "1e-2",
        "--time-limit",
        60,
        "--mesh",
        stl,
        "--slices-out",
        pq,
        "--json",
    )
    data = json.loads(out)
    assert (
        code == 3
        and data["complete"] is False
        and data["volume"] > 0
        and "time limit of 60 s" in data["reason"]
    )
    assert not stl.exists() and not pq.exists()
    assert "the volume is done" in err and len(err.strip().splitlines()) == 1


def test_one_long_cross_section_is_stopped_by_the_alarm(capsys, tmp_path):
    """XL_Laser's darwin_model next to its posts (a concurrent pencil of curves)."""
    png = tmp_path / "s.png"
    t0 = time.monotonic()
    code, out, err = run(
        capsys,
        "slice",
        f"{XL}#darwin_model",
        "--z",
        0.2,
        "--time-limit",
        2,
        "--plot",
        png,
        "--json",
    )
    elapsed = time.monotonic() - t0
    if code == 0:  # the tracer got faster than the limit: nothing to stop
        return
    assert code == 3 and elapsed < 2 + 0.2 + 3  # the alarm: 10 % of the limit after it
    data = json.loads(out)
    assert data["complete"] is False and "time limit of 2 s reached" in data["reason"]
    assert not png.exists()
    assert len(err.strip().splitlines()) == 1


def test_check_poses_past_its_time_limit_writes_no_file(capsys, tmp_path):
    poses = tmp_path / "poses.csv"
    rng = np.random.default_rng(0)
    n = 40000  # reading them alone takes far longer than the limit, on any machine
    poses.write_text(
        "x,y,z\n"
        + "\n".join(
            f"{x:.3f},{y:.3f},{z:.3f}" for x, y, z in rng.uniform([-3, -2, 1], [3, 2, 4], (n, 3))
        )
        + "\n",
        encoding="utf-8",
    )
    out_csv = tmp_path / "out.csv"
    code, out, err = run(
        capsys, "check", "IPAnema 2", "--poses", poses, "--out", out_csv, "--time-limit", 0.01
    )
    assert code == 3 and not out_csv.exists() and not out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cdpr-design: time limit of 0.01 s reached")
    code, out, err = run(capsys, "check", "IPAnema 2", "--poses", poses, "--time-limit", 0.01)
    assert code == 3
    if "the rows above" in err:  # stopped between chunks: the first rows, complete
        rows = out.splitlines()
        assert rows[0] == "x,y,z,wrench_closure,margin" and 1 <= len(rows) - 1 < n
        assert f"the first {len(rows) - 1} of {n} poses" in err
    else:  # stopped by the alarm inside a chunk: nothing printed
        assert not out


def test_time_limit_from_a_real_process_exits_3_on_time():
    """The console command as a user runs it: the 12-cable volume stopped at its limit."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", PYTHONPATH=str(REPO))
    t0 = time.monotonic()
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "cdpr_design.cli",
            "volume",
            f"{XL}#darwin_model",
            "--tol",
            "1e-3",
            "--time-limit",
            "4",
            "--json",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    elapsed = time.monotonic() - t0
    if p.returncode == 0:  # finished within the limit
        assert json.loads(p.stdout)["complete"] is True
        return
    assert p.returncode == 3, p.stderr
    assert elapsed < 4 + 0.4 + 15  # the limit, the alarm's grace, the interpreter's start
    data = json.loads(p.stdout)
    assert (
        data["complete"] is False
        and isinstance(data["heights"], list)
        and "time limit of 4 s" in data["reason"]
    )
    assert p.stderr.strip().splitlines()[-1].startswith("cdpr-design: time limit of 4 s reached")


def test_com_referenced_attachments_move_to_the_joint_frame():
    """Myorob_shoulder gives its attachments from the centre of mass, 0.225 m below the joint."""
    import xml.etree.ElementTree as ET

    path = (
        CASPR
        / "models"
        / "SCDM"
        / "spherical_manipulators"
        / "myorob_shoulder"
        / "Myorob_shoulder_cables.xml"
    )
    raw = [
        [float(v) for v in att.findtext("location").split()]
        for att in ET.parse(path).getroot().iter("attachment")
        if att.findtext("link").strip() == "1"
    ]
    loaded = open_robot(path)
    np.testing.assert_allclose(loaded.robot.platform, np.array(raw) + [0.0, 0.0, -0.225])
    assert any("S_EULER_XYZ" in n and "6 DOF" in n for n in loaded.notes)


def test_screw_driven_pulleys_and_passive_springs_are_stated():
    screw = open_robot(
        CASPR / "models" / "HCDM" / "SpiderBot_UR3_Test" / "SpiderBot_UR3_Test_cables.xml"
    )
    (note,) = [n for n in screw.notes if "screw" in n]
    assert "constant_winch_point" in note and "0.05 m" in note and "per metre of cable" in note
    springs = open_robot(
        CASPR
        / "models"
        / "SCDM"
        / "planar_manipulators"
        / "Passive_springs_planar"
        / "Passive_springs_planar_cables.xml"
    )
    assert any(n.startswith("cables 5-8 are <cable_passive_linear_spring>") for n in springs.notes)
