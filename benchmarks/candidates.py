"""Candidate curves against the exhaustive arrangement: the same cross-sections.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/candidates.py
[--cases 300] [--sets 40] [--large 12] [--ends 4]``

``trace_slice(..., prune=True)`` arranges only the curves that carry the boundary on test
lines, checked for completeness (:func:`cdpr_design.section.candidates.candidate_arrangement`); the
reference is the arrangement of every curve (``prune=False``).  A case passes when both
have the same area (to 1e-10 relative), the same loops (count, holes) and the same arcs
(kind, 6-sets, place) longer than ``SHORT`` of the bounds
(:func:`cdpr_design.testing.harness.differences`).

Cases (:mod:`cdpr_design.testing.cases`): the robustness harness's (m <= 9); ``--large``
cases with m = 10..12 (library and perturbed; slow to arrange exhaustively) and the
z-extent ends of ``--ends`` of them (small cross-sections); ``--sets`` orientation-set
cross-sections (study designs under their study's set and IPAnema 2 under tilt 5 and 10,
at uniform heights and at the set's z-extent ends, each traced exhaustively over the
union of the orientations' curves).  Exit status 1 when any case differs.
tests/section/test_candidates.py runs a 200-case subset and recorded m = 10..12 cases.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from cdpr_design import rpy
from cdpr_design.testing.cases import cases as robustness_cases
from cdpr_design.testing.cases import extent_end_cases, large_cases, set_cases
from cdpr_design.testing.harness import compare


def run(cases, verbose: bool = True) -> tuple[int, list]:
    failures = []
    for source, robot, R, z in cases:
        try:
            problems = compare(robot, z, R)
        except Exception as exc:  # noqa: BLE001 - every failure is a finding
            problems = [f"exception: {type(exc).__name__}: {exc}"]
        if problems:
            failures.append((source, robot.name, z, problems))
            if verbose:
                print(
                    f"  {source} {robot.name!r} z={z!r} m={robot.m} "
                    f"orientations={np.shape(R)[0] if np.ndim(R) == 3 else 1}: {problems[:3]}",
                    flush=True,
                )
    return len(cases), failures


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=300, help="single-orientation cases with m <= 9")
    ap.add_argument("--large", type=int, default=12, help="cases with m = 10..12")
    ap.add_argument(
        "--ends",
        type=int,
        default=4,
        help="m = 10..12 robots whose z-extent ends (small cross-sections, 1e-9 inside) are cases",
    )
    ap.add_argument("--sets", type=int, default=40, help="orientation-set cases")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    rows = []
    for label, make in (
        (
            "m <= 9",
            lambda: [
                (c.source, c.robot, rpy(*c.rpy), c.z)
                for c in robustness_cases(args.cases, args.seed)
            ],
        ),
        ("m = 10..12", lambda: large_cases(args.large, args.seed)),
        ("m = 10..12, z-extent ends", lambda: extent_end_cases(args.ends, args.seed)),
        ("orientation sets", lambda: set_cases(args.sets, args.seed)),
    ):
        t0 = time.perf_counter()
        n, failures = run(make())
        rows.append((label, n, len(failures), time.perf_counter() - t0))
    print("| cases | count | differ | seconds |\n|---|---:|---:|---:|")
    for label, n, bad, sec in rows:
        print(f"| {label} | {n} | {bad} | {sec:.0f} |")
    return 1 if any(r[2] for r in rows) else 0


if __name__ == "__main__":
    raise SystemExit(main())
