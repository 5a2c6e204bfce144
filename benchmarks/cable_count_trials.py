"""What a compare_cable_counts trial costs, per cable count, on designs drawn at random.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/cable_count_trials.py [--m 10 11 12]
[--designs 5] [--seed 0] [--limit 300] [--tol T]``

Each design is drawn uniformly in every parameter of studies/compare_cable_counts.toml's
space (those breaking its min_anchor_distance skipped, as a study scores them 0 at once)
and evaluated as a trial is (:func:`cdpr_design.design.objective.evaluate_design`, the
study's tolerance, or ``--tol``: 1e-2 is what a bound pruner's coarse step would take), in a child
process stopped after ``--limit`` seconds.  Prints one line per trial (seconds, cross-sections,
volume, fallbacks to every curve) and the median seconds per m.  Exit status 1 when a trial warns,
fails or runs out of time.
"""

from __future__ import annotations

import argparse
import json
import logging
import multiprocessing
import sys
import time
from pathlib import Path

import numpy as np

from cdpr_design.design.config import StudyConfig
from cdpr_design.design.objective import evaluate_design
from cdpr_design.testing.robots import sampled_params

STUDY = Path(__file__).resolve().parents[1] / "studies" / "compare_cable_counts.toml"


class _Fallbacks(logging.Handler):
    def __init__(self):
        super().__init__(logging.INFO)
        self.count = 0

    def emit(self, record):
        self.count += "fallback arrangement" in record.getMessage()


def _trial(m: int, params: dict, out, tol: float | None) -> None:
    from dataclasses import replace

    config = StudyConfig.from_toml(STUDY)
    config = config if tol is None else replace(config, tol=tol)
    handler = _Fallbacks()
    logger = logging.getLogger("cdpr_design.section.trace")
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    t0 = time.perf_counter()
    outcome = evaluate_design(config, config.designs[m], params)
    row = outcome.row
    out.put(
        dict(
            seconds=time.perf_counter() - t0,
            volume=row["volume"],
            reason=row["reason"],
            warnings=row["warnings"],
            fallbacks=handler.count,
            slices=0 if outcome.slices is None else int(outcome.slices["z"].nunique()),
        )
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--m",
        type=int,
        nargs="+",
        default=[10, 11, 12],
        choices=StudyConfig.from_toml(STUDY).cable_counts,
    )
    ap.add_argument("--designs", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=float, default=300.0, help="seconds per trial")
    ap.add_argument("--tol", type=float, help="evaluate at this tolerance (default: the study's)")
    args = ap.parse_args(argv)
    if args.tol is not None and not 0 < args.tol < 1:
        ap.error(f"--tol: expected 0 < tol < 1, got {args.tol:g}")
    bad = 0
    for m in args.m:
        seconds = []
        for k, params in enumerate(sampled_params(m, args.designs, args.seed)):
            queue = multiprocessing.Queue()
            proc = multiprocessing.Process(target=_trial, args=(m, params, queue, args.tol))
            t0 = time.perf_counter()
            proc.start()
            proc.join(args.limit)
            if proc.is_alive():
                proc.kill()
                proc.join()
                got = dict(
                    seconds=time.perf_counter() - t0, reason=f"not done after {args.limit:g} s"
                )
            else:
                got = (
                    queue.get()
                    if not queue.empty()
                    else dict(
                        seconds=time.perf_counter() - t0, reason=f"exit code {proc.exitcode}"
                    )
                )
            seconds.append(got["seconds"])
            bad += bool(got.get("warnings")) or got["reason"].startswith(
                ("evaluation failed", "not done", "exit")
            )
            print(
                json.dumps(
                    dict(
                        m=m,
                        design=k + 1,
                        **{
                            key: (round(v, 3) if isinstance(v, float) else v)
                            for key, v in got.items()
                        },
                    )
                ),
                flush=True,
            )
        print(
            f"m = {m}: median {np.median(seconds):.2f} s per trial over {len(seconds)} designs "
            f"(min {min(seconds):.2f}, max {max(seconds):.2f})",
            flush=True,
        )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
