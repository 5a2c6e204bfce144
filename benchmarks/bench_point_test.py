"""Point-test throughput: poses per second of each wrench-closure method, one core.

Prints a markdown table of poses/s for m = 7, 8, 10, 12 for the three methods of
``wrench_closure`` (null space, Theorem 1 hyperplanes, LP) with the wrench matrix built
inside the timing, plus a numpy baseline: ``wrench_matrix`` and a batched
``np.linalg.svd`` null space (for m = 7 with the sign test on the null vector; for m >= 8
the SVD alone, without any half-space test, so a lower bound on its cost).

Each entry is the median of several repeats; the LP is timed on a few hundred poses.
Robots: base anchors near the corners of a unit box (jittered, extra anchors uniform),
attachments within 0.2 m, the first seed with 25-75% of the positions inside; positions
uniform in the central [0.25, 0.75]^3, identity orientation.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_point_test.py
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from itertools import product  # noqa: E402

import numpy as np  # noqa: E402

from cdpr_design import Robot, wrench_closure, wrench_matrix  # noqa: E402

CORNERS = (np.array(list(product((-1.0, 1.0), repeat=3))) + 1.0) / 2.0


def robot(m: int) -> Robot:
    """The first seeded random robot with 25-75% of the benchmark positions inside."""
    probe = np.random.default_rng(1).uniform(0.25, 0.75, (2000, 3))
    for seed in range(1000):
        rng = np.random.default_rng(seed)
        base = rng.uniform(0.0, 1.0, (m, 3))
        k = min(m, 8)
        base[:k] = np.clip(
            CORNERS[rng.permutation(8)[:k]] + rng.uniform(-0.1, 0.1, (k, 3)), 0.0, 1.0
        )
        r = Robot(
            base=base, platform=rng.uniform(-0.2, 0.2, (m, 3)), name=f"bench m={m} seed={seed}"
        )
        if 0.25 <= wrench_closure(r, probe).mean() <= 0.75:
            return r
    raise RuntimeError(f"no benchmark robot found for m={m}")


def svd_baseline(r: Robot, p: np.ndarray) -> np.ndarray:
    W = wrench_matrix(r, p, moment_scale=r.platform_scale)
    _, s, vt = np.linalg.svd(W)  # full V: rows 6.. span the null space
    full_rank = s[:, -1] > 1e-10 * s[:, 0]
    if r.m == 7:
        t = vt[:, 6, :]
        return full_rank & (np.all(t > 0, axis=1) | np.all(t < 0, axis=1))
    return full_rank


def rate(fn, n: int, repeats: int) -> float:
    fn()  # warm up: imports, caches, LP compilation
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return n / float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cables", type=int, nargs="+", default=[7, 8, 10, 12])
    parser.add_argument("--poses", type=int, default=200_000, help="poses for the null-space test")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    args = parser.parse_args()
    if not args.no_pin and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})

    sizes = {"nullspace": args.poses, "hyperplane": 4000, "lp": 300, "svd": 20_000}
    rows = {name: [] for name in ("nullspace", "hyperplane", "lp", "svd")}
    inside = []
    for m in args.cables:
        r = robot(m)
        rng = np.random.default_rng(1)
        p_all = rng.uniform(0.25, 0.75, (args.poses, 3))
        inside.append(wrench_closure(r, p_all).mean())
        for method in ("nullspace", "hyperplane", "lp"):
            n = (
                min(sizes[method], args.poses)
                if method != "hyperplane"
                else max(500, sizes[method] // (m - 6) ** 2)
            )
            p = p_all[:n]
            reps = args.repeats if method != "lp" else 3
            rows[method].append(rate(lambda: wrench_closure(r, p, method=method), n, reps))
        p = p_all[: sizes["svd"]]
        rows["svd"].append(rate(lambda: svd_baseline(r, p), len(p), args.repeats))

    labels = {
        "nullspace": 'null space (`method="nullspace"`)',
        "hyperplane": 'Theorem 1 hyperplanes (`"hyperplane"`)',
        "lp": 'LP, cvxpy + Clarabel (`"lp"`)',
        "svd": "numpy batched SVD null space (baseline)",
    }
    print(
        "Point test, poses/s on one core (W built inside the timing), median of "
        f"{args.repeats} repeats"
    )
    print(
        f"python {platform.python_version()}, numpy {np.__version__}, "
        f"{platform.processor() or platform.machine()}"
    )
    print()
    print("| method | " + " | ".join(f"m = {m}" for m in args.cables) + " |")
    print("|---|" + "---:|" * len(args.cables))
    for key, values in rows.items():
        print(f"| {labels[key]} | " + " | ".join(f"{v:,.0f}" for v in values) + " |")
    print("| fraction of poses inside | " + " | ".join(f"{f:.2f}" for f in inside) + " |")


if __name__ == "__main__":
    main()
