"""Same input, same area: the tracer under different BLAS kernels and thread counts.

Run: ``.venv/bin/python benchmarks/determinism.py [--cases 300] [--seed 0]``

Another machine of this class differs from this one mainly in the BLAS/LAPACK kernels
numpy's OpenBLAS picks for its CPU (``det``, ``lstsq``, ``eigvals`` round differently) and
in the thread count.  OpenBLAS's ``OPENBLAS_CORETYPE`` forces a kernel family, so each
configuration below stands for another machine.  The robustness harness's cases are
traced in a fresh process per configuration; the areas must agree to 1e-12 relative
(absolute 1e-12 of the bounds' area for empty or tiny cross-sections).  Prints the
largest difference and the cases beyond the bar; exit status 1 when there is one.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
#: (threads, core type): this machine's default, 2 threads, and three older kernel families.
CONFIGS = (("1", None), ("2", None), ("1", "Haswell"), ("1", "Sandybridge"), ("1", "Nehalem"))
REL = 1e-12


def areas(n: int, seed: int) -> list[tuple[float, float]]:
    """(area, bounds area) of the first n robustness cases, in this process."""
    sys.path.insert(0, str(HERE))
    import robustness

    from cdpr_design import rpy, trace_slice

    out = []
    for c in robustness.cases(n, seed):
        s = trace_slice(c.robot, c.z, rpy(*c.rpy))
        b = s.bounds
        out.append((s.area, (b[1] - b[0]) * (b[3] - b[2])))
    return out


def run_config(threads: str, core: str | None, n: int, seed: int) -> list:
    env = dict(os.environ, OPENBLAS_NUM_THREADS=threads, OMP_NUM_THREADS=threads)
    env.pop("OPENBLAS_CORETYPE", None)
    if core:
        env["OPENBLAS_CORETYPE"] = core
    cmd = [sys.executable, __file__, "--child", "--cases", str(n), "--seed", str(seed)]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def compare(n: int, seed: int, configs=CONFIGS) -> tuple[float, list]:
    """Largest relative area difference over the configurations, and the cases beyond REL."""
    results = [run_config(t, c, n, seed) for t, c in configs]
    worst, bad = 0.0, []
    for k in range(n if results and len(results[0]) >= n else len(results[0])):
        vals = [r[k][0] for r in results]
        scale = max(max(abs(v) for v in vals), REL * results[0][k][1])
        diff = (max(vals) - min(vals)) / scale if scale > 0 else 0.0
        worst = max(worst, diff)
        if diff > REL:
            bad.append((k, vals))
    return worst, bad


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        print(json.dumps(areas(args.cases, args.seed)))
        return 0
    worst, bad = compare(args.cases, args.seed)
    print(f"{args.cases} cases x {len(CONFIGS)} configurations {CONFIGS}: largest relative area difference "
          f"{worst:.3g}; {len(bad)} beyond {REL:g}")
    for k, vals in bad[:10]:
        print(f"  case {k}: {vals}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
