"""Same input, same area: the tracer under different BLAS kernels and thread counts.

Run: ``.venv/bin/python benchmarks/determinism.py [--cases 300] [--seed 0]``

Another machine of this class differs from this one in the BLAS/LAPACK kernels numpy's
OpenBLAS picks for its CPU (``det``, ``lstsq``, ``eigvals``, ``@`` round differently), in
the SIMD paths of numpy's own functions (``exp``, ``log``, ``arctan2``, ``power`` differ
without AVX-512) and in the thread count.  ``OPENBLAS_CORETYPE`` forces a kernel family and
``NPY_DISABLE_CPU_FEATURES`` switches SIMD paths off, so each configuration below stands
for another machine.  The robustness harness's cases are
traced in a fresh process per configuration; the areas must agree to 1e-12 relative
(absolute 1e-12 of the bounds' area for empty or tiny cross-sections).  Prints the
largest difference and the cases beyond the bar; exit status 1 when there is one.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
#: (threads, OpenBLAS core type, numpy SIMD features disabled): this machine's default,
#: 2 threads, three older BLAS kernel families, and numpy without AVX-512 (an AVX2 CPU).
CONFIGS = (("1", None, None), ("2", None, None), ("1", "Haswell", None), ("1", "Sandybridge", None),
           ("1", "Nehalem", None), ("1", None, "X86_V4 AVX512_ICL AVX512_SPR"))
REL = 1e-12


def areas(path: str) -> list[tuple[float, float]]:
    """(area, bounds area) of the pickled cases, in this process."""
    from cdpr_design import rpy, trace_slice

    with open(path, "rb") as fh:
        cases = pickle.load(fh)
    out = []
    for c in cases:
        s = trace_slice(c.robot, c.z, rpy(*c.rpy), prune=False)
        b = s.bounds
        out.append((s.area, (b[1] - b[0]) * (b[3] - b[2])))
    return out


def run_config(config, path: str) -> list:
    threads, core, disabled = config
    env = dict(os.environ, OPENBLAS_NUM_THREADS=threads, OMP_NUM_THREADS=threads)
    for key, value in (("OPENBLAS_CORETYPE", core), ("NPY_DISABLE_CPU_FEATURES", disabled)):
        env.pop(key, None)
        if value:
            env[key] = value
    cmd = [sys.executable, __file__, "--child", path]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def compare(n: int, seed: int, configs=CONFIGS) -> tuple[float, list]:
    """Largest relative area difference over the configurations, and the cases beyond REL."""
    sys.path.insert(0, str(HERE))
    import robustness

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "cases.pickle")
        with open(path, "wb") as fh:
            pickle.dump(robustness.cases(n, seed), fh)
        results = [run_config(c, path) for c in configs]
    worst, bad = 0.0, []
    for k in range(len(results[0])):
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
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        print(json.dumps(areas(args.child)))
        return 0
    worst, bad = compare(args.cases, args.seed)
    print(f"{args.cases} cases x {len(CONFIGS)} configurations {CONFIGS}: largest relative area difference "
          f"{worst:.3g}; {len(bad)} beyond {REL:g}")
    for k, vals in bad[:10]:
        print(f"  case {k}: {vals}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
