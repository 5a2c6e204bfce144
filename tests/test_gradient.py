"""Exact area and volume gradients against central finite differences, symmetry and refinement.

References: central differences of the tracer's area and of the evaluator's volume (which
never differentiate anything), with their own error estimated from two steps
(Richardson) plus the evaluator's noise; mirror images of gradients computed here; the
design-space chain rule against sums over the cables of an orbit.
"""

from __future__ import annotations

import os
import time
from functools import lru_cache

import numpy as np
import pytest

from cdpr_design import Robot, evaluate_workspace, library, load_robot
from cdpr_design.design import DesignSpace, StudyConfig, log
from cdpr_design.gradient import area_gradient, design_gradient, volume_gradient
from cdpr_design.section import trace_slice
from cdpr_design.testing.robots import perturbed_robot
from tests.common import (
    STUDIES,
    assert_log_matches_storage,
    cli_process,
    postgres_url,
    storage_trials,
    tiny_study,
    write_study,
)


def moved(robot: Robot, part: str, i: int, c: int, h: float) -> Robot:
    arr = getattr(robot, part).copy()
    arr[i, c] += h
    return robot.replace(**{part: arr})


@pytest.mark.parametrize(
    "part, i, c", [("base", 0, 0), ("base", 3, 1), ("platform", 0, 0), ("platform", 5, 2)]
)
def test_area_gradient_matches_finite_differences(part, i, c):
    robot, z, h = perturbed_robot(), 0.5, 1e-5
    ag = area_gradient(robot, z)
    fd = (
        trace_slice(moved(robot, part, i, c, h), z, exhaustive=True).area
        - trace_slice(moved(robot, part, i, c, -h), z, exhaustive=True).area
    ) / (2 * h)
    fd2 = (
        trace_slice(moved(robot, part, i, c, 2 * h), z, exhaustive=True).area
        - trace_slice(moved(robot, part, i, c, -2 * h), z, exhaustive=True).area
    ) / (4 * h)
    fd_error = abs(fd - fd2) / 3 + 2e-12 / h  # truncation (Richardson) + area rounding
    scale = max(np.abs(ag.base).max(), np.abs(ag.platform).max())
    # the boundary integral is a midpoint rule on the densified arcs: O(h^2) ~ 1e-4 of the scale
    assert abs(getattr(ag, part)[i, c] - fd) <= 4 * fd_error + 2e-4 * scale
    assert ag.area == pytest.approx(trace_slice(robot, z, exhaustive=True).area, rel=1e-12)


def test_area_gradient_of_an_orientation_set_is_limited_by_its_orientations():
    from cdpr_design.orientations import orientation_set

    robot, z, h = (
        perturbed_robot(),
        0.5,
        1e-4,
    )  # densified polygons: too small an h sees their rounding
    Rs = orientation_set("tilt:5")
    ag = area_gradient(robot, z, Rs)

    def set_area(r):
        import shapely

        g = None
        for R in Rs:
            sl = trace_slice(r, z, R, exhaustive=True)
            poly = shapely.union_all(
                [shapely.Polygon(lp.points) for lp in sl.loops if not lp.hole]
            )
            g = poly if g is None else g.intersection(poly)
        return g.area

    # (platform 0 x is a kink: two orientations limit the set along nearly the same curve)
    for part, i, c in [("base", 3, 1), ("platform", 5, 2)]:
        fd = (set_area(moved(robot, part, i, c, h)) - set_area(moved(robot, part, i, c, -h))) / (
            2 * h
        )
        scale = max(np.abs(ag.base).max(), np.abs(ag.platform).max())
        assert abs(getattr(ag, part)[i, c] - fd) <= 1e-3 * scale


@lru_cache(maxsize=None)
def ipanema_gradient():
    robot = library.load("IPAnema 2")
    ws = evaluate_workspace(robot, tol=1e-4, margin_samples=0)
    return robot, ws, volume_gradient(robot, workspace=ws, tol=1e-2)


def test_symmetric_robot_has_a_symmetric_gradient():
    robot, _, g = ipanema_gradient()
    scale = max(np.abs(g.base).max(), np.abs(g.platform).max())
    for axis in (0, 1):
        flip = np.ones(3)
        flip[axis] = -1
        for i in range(robot.m):  # the mirror image of cable i is a cable j of the robot
            j = int(
                np.argmin(
                    np.linalg.norm(robot.base - robot.base[i] * flip, axis=1)
                    + np.linalg.norm(robot.platform - robot.platform[i] * flip, axis=1)
                )
            )
            assert np.allclose(robot.base[j], robot.base[i] * flip) and j != i
            assert np.allclose(g.base[j], g.base[i] * flip, atol=2e-3 * scale)
            assert np.allclose(g.platform[j], g.platform[i] * flip, atol=2e-3 * scale)


def test_gradient_quadrature_reproduces_the_volume():
    _, ws, g = ipanema_gradient()
    assert g.volume == pytest.approx(ws.volume, rel=3e-3)
    assert g.end_area[0] > 1 and g.end_area[1] > 1  # IPAnema 2 has flat ends: horizontal cables


def test_design_gradient_is_the_chain_rule_over_each_orbit():
    from dataclasses import replace

    robot, _, g = ipanema_gradient()
    frame = np.array([robot.base.min(0), robot.base.max(0)])
    plat = np.array([robot.platform.min(0), robot.platform.max(0)])
    space = DesignSpace(8, frame, plat, base="posts", symmetry="xy")
    params, _ = space.project(robot)
    placed = space.robot(params)  # the same cables as IPAnema 2, in the design's order
    order = [
        int(
            np.argmin(
                np.linalg.norm(robot.base - a, axis=1) + np.linalg.norm(robot.platform - b, axis=1)
            )
        )
        for a, b in zip(placed.base, placed.platform)
    ]
    g = replace(g, base=g.base[order], platform=g.platform[order])
    grad = design_gradient(space, params, g)
    height = frame[1, 2] - frame[0, 2]
    for j in range(
        space.n_orbits
    ):  # orbit j: cables 4j..4j+3; base{j}_h moves their z by the frame height
        assert grad[f"base{j}_h"] == pytest.approx(
            np.sum(g.base[4 * j : 4 * j + 4, 2]) * height, rel=1e-9
        )
        # attach{j}_x moves x by +-(platform width), the sign of each mirror image
        signs = np.sign(placed.platform[4 * j : 4 * j + 4, 0])
        expected = np.sum(g.platform[4 * j : 4 * j + 4, 0] * signs) * (plat[1, 0] - plat[0, 0])
        assert grad[f"attach{j}_x"] == pytest.approx(expected, rel=1e-9)


def test_volume_gradient_matches_finite_differences_of_the_evaluator():
    robot = perturbed_robot()
    ws = evaluate_workspace(robot, tol=1e-4, margin_samples=0)
    g = volume_gradient(robot, workspace=ws, tol=3e-3)
    scale = max(np.abs(g.base).max(), np.abs(g.platform).max())
    part, i, c, h = "platform", 3, 1, 4e-3
    vols = {}
    for k in (-2, -1, 1, 2):
        w = evaluate_workspace(moved(robot, part, i, c, k * h), tol=1e-5, margin_samples=0)
        vols[k] = (w.volume, w.volume_error)
    fd = (vols[1][0] - vols[-1][0]) / (2 * h)
    fd2 = (vols[2][0] - vols[-2][0]) / (4 * h)
    noise = (vols[1][1] + vols[-1][1]) / (2 * h)
    fd_error = abs(fd - fd2) / 3 + noise
    assert abs(g.platform[i, c] - fd) <= 4 * fd_error + 3e-3 * scale, (
        g.platform[i, c],
        fd,
        fd_error,
    )


def test_volume_gradient_of_an_orientation_set_matches_finite_differences_of_the_evaluator():
    """The set's gradient is integrated on the set's own cross-sections (each arc moved by
    the orientation whose curve carries it); the reference is the evaluator's set volume,
    which differentiates nothing, at +-h and +-2h (their difference bounds the truncation).
    A slab of the workspace (no cable horizontal at its planes, so they do not move) keeps
    the evaluations fast: the ends of the z-extent cost most of the cross-sections."""
    from cdpr_design import rpy

    robot, slab = perturbed_robot(), (0.2, 0.8)
    Rs = np.stack([rpy(0.0, 0.0, 0.0), rpy(4.0, -3.0, 6.0)])
    ws = evaluate_workspace(robot, Rs, tol=1e-4, margin_samples=0, z_range=slab)
    g = volume_gradient(robot, Rs, workspace=ws, tol=3e-3, z_range=slab)
    scale = max(np.abs(g.base).max(), np.abs(g.platform).max())
    assert g.volume == pytest.approx(ws.volume, rel=1e-4)
    h = 1e-3  # (at 4e-3 the truncation is 5 %)
    for part, i, c in [("platform", 3, 1), ("base", 5, 2)]:
        vols = {
            k: evaluate_workspace(
                moved(robot, part, i, c, k * h), Rs, tol=1e-5, margin_samples=0, z_range=slab
            )
            for k in (-2, -1, 1, 2)
        }
        fd = (vols[1].volume - vols[-1].volume) / (2 * h)
        fd2 = (vols[2].volume - vols[-2].volume) / (4 * h)
        noise = (vols[1].volume_error + vols[-1].volume_error) / (2 * h)
        fd_error = abs(fd - fd2) / 3 + noise
        assert abs(getattr(g, part)[i, c] - fd) <= 4 * fd_error + 1e-3 * scale, (
            part,
            i,
            c,
            fd,
            fd_error,
        )


def test_refine_improves_the_best_trial_of_a_small_study(tmp_path):
    from cdpr_design.design.refine import refine_study
    from cdpr_design.design.study import run_study

    # the quickstart's design space (IPAnema 2's frame, posts, x-y symmetry) at a coarse tolerance
    data = tiny_study(
        **{
            "optimiser.trials": 4,
            "optimiser.baselines": [],
            "design.symmetry": "xy",
            "design.frame_robot": "IPAnema 2",
        }
    )
    config = StudyConfig.from_toml(write_study(tmp_path, data))
    out = tmp_path / "res"
    run_study(config, out)
    before = log.read_trials(out)
    (done,) = refine_study(out, 1, iterations=2, gradient_tol=3e-2)
    after = log.read_trials(out)
    assert len(after) == len(before) + 1
    new = after[after["refined_from"].notna()].iloc[0]
    best = before.loc[before["objective"].idxmax()]
    assert (
        int(new["refined_from"]) == int(best["trial_id"]) == done.from_trial
        and int(new["trial_id"]) == done.trial_id
    )
    assert new["feasible"] and new["objective"] > best["objective"] and done.gain > 1


def test_the_polish_never_returns_a_design_that_breaks_min_anchor_distance(monkeypatch):
    """A volume that grows as platform attachments 5 and 8 of the overnight space close in
    (they start 0.2 m apart, ``min_anchor_distance = 0.1``): the unconstrained polish
    would bring them together; the polish keeps them at least 0.1 m apart and still
    gains on the start."""
    from types import SimpleNamespace

    from cdpr_design.design import refine
    from cdpr_design.design.objective import min_distance
    from cdpr_design.design.space import fit_to_boxes

    config = StudyConfig.from_toml(STUDIES / "overnight_anchor_layout.toml")
    design = config.designs[8]
    params, _ = design.project(
        fit_to_boxes(load_robot("IPAnema 2"), design.frame, design.platform)
    )
    assert min_distance(design.robot(params).platform) == pytest.approx((0.2, 5, 8))

    def gap(robot):
        return robot.platform[4] - robot.platform[7]

    def volume(robot, *args, **kwargs):  # [m³]; its gradient pulls 5 and 8 together
        return SimpleNamespace(volume=10.0 - np.linalg.norm(gap(robot)), empty=False)

    def gradient(robot, *args, **kwargs):
        g = np.zeros_like(robot.platform)
        g[4] = -gap(robot) / np.linalg.norm(gap(robot))
        g[7] = -g[4]
        return SimpleNamespace(base=np.zeros_like(robot.base), platform=g)

    monkeypatch.setattr(refine, "evaluate_workspace", volume)
    monkeypatch.setattr(refine, "volume_gradient", gradient)
    new, _, evaluations = refine.refine_params(config, design, params, iterations=4)
    d, *_ = min_distance(design.robot(new).platform)
    assert evaluations > 1 and config.min_anchor_distance <= d < 0.2


def _polished(out):
    """(refined row, its source row) pairs of a study's log (in one results folder, or
    across the folders of a list)."""
    import pandas as pd

    outs = [out] if not isinstance(out, list) else out
    rows = pd.concat([log.read_trials(o) for o in outs], ignore_index=True)
    by_id = rows.set_index("trial_id")
    return [
        (r, by_id.loc[int(r["refined_from"])])
        for _, r in rows[rows["refined_from"].notna()].iterrows()
    ], rows


POLISH = {
    "optimiser.polish_every": 3,
    "optimiser.polish_top": 1,
    "optimiser.polish_iterations": 2,
    "optimiser.baselines": [],
    "design.symmetry": "xy",
    "design.frame_robot": "IPAnema 2",
}


def test_the_study_polishes_its_best_designs_as_it_runs(tmp_path):
    """``polish_every = 3``: after the third sampled trial, the best of them is refined
    by the exact gradient and run as a trial (refined_from), which scores at least what
    it started from (the polish keeps the best design it evaluated, the start included)."""
    from cdpr_design.design.study import run_study

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.trials": 5}, **POLISH))
    )
    out = tmp_path / "res"
    run_study(config, out)
    pairs, rows = _polished(out)
    assert len(rows) == 5 and len(pairs) == 1
    new, source = pairs[0]
    first = rows[rows["trial_id"] < new["trial_id"]]
    assert int(new["refined_from"]) == int(first.loc[first["objective"].idxmax(), "trial_id"])
    assert new["feasible"] and new["objective"] >= source["objective"] * (1 - 1e-9)
    assert new["params_json"] != source["params_json"]


def test_a_polished_design_enqueued_before_the_budget_was_met_still_runs(tmp_path):
    """With two workers, one may finish the budget while the other polishes; the polished
    design it then enqueues runs all the same (here: enqueued by hand into a study whose
    3 trials are done; resuming it with the same budget runs that trial and no other)."""
    import json

    from cdpr_design.design.study import open_study, run_study

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.trials": 3}, **POLISH))
    )
    out = tmp_path / "res"
    run_study(config, out)
    rows = log.read_trials(out)
    best = rows.loc[rows["objective"].idxmax()]
    params = json.loads(best["params_json"])
    study = open_study(config, out, None)
    study.enqueue_trial(params, user_attrs={"m": 8, "refined_from": int(best["trial_id"])})
    summary = run_study(config, out)
    after = log.read_trials(out)
    assert summary.completed == 4 and len(after) == 4
    new = after[after["trial_id"] == after["trial_id"].max()].iloc[0]
    assert int(new["refined_from"]) == int(best["trial_id"]) and new["objective"] == pytest.approx(
        best["objective"]
    )
    assert run_study(config, out).completed == 4  # nothing waits: nothing more runs


def test_two_workers_on_postgresql_polish_in_the_shared_study(tmp_path):
    url = postgres_url()
    name = f"polish_pg_{os.getpid()}_{int(time.time())}"
    path = write_study(tmp_path, tiny_study(name=name, **{"optimiser.trials": 8}, **POLISH))
    outs = [tmp_path / "res1", tmp_path / "res2"]  # two machines, a results folder each
    procs = [
        cli_process("optimise", path, "--out", out, "--storage", url, "--seed", s, cwd=tmp_path)
        for s, out in zip((1, 2), outs)
    ]
    for p in procs:
        _, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
    trials = storage_trials(outs[0], name, url)
    assert_log_matches_storage(outs, trials)
    pairs, _ = _polished(outs)
    assert pairs
    for new, source in pairs:
        assert new["feasible"] and new["objective"] >= source["objective"] * (1 - 1e-9)


def test_refine_bad_input(tmp_path, capsys):
    from cdpr_design.cli import main

    assert main(["refine", str(tmp_path)]) == 2
    assert "not a study results folder" in capsys.readouterr().err


def _sampled_trials(study, config, values, rng, pruned: bool = False):
    """Add sampled 8-cable designs of the given scores to an in-memory study: complete and
    feasible, or pruned with the scores as their coarse volumes."""
    import optuna

    design, prefix = config.designs[8], config.param_prefix(8)
    dists = {
        prefix + p.name: optuna.distributions.FloatDistribution(p.low, p.high)
        for p in design.parameters
    }
    for value in values:
        params = {k: float(rng.uniform(d.low, d.high)) for k, d in dists.items()}
        if pruned:
            trial = optuna.trial.create_trial(
                params=params,
                distributions=dists,
                state=optuna.trial.TrialState.PRUNED,
                intermediate_values={0: float(value)},
                user_attrs={"m": 8},
            )
        else:
            trial = optuna.trial.create_trial(
                params=params,
                distributions=dists,
                values=[float(value)],
                user_attrs={"m": 8, "feasible": True},
            )
        study.add_trial(trial)


def test_a_polish_stops_at_the_study_deadline(tmp_path, capsys):
    """A polish (the exact gradient over 7 orientations, bounded otherwise by only
    3 x iterations x max_seconds) stops at the study's deadline, and enqueues nothing, so
    that a study ends on time."""
    import optuna

    from cdpr_design.design.objective import Sandbox
    from cdpr_design.design.polish import polish_round

    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study(**POLISH)))
    study = optuna.create_study(direction="maximize")
    _sampled_trials(study, config, [1.0] * config.polish_every, np.random.default_rng(0))
    sandbox = Sandbox()
    try:
        sandbox.run(int, ("1",), 60)  # the child and its compiled kernels, before the clock
        t0 = time.time()
        polish_round(config, study, sandbox, deadline=t0 + 0.5)
        took = time.time() - t0
    finally:
        sandbox.close(kill=True)
    assert took < 5, f"the polish ran {took:.1f} s past a deadline 0.5 s away"
    assert "stopped at the study's deadline" in capsys.readouterr().err
    assert not study.get_trials(states=(optuna.trial.TrialState.WAITING,))
    assert study.user_attrs["polish_of_0"] is None  # released: a resumed study polishes trial 0


def test_a_polish_under_way_is_not_started_again_by_the_next_round(tmp_path):
    """A polish is claimed when it starts: while it runs, another worker may complete the
    next ``polish_every`` trials, and with the design not yet marked (its result not
    enqueued) it would polish it again, to the same design.  The next round takes the
    next best design."""
    import optuna

    from cdpr_design.design.polish import POLISH_OF, polish_due

    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study(**POLISH)))
    study = optuna.create_study(direction="maximize")
    rng = np.random.default_rng(0)
    _sampled_trials(study, config, [3.0, 5.0, 4.0], rng)  # round 1: trial 1 is the best
    assert [t.number for t in polish_due(config, study)] == [1]
    assert polish_due(config, study) == []  # the round is taken
    _sampled_trials(study, config, [1.0, 2.0, 0.5], rng)  # round 2, trial 1's polish still running
    assert [t.number for t in polish_due(config, study)] == [2]
    study.set_user_attr(
        f"{POLISH_OF}2", None
    )  # released (stopped at a deadline): polished again later
    _sampled_trials(study, config, [0.1, 0.2, 0.3], rng)
    assert [t.number for t in polish_due(config, study)] == [2]


def test_pruned_trials_count_towards_the_polish_rounds(tmp_path):
    """``polish_every`` counts sampled trials, pruned ones too: the 15-minute overnight
    study (bound pruner, 657 trials of which 632 pruned) never reached its first round of 40
    when only complete trials counted.  The polish still starts from the best complete
    design, never from a pruned one."""
    import optuna

    from cdpr_design.design.polish import polish_due

    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study(**POLISH)))
    study = optuna.create_study(direction="maximize")
    rng = np.random.default_rng(0)
    _sampled_trials(study, config, [2.0], rng)
    _sampled_trials(study, config, [9.0], rng, pruned=True)
    assert polish_due(config, study) == []  # 2 of 3
    _sampled_trials(study, config, [8.0], rng, pruned=True)
    assert [t.number for t in polish_due(config, study)] == [0]


def test_a_round_polishes_the_best_sampled_design_before_a_polished_one(tmp_path):
    """A polish of a polished design gains little, while a sampled design's first polish
    can gain much: a round takes the best sampled design not yet polished, and a
    polished design only when no sampled one is left."""
    import optuna

    from cdpr_design.design.polish import polish_due

    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study(**POLISH)))
    study = optuna.create_study(direction="maximize")
    rng = np.random.default_rng(0)
    _sampled_trials(study, config, [3.0, 5.0, 4.0], rng)
    assert [t.number for t in polish_due(config, study)] == [1]
    polished = study.trials[1]  # its polish ran: trial 3, the best design so far
    study.add_trial(
        optuna.trial.create_trial(
            params=polished.params,
            distributions=polished.distributions,
            values=[9.0],
            user_attrs={"m": 8, "feasible": True, "refined_from": 1},
        )
    )
    _sampled_trials(study, config, [1.0, 2.0, 0.5], rng)  # round 2
    assert [t.number for t in polish_due(config, study)] == [
        2
    ]  # sampled 4.0, not the polished 9.0
    for t in study.trials:  # every sampled design so far polished (or claimed)
        if t.user_attrs.get("refined_from") is None:
            study.set_user_attr(f"polish_of_{t.number}", "done")
    _sampled_trials(study, config, [1.5, 1.2, 1.1], rng)  # round 3
    assert [t.number for t in polish_due(config, study)] == [
        7
    ]  # sampled 1.5, before the polished 9.0
    _sampled_trials(study, config, [0.5, 0.5, 0.5], rng)  # round 4
    for n in range(8, 13):
        study.set_user_attr(f"polish_of_{n}", "done")
    assert [t.number for t in polish_due(config, study)] == [
        3
    ]  # no sampled design left: the polished one
