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

import numpy as np

from cdpr_design import Robot, rpy, trace_slice, wrench_closure


def generic_robot(m: int, seed: int = 1) -> Robot:
    """An IPAnema-2-like robot with m cables (7..12), every point perturbed (seeded).

    The perturbation (5 cm on the anchors, 1 cm on the attachments) breaks the symmetry,
    so the curves are true cubics.
    """
    rng = np.random.default_rng(seed)
    ip = Robot.named("IPAnema 2")
    extra_base = np.array([[0.0, 3.0, 5.0], [0.0, -3.0, 1.0], [4.0, 0.0, 5.0], [-4.0, 0.0, 1.0]])
    extra_plat = np.array([[0.0, 0.125, 0.25], [0.0, -0.1, 0.75], [0.65, 0.0, 0.25], [-0.75, 0.0, 0.75]])
    if m == 7:
        base, plat = ip.base[[0, 1, 2, 3, 4, 5, 6]], ip.platform[[0, 1, 2, 3, 4, 5, 6]]
        base = np.vstack([base[:6], [[-4.0, -3.0, 1.0]]])
        plat = np.vstack([plat[:6], [[-0.75, -0.1, 0.75]]])
    else:
        base = np.vstack([ip.base, extra_base[: m - 8]])
        plat = np.vstack([ip.platform, extra_plat[: m - 8]])
    base = base + rng.normal(0, 0.05, base.shape)
    plat = plat + rng.normal(0, 0.01, plat.shape)
    return Robot(base=base, platform=plat, name=f"perturbed IPAnema 2, m={m}")


def timed(fn, repeats=5):
    out, times = None, []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, statistics.median(times)


def grid_area(robot, z, R, bounds, n):
    xs = np.linspace(bounds[0], bounds[1], n + 1)
    ys = np.linspace(bounds[2], bounds[3], n + 1)
    X, Y = np.meshgrid((xs[:-1] + xs[1:]) / 2, (ys[:-1] + ys[1:]) / 2, indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
    inside = wrench_closure(robot, P, R)
    return inside.mean() * (bounds[1] - bounds[0]) * (bounds[3] - bounds[2])


def main():
    R = rpy(4.0, -3.0, 8.0)
    z = 3.0
    rows = []
    print(f"machine: {os.cpu_count()} cores; OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")
    # m = 12 exhaustive (924 curves, ~426,000 pairs) is left out: it needs several GB and minutes
    for m, prune, reps in ((7, False, 5), (8, False, 5), (10, False, 1), (10, True, 3), (12, True, 1)):
        robot = generic_robot(m)
        sl, sec = timed(lambda: trace_slice(robot, z, R, prune=prune), reps)
        rows.append((f"exact tracer, m = {m}" + (" (pruned)" if prune else ""), sec, sl.area, sl.arrangement.n_components,
                     len(sl.arrangement.intersections), sl.dangling))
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
