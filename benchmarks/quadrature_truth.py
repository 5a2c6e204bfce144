"""The volume's error estimate against its true error, on designs the cable-count study draws.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/quadrature_truth.py [--designs 8:1 10:2
...] [--tol 1e-3] [--reference 1e-5]``

Each design (``m:k``, the k-th drawn by :func:`cdpr_design.testing.robots.sampled_designs`) is
evaluated as a compare_cable_counts trial is (``evaluate_workspace(robot, tol=tol,
margin_samples=0)``) and again at the reference tolerance.  Prints one markdown row per
design: cross-sections, volume, the evaluator's error estimate, the true error (against
the reference volume) and their ratio.  Exit status 1 when a true error exceeds the
estimate plus the reference's own estimate (the estimate does not bound it).  References
at m = 12 are slow.
"""

from __future__ import annotations

import argparse
import sys
import time

from cdpr_design import evaluate_workspace
from cdpr_design.testing.robots import sampled_designs

DESIGNS = ("8:1", "8:4", "9:2", "10:2", "11:1", "12:1")


def _design(text: str):
    try:
        m, k = (int(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected m:k (cable count, design number), got {text!r}"
        ) from None
    if not 7 <= m <= 12 or k < 1:
        raise argparse.ArgumentTypeError(f"expected 7 <= m <= 12 and k >= 1, got {text!r}")
    return m, k


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=_design, nargs="+", default=[_design(d) for d in DESIGNS])
    ap.add_argument("--tol", type=float, default=1e-3)
    ap.add_argument("--reference", type=float, default=1e-5)
    args = ap.parse_args(argv)
    if not 0 < args.reference < args.tol < 1:
        ap.error(f"expected 0 < --reference < --tol < 1, got {args.reference:g} and {args.tol:g}")
    print(
        f"| design | cross-sections | volume [m³] at tol {args.tol:g} | estimate [m³] | true "
        f"error [m³] | estimate / true | reference [m³] at {args.reference:g} | seconds |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    short = 0
    for m, k in args.designs:
        robot = sampled_designs(m, k)[k - 1]
        t0 = time.perf_counter()
        w = evaluate_workspace(robot, None, tol=args.tol, margin_samples=0)
        seconds = time.perf_counter() - t0
        ref = evaluate_workspace(robot, None, tol=args.reference, margin_samples=0)
        true = abs(w.volume - ref.volume)
        short += true > w.volume_error + ref.volume_error
        ratio = w.volume_error / true if true > 0 else float("inf")
        print(
            f"| {m} cables #{k} | {w.evaluations} | {w.volume:.10g} | {w.volume_error:.3g} | "
            f"{true:.3g} | {ratio:.3g} | {ref.volume:.10g} ± {ref.volume_error:.2g} | "
            f"{seconds:.2f} |",
            flush=True,
        )
    return 1 if short else 0


if __name__ == "__main__":
    sys.exit(main())
