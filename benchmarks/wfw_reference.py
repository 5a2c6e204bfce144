"""Exact WFW cross-sections of real robots against two references that share no code with them.

For each robot and height: the exact cross-section (``trace_wfw_slice``, arcs, given the
WCW cross-section as ``slice --wrench-set`` does), the row-wise path (``method="rows"``)
at tol 1e-10, and Monte Carlo over the bounds with the LP
(:func:`cdpr_design.testing.wfw_cases.lp_slack`, cvxpy) deciding each sample: the area
estimate with its standard error, and the samples the arcs' region classifies otherwise
than the LP (beyond the LP's sign tolerance, 1e-6 of the tension range).

Cases: IPAnema 2 with ``examples/wrench_set.toml`` at z = 3 m, at its flat faces and
1e-9 m beside them, near the ends of its z bound and tilted by rpy (5, -5, 5) deg; WireX's
IPAnema 1 design ([1, 10] N, no wrench, no weight) at several heights.  Writes
``benchmarks/results/wfw_reference.json``.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/wfw_reference.py [--samples 800]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
JSON_DEFAULT = HERE / "results" / "wfw_reference.json"


def cases():
    """(label, robot, rpy, z, wrench set, options) of every case (module docstring)."""
    from cdpr_design import library, rpy
    from cdpr_design.section.minors import face_heights
    from cdpr_design.testing.robots import wirex_ipanema1
    from cdpr_design.wfw import WrenchSet

    ip2 = library.load("IPAnema 2")
    example = WrenchSet.from_toml(ROOT / "examples" / "wrench_set.toml")
    a = ip2.base - ip2.platform
    lo, hi = float(a[:, 2].min()), float(a[:, 2].max())
    zs = [
        3.0,
        lo + 1e-9 * (hi - lo),
        lo + 1e-3 * (hi - lo),
        hi - 1e-3 * (hi - lo),
        hi - 1e-9 * (hi - lo),
    ]
    for c, _ in face_heights(ip2, rpy(0, 0, 0)):
        zs += [c, c - 1e-9, c + 1e-9]
    out = [(f"IPAnema 2, z = {z:.12g}", ip2, (0.0, 0.0, 0.0), float(z), example, {}) for z in zs]
    out += [
        (f"IPAnema 2 rpy (5, -5, 5), z = {z:g}", ip2, (5.0, -5.0, 5.0), z, example, {})
        for z in (1.5, 3.0)
    ]
    wx = wirex_ipanema1()
    out += [
        (f"WireX IPAnema 1, z = {z:g}", wx, (0.0, 0.0, 0.0), z, WrenchSet(), {"mass": 0.0})
        for z in (0.05, 0.5, 1.0, 1.5, 1.95)
    ]
    return out


def measure(label, robot, angles, z, ws, options, samples: int, rng) -> dict:
    import shapely

    from cdpr_design import rpy, trace_slice
    from cdpr_design.testing.wfw_cases import lp_slack
    from cdpr_design.wfw.capacity import margin_inputs
    from cdpr_design.wfw.section import seed_contains_wfw, trace_wfw_slice

    R = rpy(*angles)
    wcw = (
        trace_slice(robot, z, R)
        if seed_contains_wfw(robot, ws, mass=options.get("mass"))
        else None
    )
    t = time.perf_counter()
    s = trace_wfw_slice(robot, z, R, ws, wcw=wcw, **options)
    seconds = time.perf_counter() - t
    r = trace_wfw_slice(robot, z, R, ws, wcw=wcw, method="rows", tol=1e-10, **options)
    b = s.bounds
    pts = rng.uniform([b[0], b[2]], [b[1], b[3]], (samples, 2))
    slack = lp_slack(robot, ws, z, R, pts, mass=options.get("mass"))
    t_min, t_max, *_ = margin_inputs(robot, ws, None, options.get("mass"), None, None)
    decided = np.abs(slack) > 1e-6 * float(np.max(t_max - t_min))
    inside = shapely.contains_xy(s.dense_geometry(), pts[:, 0], pts[:, 1])
    box = (b[1] - b[0]) * (b[3] - b[2])
    p = float(np.mean(slack > 0))
    mc, mc_err = p * box, float(np.sqrt(p * (1 - p) / samples)) * box
    return {
        "case": label,
        "z": z,
        "arcs_area": s.area,
        "arcs_seconds": seconds,
        "unclosed": s.unclosed,
        "arcs": len(s.arcs),
        "rows_area": r.area,
        "rows_area_error": r.area_error,
        "rel_difference_from_rows": abs(s.area - r.area) / r.area
        if r.area > 0
        else abs(s.area - r.area),
        "mc_area": mc,
        "mc_standard_error": mc_err,
        "mc_sigmas": abs(s.area - mc) / mc_err if mc_err > 0 else None,
        "samples": samples,
        "undecided_by_lp": int(np.sum(~decided)),
        "misclassified": int(np.sum(decided & ((slack > 0) != inside))),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=800, help="Monte Carlo samples per case")
    ap.add_argument("--json", type=Path, default=JSON_DEFAULT)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    rows = []
    print(
        "| case | arcs m² | rows rel. diff | Monte Carlo m² (σ) | misclassified "
        "|\n|---|---|---|---|---|"
    )
    for c in cases():
        rows.append(measure(*c, args.samples, rng))
        q = rows[-1]
        print(
            f"| {q['case']} | {q['arcs_area']:.12g} | {q['rel_difference_from_rows']:.2e} | "
            f"{q['mc_area']:.5g} ({q['mc_standard_error']:.2g}) | {q['misclassified']} of "
            f"{q['samples'] - q['undecided_by_lp']} |",
            flush=True,
        )
    summary = {
        "cases": len(rows),
        "unclosed": sum(q["unclosed"] for q in rows),
        "max_rel_difference_from_rows": max(q["rel_difference_from_rows"] for q in rows),
        "max_mc_sigmas": max(q["mc_sigmas"] or 0.0 for q in rows),
        "misclassified": sum(q["misclassified"] for q in rows),
        "samples_decided": sum(q["samples"] - q["undecided_by_lp"] for q in rows),
    }
    print(json.dumps(summary, indent=1))
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(
        json.dumps({"summary": summary, "rows": rows}, indent=1, default=float) + "\n"
    )
    return 1 if summary["misclassified"] or summary["unclosed"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
