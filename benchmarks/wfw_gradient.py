"""The exact WFW volume gradient against converged central differences of WFW volumes.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/wfw_gradient.py [--quick] [--json PATH]

Robots: IPAnema 2 and IPAnema 2 with seeded noise on every anchor (5 cm) and attachment
(1 cm), both with ``examples/wrench_set.toml`` (its mass and required box).  For each, the
gradient (:func:`~cdpr_design.gradient.wfw_volume_gradient`, z quadrature tol 1e-6) is
compared with central differences of :func:`~cdpr_design.wfw.wfw_volume` at tol 1e-8 with
step h = 2e-3 m on a few coordinates, the difference taken relative to the gradient's
largest component (``agreement``) and to the component itself.  Also the time of the
gradient against one volume at tol 1e-6 (medians of ``--repeats`` runs, default 3).
Writes ``benchmarks/results/wfw_gradient.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from cdpr_design import library
from cdpr_design.gradient import wfw_volume_gradient
from cdpr_design.testing.timing import machine_label, median_time
from cdpr_design.wfw import WrenchSet, wfw_volume

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "wfw_gradient.json"
COORDS = (("base", 0, 0), ("base", 5, 2), ("platform", 1, 1), ("platform", 6, 0))


def perturbed_ipanema(seed: int = 7):
    ref = library.load("IPAnema 2")
    rng = np.random.default_rng(seed)
    return ref.replace(
        base=ref.base + rng.normal(0.0, 0.05, ref.base.shape),
        platform=ref.platform + rng.normal(0.0, 0.01, ref.platform.shape),
        name=f"perturbed IPAnema 2 (seed {seed})",
    )


def moved(robot, part, i, c, h):
    arr = getattr(robot, part).copy()
    arr[i, c] += h
    return robot.replace(**{part: arr})


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="two coordinates per robot")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs (median)")
    ap.add_argument("--fd-tol", type=float, default=1e-8)
    ap.add_argument("--grad-tol", type=float, default=1e-6)
    ap.add_argument("--step", type=float, default=2e-3)
    ap.add_argument("--json", type=Path, default=OUT, metavar="PATH", help="output file")
    args = ap.parse_args()
    ws = WrenchSet.from_toml(ROOT / "examples" / "wrench_set.toml")
    repeats = args.repeats
    coords = COORDS[:2] if args.quick else COORDS
    rows = []
    for robot in (library.load("IPAnema 2"), perturbed_ipanema()):
        t_vol, vol = median_time(lambda: wfw_volume(robot, None, ws, tol=1e-6), repeats)
        t_grad, g = median_time(
            lambda: wfw_volume_gradient(robot, None, ws, workspace=vol, tol=args.grad_tol),
            repeats,
        )
        scale = float(max(np.abs(g.base).max(), np.abs(g.platform).max()))
        checks = []
        for part, i, c in coords:
            h = args.step
            vp = wfw_volume(moved(robot, part, i, c, h), None, ws, tol=args.fd_tol)
            vm = wfw_volume(moved(robot, part, i, c, -h), None, ws, tol=args.fd_tol)
            fd = (vp.volume - vm.volume) / (2 * h)
            value = float(getattr(g, part)[i, c])
            checks.append(
                {
                    "coordinate": f"{part}[{i},{c}]",
                    "gradient": value,
                    "central_difference": fd,
                    "fd_noise": (vp.volume_error + vm.volume_error) / (2 * h),
                    "difference_over_scale": abs(value - fd) / scale,
                    "difference_over_component": abs(value - fd) / max(abs(fd), 1e-300),
                }
            )
            print(robot.name, checks[-1], flush=True)
        rows.append(
            {
                "robot": robot.name,
                "volume": vol.volume,
                "gradient_volume": g.volume,
                "gradient_nodes": g.nodes,
                "gradient_singular": g.singular,
                "gradient_scale": scale,
                "agreement": max(r["difference_over_scale"] for r in checks),
                "seconds_gradient": t_grad,
                "seconds_volume": t_vol,
                "ratio_gradient_to_volume": t_grad / t_vol,
                "checks": checks,
            }
        )
    out = {
        "machine": machine_label(),
        "wrench_set": "examples/wrench_set.toml",
        "fd_tol": args.fd_tol,
        "grad_tol": args.grad_tol,
        "step": args.step,
        "robots": rows,
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
