"""Design studies: study files, design spaces, the objective, the trial log, resume, workers.

Independent references: anchor placement is checked with plain geometry (posts, faces,
mirror images computed here), logged volumes against Monte Carlo with the point test,
logged slices against the point test at sampled positions, and storage against the
parquet log by trial ids.  The PostgreSQL test uses the server that ``make test``
starts (``CDPR_TEST_POSTGRES_URL``, see scripts/test_postgres.sh).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import pytest

from cdpr_design import Robot, evaluate_workspace, library, load_robot, wrench_closure
from cdpr_design.design import DesignSpace, StudyConfig, fit_to_boxes, log
from cdpr_design.design.best import pareto_mask
from cdpr_design.design.objective import Sandbox, evaluate_design, min_distance
from tests.common import (
    DATA,
    FAST,
    PATIENCE,
    REPO,
    assert_bad_study,
    assert_log_matches_storage,
    cli_process,
    postgres_url,
    run_cli,
    storage_trials,
    tiny_study,
    wait_until,
    write_study,
)


# -- study files ------------------------------------------------------------------------
@pytest.mark.parametrize(
    "change, fragment",
    [
        ({"colour": "red"}, "unknown key 'colour'"),
        ({"design.anchors": 3}, "unknown key 'design.anchors'"),
        ({"optimiser.sampler": "annealing"}, "'optimiser.sampler'"),
        ({"design.m": 6}, "'m'"),
        ({"design.m": [8, 8]}, "'design.m'"),
        ({"design.m": 9}, "'symmetry'"),  # xy ties cables in fours
        ({"design.base": "ceiling"}, "'base'"),
        ({"design.frame_robot": None}, "'frame'"),
        ({"design.frame": [0, 1, 0, 1, 0, 1]}, "not both"),
        (
            {
                "design.frame_robot": None,
                "design.frame": [0, 1, 0, 1, 1, 0],
                "design.platform": [0, 1, 0, 1, 0, 1],
            },
            "'design.frame'",
        ),
        ({"design.frame_robot": None, "design.frame": [0, 1, 0, 1, 0, 1]}, "'design.platform'"),
        ({"evaluation.tol": 2}, "'evaluation.tol'"),
        ({"evaluation.max_seconds": -1}, "'evaluation.max_seconds'"),
        ({"evaluation.orientation_volumes": "yes"}, "'evaluation.orientation_volumes'"),
        ({"constraints.task_box": [0, 1]}, "'constraints.task_box'"),
        ({"objective.minimise": ["cost"]}, "'objective.minimise'"),
        ({"objective.minimise": ["cables"]}, "'cables' needs several"),
        ({"optimiser.baselines": ["SEGESTA"]}, "has 10 cables"),
        ({"optimiser.baselines": ["No Such Robot"]}, "'optimiser.baselines'"),
        ({"optimiser.trials": 0}, "'optimiser.trials'"),
        ({"optimiser.trials": None}, "'trials' or 'hours'"),
        ({"optimiser.polish_every": 0}, "'optimiser.polish_every'"),
        ({"optimiser.pruner": "sometimes"}, "'optimiser.pruner'"),
        (
            {"optimiser.pruner": "bound", "objective.minimise": ["frame_volume"]},
            "single objective",
        ),
        ({"optimiser.prune_tol": 0}, "'optimiser.prune_tol'"),
        ({"optimiser.polish_top": 1.5}, "'optimiser.polish_top'"),
        ({"design.attach": "corners", "optimiser.sampler": "cmaes"}, "'cmaes'"),
        ({"log.slices": "some"}, "'log.slices'"),
        ({"name": "../x"}, "'name'"),
    ],
)
def test_bad_study_file_names_the_key(tmp_path, capsys, change, fragment):
    assert_bad_study(tmp_path, capsys, tiny_study(**change), fragment)


def test_not_toml_and_missing_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [")
    for path in (bad, tmp_path / "missing.toml"):
        code, _, err = run_cli(capsys, "optimise", path)
        assert code == 2 and str(path) in err


def test_shipped_studies_parse():
    for path in sorted((REPO / "studies").glob("*.toml")):
        config = StudyConfig.from_toml(path)
        assert config.trials or config.hours
    cmp = StudyConfig.from_toml(REPO / "studies" / "compare_cable_counts.toml")
    assert cmp.cable_counts == (7, 8, 9, 10, 11, 12)
    night = StudyConfig.from_toml(REPO / "studies" / "overnight_anchor_layout.toml")
    assert len(night.orientations) == 7 and night.cable_counts == (8,)
    # the WFW study's wrench set is the example file's on IPAnema 2's own cables: a design
    # takes the study's tensions, not its frame robot's, so they must be written out
    from cdpr_design.wfw import WrenchSet

    wfw = StudyConfig.from_toml(REPO / "studies" / "overnight_wfw.toml").wrench_set
    example = WrenchSet.from_toml(REPO / "examples" / "wrench_set.toml")
    assert np.array_equal(wfw.force, example.force) and wfw.mass == example.mass
    assert np.array_equal(wfw.moment, example.moment)
    limits = load_robot("IPAnema 2").tension_limits
    assert np.all(limits == np.array(wfw.tension))


# -- design spaces --------------------------------------------------------------------
FRAME = np.array([[-2.0, -1.5, 0.0], [2.0, 1.5, 3.0]])
PLATFORM = np.array([[-0.2, -0.1, -0.05], [0.2, 0.1, 0.05]])


def random_params(space: DesignSpace, rng) -> dict:
    return {
        p.name: (int(rng.choice(p.choices)) if p.choices else float(rng.uniform(p.low, p.high)))
        for p in space.parameters
    }


def mirror(points: np.ndarray, box: np.ndarray, axis: int) -> np.ndarray:
    out = points.copy()
    out[:, axis] = box[0, axis] + box[1, axis] - out[:, axis]
    return out


def cable_set(base, platform) -> set:
    return {tuple(np.round(np.r_[a, b], 9)) for a, b in zip(base, platform)}


@pytest.mark.parametrize("m", [7, 8, 9, 10, 11, 12])
@pytest.mark.parametrize("base", ["posts", "faces", "free"])
def test_anchors_lie_where_the_layout_says(m, base):
    space = DesignSpace(m, FRAME, PLATFORM, base=base, attach="free")
    rng = np.random.default_rng(m)
    for _ in range(5):
        robot = space.robot(random_params(space, rng))
        A, b = robot.base, robot.platform
        assert robot.m == m
        assert np.all((A >= FRAME[0] - 1e-12) & (A <= FRAME[1] + 1e-12))
        assert np.all((b >= PLATFORM[0] - 1e-12) & (b <= PLATFORM[1] + 1e-12))
        on_x = np.isclose(A[:, 0], FRAME[0, 0]) | np.isclose(A[:, 0], FRAME[1, 0])
        on_y = np.isclose(A[:, 1], FRAME[0, 1]) | np.isclose(A[:, 1], FRAME[1, 1])
        if base == "posts":
            assert np.all(on_x & on_y)
            posts = {(round(x, 9), round(y, 9)) for x, y in A[:, :2]}
            assert len(posts) == min(m, 4)  # spread over all four posts
        elif base == "faces":
            assert np.all(on_x | on_y)


@pytest.mark.parametrize("symmetry, axes", [("x", [0]), ("y", [1]), ("xy", [0, 1])])
@pytest.mark.parametrize(
    "base, attach", [("posts", "free"), ("faces", "free"), ("free", "corners")]
)
def test_mirror_symmetry_maps_the_robot_onto_itself(symmetry, axes, base, attach):
    space = DesignSpace(8, FRAME, PLATFORM, base=base, attach=attach, symmetry=symmetry)
    assert len(space.parameters) < len(
        DesignSpace(8, FRAME, PLATFORM, base=base, attach=attach).parameters
    )
    robot = space.robot(random_params(space, np.random.default_rng(1)))
    cables = cable_set(robot.base, robot.platform)
    for axis in axes:
        assert (
            cable_set(mirror(robot.base, FRAME, axis), mirror(robot.platform, PLATFORM, axis))
            == cables
        )


def test_frame_scale_scales_x_and_y_about_the_centre():
    space = DesignSpace(8, FRAME, PLATFORM, frame_scale=[0.5, 1.0])
    params = random_params(space, np.random.default_rng(2)) | {"frame_scale": 0.5}
    robot = space.robot(params)
    assert np.allclose(np.abs(robot.base[:, :2]), [1.0, 0.75])
    assert space.frame_volume(params) == pytest.approx(2.0 * 1.5 * 3.0)


@pytest.mark.parametrize(
    "name, base, symmetry",
    [
        ("IPAnema 2", "posts", "xy"),
        ("IPAnema 2", "faces", "none"),
        (FAST, "posts", "xy"),
        ("MACARM", "free", "none"),
    ],
)
def test_baseline_projection_is_exact_for_robots_of_the_layout(name, base, symmetry):
    ref = library.load(name)
    frame = np.array([ref.base.min(0), ref.base.max(0)])
    plat = np.array([ref.platform.min(0), ref.platform.max(0)])
    space = DesignSpace(ref.m, frame, plat, base=base, symmetry=symmetry)
    fitted = fit_to_boxes(ref, frame, plat)
    assert cable_set(fitted.base, fitted.platform) == cable_set(
        ref.base, ref.platform
    )  # already fills its boxes
    params, rms = space.project(fitted)
    assert rms < 1e-9
    robot = space.robot(params)
    assert cable_set(robot.base, robot.platform) == cable_set(ref.base, ref.platform)


def test_fit_to_boxes_maps_the_bounding_boxes():
    ref = library.load("SEGESTA")
    frame, plat = np.array([[0, 0, 0], [4, 2, 3.0]]), np.array([[-0.1, -0.1, 0], [0.1, 0.1, 0.2]])
    fitted = fit_to_boxes(ref, frame, plat)
    assert np.allclose([fitted.base.min(0), fitted.base.max(0)], frame)
    assert np.allclose([fitted.platform.min(0), fitted.platform.max(0)], plat)


# -- the objective --------------------------------------------------------------------
def config_of(**changes) -> StudyConfig:
    return StudyConfig.from_dict(tiny_study(**changes), "<test>")


def test_degenerate_design_scores_zero_with_its_reason():
    config = config_of(**{"design.symmetry": "none", "design.base": "posts"})
    space = config.designs[8]
    params = random_params(space, np.random.default_rng(0))  # generators 0 and 4 share post (1, 1)
    params["base4_h"] = params["base0_h"]
    for c in "xyz":
        params[f"attach4_{c}"] = params[f"attach0_{c}"]
    outcome = evaluate_design(config, space, params)
    assert outcome.values == [0.0] and not outcome.row["feasible"]
    assert (
        outcome.row["reason"].startswith("degenerate design")
        and "identical" in outcome.row["reason"]
    )


def test_anchor_distance_constraint():
    config = config_of(**{"constraints.min_anchor_distance": 0.3})
    space = config.designs[8]
    params = {n: 0.5 for n in space.names} | {"base0_h": 0.0, "base1_h": 0.1}
    robot = space.robot(params)
    d = np.linalg.norm(robot.base[:, None] - robot.base[None], axis=-1)
    assert 0 < np.min(d[d > 0]) < 0.3  # the cube's posts carry anchors 0.1 m apart
    outcome = evaluate_design(config, space, params)
    assert outcome.values[0] == 0.0 and "min_anchor_distance" in outcome.row["reason"]
    dist, i, j = min_distance(robot.base)
    assert dist == pytest.approx(np.min(d[d > 0]))


@pytest.mark.parametrize(
    "box, feasible",
    [([0.45, 0.55, 0.45, 0.55, 0.45, 0.55], True), ([-0.1, 1.1, -0.1, 1.1, 0.0, 1.0], False)],
)
def test_task_box_constraint(box, feasible):
    config = config_of(**{"constraints.task_box": box, "design.symmetry": "none"})
    space = config.designs[8]
    params, _ = space.project(fit_to_boxes(library.load(FAST), space.frame, space.platform))
    outcome = evaluate_design(config, space, params)
    assert outcome.row["feasible"] is feasible
    if not feasible:
        assert "task box" in outcome.row["reason"] and outcome.values[0] == 0.0
    centre = np.array([[np.mean(box[0:2]), np.mean(box[2:4]), np.mean(box[4:6])]])
    assert (
        bool(wrench_closure(space.robot(params), centre)[0]) is True
    )  # the box centre is inside either way


def test_evaluation_error_is_recorded_not_raised(monkeypatch):
    import cdpr_design.design.objective as objective

    def broken(*args, **kwargs):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(objective, "evaluate_workspace", broken)
    config = config_of()
    space = config.designs[8]
    outcome = evaluate_design(config, space, random_params(space, np.random.default_rng(4)))
    assert (
        outcome.values == [0.0]
        and outcome.row["reason"] == "evaluation failed: ZeroDivisionError: boom"
    )


def test_warnings_logged_or_raised_in_an_evaluation_go_to_the_trial_row(
    monkeypatch, recwarn, caplog
):
    """A library's Python warning (cvxpy's "Solution may be inaccurate", printed while the
    row would say nothing) is a trial's warning like a logged one."""
    import logging
    import warnings

    import cdpr_design.design.objective as objective

    real = objective.evaluate_workspace

    def noisy(*args, **kwargs):
        logging.getLogger("cdpr_design.section.trace").warning("a logged warning")
        warnings.warn("Solution may be inaccurate.", UserWarning)
        return real(*args, **kwargs)

    monkeypatch.setattr(objective, "evaluate_workspace", noisy)
    config = config_of()
    space = config.designs[8]
    params, _ = space.project(fit_to_boxes(library.load(FAST), space.frame, space.platform))
    outcome = evaluate_design(config, space, params)
    assert outcome.row["feasible"] and outcome.row["volume"] > 0
    logged, raised = outcome.row["warnings"].split("; ")
    assert logged == "a logged warning"
    assert raised.startswith("UserWarning: Solution may be inaccurate. (test_optimise.py:")
    assert not recwarn.list and not caplog.records  # nothing reached the terminal


def test_sandbox_kills_an_evaluation_at_its_time_limit():
    sandbox = Sandbox()
    try:
        assert sandbox.run(pow, (2, 10), 30) == 1024
        t0 = time.perf_counter()
        with pytest.raises(TimeoutError, match="max_seconds"):
            sandbox.run(time.sleep, (60,), 1.0)
        assert time.perf_counter() - t0 < 10
        assert sandbox.run(pow, (3, 3), 30) == 27  # a fresh child after the kill
    finally:
        sandbox.close(kill=True)


def test_a_new_evaluation_process_compiles_the_kernels_outside_the_time_limit():
    """On a fresh clone the kernels' first compilation can outlast a trial's time limit,
    and charged to the first trials it would time them out.  A new sandbox child runs
    ``warm_up`` first, uncharged (the first evaluation here has 0.5 s; importing the
    package and tracing two cross-sections take longer), and ``warm_up`` compiles every
    public kernel (in a fresh process: nothing compiled before)."""
    sandbox = Sandbox()
    try:
        assert sandbox.run(pow, (2, 10), 0.5) == 1024
    finally:
        sandbox.close(kill=True)
    code = (
        "from numba.core.registry import CPUDispatcher\n"
        "from cdpr_design.design.objective import warm_up\n"
        "from cdpr_design.section import kernels\n"
        "warm_up()\n"
        "print([n for n in kernels.__all__ if isinstance(getattr(kernels, n), CPUDispatcher)\n"
        "       and not getattr(kernels, n).signatures])\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]", done.stdout


def test_sandbox_survives_an_evaluation_that_runs_out_of_memory_or_dies():
    """A 4 GiB allocation under a 3 GiB cap fails alone, with the limit in its message; a
    child that dies (here by abort, as the system's out-of-memory killer would end it) is
    an error for that evaluation only, and the next one gets a fresh child (a dead child
    reused would fail every later trial of its worker)."""
    sandbox = Sandbox(memory_bytes=3 * 2**30)
    try:
        with pytest.raises(MemoryError, match="memory limit of 3.0 GiB"):
            sandbox.run(bytearray, (4 * 2**30,), 60)
        assert sandbox.run(pow, (2, 5), 30) == 32
        with pytest.raises(RuntimeError, match="process died"):
            sandbox.run(os.abort, (), 60)
        assert sandbox.run(pow, (3, 3), 30) == 27
    finally:
        sandbox.close(kill=True)


def test_pareto_mask():
    v = np.array([[10, 5], [8, 4], [9, 6], [10, 4], [1, 1]])  # volume max, frame min
    assert pareto_mask(v).tolist() == [False, False, False, True, True]


# -- running a study ------------------------------------------------------------------
@pytest.fixture(scope="module")
def finished_study(tmp_path_factory):
    from cdpr_design.design.study import run_study

    tmp = tmp_path_factory.mktemp("study")
    config = StudyConfig.from_toml(write_study(tmp, tiny_study()))
    statuses = []
    summary = run_study(config, tmp / "res", progress=statuses.append)
    return config, tmp / "res", summary, statuses


def test_study_runs_and_logs_every_trial(finished_study):
    config, out, summary, statuses = finished_study
    trials = storage_trials(out)
    assert summary.completed == 4 == len([t for t in trials if t.state.name == "COMPLETE"])
    assert assert_log_matches_storage(out, trials) == {0, 1, 2, 3}
    assert [s["done"] for s in statuses] == [1, 2, 3, 4] and statuses[-1]["target"] == 4
    rows = log.read_trials(out)
    assert rows.loc[0, "baseline"] == FAST and rows.loc[0, "fit_residual"] < 1e-9
    assert summary.baseline_volume == pytest.approx(rows.loc[0, "volume"])
    assert summary.best_volume == rows["objective"].max()
    slices = log.read_slices(out)
    assert set(slices["trial_id"]) == {int(t) for t in rows.loc[rows["volume"] > 0, "trial_id"]}
    assert list(slices.columns[:1]) == ["orientation_id"] or "combination" in slices.columns


def test_logged_volume_agrees_with_monte_carlo(finished_study):
    _, out, _, _ = finished_study
    rows = log.read_trials(out)
    row = rows.loc[rows["volume"].idxmax()]
    robot = Robot.from_dict(tomllib.loads(row["robot_toml"]))
    rng = np.random.default_rng(11)
    lo, hi = (
        robot.base.min(0) - 0.1,
        robot.base.max(0) + 0.1,
    )  # identity: the WCW lies in the anchors' hull
    n = 60_000
    inside = wrench_closure(robot, rng.uniform(lo, hi, (n, 3)))
    p, vbox = inside.mean(), np.prod(hi - lo)
    sigma = vbox * np.sqrt(p * (1 - p) / n)
    assert (
        abs(row["volume"] - p * vbox) < 4 * sigma + 2e-2 * row["volume"]
    )  # MC error + the study's tol


def test_logged_slices_agree_with_the_point_test(finished_study):
    import shapely

    _, out, _, _ = finished_study
    rows = log.read_trials(out)
    tid = int(rows.loc[rows["volume"].idxmax(), "trial_id"])
    robot = Robot.from_dict(tomllib.loads(rows.loc[rows["trial_id"] == tid, "robot_toml"].iloc[0]))
    slices = log.read_slices(out, tid)
    rng = np.random.default_rng(5)
    checked = 0
    for z, sl in list(slices.groupby("z"))[::4]:
        polys = [shapely.Polygon(g[["x", "y"]].to_numpy()) for _, g in sl.groupby("loop_id")]
        holes = [bool(g["hole"].iloc[0]) for _, g in sl.groupby("loop_id")]
        area = shapely.union_all([p for p, h in zip(polys, holes) if not h])
        if holes and any(holes):
            area = area.difference(shapely.union_all([p for p, h in zip(polys, holes) if h]))
        x0, y0, x1, y1 = area.bounds
        pts = rng.uniform([x0 - 0.1, y0 - 0.1], [x1 + 0.1, y1 + 0.1], (400, 2))
        inside = shapely.contains_xy(area, pts[:, 0], pts[:, 1])
        # tolerance 1e-13: 1e-9 of the height above a face (the cube's floor, scanned as an
        # event) the margins are ~1e-9, and the default tolerance calls 2/3 of the inside out
        wc = wrench_closure(robot, np.c_[pts, np.full(len(pts), z)], tol=1e-13)
        near = shapely.distance(area.boundary, shapely.points(pts)) < 1e-3
        assert np.all((inside == wc) | near), f"z = {z}"
        checked += 1
    assert checked >= 3


def test_best_writes_a_robot_that_reproduces_the_logged_volume(finished_study, tmp_path, capsys):
    _, out, _, _ = finished_study
    target = tmp_path / "best.toml"
    code, stdout, err = run_cli(capsys, "best", out, "--out", target, "--json")
    assert code == 0, err
    best = json.loads(stdout)
    rows = log.read_trials(out)
    assert best["volume"] == rows["objective"].max() and best["trial_id"] == int(
        rows.loc[rows["objective"].idxmax(), "trial_id"]
    )
    robot = Robot.from_toml(target)
    ws = evaluate_workspace(robot, None, tol=1e-2, margin_samples=0)
    assert ws.volume == pytest.approx(best["volume"], rel=1e-12)
    code, stdout, _ = run_cli(
        capsys,
        "volume",
        target,
        "--orientations",
        out / "orientations.toml",
        "--tol",
        "0.01",
        "--json",
        "--margin-samples",
        "0",
    )
    assert code == 0 and json.loads(stdout)["volume"] == pytest.approx(best["volume"], rel=1e-12)


def test_best_bad_folder(tmp_path, capsys):
    code, out, err = run_cli(capsys, "best", tmp_path)
    assert code == 2 and "not a study results folder" in err


def test_resume_with_a_different_study_is_refused(finished_study, tmp_path, capsys):
    _, out, _, _ = finished_study
    before = sorted(p.name for p in (out / "trials").iterdir())
    path = write_study(tmp_path, tiny_study(**{"evaluation.tol": 5e-3}))
    code, _, err = run_cli(capsys, "optimise", path, "--out", out, "--trials", 6)
    assert code == 2 and "different study" in err
    assert sorted(p.name for p in (out / "trials").iterdir()) == before


def test_more_trials_continue_the_same_study(tmp_path):
    from cdpr_design.design.study import run_study

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.baselines": []}))
    )
    run_study(config, tmp_path / "res", trials=2)
    summary = run_study(config, tmp_path / "res", trials=3)
    assert summary.completed == 3 and summary.ran == 1
    assert assert_log_matches_storage(tmp_path / "res", storage_trials(tmp_path / "res")) == {
        0,
        1,
        2,
    }


def test_a_resumed_study_removes_the_files_a_killed_writer_left(tmp_path):
    """A worker killed while writing a trial's row or slices leaves the atomic write's
    temporary file (as the kill -9 test above can); the next run removes those of
    finished trials, and leaves those of a trial it does not know (another machine's
    worker may be writing it) and files it did not name."""
    from cdpr_design.design.study import run_study

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.baselines": []}))
    )
    out = tmp_path / "res"
    run_study(config, out, trials=2)
    left = [
        out / "trials" / ".trial_000001.parquet.k1ll3d.parquet.tmp",
        out / "slices" / "trial_id=1" / ".part.parquet.k1ll3d.parquet.tmp",
    ]
    other = out / "trials" / ".trial_000099.parquet.w0rk3r.parquet.tmp"
    stray = out / "trials" / ".trial_notes.tmp"  # not named as the log names its files
    for f in left + [other, stray]:
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_bytes(b"PAR1")
    run_study(config, out, trials=3)
    assert not any(f.exists() for f in left) and other.exists() and stray.exists()
    other.unlink()
    stray.unlink()
    assert assert_log_matches_storage(out, storage_trials(out)) == {0, 1, 2}


def test_a_bad_seed_is_refused_before_anything_is_written(tmp_path, capsys):
    path = write_study(tmp_path, tiny_study())
    code, _, err = run_cli(capsys, "optimise", path, "--seed", -1, "--out", tmp_path / "res")
    assert code == 2 and "--seed: expected an integer from 0 to 2**32 - 1, got -1" in err
    assert "Traceback" not in err and not (tmp_path / "res").exists()


def test_the_results_folder_records_the_seed_it_was_run_with(tmp_path):
    """``--seed`` is written into the folder's study.toml (the report labels runs by it);
    a resume under another seed (another machine joining) is accepted and keeps it."""
    from cdpr_design.design.study import run_study

    data = tiny_study(**{"optimiser.baselines": []})
    config = StudyConfig.from_toml(write_study(tmp_path, data))
    run_study(config, tmp_path / "res", trials=1, seed=11)
    stored = tomllib.loads((tmp_path / "res" / "study.toml").read_text())
    assert stored["optimiser"]["seed"] == 11 and data["optimiser"]["seed"] == 3
    assert {**stored, "optimiser": data["optimiser"]} == data
    summary = run_study(config, tmp_path / "res", trials=2, seed=12)
    assert summary.completed == 2 and summary.ran == 1
    assert tomllib.loads((tmp_path / "res" / "study.toml").read_text()) == stored


@pytest.mark.parametrize("sampler", ["cmaes", "random", "nsga2"])
def test_every_sampler_runs_a_study(tmp_path, sampler):
    """Each sampler the study files accept runs (its package is a dependency) and samples
    the design space: trials after the baseline differ from it."""
    from cdpr_design.design.study import run_study

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.sampler": sampler, "optimiser.trials": 3}))
    )
    summary = run_study(config, tmp_path / "res")
    assert summary.completed == 3
    rows = log.read_trials(tmp_path / "res")
    params = [json.loads(p) for p in rows.sort_values("trial_id")["params_json"]]
    assert params[1] != params[0] and params[2] != params[1]


@pytest.mark.parametrize("sampler", ["tpe", "cmaes"])
def test_the_samplers_learn_from_pruned_trials(tmp_path, sampler):
    """Most trials of a pruned study stop at their coarse step, and CMA-ES ignores pruned
    trials by default: it would never leave its first distribution.  Two
    studies whose pruned trials differ in their intermediate values only (after one
    complete trial, as a baseline) must sample differently."""
    import optuna

    from cdpr_design.design import storage

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.sampler": sampler}))
    )
    dists = {k: optuna.distributions.FloatDistribution(0.0, 1.0) for k in ("x", "y")}
    nexts = []
    for score in (lambda p: p["x"], lambda p: -p["x"]):

        def objective(trial, score=score):
            value = score({k: trial.suggest_float(k, 0.0, 1.0) for k in dists})
            if trial.number == 0:
                return value
            trial.report(value, step=0)
            raise optuna.TrialPruned()

        study = optuna.create_study(direction="maximize", sampler=storage.sampler(config, seed=0))
        study.optimize(objective, n_trials=30)
        nexts.append(study.ask(dists).params)
    assert nexts[0] != nexts[1]


def test_cable_counts_take_turns_with_their_own_parameters(tmp_path):
    from cdpr_design.design.study import run_study

    data = tiny_study(
        **{
            "design.m": [7, 8],
            "design.symmetry": "none",
            "optimiser.baselines": [],
            "optimiser.trials": 4,
            "objective.minimise": ["cables"],
            "optimiser.sampler": "nsga2",
        }
    )
    config = StudyConfig.from_toml(write_study(tmp_path, data))
    run_study(config, tmp_path / "res")
    rows = log.read_trials(tmp_path / "res")
    assert rows["m"].tolist() == [7, 8, 7, 8]
    for _, row in rows.iterrows():
        params = json.loads(row["params_json"])
        assert all(k.startswith(f"m{row['m']}_") for k in params)
        assert (
            len(params) == 4 * row["m"]
            and len(row["values"]) == 2
            and row["values"][1] == row["m"]
        )
        assert (
            Robot.from_dict(tomllib.loads(row["robot_toml"])).m == row["m"]
            if row["robot_toml"]
            else True
        )


# -- workers (real processes; their faults: test_faults.py) ------------------------------
def wait_for_rows(out: Path, n: int, proc: subprocess.Popen) -> None:
    wait_until(lambda: len(log.logged_ids(out)) >= n, f"{n} logged trial(s)", proc)


def test_local_workers_share_one_study(tmp_path):
    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 6, "optimiser.baselines": []}))
    proc = cli_process("optimise", path, "--out", tmp_path / "res", "--workers", 2, cwd=tmp_path)
    _, err = proc.communicate(timeout=PATIENCE)
    assert proc.returncode == 0, err
    trials = storage_trials(tmp_path / "res")
    complete = assert_log_matches_storage(tmp_path / "res", trials)
    assert 6 <= len(complete) <= 7  # K workers may overshoot by K - 1
    workers = {t.user_attrs["worker"] for t in trials if t.state.name == "COMPLETE"}
    assert len(workers) == 2


def _pruned_study(tmp_path, trials: int, **changes):
    """Run a tiny random-sampled study with the bound pruner (prune_top 2): its config,
    folder, log rows, pruned trials and best complete score."""
    from cdpr_design.design.study import run_study

    path = write_study(
        tmp_path,
        tiny_study(
            **{
                "optimiser.trials": trials,
                "optimiser.pruner": "bound",
                "optimiser.prune_top": 2,
                "optimiser.sampler": "random",
                **changes,
            }
        ),
    )
    config = StudyConfig.from_toml(path)
    out = tmp_path / "res"
    run_study(config, out)
    trials_ = storage_trials(out)
    assert len(assert_log_matches_storage(out, trials_)) == trials
    pruned = [t for t in trials_ if t.state.name == "PRUNED"]
    assert pruned
    rows = log.read_trials(out)
    return config, out, rows, pruned, rows.loc[rows["state"] == "COMPLETE", "objective"].max()


def test_the_bound_pruner_stops_designs_that_cannot_reach_the_best(tmp_path):
    """Each sampled trial is first evaluated at prune_tol; those whose optimistic coarse
    volume is below the best are stopped and logged with their coarse figures.  Honest:
    evaluated in full at the study's own tolerance, none of them reaches the best."""
    from cdpr_design import evaluate_workspace
    from cdpr_design.report.data import load_report

    config, out, rows, pruned, best = _pruned_study(tmp_path, 4)
    for t in pruned:
        row = rows[rows["trial_id"] == t.number].iloc[0]
        assert (
            not row["feasible"] and row["objective"] == 0 and row["reason"].startswith("pruned: ")
        )
        assert row["volume"] == t.user_attrs["coarse_volume"] == t.intermediate_values[0]
        if row["robot_toml"]:
            robot = Robot.from_dict(tomllib.loads(row["robot_toml"]))
            assert (
                evaluate_workspace(
                    robot, config.orientations, tol=config.tol, margin_samples=0
                ).volume
                < best
            )
    assert f"{len(pruned)} more pruned" in load_report(out).progress["text"]


def test_the_bound_pruner_bounds_a_set_by_its_own_coarse_volume(tmp_path):
    """When the study maximises an orientation set's WCW volume, the coarse step is that
    set's volume at prune_tol (the tight bound).  Checked: each pruned trial's logged bound
    is the set's volume traced again here at the coarse tolerance, and evaluated in full
    at the study's tolerance the set does not reach the best."""
    from cdpr_design import evaluate_workspace

    config, _, rows, pruned, best = _pruned_study(
        tmp_path, 5, orientations={"rpy": [[0, 0, 0], [8, 0, 0]]}
    )
    for t in pruned[:3]:
        row = rows[rows["trial_id"] == t.number].iloc[0]
        assert "the orientation set's coarse volume" in row["reason"]
        bound = t.user_attrs["coarse_volume"]
        assert row["volume"] == bound == t.intermediate_values[0]
        if row["robot_toml"]:
            robot = Robot.from_dict(tomllib.loads(row["robot_toml"]))
            coarse = evaluate_workspace(
                robot, config.orientations, tol=config.prune_tol, margin_samples=0
            )
            assert coarse.volume == pytest.approx(bound, rel=1e-9)
            assert (
                evaluate_workspace(
                    robot, config.orientations, tol=config.tol, margin_samples=0
                ).volume
                < best
            )


def test_the_bound_pruner_compares_a_design_with_the_best_of_its_cable_count():
    """compare_cable_counts answers with the best design per cable count: a 7-cable design
    that cannot beat the 12-cable best but can enter the 7-cable top is not pruned."""
    import optuna

    from cdpr_design.design.pruning import BoundPruner

    study = optuna.create_study(direction="maximize")
    dist = {"x": optuna.distributions.FloatDistribution(0, 1)}
    for m, score in [(7, 10.0), (7, 11.0), (12, 50.0), (12, 60.0)]:
        study.add_trial(
            optuna.trial.create_trial(
                params={"x": 0.5}, distributions=dist, values=[score], user_attrs={"m": m}
            )
        )
    pruner = BoundPruner(top=2, prune_tol=0.0)

    def coarse(m, volume):
        return optuna.trial.create_trial(
            params={"x": 0.5},
            distributions=dist,
            state=optuna.trial.TrialState.PRUNED,
            intermediate_values={0: volume},
            user_attrs={"m": m, "coarse_error": 0.0},
        )

    assert not pruner.prune(
        study, coarse(7, 20.0)
    )  # above the 7-cable 2nd best (10), below the 12-cable one
    assert pruner.prune(study, coarse(7, 9.0))
    assert pruner.prune(study, coarse(12, 20.0))
    assert not pruner.prune(
        study, coarse(9, 1.0)
    )  # no complete 9-cable trial yet: nothing to compare with


def test_two_workers_on_postgresql_share_one_study(tmp_path):
    """Two machines on one PostgreSQL study, each with its own results folder (a folder
    belongs to one run): together they run the budget, each trial logged once in the
    folder of the machine that ran it."""
    url = postgres_url()
    name = f"tiny_pg_{os.getpid()}_{int(time.time())}"
    # 32 trials: enough that the second machine's start (imports, the warm-up) does not
    # outlast the budget, or the first machine runs them all
    path = write_study(tmp_path, tiny_study(name=name, **{"optimiser.trials": 32}))
    outs = [tmp_path / "res1", tmp_path / "res2"]
    first = cli_process(
        "optimise", path, "--out", outs[0], "--storage", url, "--seed", 1, cwd=tmp_path
    )
    wait_for_rows(outs[0], 1, first)  # the second machine joins a running study
    procs = [
        first,
        cli_process(
            "optimise", path, "--out", outs[1], "--storage", url, "--seed", 2, cwd=tmp_path
        ),
    ]
    for p in procs:
        _, err = p.communicate(timeout=PATIENCE)
        assert p.returncode == 0, err
    trials = storage_trials(outs[0], name, url)
    complete = assert_log_matches_storage(outs, trials)
    assert 32 <= len(complete) <= 33
    per_worker = {}
    for t in trials:
        if t.state.name == "COMPLETE":
            per_worker[t.user_attrs["worker"]] = per_worker.get(t.user_attrs["worker"], 0) + 1
    assert len(per_worker) == 2 and sum(per_worker.values()) == len(complete)
    for out in outs:  # each machine's trials in its own folder
        mine = {
            t.number
            for t in trials
            if t.user_attrs.get("results_folder", "").endswith(str(out.resolve()))
        }
        assert log.logged_ids(out) <= mine
    assert (
        sum(1 for t in trials if t.user_attrs.get("baseline")) == 1
    )  # enqueued once, not per worker


@pytest.mark.parametrize("tol", [1e-2, 1e-3])
def test_a_workspace_that_fills_the_anchors_box_is_not_a_tracer_defect(tol):
    """A design polished in the shared-study test (tests/data/box_workspace_design.toml):
    its WCW is the whole box of the anchors, 9.5 x 6.25 x 3.5 m (the point test holds at
    the box's corners pulled in by 1e-6 m, and fails 1e-6 m outside its faces).  Its
    volume reads up to its quadrature error above the box's 207.8125 m³ (207.813 at tol
    1e-3: the cosine map does not integrate a constant area exactly), which is no tracer
    defect: the design must not score 0.  A volume more than its error above the box
    still is one."""
    from cdpr_design.design.objective import beyond_the_anchors_box

    robot = load_robot(DATA / "box_workspace_design.toml")
    pts = robot.base - robot.platform
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    box = float(np.prod(hi - lo))
    assert box == pytest.approx(9.5 * 6.25 * 3.5, rel=1e-12)
    corners = np.array(np.meshgrid(*zip(lo + 1e-6, hi - 1e-6))).reshape(3, -1).T
    assert wrench_closure(robot, corners, method="hyperplane", tol=1e-13).all()
    outside = np.array(
        [
            [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), hi[2] + 1e-6],
            [hi[0] + 1e-6, 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])],
        ]
    )
    assert not wrench_closure(robot, outside, method="hyperplane", tol=1e-13).any()
    ws = evaluate_workspace(robot, None, tol=tol, margin_samples=0)
    assert abs(ws.volume - box) <= ws.volume_error <= tol * box
    assert beyond_the_anchors_box(ws.volume, ws.volume_error, box) == ""
    assert "tracer defect" in beyond_the_anchors_box(
        box + 2 * ws.volume_error, ws.volume_error, box
    )
