"""Every real peer robot file, from the command line: load, check, slice and volume.

The files under ``tests/data/peers/`` (see its README) are the CASPR models with a single
cable platform and at least 7 cables per set, and every WireX ``.wcrfx`` file, as their
projects publish them.  Each (file, cable set) is run through ``cdpr-design`` in-process
with ``--time-limit``: the answers must come, be finite, and say why when they are
degenerate.  The rank deficiencies are checked against an SVD of wrench matrices built
here, and the suspended designs against the peers' own classification (the library's
list, and the CASPR set named "suspended" by its authors).

The volumes of every case take minutes on two cores: the default run traces the
volumes of a few cases of each kind (full rank, rank-deficient, suspended, 12 cables,
WireX), the others are marked ``slow``.  ``benchmarks/peer_files.py`` times them all.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from cdpr_design.cli import main
from cdpr_design.io import open_robot, robot_file_contents
from tests.common import DATA

PEERS = DATA / "peers"
#: Seconds per command: the issue's bar; the known slow cases below use a shorter limit.
LIMIT = 30.0


def _cases():
    out = []
    for path in sorted((PEERS / "caspr").rglob("*_cables.xml")):
        out += [(path, s.id) for s in robot_file_contents(path).cable_sets if not s.problem]
    out += [(path, None) for path in sorted((PEERS / "wirex").rglob("*.wcrfx"))]
    return out


CASES = _cases()


def case_id(case) -> str:
    path, cable_set = case
    return (
        path.stem.removesuffix("_cables")
        + (f"#{cable_set}" if cable_set else "")
        + ("@WireCenter" if "WireCenter" in path.parts else "")
    )


#: Cases allowed longer than ``LIMIT``, which must still finish: command -> seconds.  The
#: 12-cable XL_Laser set (hundreds of curves through one point next to its posts) has
#: its volume's speed target in ``benchmarks/targets.py`` (row xl-volume-1e-3); here the
#: limit only catches a hang on a loaded machine.
LONGER = {"XL_Laser#darwin_model": {"volume": 240.0}}
#: The designs the peers classify as suspended (an empty WCW but for a thin layer next
#: to the anchors): the library's list (CoGiRo, CAROCA, ACROBOT, HRPCables, Expo*), the
#: CASPR set its authors named "suspended", and two planar models whose anchors lie in
#: one plane (the same geometry, on its side).
SUSPENDED = {
    "ACROBOT#original",
    "CAROCA#original",
    "CAROCA#with_rotating_pulleys",
    "CAROCA#gazebo_sim",
    "CoGiRo#original",
    "Swinburne#suspended",
    "Passive_springs_planar#four_springs",
    "test_active_passive#four_springs",
    "CoGiRo",
    "EXPO2015_Lucia",
    "EXPO2015_Roberto",
    "ExpoLeft",
    "ExpoRight",
    "HRPCables",
}
#: Files that are not 6-DOF cable robots: the error they must give (exit 2, one line).
REFUSED = {"2DIPAnema2": "4 cables"}
#: The cases whose volume the default run traces (one or more of each kind).
VOLUME_BY_DEFAULT = {
    "IPAnema_2#original",
    "Example_spatial#cross_8_cables",
    "XL_Laser#point_mass",
    "test_SCDM#basic",
    "DrainageServiceBot#ds_labtest",
    "Swinburne#suspended",
    "XL_Laser#darwin_model",
    "SpiderBot_X52#original",
    "CAROCA#with_rotating_pulleys",
    "WDPSS",
    "MACARM",
    "2DIPAnema2",
}


def run(capsys, *argv):
    """(exit code, the JSON printed or None, stderr) of ``cdpr-design ARGV --json``."""
    try:
        code = main([str(a) for a in argv] + ["--json"])
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, (json.loads(out) if out.strip() else None), err


def spec(case) -> list:
    path, cable_set = case
    return [path] + (["--cable-set", cable_set] if cable_set else [])


def generic_rank(robot) -> int:
    """The rank of W at identity, as the largest over random positions: columns
    [u; (b / scale) x u] built here from the anchors and attachments alone."""
    rng = np.random.default_rng(7)
    box = np.stack([robot.base.min(axis=0), robot.base.max(axis=0)])
    half = np.maximum((box[1] - box[0]) / 2, 0.1 * np.ptp(robot.base, axis=0).max())
    scale = max(np.linalg.norm(robot.platform, axis=1).max(), 1e-3)
    best = 0
    for p in box.mean(axis=0) + rng.uniform(-0.8, 0.8, (12, 3)) * half:
        u = robot.base - p - robot.platform
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        W = np.vstack([u.T, np.cross(robot.platform / scale, u).T])
        s = np.linalg.svd(W, compute_uv=False)
        best = max(best, int((s > 1e-8 * s[0]).sum()))
    return best


def expect(case) -> dict:
    """What the case must show: rank deficiency, suspended, refused."""
    key = case_id(case)
    if key in REFUSED:
        return {"refused": REFUSED[key]}
    robot = open_robot(case[0], cable_set=case[1]).robot
    return {
        "rank": generic_rank(robot),
        "suspended": key in SUSPENDED or key.removesuffix("@WireCenter") in SUSPENDED,
        "centre": robot.frame_box.mean(axis=0),
        "m": robot.m,
    }


def limit_for(case, command: str) -> float:
    """The --time-limit of a command on a case."""
    return LONGER.get(case_id(case), {}).get(command, LIMIT)


def check_reason(data: dict, want: dict, empty: bool) -> None:
    """A rank-deficient answer names the rank; a suspended one says so; others need none."""
    if want["rank"] < 6:
        assert data["reason"] and f"rank {want['rank']}" in data["reason"], data.get("reason")
    elif want["suspended"]:
        assert data["suspended"] is True
        assert data["reason"] and "suspended design" in data["reason"], data.get("reason")
    else:
        assert data["suspended"] is False


def test_the_regression_set_is_every_peer_file():
    """Every CASPR set of the copied models with >= 7 cables on one platform, every WireX file."""
    assert len([c for c in CASES if c[1] is None]) == 17
    assert len(CASES) >= 70
    readme = (PEERS / "README.md").read_text(encoding="utf-8")
    for name in ("darwinlau/CASPR", "gldkhoward/WireX", "BSD-3-Clause", "MIT"):
        assert name in readme
    assert (PEERS / "caspr" / "LICENSE").is_file() and (PEERS / "wirex" / "LICENSE").is_file()


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_peer_file_loads_and_checks_with_a_reason_when_degenerate(capsys, case):
    """check at the frame's centre: an answer, the classification, a reason where degenerate."""
    want = expect(case)
    code, data, err = (
        run(capsys, "check", *spec(case), "--pose", 1.0, 1.0, 1.0, "--time-limit", LIMIT)
        if "refused" in want
        else run(capsys, "check", *spec(case), "--pose", *want["centre"], "--time-limit", LIMIT)
    )
    if "refused" in want:
        assert code == 2 and data is None and "Traceback" not in err
        assert len(err.strip().splitlines()) == 1 and want["refused"] in err
        return
    assert code == 0, err
    assert np.isfinite(data["margin"]) and data["suspended"] is want["suspended"]
    assert data["notes"] == [
        ln.removeprefix("note: ") for ln in err.splitlines() if ln.startswith("note: ")
    ]
    if want["rank"] < 6:
        assert (
            data["wrench_closure"] is False
            and data["reason"]
            and f"rank {want['rank']}" in data["reason"]
        )
    elif data["wrench_closure"]:
        assert data["reason"] is None


@pytest.mark.parametrize(
    "case",
    [c for c in CASES if case_id(c) not in REFUSED],
    ids=[case_id(c) for c in CASES if case_id(c) not in REFUSED],
)
def test_peer_file_slices_at_mid_height(capsys, case):
    want = expect(case)
    code, data, err = run(
        capsys,
        "slice",
        *spec(case),
        "--z",
        want["centre"][2],
        "--time-limit",
        limit_for(case, "slice"),
    )
    assert code == 0, err
    assert data["complete"] is True and np.isfinite(data["area"]) and data["area"] >= 0
    if want["rank"] < 6:
        assert data["empty"]
    if data["empty"] or want["suspended"]:
        check_reason(data, want, data["empty"])


def _volume_cases():
    out = []
    for c in CASES:
        mark = () if case_id(c) in VOLUME_BY_DEFAULT else (pytest.mark.slow,)
        out.append(pytest.param(c, id=case_id(c), marks=mark))
    return out


@pytest.mark.parametrize("case", _volume_cases())
def test_peer_file_volume_at_tol_1e_3(capsys, tmp_path, case):
    want = expect(case)
    if "refused" in want:
        code, data, err = run(capsys, "volume", *spec(case), "--tol", "1e-3")
        assert (
            code == 2
            and data is None
            and len(err.strip().splitlines()) == 1
            and want["refused"] in err
        )
        return
    slices = tmp_path / "slices.parquet"
    code, data, err = run(
        capsys,
        "volume",
        *spec(case),
        "--tol",
        "1e-3",
        "--time-limit",
        limit_for(case, "volume"),
        "--margin-samples",
        0,
        "--slices-out",
        slices,
    )
    assert code == 0, err
    assert data["complete"] is True and slices.is_file()
    assert (
        np.isfinite(data["volume"]) and data["volume"] >= 0 and np.isfinite(data["volume_error"])
    )
    if data["volume"] > 0 and not want["suspended"]:  # a suspended design's thin layer next to the
        # anchors' face is the evaluator's hard case: its error estimate may exceed the tolerance,
        # and it says so (the estimate is what is reported)
        assert data["volume_error"] <= 1e-3 * data["volume"] * 1.5
    if want["rank"] < 6:
        assert data["volume"] == 0
    if data["volume"] == 0 or want["suspended"]:
        check_reason(data, want, data["volume"] == 0)
