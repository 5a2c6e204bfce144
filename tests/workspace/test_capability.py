"""Orientation capability (the largest tilt with the task box inside) against the point test.

Independent references: the closure LP (Clarabel) at points on and in the task box
where it must fit, the null-space test on a denser grid where it must not, for every
orientation of the tilt set built here with scipy's Rotation.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cdpr_design import load_robot, wrench_closure
from cdpr_design.design import StudyConfig
from cdpr_design.design.objective import evaluate_design
from cdpr_design.errors import InputError, StudyFileError
from cdpr_design.workspace.capability import box_scale, tilt_capability
from tests.common import FAST, tiny_study

BOX = [0.4, 0.6, 0.4, 0.6, 0.45, 0.55]  # in the middle of FAST's 1 m cube


def box_points(box, n: int) -> np.ndarray:
    """A grid of n per side on the box's six faces, and its centre [m]."""
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    u = np.linspace(0, 1, n)
    a, b = (g.ravel() for g in np.meshgrid(u, u))
    pts = [lo + 0.5 * (hi - lo)]
    for axis in range(3):
        others = [k for k in range(3) if k != axis]
        for side in (0.0, 1.0):
            f = np.empty((len(a), 3))
            f[:, axis] = side
            f[:, others[0]], f[:, others[1]] = a, b
            pts.append(lo + f * (hi - lo))
    return np.vstack([pts[0][None], *pts[1:]])


def tilt_rotations(angle: float) -> list:
    return [np.eye(3)] + [
        Rotation.from_rotvec(np.deg2rad(s * angle) * e).as_matrix()
        for e in np.eye(3)
        for s in (1, -1)
    ]


def all_inside(robot, pts, angle, method: str = "lp") -> bool:
    return all(wrench_closure(robot, pts, R, method=method).all() for R in tilt_rotations(angle))


def test_capability_against_the_closure_lp():
    robot = load_robot(FAST)
    angle, tests = tilt_capability(robot, BOX, max_angle=30, step=0.5)
    assert 1 < angle < 30 and tests >= 7
    assert all_inside(robot, box_points(BOX, 5), angle)
    assert not all_inside(robot, box_points(BOX, 15), angle + 1.5, "nullspace")
    # proven on whole ranges: every tilt between 0 and the capability fits too
    for a in np.linspace(0, angle, 9)[1:-1]:
        assert all_inside(robot, box_points(BOX, 9), a, "hyperplane"), a


def test_a_larger_box_has_a_smaller_capability():
    robot = load_robot(FAST)
    small, _ = tilt_capability(robot, BOX, max_angle=30, step=1.0)
    large, _ = tilt_capability(robot, [0.3, 0.7, 0.3, 0.7, 0.4, 0.6], max_angle=30, step=1.0)
    assert large < small


def test_a_box_outside_the_workspace_has_no_capability():
    robot = load_robot(FAST)
    assert tilt_capability(robot, [0.0, 0.2, 0.0, 0.2, 0.45, 0.55], step=1.0) == (-1.0, 1)
    assert box_scale(robot, [0.0, 0.2, 0.0, 0.2, 0.45, 0.55], np.eye(3)) <= 1.0


def test_bad_capability_range():
    with pytest.raises(InputError, match="step"):
        tilt_capability(load_robot(FAST), BOX, max_angle=10, step=20)


def test_capability_is_the_second_objective():
    config = StudyConfig.from_dict(
        tiny_study(
            **{
                "objective.maximise": ["tilt_capability"],
                "constraints.task_box": BOX,
                "objective.capability_max": 16,
                "objective.capability_step": 2,
            }
        )
    )
    assert config.directions == ["maximize", "maximize"]
    design = config.designs[8]
    params, _ = design.project(load_robot(FAST))
    found = evaluate_design(config, design, params)
    assert found.row["feasible"], found.row["reason"]
    angle = found.values[1]
    assert angle == found.row["tilt_capability"] and 0 < angle <= 16
    robot = design.robot(params)
    assert all_inside(robot, box_points(BOX, 4), angle)
    assert not all_inside(robot, box_points(BOX, 15), angle + 2 + 1.5, "nullspace")


@pytest.mark.parametrize(
    "change, fragment",
    [
        ({"objective.maximise": ["tilt_capability"]}, "needs constraints.task_box"),
        ({"objective.capability_max": 120}, "'objective.capability_max'"),
        (
            {"objective.capability_max": 5, "objective.capability_step": 10},
            "'objective.capability_step'",
        ),
    ],
)
def test_bad_capability_settings(change, fragment):
    with pytest.raises(StudyFileError, match=fragment):
        StudyConfig.from_dict(tiny_study(**change))
