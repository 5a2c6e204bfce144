"""Harness of the exact WFW cross-sections: many (design, orientation, height, required
set) cases traced as arcs and checked against the row-wise reference
(:mod:`cdpr_design.testing.wfw_cases` says which cases and what is checked).

Prints the problems as they are found and a JSON summary (cases, problems by kind, the
largest relative area difference from the rows); writes every case's figures to ``--json``
(default ``benchmarks/results/wfw_harness.json``), every 10 cases and at the end.  Exit status 1
when any problem is found.  ``--shard K/N`` runs every N-th case from the K-th (two processes on
two cores).  Each case runs in a worker process; one still running after ``--case-timeout``
seconds is stopped and counted as a hang.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/wfw_harness.py \\
        [--cases 500] [--seed 0] [--shard 0/2]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys
import time
from pathlib import Path

from cdpr_design.testing.wfw_cases import cases, check, summarise

JSON_DEFAULT = Path(__file__).resolve().parent / "results" / "wfw_harness.json"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--shard", default="0/1", metavar="K/N", help="run cases K, K + N, K + 2N, ..."
    )
    parser.add_argument(
        "--json",
        type=Path,
        metavar="OUT.json",
        help="default benchmarks/results/wfw_harness.json (wfw_harness.K-of-N.json for a shard)",
    )
    parser.add_argument("--no-reference", action="store_true", help="skip the row-wise reference")
    parser.add_argument(
        "--case-timeout",
        type=float,
        default=600.0,
        metavar="S",
        help="a case still running after S seconds is stopped and counted as a hang (600)",
    )
    args = parser.parse_args(argv)
    if not args.case_timeout > 0:
        parser.error(f"--case-timeout: expected seconds > 0, got {args.case_timeout:g}")
    k0, n = (int(v) for v in args.shard.split("/"))
    if args.json is None:
        args.json = (
            JSON_DEFAULT if n == 1 else JSON_DEFAULT.with_name(f"wfw_harness.{k0}-of-{n}.json")
        )
    t0 = time.perf_counter()
    todo = cases(args.cases, args.seed)
    results = []
    args.json.parent.mkdir(parents=True, exist_ok=True)

    def write(done: bool) -> dict:
        summary = summarise(results, time.perf_counter() - t0)
        summary.update(seed=args.seed, shard=args.shard, cases_asked=args.cases, finished=done)
        args.json.write_text(
            json.dumps({"summary": summary, "results": results}, indent=1, default=float) + "\n"
        )
        return summary

    # each case in a worker process, so that a case stuck in compiled code (a hang is a
    # finding) is stopped at the time-out and the run goes on
    context = multiprocessing.get_context("spawn")
    pool = context.Pool(1)
    for k in range(k0, len(todo), n):
        job = pool.apply_async(check, (todo[k], not args.no_reference))
        try:
            results.append(job.get(args.case_timeout))
        except multiprocessing.TimeoutError:
            pool.terminate()
            pool = context.Pool(1)
            results.append(
                {
                    "case": todo[k].label(),
                    "problems": [f"hang: still running after {args.case_timeout:g} s (stopped)"],
                    "seconds": args.case_timeout,
                }
            )
        results[-1]["index"] = k
        if results[-1]["problems"]:
            print(f"[{k}] {todo[k].label()}: {results[-1]['problems']}", flush=True)
        if len(results) % 10 == 0:
            write(False)  # the figures so far, should the run be stopped
    pool.close()
    summary = write(True)
    print(json.dumps(summary, indent=1))
    return 1 if summary["problems"] else 0


if __name__ == "__main__":
    sys.exit(main())
