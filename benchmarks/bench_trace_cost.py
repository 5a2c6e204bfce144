"""Per-cross-section cost of the tracer (median of 21 heights, per-orientation setup outside the
timing).

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_trace_cost.py``
"""

import time

import numpy as np

from cdpr_design import library, rpy
from cdpr_design.section import trace_slice
from cdpr_design.testing.robots import perturbed_robot

ip = library.load("IPAnema 2")
pert = perturbed_robot()
for name, robot, R, zs in [
    ("IPAnema 2 rpy(10,0,0)", ip, rpy(10, 0, 0), np.linspace(0.5, 4.5, 21)),
    ("IPAnema 2 rpy(0,5,0)", ip, rpy(0, 5, 0), np.linspace(0.5, 4.5, 21)),
    ("perturbed cross_8", pert, np.eye(3), np.linspace(-0.8, 0.8, 21)),
]:
    trace_slice(
        robot, float(zs[0]) + 1e-3, R, prune=False
    )  # per-orientation setup outside the timing
    ts = []
    for z in zs:
        t0 = time.perf_counter()
        trace_slice(robot, float(z), R, prune=False)
        ts.append(time.perf_counter() - t0)
    print(
        f"{name}: median {np.median(ts) * 1e3:.1f} ms, min {np.min(ts) * 1e3:.1f}, max "
        f"{np.max(ts) * 1e3:.1f}"
    )
