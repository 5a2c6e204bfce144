"""Workspace volume: the exact evaluator beside Monte Carlo and a 3-D grid, in one run.

For 'IPAnema 2' (identity) and a perturbed crossed 8-cable robot (true cubic curves):

* ``evaluate_workspace`` at tol 1e-4 and 1e-6: median seconds of 3 repeats, the
  achieved relative error against a reference run at tol 1e-8, and the evaluator's own
  error estimate;
* Monte Carlo with the null-space point test, uniform in the box of the points
  ``A_i - b_i`` (which contains the WCW), 10^4, 10^5, 10^6 samples: seconds, error
  ``|V_mc - V_ref|`` and its standard error sigma;
* a midpoint grid of n^3 cells over the same box, n = 25, 50, 100: seconds and error;

and the 7-orientation set 'tilt:5' on 'IPAnema 2' at tol 1e-4 with 1 and 2 worker
processes (one run each).  Prints markdown tables.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_volume.py [--quick]

``--quick`` uses one repeat and skips the orientation set.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import logging  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from cdpr_design import Robot, evaluate_workspace, library, wrench_closure  # noqa: E402
from cdpr_design.testing.robots import perturbed_robot  # noqa: E402


def timed(fn, repeats: int):
    """(median seconds, last result)."""
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def hull_box(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    a = robot.base - robot.platform
    return a.min(axis=0), a.max(axis=0)


def monte_carlo(robot: Robot, n: int, seed: int = 0) -> tuple[float, float]:
    lo, hi = hull_box(robot)
    p = np.random.default_rng(seed).uniform(lo, hi, (n, 3))
    frac = wrench_closure(robot, p).mean()
    box = float(np.prod(hi - lo))
    return frac * box, box * math.sqrt(frac * (1 - frac) / n)


def grid(robot: Robot, n: int) -> float:
    lo, hi = hull_box(robot)
    h = (hi - lo) / n
    axes = [lo[k] + h[k] * (np.arange(n) + 0.5) for k in range(3)]
    X, Y = np.meshgrid(axes[0], axes[1], indexing="ij")
    xy = np.column_stack([X.ravel(), Y.ravel()])
    count = sum(
        int(wrench_closure(robot, np.column_stack([xy, np.full(len(xy), z)])).sum())
        for z in axes[2]
    )
    return count * float(np.prod(h))


def bench_robot(robot: Robot, repeats: int) -> list[str]:
    t_ref = time.perf_counter()
    ref = evaluate_workspace(robot, tol=1e-8, margin_samples=0)
    t_ref = time.perf_counter() - t_ref
    v_ref = ref.volume
    rows = [
        f"\n### {robot.name}: V_ref = {v_ref:.10g} m³ (tol 1e-8 run: {t_ref:.1f} s, "
        f"{ref.evaluations} cross-sections, estimated error {ref.volume_error / v_ref:.1e})\n",
        "| method | setting | seconds | relative error vs V_ref | error estimate (relative) "
        "| cross-sections / samples |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for tol in (1e-4, 1e-6):
        sec, ws = timed(lambda: evaluate_workspace(robot, tol=tol, margin_samples=0), repeats)
        rows.append(
            f"| exact (evaluate_workspace) | tol {tol:g} | {sec:.2f} | "
            f"{abs(ws.volume - v_ref) / v_ref:.1e} | {ws.volume_error / ws.volume:.1e} | "
            f"{ws.evaluations} |"
        )
    for n in (10**4, 10**5, 10**6):
        sec, (v, sigma) = timed(lambda: monte_carlo(robot, n), repeats)
        rows.append(
            f"| Monte Carlo | {n:.0e} samples | {sec:.2f} | {abs(v - v_ref) / v_ref:.1e} | "
            f"σ = {sigma / v_ref:.1e} | {n} |"
        )
    for n in (25, 50, 100):
        sec, v = timed(lambda: grid(robot, n), repeats)
        rows.append(
            f"| 3-D grid | {n}³ cells | {sec:.2f} | {abs(v - v_ref) / v_ref:.1e} | — | {n**3} |"
        )
    return rows


def bench_set() -> list[str]:
    robot = library.load("IPAnema 2")
    rows = [
        "\n### 'tilt:5' (7 orientations) on IPAnema 2, tol 1e-4, one run each\n",
        "| workers | seconds | set volume [m³] | estimated error (relative) | cross-sections |",
        "|---:|---:|---:|---:|---:|",
    ]
    vols = []
    for workers in (1, 2):
        sec, ws = timed(
            lambda: evaluate_workspace(
                robot, "tilt:5", tol=1e-4, margin_samples=0, workers=workers
            ),
            1,
        )
        vols.append(ws.volume)
        rows.append(
            f"| {workers} | {sec:.1f} | {ws.volume:.8g} | {ws.volume_error / ws.volume:.1e} "
            f"| {ws.evaluations} |"
        )
    rows.append(f"\nworkers=2 volume identical to workers=1: {vols[0] == vols[1]}")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat, no orientation set")
    args = parser.parse_args()
    logging.basicConfig(level=logging.ERROR)
    repeats = 1 if args.quick else 3
    print(
        f"# Workspace volume benchmark\n\n{platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}; "
        f"median of {repeats} repeat(s)"
    )
    for robot in (library.load("IPAnema 2"), perturbed_robot()):
        print("\n".join(bench_robot(robot, repeats)), flush=True)
    if not args.quick:
        print("\n".join(bench_set()), flush=True)


if __name__ == "__main__":
    main()
