"""Successive halving between cable counts (:mod:`cdpr_design.design.halving`).

The schedule against the rule written out by hand (block sizes, the better half by best
score, ties to the fewer cables, a count without a score last); the same schedule read
from an optuna study's finished trials; the study file's checks; and a small two-count
study run twice with one seed: every trial logged with its rung and tolerance, the last
rung holding only the count that scored best in the first, the same allocation both times;
and the study file's [cost] table (the report's prices of a cable and a motor).
"""

from __future__ import annotations

import optuna
import pytest

from cdpr_design.design import log
from cdpr_design.design.config import StudyConfig
from cdpr_design.design.halving import rung_of, survivors, trial_rung
from cdpr_design.design.study import run_study
from tests.common import assert_bad_study, tiny_study, write_study


class _Config:
    cable_counts = (7, 8, 9, 10, 11, 12)
    halving_tols = (1e-2, 3e-3)
    halving_trials = 2
    tol = 1e-3


def test_the_better_half_by_best_score_ties_to_fewer_cables():
    counts = (7, 8, 9, 10, 11, 12)
    assert survivors(counts, {7: 1.0, 8: 5.0, 9: 5.0, 10: 2.0, 11: 9.0, 12: 0.5}) == (8, 9, 11)
    assert survivors(counts, {12: 3.0}) == (7, 8, 12)  # unscored counts last, fewer cables first
    assert survivors((8, 10, 12), {8: 1.0, 10: 2.0, 12: 3.0}) == (10, 12)  # half of 3: 2


def test_rungs_are_blocks_of_trial_numbers_between_the_better_halves():
    scores = {
        (0, 12): {7: 1.0, 8: 5.0, 9: 4.0, 10: 6.0, 11: 0.0, 12: 3.0},  # rung 0: 2 x 6 trials
        (12, 24): {8: 7.0, 9: 8.0, 10: 2.0},  # rung 1: 4 x 3 trials
    }
    asked = []

    def block_scores(lo, hi):
        asked.append((lo, hi))
        return scores[(lo, hi)]

    first = rung_of(_Config, 0, block_scores)
    assert first == (0, 1e-2, (7, 8, 9, 10, 11, 12), 0, 12) and asked == []
    assert [first.count_of(n) for n in range(12)] == [7, 8, 9, 10, 11, 12] * 2
    second = rung_of(_Config, 23, block_scores)
    assert second == (1, 3e-3, (8, 9, 10), 12, 12) and asked == [(0, 12)]
    last = rung_of(_Config, 24, block_scores)
    assert last == (2, 1e-3, (8, 9), 24, None)
    assert [last.count_of(n) for n in range(24, 28)] == [8, 9, 8, 9]
    assert rung_of(_Config, 10_000, block_scores).counts == (8, 9)


def test_an_optuna_study_gives_its_finished_trials_scores():
    study = optuna.create_study(direction="maximize")
    dist = {"x": optuna.distributions.FloatDistribution(0, 1)}
    volumes = {7: [1.0, 2.0], 8: [3.0, 0.5], 9: [9.0, 0.0], 10: [4.0, 1.0], 11: [], 12: [8.0, 1.0]}
    for m, values in volumes.items():
        for v in values:
            study.add_trial(
                optuna.trial.create_trial(
                    params={"x": 0.5}, distributions=dist, values=[v], user_attrs={"m": m}
                )
            )
    for _ in range(2):  # failed trials finish the block without a score
        study.add_trial(
            optuna.trial.create_trial(
                params={"x": 0.5},
                distributions=dist,
                state=optuna.trial.TrialState.FAIL,
                user_attrs={"m": 11},
            )
        )
    assert len(study.trials) == 12
    rung = trial_rung(_Config, study, 12, poll=0.01)
    assert rung.index == 1 and rung.counts == (9, 10, 12)


@pytest.mark.parametrize(
    "changes, fragment",
    [
        ({"optimiser.allocation": "random"}, "optimiser.allocation"),
        ({"optimiser.allocation": "halving", "optimiser.halving_tols": [1e-3]}, "halving_tols"),
        (
            {"optimiser.allocation": "halving", "optimiser.halving_tols": [0.02, 0.05]},
            "halving_tols",
        ),
        ({"optimiser.halving_trials": 3}, "need allocation"),
        ({"optimiser.allocation": "halving", "optimiser.halving_trials": 0}, "halving_trials"),
    ],
)
def test_bad_halving_settings_are_refused(tmp_path, capsys, changes, fragment):
    assert_bad_study(tmp_path, capsys, tiny_study(**changes), fragment)


@pytest.mark.parametrize(
    "changes, fragment",
    [
        ({"cost.cable": -1.0}, "cost.cable"),
        ({"cost.motor": "cheap"}, "cost.motor"),
        ({"cost.unit": 3}, "cost.unit"),
        ({"cost.price": 3}, "price"),
    ],
)
def test_bad_cost_tables_are_refused(tmp_path, capsys, changes, fragment):
    assert_bad_study(tmp_path, capsys, tiny_study(**changes), fragment)


def _run(tmp_path, name):
    data = tiny_study(
        **{
            "design.m": [7, 8],
            "design.symmetry": "none",
            "optimiser.trials": 5,
            "optimiser.allocation": "halving",
            "optimiser.halving_tols": [0.1],
            "optimiser.halving_trials": 2,
            "optimiser.baselines": [],
            "evaluation.tol": 3e-2,
        }
    )
    config = StudyConfig.from_toml(write_study(tmp_path, data, f"{name}.toml"))
    run_study(config, tmp_path / name)
    return log.read_trials(tmp_path / name)


def test_a_halving_study_logs_its_rungs_and_is_the_same_for_its_seed(tmp_path):
    rows = _run(tmp_path, "a")
    complete = rows[rows.state == "COMPLETE"]
    assert list(complete.trial_id) == list(range(5))
    first, last = complete[complete.trial_id < 4], complete[complete.trial_id >= 4]
    assert set(first.rung) == {0} and set(first.tol) == {0.1}
    assert set(last.rung) == {1} and set(last.tol) == {3e-2}
    assert set(first.m) == {7, 8}
    best = first.sort_values(["objective", "m"], ascending=[False, True]).iloc[0]
    assert set(last.m) == {best.m}
    again = _run(tmp_path, "b")
    again = again[again.state == "COMPLETE"]
    assert list(again.m) == list(complete.m) and list(again.tol) == list(complete.tol)
    assert list(again.objective) == list(complete.objective)
