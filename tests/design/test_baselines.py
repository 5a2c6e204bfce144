"""Baselines for every cable count: library robots that keep the constraints, and derived
designs where a count has none (checked with the point test and fresh evaluations)."""

from __future__ import annotations

import numpy as np

from cdpr_design import Robot, evaluate_workspace, library, wrench_closure
from cdpr_design.design import StudyConfig
from cdpr_design.design.baselines import study_baselines, with_fewer_cables, with_more_cables
from cdpr_design.design.objective import distance_violation
from tests.common import STUDIES


def test_more_cables_keep_every_pose_of_the_baseline():
    config = StudyConfig.from_toml(STUDIES / "compare_cable_counts.toml")
    robot = library.load("IPAnema 2")
    bigger = with_more_cables(robot, 11, config.designs[11])
    assert (
        bigger.m == 11
        and np.array_equal(bigger.base[:8], robot.base)
        and "+ 3 cables" in bigger.name
    )
    rng = np.random.default_rng(0)
    p = rng.uniform([-4, -3, 0.5], [4, 3, 5], size=(4000, 3))
    inside = wrench_closure(robot, p, method="hyperplane")
    assert inside.any() and wrench_closure(bigger, p[inside], method="hyperplane").all()
    assert not distance_violation(bigger, 0.05)


def test_fewer_cables_drop_the_cable_that_costs_least():
    robot = library.load("IPAnema 2")
    smaller = with_fewer_cables(robot, 7)
    dropped = int(smaller.name.rsplit(" ", 1)[1]) - 1
    volumes = []
    for i in range(8):
        rest = [k for k in range(8) if k != i]
        cut = Robot(base=robot.base[rest], platform=robot.platform[rest])
        volumes.append(evaluate_workspace(cut, tol=1e-3, margin_samples=0).volume)
    assert smaller.m == 7 and volumes[dropped] >= max(volumes) * (1 - 3e-2)


def test_compare_cable_counts_has_a_feasible_baseline_for_every_count():
    config = StudyConfig.from_toml(STUDIES / "compare_cable_counts.toml")
    baselines = study_baselines(config)
    best = {}
    for b in baselines:
        design = config.designs[b.m]
        try:
            robot = design.robot(b.params)
        except Exception:  # noqa: BLE001 - a library robot that degenerates after its fit
            assert not b.derived, b.label
            continue
        if distance_violation(robot, config.min_anchor_distance):
            assert not b.derived, b.label
            continue
        best[b.m] = max(
            best.get(b.m, 0.0), evaluate_workspace(robot, tol=1e-2, margin_samples=0).volume
        )
    assert sorted(best) == [7, 8, 9, 10, 11, 12]
    assert all(v > 1.0 for v in best.values()), best
    derived = {b.m for b in baselines if b.derived}
    assert {7, 9, 11, 12} <= derived and 8 not in derived
    # a resumed study derives nothing again
    assert not [b for b in study_baselines(config, derived_before=derived) if b.derived]
