"""The command line: ``cdpr_design.cli.main([...])`` with captured stdout and stderr.

Bad input (a bad file, a bad value, a bad flag) exits with code 2 and one line on
stderr, without a traceback and without writing (or touching) the output file.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cdpr_design import library, load_robot, wrench_closure
from tests.common import SHARED, assert_bad_input
from tests.common import run_cli as run

FORMATS = SHARED / "robots" / "formats"
CASPR_XML = FORMATS / "IPAnema_2_cables.xml"
WIREX = FORMATS / "Segesta.wcrfx"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
ROBOT = "IPAnema 2"
FAST_ROBOT = "Example spatial cross_8_cables"  # cheapest volume: ~40 cross-sections at tol 1e-3


def need(path: Path):
    if not path.exists():
        pytest.skip(f"{path} not available")
    return path


# -- robots --------------------------------------------------------------------------------
def test_robots_lists_the_library(capsys):
    from cdpr_design.library import names

    code, out, err = run(capsys, "robots")
    assert code == 0
    for name in names():
        assert name in out
    code, out, _ = run(capsys, "robots", "--json")
    rows = json.loads(out)
    assert [r["name"] for r in rows] == names()
    ipa = next(r for r in rows if r["name"] == ROBOT)
    assert ipa["m"] == 8 and ipa["suspended"] is False and len(ipa["frame_size"]) == 3


# -- check ---------------------------------------------------------------------------------
def test_check_one_pose(capsys):
    code, out, _ = run(capsys, "check", ROBOT, "--pose", 0, 0, 2.5)
    assert code == 0 and "inside" in out and "outside" not in out
    code, out, _ = run(capsys, "check", ROBOT, "--pose", 0, 0, 2.5, "--rpy", 1, 2, 3, "--json")
    data = json.loads(out)
    R = library.load(ROBOT)
    from cdpr_design import rpy

    expected = bool(wrench_closure(R, [0, 0, 2.5], rpy(1, 2, 3))[0])
    assert data["wrench_closure"] is expected is True
    assert data["rpy"] == [1.0, 2.0, 3.0] and data["pose"] == [0.0, 0.0, 2.5]
    assert data["margin"] > 0
    code, out, _ = run(capsys, "check", ROBOT, "--pose", 0, 0, 9.0, "--json")
    assert json.loads(out)["wrench_closure"] is False


def test_check_inside_pose_of_suspended_robot_does_not_claim_an_empty_workspace(capsys):
    """CoGiRo is marked suspended, yet has a thin WCW layer under its anchors (LP agrees)."""
    pose = (-6.86781132, -5.14427101, 4.813825235393823)
    assert wrench_closure(library.load("CoGiRo"), pose, method="lp")[0]
    code, out, _ = run(capsys, "check", "CoGiRo", "--pose", *pose)
    assert code == 0 and "inside" in out
    assert "workspace is empty" not in out, out


def write_csv(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_check_poses_file(capsys, tmp_path):
    poses = write_csv(
        tmp_path / "poses.csv",
        "x,y,z,roll,pitch,yaw,label\n0,0,2.5,0,0,0,a\n0,0,9,0,0,0,b\n1,1,3,5,0,0,c\n",
    )
    out_csv = tmp_path / "out.csv"
    code, out, err = run(capsys, "check", ROBOT, "--poses", poses, "--out", out_csv)
    assert code == 0 and "Traceback" not in err
    rows = list(csv.DictReader(out_csv.open()))
    assert [r["label"] for r in rows] == ["a", "b", "c"]
    assert [r["wrench_closure"] for r in rows] == ["true", "false", "true"]
    assert all(np.isfinite(float(r["margin"])) for r in rows)
    # without --out: the same CSV on stdout
    code, out, _ = run(capsys, "check", ROBOT, "--poses", poses)
    assert code == 0 and out == out_csv.read_text()


@pytest.mark.parametrize(
    "text, fragments",
    [
        ("x,y,roll\n0,0,0\n", ["'z'"]),  # missing column
        ("x,y,z\n0,0,2.5\n0,abc,2.5\n", ["line 3", "'y'", "'abc'"]),  # non-numeric value
        ("x,y,z\n0,0,2.5\n0,0,nan\n", ["line 3", "'z'"]),  # not finite
        ("x,y,z\n0,0,2.5\n0,0\n", ["line 3"]),  # ragged row
        ("", ["empty"]),
    ],
)
def test_check_bad_csv(capsys, tmp_path, text, fragments):
    poses = write_csv(tmp_path / "bad.csv", text)
    out_csv = tmp_path / "out.csv"
    code, out, err = run(capsys, "check", ROBOT, "--poses", poses, "--out", out_csv)
    assert_bad_input(code, out, err, "bad.csv", *fragments)
    assert not out_csv.exists()
    # an existing output file is left untouched
    out_csv.write_text("keep me\n")
    before = out_csv.stat().st_mtime_ns
    code, out, err = run(capsys, "check", ROBOT, "--poses", poses, "--out", out_csv)
    assert code == 2
    assert out_csv.read_text() == "keep me\n" and out_csv.stat().st_mtime_ns == before
    assert {p.name for p in tmp_path.iterdir()} == {"bad.csv", "out.csv"}  # no temporary file left


def test_check_missing_poses_file(capsys, tmp_path):
    code, out, err = run(capsys, "check", ROBOT, "--poses", tmp_path / "nope.csv")
    assert_bad_input(code, out, err, "nope.csv")


# -- slice ---------------------------------------------------------------------------------
SLICE_KEYS = {"area", "empty", "loops", "curves", "intersections", "touches_bounds", "seconds"}


def test_slice_json(capsys):
    code, out, err = run(capsys, "slice", ROBOT, "--z", 2.5, "--rpy", 0, 0, 3, "--json")
    assert code == 0
    data = json.loads(out)
    assert SLICE_KEYS <= set(data)
    assert data["empty"] is False and data["area"] > 0 and data["touches_bounds"] is False
    assert data["curves"] > 0 and data["intersections"] > 0 and data["seconds"] > 0
    assert data["loops"] and all({"hole", "points"} <= set(lp) for lp in data["loops"])
    # the loop's points are on the boundary: just inside them (towards the centroid) the
    # point test says inside, just outside it says outside
    from cdpr_design import rpy

    R = rpy(0, 0, 3)
    pts = np.array(data["loops"][0]["points"])
    c = pts.mean(axis=0)
    rob = library.load(ROBOT)
    near = lambda f: np.column_stack([c + f * (pts - c), np.full(len(pts), 2.5)])  # noqa: E731
    assert wrench_closure(rob, near(1 - 1e-4), R).mean() > 0.99
    assert not wrench_closure(rob, near(1 + 1e-4), R).any()
    # area against a shoelace of the loops
    shoelace = sum(
        (-1 if lp["hole"] else 1)
        * abs(0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))
        for lp in data["loops"]
        for p in [np.array(lp["points"])]
    )
    assert shoelace == pytest.approx(data["area"], rel=1e-4)


def test_slice_empty_plane(capsys):
    code, out, _ = run(capsys, "slice", ROBOT, "--z", 0.1, "--json")
    assert code == 0
    data = json.loads(out)
    assert data["empty"] is True and data["area"] == 0 and data["loops"] == []


def test_slice_plot(capsys, tmp_path):
    png = tmp_path / "slice.png"
    code, out, err = run(capsys, "slice", ROBOT, "--z", 2.5, "--plot", png)
    assert code == 0 and "Traceback" not in err
    assert png.read_bytes()[:8] == PNG_MAGIC


def test_slice_text(capsys):
    code, out, _ = run(capsys, "slice", ROBOT, "--z", 2.5)
    assert code == 0 and "area" in out


# -- volume --------------------------------------------------------------------------------
def test_volume_json(capsys):
    code, out, err = run(capsys, "volume", FAST_ROBOT, "--tol", 1e-3, "--json")
    assert code == 0
    data = json.loads(out)
    assert {"volume", "z_range", "slices", "components", "seconds"} <= set(data)
    # against Monte Carlo (1e5 samples in the hull box of A_i - b_i)
    rob = library.load(FAST_ROBOT)
    a = rob.base - rob.platform
    lo, hi = a.min(axis=0), a.max(axis=0)
    p = np.random.default_rng(0).uniform(lo, hi, (100_000, 3))
    frac = wrench_closure(rob, p).mean()
    box = np.prod(hi - lo)
    assert (
        abs(data["volume"] - frac * box)
        <= 4 * box * np.sqrt(frac * (1 - frac) / len(p)) + 1e-3 * data["volume"]
    )
    assert len(data["z_range"]) == 2 and data["z_range"][0] < data["z_range"][1]
    assert data["components"] == 1 and data["seconds"] > 0
    assert data["slices"] > 0, (
        "summary 'slices' counts orientation_id -1 records only: 0 for one orientation"
    )


def test_volume_orientations_file_and_task_box(capsys, tmp_path):
    toml = tmp_path / "o.toml"
    toml.write_text("rpy = [[0, 0, 0], [0, 0, 2]]\n")
    code, out, err = run(
        capsys,
        "volume",
        FAST_ROBOT,
        "--tol",
        1e-3,
        "--json",
        "--orientations",
        toml,
        "--task-box",
        0.4,
        0.6,
        0.4,
        0.6,
        0.4,
        0.6,
        "--margin-samples",
        0,
        "--orientation-volumes",
    )
    assert code == 0, err
    data = json.loads(out)
    vols = data["orientation_volumes"]
    assert len(vols) == 2 and all(v > 0 for v in vols)
    assert data["volume"] <= min(vols) * (1 + 1e-3)
    assert data["task_box_fits"] is True and data["task_box_scale"] > 1
    # without the flag only the set is traced: the same volume, no per-orientation figures
    code, out, err = run(
        capsys,
        "volume",
        FAST_ROBOT,
        "--tol",
        1e-3,
        "--json",
        "--orientations",
        toml,
        "--margin-samples",
        0,
    )
    assert code == 0, err
    alone = json.loads(out)
    assert alone["orientation_volumes"] == [None, None] and alone["orientation_z_ranges"] == [
        None,
        None,
    ]
    assert alone["volume"] == pytest.approx(data["volume"], rel=2e-3)


def test_volume_slices_out_and_plot(capsys, tmp_path):
    import pandas as pd

    from cdpr_design import Workspace

    pq = tmp_path / "s.parquet"
    png = tmp_path / "v.png"
    code, out, err = run(
        capsys,
        "volume",
        FAST_ROBOT,
        "--tol",
        1e-3,
        "--slices-out",
        pq,
        "--plot",
        png,
        "--margin-samples",
        0,
    )
    assert code == 0, err
    assert "volume" in out
    assert png.read_bytes()[:8] == PNG_MAGIC
    frame = pd.read_parquet(pq)
    assert list(frame.columns) == [
        "orientation_id",
        "z",
        "loop_id",
        "hole",
        "point_index",
        "x",
        "y",
        "combination",
    ]
    ws = Workspace.from_parquet(pq)
    assert ws.volume > 0 and f"{ws.volume:.8g}" in out


@pytest.mark.parametrize(
    "argv, fragments",
    [
        (["volume", ROBOT, "--tol", "0"], ["--tol"]),
        (["volume", ROBOT, "--tol", "1.5"], ["--tol"]),
        (["volume", ROBOT, "--workers", "0"], ["workers"]),
        (["volume", ROBOT, "--slices-out", "x.csv"], ["--slices-out"]),
        (["volume", ROBOT, "--plot", "x.txt"], ["--plot"]),
        (["volume", ROBOT, "--rpy", "0", "0", "0", "--orientations", "o.toml"], ["--rpy"]),
        (["volume", ROBOT, "--task-box", "1", "0", "0", "1", "0", "1"], ["task_box"]),
        (["volume", ROBOT, "--orientations", "missing.toml"], ["missing.toml"]),
        (["slice", ROBOT, "--z", "nan"], ["--z"]),
        (["slice", ROBOT, "--z", "1", "--bounds", "1", "0", "0", "1"], ["--bounds"]),
        (["slice", ROBOT, "--z", "1", "--plot", "x.txt"], ["--plot"]),
        (["check", ROBOT], ["--pose"]),
        (["check", ROBOT, "--pose", "0", "0", "inf"], ["--pose"]),
        (["check", "No Such Robot", "--pose", "0", "0", "1"], ["No Such Robot"]),
        (["check", "missing.toml", "--pose", "0", "0", "1"], ["missing.toml"]),
    ],
)
def test_bad_values_exit_2(capsys, tmp_path, monkeypatch, argv, fragments):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *argv)
    assert_bad_input(code, out, err, *fragments)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "argv",
    [
        [],
        ["frobnicate"],
        ["volume"],
        ["volume", ROBOT, "--tol", "abc"],
        ["slice", ROBOT],
        ["check", ROBOT, "--pose", "0", "0"],
        ["robots", "--bogus"],
    ],
)
def test_bad_flags_exit_2(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert "Traceback" not in err and "usage" in err


# -- robot files ---------------------------------------------------------------------------
def test_robot_as_toml_path(capsys, tmp_path):
    path = tmp_path / "ipa.toml"
    library.load(ROBOT).to_toml(path)
    code, out, _ = run(capsys, "check", path, "--pose", 0, 0, 2.5, "--json")
    assert code == 0 and json.loads(out)["wrench_closure"] is True
    code, out, _ = run(capsys, "slice", path, "--z", 2.5, "--json")
    code2, out2, _ = run(capsys, "slice", ROBOT, "--z", 2.5, "--json")
    assert json.loads(out)["area"] == pytest.approx(json.loads(out2)["area"], rel=1e-12)


@pytest.mark.parametrize("path", [CASPR_XML, WIREX], ids=["caspr-xml", "wirex"])
def test_robot_as_peer_file(capsys, path):
    need(path)
    rob = load_robot(path)
    centre = rob.frame_box.mean(axis=0)
    code, out, err = run(capsys, "check", path, "--pose", *centre, "--json")
    assert code == 0, err
    assert json.loads(out)["wrench_closure"] is bool(wrench_closure(rob, centre)[0])
    code, out, err = run(capsys, "slice", path, "--z", centre[2], "--json")
    assert code == 0, err
    data = json.loads(out)
    assert SLICE_KEYS <= set(data)


def test_bad_robot_file_exit_2(capsys, tmp_path):
    path = tmp_path / "bad.toml"
    library.load(ROBOT).to_toml(path)
    text = path.read_text()
    path.write_text("colour = 'red'\n" + text)
    code, out, err = run(capsys, "check", path, "--pose", 0, 0, 2.5)
    assert_bad_input(code, out, err, "bad.toml", "colour")
    code, out, err = run(capsys, "volume", path, "--tol", 1e-3)
    assert_bad_input(code, out, err, "bad.toml", "colour")
    path.write_text(text.replace("[[cable]]", "[[cable]]\nlength = 3", 1))
    code, out, err = run(capsys, "slice", path, "--z", 2.5)
    assert_bad_input(code, out, err, "bad.toml", "length")


# -- import weight -------------------------------------------------------------------------
def test_import_is_light():
    code = (
        "import sys, cdpr_design; "
        "print(','.join(m for m in ('cvxpy', 'optuna', 'casadi', 'matplotlib') if m in "
        "sys.modules))"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert res.stdout.strip() == ""


_HEAVY = ("cvxpy", "casadi", "matplotlib", "pandas", "optuna", "numba", "shapely", "scipy")


def _loaded_after(code: str) -> set[str]:
    """The heavy modules a fresh interpreter has loaded after running ``code``."""
    script = f"import sys\n{code}\nprint(','.join(m for m in {_HEAVY!r} if m in sys.modules))"
    res = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True
    )
    return set(filter(None, res.stdout.strip().split(",")))


def test_the_parser_loads_no_command_dependency():
    """``cdpr-design --help`` builds every command's parser: none of the heavy modules."""
    assert _loaded_after("from cdpr_design.cli import build_parser; build_parser()") == set()


def test_a_volume_loads_only_what_it_uses():
    """A volume loads neither the LP modelling, the gradient, the plots nor the study
    machinery; nor numba when the kernels are compiled ahead."""
    from cdpr_design.section import kernels

    code = (
        "import contextlib, io\nfrom cdpr_design.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    assert main(['volume', 'IPAnema-2', '--tol', '1e-2', '--json']) == 0"
    )
    loaded = _loaded_after(code)
    assert not loaded & {"cvxpy", "casadi", "matplotlib", "pandas", "optuna"}
    assert ("numba" in loaded) == (not kernels.AHEAD)


def test_the_limits_and_the_wrench_set_load_no_wfw_kernel():
    """``cdpr_design.limits`` and the WFW package's light modules load none of the WFW's
    numba kernels (the package's names load on first use); nor numba at all when the
    tracer's kernels are compiled ahead, which ``cdpr_design.limits`` imports."""
    from cdpr_design.section import kernels

    report = (
        "import json\nprint(json.dumps([sorted(m for m in sys.modules "
        "if m.startswith('cdpr_design.wfw.')), 'numba' in sys.modules]))"
    )
    for code, numba in (
        ("import cdpr_design.limits", not kernels.AHEAD),
        ("import cdpr_design.wfw.wrench_set, cdpr_design.wfw.types", False),
        ("from cdpr_design.wfw import WrenchSet, WfwSlice", False),
    ):
        res = subprocess.run(
            [sys.executable, "-c", f"import sys\n{code}\n{report}"],
            capture_output=True,
            text=True,
            check=True,
        )
        modules, loaded = json.loads(res.stdout)
        assert set(modules) <= {"cdpr_design.wfw.wrench_set", "cdpr_design.wfw.types"}, code
        assert loaded == numba, code
