"""WFW point test: poses/s of the compiled and numpy capacity margins and of the LP reference.

OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_wfw.py
"""

from __future__ import annotations

import time

import numpy as np

from cdpr_design import library, wrench_matrix
from cdpr_design.closure.lp import lp_tension_margin
from cdpr_design.wfw import WrenchSet, zonotope_margin
from cdpr_design.wfw.capacity import _setup


def rate(fn, n):
    fn(min(n, 4))  # compile / warm up
    t = time.perf_counter()
    fn(n)
    return n / (time.perf_counter() - t)


def main():
    ws = WrenchSet(force=[[-20, 20]] * 3, moment=[[-2, 2]] * 3)
    print(f"{'robot':<34} {'m':>2} {'compiled/s':>11} {'numpy/s':>9} {'LP/s':>6}")
    for name in ("Example spatial basic_7_cables", "IPAnema 2", "Example spatial cross_8_cables"):
        robot = library.load(name)
        lo, hi = robot.frame_box
        p = lo + (hi - lo) * np.random.default_rng(0).random((20000, 3))
        t_min, t_max, c, h, L = _setup(robot, ws, None, None, None, None)
        W = wrench_matrix(robot, p, None, moment_scale=L)
        V = ws.vertices(robot) * np.array([1, 1, 1, 1 / L, 1 / L, 1 / L])
        comp = rate(lambda n: zonotope_margin(W[:n], t_min, t_max, c, h, compiled=True), 20000)
        nump = rate(lambda n: zonotope_margin(W[:n], t_min, t_max, c, h, compiled=False), 2000)
        lp = rate(lambda n: lp_tension_margin(W[:n], t_min, t_max, V), 40)
        print(f"{name:<34} {robot.m:>2} {comp:>11,.0f} {nump:>9,.0f} {lp:>6,.0f}")


if __name__ == "__main__":
    main()
