"""Same input, same area: the tracer under different BLAS kernels and thread counts.

Run: ``.venv/bin/python benchmarks/determinism.py [--cases 300] [--seed 0]``

The robustness harness's cases are traced in a fresh process per configuration of
:data:`cdpr_design.testing.determinism.CONFIGS` (this machine's default, 2 threads, three
older OpenBLAS kernel families, numpy without AVX-512: each stands for another machine of
this class); the areas must agree to 1e-12 relative (absolute 1e-12 of the bounds' area
for empty or tiny cross-sections).  Prints the largest difference and the cases beyond
the bar; exit status 1 when there is one.  tests/section/test_determinism.py runs 30
cases under three configurations.
"""

from __future__ import annotations

import argparse

from cdpr_design.testing.determinism import CONFIGS, REL, compare


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    worst, bad = compare(args.cases, args.seed)
    print(
        f"{args.cases} cases x {len(CONFIGS)} configurations {CONFIGS}: largest relative area "
        f"difference {worst:.3g}; {len(bad)} beyond {REL:g}"
    )
    for k, vals in bad[:10]:
        print(f"  case {k}: {vals}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
