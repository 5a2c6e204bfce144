"""The limits in studies: limited and wrench-feasible volumes as objectives, task-box constraints.

Independent references: Monte Carlo in a slab of the workspace with the pointwise tests
(the null-space closure test, cable lengths computed here, the collision LP, the
wrench-feasibility test), and segment distances computed here for the task box.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr_design import load_robot, wrench_closure
from cdpr_design.design import StudyConfig
from cdpr_design.design.objective import evaluate_design
from cdpr_design.limits.collisions import collides
from cdpr_design.rotation import rpy
from cdpr_design.wfw import WrenchSet, wrench_feasible
from tests.common import FAST, assert_bad_study, run_cli, storage_trials, tiny_study, write_study

Z_BAND = [0.45, 0.6]  # a slab of FAST's 1 m cube keeps the evaluations fast
TILT = [10.0, 10.0, 0.0]  # two cable pairs of FAST cross inside its workspace here
WRENCH = {
    "force": [[-2.0, 2.0], [-2.0, 2.0], [-2.0, 2.0]],
    "moment": [[-0.1, 0.1]] * 3,
    "mass": 0.5,
    "tension": [1.0, 100.0],
}
LENGTHS = [0.2, 1.2]


def limited_study(**changes) -> dict:
    base = {
        "orientations": {"rpy": [TILT]},
        "evaluation.z_range": Z_BAND,
        "evaluation.tol": 1e-3,
        "limits.lengths": LENGTHS,
        "limits.wrench_set": WRENCH,
    }
    return tiny_study(**{**base, **changes})


def baseline(config):
    design = config.designs[8]
    params, _ = design.project(load_robot(FAST))
    return design, params


def monte_carlo(robot, inside, n: int = 200_000) -> tuple[float, float]:
    """Volume [m³] of {p in the slab : inside(p)} and its standard error."""
    R = rpy(*TILT)
    a = robot.base - robot.platform @ R.T
    lo, hi = a.min(axis=0), a.max(axis=0)
    lo[2], hi[2] = Z_BAND
    p = lo + np.random.default_rng(5).random((n, 3)) * (hi - lo)
    hit = inside(p, R)
    box = float(np.prod(hi - lo))
    q = hit.mean()
    return box * q, box * np.sqrt(q * (1 - q) / n)


def lengths_ok(robot, p, R) -> np.ndarray:
    ell = np.linalg.norm(robot.base[None] - (p[:, None] + robot.platform @ R.T), axis=-1)
    return np.all((ell >= LENGTHS[0]) & (ell <= LENGTHS[1]), axis=1)


def no_collision(robot, p, R) -> np.ndarray:
    return ~np.asarray(collides(robot, p, R)).reshape(len(p), -1).any(axis=1)


@pytest.mark.parametrize(
    "volume, inside",
    [
        (
            "limited",
            lambda r, p, R: wrench_closure(r, p, R) & lengths_ok(r, p, R) & no_collision(r, p, R),
        ),
        (
            "limited_wfw",
            lambda r, p, R: (
                wrench_feasible(r, p, R, WrenchSet.from_dict(WRENCH))
                & lengths_ok(r, p, R)
                & no_collision(r, p, R)
            ),
        ),
    ],
)
def test_limited_objectives_against_monte_carlo(volume, inside):
    config = StudyConfig.from_dict(limited_study(**{"objective.volume": volume}))
    design, params = baseline(config)
    found = evaluate_design(config, design, params)
    assert found.row["feasible"], found.row["reason"]
    assert found.values[0] == found.row[f"{volume}_volume"] and not found.row["warnings"]
    robot = design.robot(params)
    expected, sigma = monte_carlo(robot, lambda p, R: inside(robot, p, R))
    assert found.values[0] < found.row["volume"]  # the lengths cut the slab's WCW
    assert found.values[0] == pytest.approx(expected, abs=4 * sigma + 2e-3 * expected)


def test_task_box_where_cables_cross_is_not_free():
    """IPAnema 2 tilted: cables 4 and 8 cross the cross-section at z = 3 near (0, -0.9)."""
    from cdpr_design.limits.interference import segment_distance

    box = [-0.3, 0.3, -1.2, -0.6, 2.9, 3.1]
    rot = [10.0, -10.0, 10.0]
    data = tiny_study(
        **{
            "design.frame_robot": "IPAnema 2",
            "optimiser.baselines": ["IPAnema 2"],
            "orientations": {"rpy": [rot]},
            "evaluation.z_range": [2.8, 3.2],
            "constraints.task_box": box,
            "constraints.task_box_free": True,
        }
    )
    config = StudyConfig.from_dict(data)
    design = config.designs[8]
    params, _ = design.project(load_robot("IPAnema 2"))
    found = evaluate_design(config, design, params)
    assert (
        found.row["task_box_fits"]
        and not found.row["feasible"]
        and found.row["task_box_free"] is False
    )
    assert found.row["reason"].startswith(
        "task box not free of the limits: cables 4 and 8 can meet"
    )
    # brute force: somewhere in the box cables 4 and 8 come within a grid step of each other
    robot, R = design.robot(params), rpy(*rot)
    g = np.linspace(0, 1, 31)
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    p = lo + np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3) * (hi - lo)
    tips = p[:, None] + robot.platform @ R.T
    d = segment_distance(
        np.broadcast_to(robot.base[3], p.shape),
        tips[:, 3],
        np.broadcast_to(robot.base[7], p.shape),
        tips[:, 7],
    )
    assert d.min() < np.max(hi - lo) / 30
    # the same box at the reference orientation is free (IPAnema 2's cables do not cross there)
    upright = StudyConfig.from_dict({**data, "orientations": {"rpy": [[0.0, 0.0, 0.0]]}})
    free = evaluate_design(upright, upright.designs[8], params)
    assert free.row["feasible"] and free.row["task_box_free"] is True


def test_task_box_in_the_wfw():
    inside_box = [0.45, 0.55, 0.45, 0.55, 0.48, 0.52]
    config = StudyConfig.from_dict(
        limited_study(**{"constraints.task_box": inside_box, "constraints.task_box_in_wfw": True})
    )
    design, params = baseline(config)
    found = evaluate_design(config, design, params)
    assert found.row["feasible"], found.row["reason"]
    assert found.row["task_box_in_wfw"] is True
    assert found.row["task_box_wfw_certificate"] == "inside"
    # a box inside the WCW (scale ~1.08) that leaves the WFW (scale ~0.96 at z = 0.5)
    c, h = 0.537, 0.38
    big = StudyConfig.from_dict(
        limited_study(
            **{
                "constraints.task_box": [c - h, c + h, c - h, c + h, 0.49, 0.51],
                "constraints.task_box_in_wfw": True,
            }
        )
    )
    found = evaluate_design(big, design, params)
    assert found.row["task_box_fits"] and found.row["task_box_in_wfw"] is False
    assert found.row["task_box_wfw_certificate"] == "outside"
    reason = found.row["reason"]
    assert reason.startswith("task box not inside: the pose (") and reason.endswith(
        ") m is outside the wrench-feasible workspace"
    ), reason
    witness = np.array([float(v) for v in reason.split("(")[1].split(")")[0].split(",")])
    assert np.all(np.abs(witness[:2] - c) <= h + 1e-3) and 0.49 - 1e-3 <= witness[2] <= 0.51 + 1e-3
    pts = np.array([[c + sx * h, c + sy * h, 0.5] for sx in (-1, 0, 1) for sy in (-1, 0, 1)])
    robot, ws = design.robot(params), WrenchSet.from_dict(WRENCH)
    assert not wrench_feasible(robot, pts, rpy(*TILT), ws).all()
    assert not wrench_feasible(robot, witness, rpy(*TILT), ws)[0]


@pytest.mark.parametrize(
    "change, fragment",
    [
        ({"objective.volume": "largest"}, "'objective.volume'"),
        ({"objective.volume": "limited", "orientations": {"tilt": 5}}, "one orientation"),
        ({"objective.volume": "length_limited", "limits.lengths": None}, "needs limits.lengths"),
        ({"objective.volume": "wfw", "limits.wrench_set": None}, "needs limits.wrench_set"),
        (
            {"objective.volume": "wfw", "optimiser.pruner": "bound"},
            "need not hold its wrench-feasible",
        ),
        (
            {"objective.volume": "limited_wfw", "optimiser.pruner": "bound"},
            "need not hold its wrench-feasible",
        ),
        (
            {
                "objective.volume": "limited_wfw",
                "optimiser.pruner": "median",
                "optimiser.polish_every": 4,
            },
            "limited WFW volume has none",
        ),
        ({"constraints.task_box_free": True}, "needs constraints.task_box"),
        ({"constraints.task_box_in_wfw": "yes"}, "'constraints.task_box_in_wfw'"),
        ({"limits.lengths": [2, 1]}, "'limits.lengths'"),
        ({"limits.cable_radius": -0.01}, "'limits.cable_radius'"),
        ({"limits.home": [0, "x"]}, "'limits.home'"),
        ({"limits.wrench_set": "file.toml"}, "'limits.wrench_set'"),
        ({"limits.wrench_set": {"force": [[1, 0]] * 3}}, "[limits.wrench_set]"),
        ({"limits.wrench_set": {"torque": [[0, 1]] * 3}}, "torque"),
        ({"limits.colour": 1}, "unknown key 'limits.colour'"),
    ],
)
def test_bad_limits_name_the_key(tmp_path, capsys, change, fragment):
    assert_bad_study(tmp_path, capsys, limited_study(**change), fragment)


def test_the_median_pruner_compares_the_objective_s_coarse_scores(tmp_path):
    """The median rule compares trials by the score they are run for: with
    ``objective.volume = "length_limited"`` each trial reports its coarse length-limited
    volume (no more than its coarse WCW volume, and below it for these cable lengths),
    not its WCW volume (which the bound rule uses: it holds every limited volume)."""
    from cdpr_design.design import log
    from cdpr_design.design.study import run_study

    path = write_study(
        tmp_path,
        limited_study(
            **{
                "objective.volume": "length_limited",
                "optimiser.pruner": "median",
                "optimiser.sampler": "random",
                "optimiser.trials": 13,
                "evaluation.tol": 1e-2,
                "optimiser.baselines": [],
            }
        ),
    )
    config = StudyConfig.from_toml(path)
    out = tmp_path / "res"
    run_study(config, out)
    rows = log.read_trials(out)
    pruned = [t for t in storage_trials(out) if t.state.name == "PRUNED"]
    assert pruned
    for t in pruned:
        row = rows[rows["trial_id"] == t.number].iloc[0]
        assert row["reason"].startswith("pruned: coarse score (length_limited volume)")
        assert (
            t.intermediate_values[0]
            == row["length_limited_volume"]
            < row["volume"]
            == t.user_attrs["coarse_volume"]
        )


def test_limited_study_and_its_report(tmp_path, capsys):
    from cdpr_design.design import log

    path = write_study(
        tmp_path,
        limited_study(
            **{"objective.volume": "limited", "evaluation.tol": 1e-2, "optimiser.trials": 2}
        ),
    )
    code, _, err = run_cli(capsys, "optimise", path, "--out", tmp_path / "res")
    assert code == 0, err
    rows = log.read_trials(tmp_path / "res")
    assert (
        len(rows) == 2
        and (rows["objective"] == rows["limited_volume"].where(rows["feasible"], 0.0)).all()
    )
    code, _, err = run_cli(capsys, "report", tmp_path / "res")
    assert code == 0, err
    html = (tmp_path / "res" / "report.html").read_text()
    assert "<h2>Limits</h2>" in html and "all three limits [m³] (lost)" in html


@pytest.mark.slow
def test_the_polish_follows_the_wfw_volume_gradient(tmp_path):
    """With objective.volume = "wfw" the refinement climbs the WFW volume (measured apart by
    wfw_volume at the study's tolerance); with "limited_wfw" it is refused.  (Slow: ~9
    minutes on two shared cores, two L-BFGS-B iterations of WFW volumes and gradients.)"""
    from cdpr_design.design.refine import refine_params
    from cdpr_design.errors import InputError
    from cdpr_design.wfw import wfw_volume

    config = StudyConfig.from_toml(
        write_study(
            tmp_path, limited_study(**{"objective.volume": "wfw", "optimiser.pruner": "median"})
        )
    )
    design, params = baseline(config)
    new, _, evaluations = refine_params(config, design, params, iterations=2)
    R = design.rotations(params)[0]

    def volume(p):
        return wfw_volume(
            design.robot(p), R, config.wrench_set, tol=config.tol, z_range=config.z_range
        ).volume

    assert evaluations >= 2 and volume(new) > volume(params) * (1 + 10 * config.tol)
    limited = StudyConfig.from_toml(
        write_study(
            tmp_path,
            limited_study(**{"objective.volume": "limited_wfw", "optimiser.pruner": "median"}),
        )
    )
    with pytest.raises(InputError, match="limited WFW volume has none"):
        refine_params(limited, design, params)
