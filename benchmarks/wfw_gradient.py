"""The exact WFW volume gradient against central differences of WFW volumes.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/wfw_gradient.py [--json PATH]

Robots: IPAnema 2 and IPAnema 2 with seeded noise on every anchor (5 cm) and attachment
(1 cm), both with ``examples/wrench_set.toml`` (its mass and required box).  For each, the
gradient (:func:`~cdpr_design.gradient.wfw_volume_gradient`, z quadrature ``--grad-tol``)
is compared on a few coordinates with central differences of
:func:`~cdpr_design.wfw.wfw_volume` at ``--fd-tol`` with steps h and 2h, extrapolated
(Richardson: ``(4 D(h) - D(2h)) / 3``); ``agreement`` is the largest difference from the
extrapolation over the gradient's largest component, ``fd_spread`` the same for
``|D(h) - D(2h)|`` (how far the differences themselves are converged).  Also the time of
the gradient beside one volume at tol 1e-6 (medians of ``--repeats`` runs).  Writes
``benchmarks/results/wfw_gradient.json``.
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
COORDS = (("platform", 1, 1), ("base", 5, 2), ("base", 0, 0), ("platform", 6, 0))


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
    ap.add_argument("--coordinates", type=int, default=2, help="coordinates per robot (<= 4)")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs (median)")
    ap.add_argument("--fd-tol", type=float, default=1e-8, help="the volumes' tolerance")
    ap.add_argument("--grad-tol", type=float, default=1e-6)
    ap.add_argument("--step", type=float, default=1e-3, help="h [m]")
    ap.add_argument("--json", type=Path, default=OUT, metavar="PATH", help="output file")
    args = ap.parse_args()
    ws = WrenchSet.from_toml(ROOT / "examples" / "wrench_set.toml")
    h = args.step

    def volume(robot):
        return wfw_volume(robot, None, ws, tol=args.fd_tol)

    rows = []
    for robot in (library.load("IPAnema 2"), perturbed_ipanema()):
        t_vol, vol = median_time(lambda: wfw_volume(robot, None, ws, tol=1e-6), args.repeats)
        t_grad, g = median_time(
            lambda: wfw_volume_gradient(robot, None, ws, workspace=vol, tol=args.grad_tol),
            args.repeats,
        )
        scale = float(max(np.abs(g.base).max(), np.abs(g.platform).max()))
        checks = []
        for part, i, c in COORDS[: args.coordinates]:
            v = {k: volume(moved(robot, part, i, c, k * h)) for k in (1, -1, 2, -2)}
            d1 = (v[1].volume - v[-1].volume) / (2 * h)
            d2 = (v[2].volume - v[-2].volume) / (4 * h)
            fd = (4 * d1 - d2) / 3
            value = float(getattr(g, part)[i, c])
            checks.append(
                {
                    "coordinate": f"{part}[{i},{c}]",
                    "gradient": value,
                    "central_difference_h": d1,
                    "central_difference_2h": d2,
                    "central_difference": fd,
                    "fd_noise": sum(x.volume_error for x in v.values()) / (2 * h),
                    "fd_spread": abs(d1 - d2) / scale,
                    "difference_over_scale": abs(value - fd) / scale,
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
        "step": h,
        "robots": rows,
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
