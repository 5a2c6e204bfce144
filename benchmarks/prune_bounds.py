"""How tight, and how cheap, the bound pruner's coarse step is on a study's own designs.

For every ``--every``-th complete sampled trial of a study folder (its logged volume, at
the study's tolerance, is the truth), evaluates the design's orientation set at each
``--tols`` (the coarse step at that ``prune_tol``) and, for comparison, its first
orientation alone at 1e-2 (a cheaper coarse step), and prints per bound the
median (min–max) of its optimistic reading ``V + 3 error + tol V`` over the truth, of
its raw error, and of its seconds.  A bound never below 1 prunes no design that could
have won.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/prune_bounds.py \\
        STUDY_DIR [STUDY_DIR ...] --every 5
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from cdpr_design.design import StudyConfig
from cdpr_design.design.log import read_trials
from cdpr_design.design.objective import warm_up
from cdpr_design.design.pruning import optimistic
from cdpr_design.workspace import evaluate_workspace


def _spread(x) -> str:
    x = np.asarray(x, dtype=float)
    return f"{np.median(x):.3f} ({x.min():.3f}–{x.max():.3f})"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "studies", nargs="+", type=Path, help="study result folders (with study.toml and trials/)"
    )
    ap.add_argument(
        "--tols", default="3e-2,1e-1", help="prune_tol values of the set's coarse step"
    )
    ap.add_argument("--every", type=int, default=5, help="take every N-th complete sampled trial")
    args = ap.parse_args()
    try:
        tols = [float(t) for t in args.tols.split(",")]
    except ValueError:
        ap.error(f"--tols: expected comma-separated numbers, got {args.tols!r}")
    for folder in args.studies:
        if not (folder / "study.toml").is_file() or not (folder / "trials").is_dir():
            ap.error(f"{folder}: not a study results folder (no study.toml and trials/)")
    warm_up()
    bounds = [("first orientation, tol 0.01", True, 1e-2)] + [
        (f"set, tol {t:g}", False, t) for t in tols
    ]
    got = {name: ([], [], []) for name, _, _ in bounds}
    for folder in args.studies:
        config = StudyConfig.from_toml(folder / "study.toml")
        rows = read_trials(folder)
        done = rows[
            (rows["state"] == "COMPLETE")
            & rows["baseline"].isna()
            & rows["refined_from"].isna()
            & (rows["volume"] > 0)
        ].sort_values("trial_id")
        for _, row in done.iloc[:: args.every].iterrows():
            params = json.loads(row["params_json"])
            design = config.design_for_trial(int(row["trial_id"]), int(row["m"]))
            prefix = config.param_prefix(design.m)
            params = {k[len(prefix) :]: v for k, v in params.items()}
            robot, rotations = design.robot(params), design.rotations(params)
            for name, first, tol in bounds:
                t0 = time.perf_counter()
                ws = evaluate_workspace(
                    robot, rotations[:1] if first else rotations, tol=tol, margin_samples=0
                )
                ratio, error, seconds = got[name]
                ratio.append(optimistic(ws.volume, ws.volume_error, tol) / row["volume"])
                error.append(ws.volume / row["volume"] - 1)
                seconds.append(time.perf_counter() - t0)
    n = len(next(iter(got.values()))[0])
    print(f"{n} designs; median (min–max)\n")
    print("| coarse step | bound / volume | raw error | seconds |\n|---|---:|---:|---:|")
    for name, (ratio, error, seconds) in got.items():
        print(f"| {name} | {_spread(ratio)} | {_spread(error)} | {_spread(seconds)} |")


if __name__ == "__main__":
    main()
