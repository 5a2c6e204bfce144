"""Cost of one exact volume gradient against 2 x (number of parameters) finite differences.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_gradient.py

Robots: the perturbed crossed 8-cable robot (true cubics; 48 anchor coordinates) and
IPAnema 2 (symmetric, flat ends).  Finite differences need 2 P evaluations of the volume at
a tolerance fine enough for the step (tol 1e-5, h = 4e-3 relative to the frame); their cost
is 2 P times the median time of one evaluation (3 timed), and two components are computed
to show their agreement with the gradient.  Medians of 3 gradient runs.
"""

from __future__ import annotations

import statistics
import time

from cdpr_design import evaluate_workspace, library
from cdpr_design.gradient import volume_gradient
from cdpr_design.testing.robots import perturbed_robot


def timed(fn, n=3):
    out, ts = None, []
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return out, statistics.median(ts)


def main() -> None:
    print(
        "| robot | P | gradient s (nodes) | one evaluation s (tol 1e-5) | 2P evaluations s "
        "| ratio | component: gradient / FD |"
    )
    print("|---|---:|---:|---:|---:|---:|---|")
    for robot in (perturbed_robot(), library.load("IPAnema 2")):
        ws = evaluate_workspace(robot, tol=1e-4, margin_samples=0)
        volume_gradient(robot, workspace=ws, tol=3e-3)  # JIT warm-up
        g, tg = timed(lambda: volume_gradient(robot, workspace=ws, tol=3e-3))
        _, te = timed(lambda: evaluate_workspace(robot, tol=1e-5, margin_samples=0))
        P = 6 * robot.m
        h = 4e-3 * robot.length_scale
        checks = []
        for part, i, c in (("base", 3, 1), ("platform", 0, 0)):
            vals = []
            for s in (1, -1):
                arr = getattr(robot, part).copy()
                arr[i, c] += s * h
                vals.append(
                    evaluate_workspace(
                        robot.replace(**{part: arr}), tol=1e-5, margin_samples=0
                    ).volume
                )
            checks.append(
                f"{part}[{i},{c}] {getattr(g, part)[i, c]:.5g} / "
                f"{(vals[0] - vals[1]) / (2 * h):.5g}"
            )
        print(
            f"| {robot.name} | {P} | {tg:.1f} ({g.nodes}) | {te:.1f} | {2 * P * te:.0f} | "
            f"{2 * P * te / tg:.0f}x | {'; '.join(checks)} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
