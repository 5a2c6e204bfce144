"""Orientation sets as design variables: the set's extent (tilt, scale) and centre (mount).

Independent references: the sets are rebuilt here with scipy's Rotation (not the
toolkit's rpy); the mounting rotation's meaning is checked by evaluating a robot whose
attachments are pre-rotated by it at the plain tilt set; a study's logged volumes are
recomputed with ``cdpr-design volume`` from the files ``cdpr-design best`` writes.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cdpr_design import Robot, evaluate_workspace, load_robot
from cdpr_design.design import StudyConfig, log
from cdpr_design.design.objective import evaluate_design
from cdpr_design.design.orientation_space import OrientationSpace
from tests.common import FAST, assert_bad_study, run_cli, tiny_study, write_study

Z_BAND = [0.45, 0.6]  # a slab of FAST's 1 m cube keeps the evaluations fast


def as_set(R) -> set:
    return {tuple(np.round(np.asarray(r).ravel(), 12)) for r in R}


def same_rotations(A, B, atol: float = 1e-9) -> bool:
    """Whether the stacks A and B hold the same rotations (any order) to ``atol``."""
    A, B = np.reshape(A, (-1, 9)), np.reshape(B, (-1, 9))
    return len(A) == len(B) and all(np.abs(B - a).max(axis=1).min() < atol for a in A)


def scipy_tilt_set(a: float, mount_rpy) -> list:
    M = Rotation.from_euler("xyz", mount_rpy, degrees=True)
    tilts = [Rotation.identity()] + [
        Rotation.from_rotvec(np.deg2rad(s * a) * e) for e in np.eye(3) for s in (1, -1)
    ]
    return [(T * M).as_matrix() for T in tilts]


@pytest.mark.parametrize(
    "tilt, mount", [(10.0, (0, 0, 0)), (7.5, (5, -3, 30)), (22.0, (0, 0, -45))]
)
def test_tilt_set_after_the_mounting_rotation(tilt, mount):
    space = OrientationSpace(
        {
            "tilt_range": [0, 30],
            "mount_roll": [-10, 10],
            "mount_pitch": [-10, 10],
            "mount_yaw": [-90, 90],
        }
    )
    assert space.names == ("tilt", "mount_roll", "mount_pitch", "mount_yaw")
    params = {"tilt": tilt, "mount_roll": mount[0], "mount_pitch": mount[1], "mount_yaw": mount[2]}
    R = space.rotations(params)
    assert R.shape == (7, 3, 3)
    assert as_set(R) == as_set(scipy_tilt_set(tilt, mount))


def test_zero_tilt_is_the_mounting_rotation_once():
    space = OrientationSpace({"tilt_range": [0, 20], "mount_yaw": 15})
    R = space.rotations({"tilt": 0.0})
    assert R.shape == (1, 3, 3)
    np.testing.assert_allclose(
        R[0], Rotation.from_euler("z", 15, degrees=True).as_matrix(), atol=1e-15
    )


def test_scale_multiplies_every_angle_of_a_fixed_set():
    space = OrientationSpace(
        {"grid": {"roll": [-10, 10, 3], "yaw": [0, 20, 2]}, "scale": [0.1, 2.0]}
    )
    assert space.names == ("orientation_scale",)
    R = space.rotations({"orientation_scale": 0.5})
    expected = [
        Rotation.from_euler("xyz", [r, 0, y], degrees=True).as_matrix()
        for r in (-5, 0, 5)
        for y in (0, 10)
    ]
    assert as_set(R) == as_set(expected)


def test_fixed_set_has_no_parameters():
    space = OrientationSpace({"tilt": 10})
    assert not space.variable and space.nominal() == {}
    assert as_set(space.rotations()) == as_set(scipy_tilt_set(10, (0, 0, 0)))


def test_the_mount_rotates_the_attachments():
    """The set {T_k M} of a robot is the set {T_k} of the robot with attachments M b_i."""
    config = StudyConfig.from_dict(
        tiny_study(
            orientations={"tilt_range": [0, 10], "mount_yaw": [-30, 30]},
            **{"evaluation.z_range": Z_BAND},
        )
    )
    design = config.designs[8]
    params, _ = design.project(load_robot(FAST))
    params.update(tilt=4.0, mount_yaw=6.0)
    found = evaluate_design(config, design, params)
    assert found.row["feasible"], found.row["reason"]
    robot = design.robot(params)
    M = Rotation.from_euler("z", 6, degrees=True).as_matrix()
    turned = Robot(base=robot.base, platform=robot.platform @ M.T, name="turned")
    ws = evaluate_workspace(turned, "tilt:4", tol=1e-2, z_range=Z_BAND, margin_samples=0)
    assert found.row["volume"] == pytest.approx(
        ws.volume, abs=2 * (ws.volume_error + found.row["volume_error"])
    )
    assert found.values == [found.row["volume"]]


@pytest.mark.parametrize(
    "change, fragment",
    [
        ({"orientations": {"tilt_range": [10, 5]}}, "'orientations.tilt_range'"),
        ({"orientations": {"tilt_range": [0, 100]}}, "'orientations.tilt_range'"),
        ({"orientations": {"tilt_range": [0, 10], "tilt": 5}}, "give one of them"),
        ({"orientations": {"mount_yaw": "left"}}, "'orientations.mount_yaw'"),
        ({"orientations": {"mount_yaw": [0, 400]}}, "'orientations.mount_yaw'"),
        ({"orientations": {"mount_yw": [0, 10]}}, "unknown key 'orientations.mount_yw'"),
        ({"orientations": {"scale": [0.5, 2]}}, "'orientations.scale'"),
        ({"orientations": {"tilt_range": [0, 10], "scale": [0.5, 2]}}, "'orientations.scale'"),
        ({"objective.maximise": ["tilt"]}, "needs a variable tilt"),
        ({"objective.maximise": ["roll"]}, "'objective.maximise'"),
        (
            {"orientations": {"tilt_range": [0, 10]}, "optimiser.baseline_tilts": [0, 12]},
            "'optimiser.baseline_tilts'",
        ),
        ({"optimiser.baseline_tilts": [0]}, "no orientations.tilt_range"),
        (
            {
                "orientations": {"tilt_range": [0, 10]},
                "objective.maximise": ["tilt"],
                "optimiser.pruner": "bound",
            },
            "single objective",
        ),
    ],
)
def test_bad_orientation_variables_name_the_key(tmp_path, capsys, change, fragment):
    assert_bad_study(tmp_path, capsys, tiny_study(**change), fragment)


@pytest.fixture(scope="module")
def front_study(tmp_path_factory):
    """A 2-objective study (volume, tilt) with the tilt and the mounting yaw as variables."""
    from cdpr_design.design.study import run_study

    tmp = tmp_path_factory.mktemp("front")
    data = tiny_study(
        orientations={"tilt_range": [0, 6], "mount_yaw": [-8, 8]},
        **{
            "objective.maximise": ["tilt"],
            "optimiser.sampler": "nsga2",
            "optimiser.trials": 4,
            "optimiser.baseline_tilts": [0, 3, 6],
            "log.slices": "set",
            "evaluation.z_range": Z_BAND,
        },
    )
    path = write_study(tmp, data)
    config = StudyConfig.from_toml(path)
    summary = run_study(config, tmp / "res")
    return config, tmp / "res", summary


def test_front_study_logs_volume_and_tilt(front_study):
    config, out, summary = front_study
    assert config.directions == ["maximize", "maximize"]
    rows = log.read_trials(out).sort_values("trial_id")
    assert len(rows) == 4 and (rows["state"] == "COMPLETE").all()
    base = rows[rows["baseline"].notna()]
    assert list(base["baseline"]) == [f"{FAST} (tilt {a}°)" for a in (0, 3, 6)]
    for row in rows.itertuples():
        params = json.loads(row.params_json)
        assert row.values[1] == params["tilt"]
        assert len(row.orientation_volumes) == (1 if params["tilt"] == 0 else 7)
    # the baseline at tilt 0 is the library robot at the identity (fitted to its own frame: itself)
    ws = evaluate_workspace(load_robot(FAST), None, tol=1e-2, z_range=Z_BAND, margin_samples=0)
    assert base["volume"].iloc[0] == pytest.approx(ws.volume, rel=1e-9)
    # a larger tilt set holds fewer positions for the same layout
    assert (
        base["volume"].is_monotonic_decreasing and base["volume"].iloc[-1] < base["volume"].iloc[0]
    )


def test_best_writes_the_trials_orientation_set(front_study, tmp_path, capsys):
    _, out, _ = front_study
    target = tmp_path / "pick.toml"
    code, stdout, err = run_cli(capsys, "best", out, "--out", target, "--json")
    assert code == 0, err
    best = json.loads(stdout)
    assert best["orientations_file"] == str(tmp_path / "pick_orientations.toml")
    row = log.read_trials(out).set_index("trial_id").loc[best["trial_id"]]
    params = json.loads(row["params_json"])
    code, stdout, err = run_cli(
        capsys,
        "volume",
        target,
        "--orientations",
        best["orientations_file"],
        "--tol",
        "0.01",
        "--json",
        "--margin-samples",
        "0",
        "--z-range",
        *map(str, Z_BAND),
    )
    assert code == 0, err
    result = json.loads(stdout)
    assert result["volume"] == pytest.approx(best["volume"], rel=1e-9)
    from cdpr_design.orientations import orientation_file

    expected = scipy_tilt_set(params["tilt"], (0, 0, params["mount_yaw"]))[
        : 1 if params["tilt"] == 0 else 7
    ]
    assert same_rotations(orientation_file(best["orientations_file"]), expected)


def test_report_shows_the_front(front_study, capsys):
    _, out, _ = front_study
    code, _, err = run_cli(capsys, "report", out)
    assert code == 0, err
    html = (out / "report.html").read_text()
    assert "<h2>Pareto front</h2>" in html
    assert "design variables: tilt in [0, 6]°, mount_yaw in [-8, 8]°" in html
