"""The limits on the command line and over z: ``slice/volume --interference``, ``check
--interference``, bad input; volumes against Monte Carlo with its error bar."""

from __future__ import annotations

import csv
import io
import json
from itertools import combinations

import numpy as np
import pytest

from cdpr_design import library, rpy, wrench_closure
from cdpr_design.limits import length_ok
from cdpr_design.limits.volume import limited_volumes
from cdpr_design.testing.reference import cable_gap
from tests.common import FAST as CROSS
from tests.common import assert_bad_input
from tests.common import run_cli as run

IP2 = library.load("IPAnema 2")


def test_slice_interference_json_contract(capsys):
    code, out, err = run(
        capsys, "slice", CROSS, "--z", 0.8, "--rpy", 10, 10, 0, "--interference", "--json"
    )
    assert code == 0, err
    d = json.loads(out)
    assert sorted(tuple(s["cables"]) for s in d["interference"]) == [(2, 8), (4, 6)]
    R = rpy(10, 10, 0)
    robot = library.load(CROSS)
    for s in d["interference"]:
        pts = np.array(s["points"])
        assert pts.shape == (2, 2) and "kind" not in s
        i, j = s["cables"][0] - 1, s["cables"][1] - 1
        p = np.column_stack([np.vstack([pts, pts.mean(axis=0)]), np.full(3, 0.8)])
        assert cable_gap(robot, R, i, j, p).max() < 1e-9
    assert 0 < d["area"] - d["interference_free_area"] < 1e-3
    assert d["interference_regions"] == 3 and d["interference_region"] == "home"
    assert d["length_limited_area"] is None  # the library robot has no lengths
    assert d["collision_free_area"] < d["area"]
    # without a crossing inside, the interference-free area is the area
    code, out, err = run(capsys, "slice", "IPAnema 2", "--z", 3, "--interference", "--json")
    d = json.loads(out)
    assert d["interference"] == [] and d["interference_free_area"] == pytest.approx(
        d["area"], rel=1e-12
    )


def test_slice_with_radius_and_lengths_from_the_robot_file(capsys, tmp_path):
    data = library.load(CROSS).to_dict()
    for c in data["cable"]:
        c["length"] = [0.3, 1.2]
    path = tmp_path / "cross.toml"
    import tomli_w

    path.write_text(tomli_w.dumps(data))
    code, out, err = run(
        capsys,
        "slice",
        path,
        "--z",
        0.8,
        "--rpy",
        10,
        10,
        0,
        "--interference",
        "--cable-radius",
        2e-3,
        "--json",
        "--plot",
        tmp_path / "f.png",
    )
    assert code == 0, err
    d = json.loads(out)
    assert 0 < d["length_limited_area"] < d["area"]
    assert d["limited_area"] <= min(d["length_limited_area"], d["interference_free_area"]) + 1e-12
    assert {tuple(s["cables"]) for s in d["interference_strips"]} >= {(2, 8), (4, 6)}
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_check_interference_column_against_brute_force(capsys, tmp_path):
    rng = np.random.default_rng(11)
    robot = library.load(CROSS)
    poses = np.column_stack([rng.uniform(0.2, 0.8, (40, 3)), np.tile([10.0, 10.0, 0.0], (40, 1))])
    path = tmp_path / "poses.csv"
    path.write_text(
        "x,y,z,roll,pitch,yaw\n"
        + "\n".join(",".join(repr(float(v)) for v in row) for row in poses)
    )
    radius = 2e-3
    code, out, err = run(
        capsys, "check", CROSS, "--poses", path, "--interference", "--cable-radius", radius
    )
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    R = rpy(10, 10, 0)
    pairs = list(combinations(range(robot.m), 2))
    seen = 0
    for row, pose in zip(rows, poses):
        want = [
            f"{i + 1}-{j + 1}"
            for i, j in pairs
            if cable_gap(robot, R, i, j, pose[None, :3])[0] <= 2 * radius
        ]
        got = [s for s in row["interference"].split(";") if s]
        assert got == want
        seen += bool(want)
    assert seen  # cables 3 and 5 run within 4 mm of each other
    code, out, err = run(
        capsys,
        "check",
        CROSS,
        "--pose",
        0.5,
        0.5,
        0.5,
        "--rpy",
        10,
        10,
        0,
        "--interference",
        "--cable-radius",
        radius,
        "--json",
    )
    assert json.loads(out)["interference"] == [[3, 5]]


def test_bad_limits_input_exit_2_without_output(capsys, tmp_path):
    png = tmp_path / "out.png"
    assert_bad_input(
        *run(
            capsys,
            "slice",
            CROSS,
            "--z",
            0.5,
            "--interference",
            "--cable-radius",
            -0.001,
            "--plot",
            png,
        ),
        "--cable-radius",
        ">= 0",
    )
    assert not png.exists()
    assert_bad_input(
        *run(capsys, "volume", CROSS, "--interference", "--cable-radius", "nan"),
        "--cable-radius",
        "finite",
    )
    assert_bad_input(
        *run(capsys, "slice", CROSS, "--z", 0.5, "--interference", "--lengths", 2, 1),
        "--lengths",
        "LMIN <= LMAX",
    )
    assert_bad_input(
        *run(capsys, "slice", CROSS, "--z", 0.5, "--cable-radius", 0.01), "go with --interference"
    )
    assert_bad_input(
        *run(
            capsys, "check", CROSS, "--pose", 0.5, 0.5, 0.5, "--interference", "--cable-radius", -1
        ),
        "--cable-radius",
    )
    assert_bad_input(
        *run(capsys, "check", CROSS, "--pose", 0.5, 0.5, 0.5, "--cable-radius", 0.01),
        "go with --interference",
    )
    data = library.load(CROSS).to_dict()
    for c in data["cable"]:
        c["length"] = [0.3, 1.2]
    data["cable"][2]["length"] = [1.5, 1.2]
    import tomli_w

    bad = tmp_path / "bad.toml"
    bad.write_text(tomli_w.dumps(data))
    assert_bad_input(
        *run(capsys, "slice", bad, "--z", 0.5, "--interference"),
        str(bad),
        "cable 3",
        "'length'",
        "L_min <= L_max",
    )
    del data["cable"][2]["length"]
    bad.write_text(tomli_w.dumps(data))
    assert_bad_input(
        *run(capsys, "slice", bad, "--z", 0.5),
        str(bad),
        "'length'",
        "every cable or for none",
        "7 of 8",
    )


def test_volumes_against_monte_carlo(capsys):
    """IPAnema 2 at identity with lengths [1.5, 6.5] m: the length-limited volume against
    Monte Carlo of the null-space test and the lengths (4 sigma plus the estimates);
    the interference-free volume is the WCW volume (its cables cross only outside it)."""
    lengths = [1.5, 6.5]
    v = limited_volumes(IP2, tol=1e-2, lengths=lengths)
    assert v.volumes["interference_free"] == v.wcw
    rng = np.random.default_rng(12)
    n = 400_000
    lo, hi = np.array([-3.5, -3.0, v.z_range[0]]), np.array([3.5, 3.0, v.z_range[1]])
    p = rng.uniform(lo, hi, (n, 3))
    ok = wrench_closure(IP2, p) & np.all(length_ok(IP2, p, lengths=lengths), axis=1)
    box = float(np.prod(hi - lo))
    frac = ok.mean()
    sigma = box * np.sqrt(frac * (1 - frac) / n)
    assert abs(v.volumes["length_limited"] - frac * box) < 4 * sigma + v.errors["length_limited"]
    assert v.volumes["limited"] == pytest.approx(v.volumes["length_limited"], rel=1e-12)
    code, out, err = run(
        capsys,
        "volume",
        "IPAnema 2",
        "--tol",
        1e-2,
        "--interference",
        "--lengths",
        *lengths,
        "--json",
    )
    d = json.loads(out)
    assert code == 0 and d["interference_free_volume"] == d["volume"]
    assert d["length_limited_volume"] == v.volumes["length_limited"]  # the same computation
    assert_bad_input(
        *run(capsys, "volume", "IPAnema 2", "--interference", "--orientations", "x.toml"),
        "one orientation",
    )
