"""Cross-section tracer benchmark: exact arcs against grid classification, one run.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_slice.py``
Prints a markdown table of median seconds per cross-section (5 repeats) for generic
(perturbed, so the curves are true cubics) robots at a tilted orientation, m = 7, 8,
10, 12, and the seconds and area error of grid classification with the fast point test
at 100², 200², 400² on the 8-cable case.
"""

from __future__ import annotations

import os
import statistics
import time

from cdpr_design import rpy, trace_slice
from cdpr_design.testing.reference import grid_area
from cdpr_design.testing.robots import generic_robot


def timed(fn, repeats=5):
    out, times = None, []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, statistics.median(times)


def main():
    R = rpy(4.0, -3.0, 8.0)
    z = 3.0
    rows = []
    print(
        f"machine: {os.cpu_count()} cores; "
        f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}"
    )
    # m = 12 exhaustive (924 curves, ~426,000 pairs) is left out: too large to arrange whole
    for m, prune, reps in (
        (7, False, 5),
        (8, False, 5),
        (10, False, 1),
        (10, True, 3),
        (12, True, 1),
    ):
        robot = generic_robot(m)
        sl, sec = timed(lambda: trace_slice(robot, z, R, prune=prune), reps)
        rows.append(
            (
                f"exact tracer, m = {m}" + (" (pruned)" if prune else ""),
                sec,
                sl.area,
                sl.arrangement.n_components,
                len(sl.arrangement.intersections),
                sl.dangling,
            )
        )
        print(rows[-1], flush=True)
    robot = generic_robot(8)
    exact = trace_slice(robot, z, R, prune=False)
    grid_rows = []
    for n in (100, 200, 400):
        area, sec = timed(lambda: grid_area(robot, z, R, exact.bounds, n), 3)
        grid_rows.append((n, sec, area, abs(area - exact.area) / exact.area))
    print()
    print("| method | median s / cross-section | area [m²] | curves | special points | dangling |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, sec, area, nc, npts, dang in rows:
        print(f"| {name} | {sec:.3f} | {area:.10g} | {nc} | {npts} | {dang} |")
    print()
    print("| grid (m = 8, fast point test) | median s | area [m²] | relative error vs exact |")
    print("|---|---:|---:|---:|")
    for n, sec, area, err in grid_rows:
        print(f"| {n}×{n} | {sec:.3f} | {area:.10g} | {err:.2e} |")


if __name__ == "__main__":
    main()
