"""Robustness harness for the exact tracer: many (design, orientation, height) cases, each
traced and checked against a reference that shares no code with the tracer.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/robustness.py [--cases 5000] [--seed 0]``

Cases (:func:`cdpr_design.testing.cases.cases`) are drawn from the three studies' design
spaces, every library robot and perturbed IPAnema-2-like robots (m = 7..9), at the heights
the evaluator probes on purpose: flat faces and 1e-9 .. 1e-3 m either side, the ends of
the z bound and of the workspace's z-extent, both ends of brackets around changes of the
cross-section's type, and uniform heights in between.  Each case is traced as the
evaluators trace it and counts as a problem (:func:`cdpr_design.testing.harness.check`)
when the tracer raises, warns, returns a non-finite area or point, leaves boundary pieces
unclosed, or when its area lies outside the error of a grid of the null-space point test
(tolerance 1e-13, so that margins ~1e-9 next to a face still decide).  Prints the counts
per category and the first failing cases; exit status 1 when any problem is found.
tests/section/test_robustness.py runs a 200-case subset.
"""

from __future__ import annotations

import argparse
import time

from cdpr_design.testing.cases import cases
from cdpr_design.testing.harness import check


def run(all_cases, verbose: bool = True) -> dict:
    counts = {"cases": 0, "exception": 0, "warning": 0, "nan": 0, "unclosed": 0, "area": 0}
    failures = []
    for case in all_cases:
        counts["cases"] += 1
        problems = check(case)
        for p in problems:
            counts[p.split(":")[0]] += 1
        if problems:
            failures.append((case, problems))
    if verbose:
        for case, problems in failures[:20]:
            print(
                f"  {case.source} {case.robot.name!r} rpy={case.rpy} z={case.z!r} "
                f"({case.kind}): {problems}"
            )
    counts["failing cases"] = len(failures)
    return counts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    all_cases = cases(args.cases, args.seed)
    kinds = {
        k: sum(c.kind == k for c in all_cases)
        for k in ("face", "end", "extent", "change", "uniform")
    }
    sources = {}
    for c in all_cases:
        sources[c.source] = sources.get(c.source, 0) + 1
    print(f"{len(all_cases)} cases: heights {kinds}; sources {sources}")
    counts = run(all_cases)
    print("| " + " | ".join(counts) + " | seconds |")
    print("|" + "---:|" * (len(counts) + 1))
    print(
        "| " + " | ".join(str(v) for v in counts.values()) + f" | {time.perf_counter() - t0:.0f} |"
    )
    return 1 if counts["failing cases"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
