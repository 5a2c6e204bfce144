"""Guaranteed volume under mounting tolerances against robots built within them.

For IPAnema 2 and a design drawn from the overnight study's space (the first of its
uniform samples with a workspace above 1 m³), at +-``--anchors`` per base anchor
coordinate and +-``--attachments`` per attachment coordinate: the nominal volume's time
and the guaranteed volume's (medians over ``--repeats``, after a first call that compiles
the derivatives), the guaranteed volume beside the minimum over ``--robots`` Latin
hypercube samples and the first-order worst corner, and how the guaranteed loss compares
with the worst loss seen (target: the guarantee below every robot, its loss within 2x).

    OPENBLAS_NUM_THREADS=1 python benchmarks/robust.py --json benchmarks/results/robust.json
"""

from __future__ import annotations

import argparse
import json

from cdpr_design import evaluate_workspace, library
from cdpr_design.robust import guaranteed_volume, perturbed_volumes, worst_vertex
from cdpr_design.testing.robots import sampled_designs
from cdpr_design.testing.timing import machine_label, median_time


def overnight_design():
    for robot in sampled_designs(8, 40, seed=0, study="overnight_anchor_layout"):
        if evaluate_workspace(robot, tol=1e-2, margin_samples=0).volume > 1.0:
            return robot
    raise RuntimeError("no sampled overnight design with a workspace above 1 m³ in 40 draws")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--anchors", type=float, default=5e-3)
    ap.add_argument("--attachments", type=float, default=1e-3)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--robots", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    tol_kw = dict(anchors=args.anchors, attachments=args.attachments)
    rows = []
    for robot in (library.load("IPAnema 2"), overnight_design()):
        guaranteed_volume(robot, tol=args.tol, **tol_kw)  # compiles the derivatives
        t_volume, ws = median_time(
            lambda: evaluate_workspace(robot, tol=args.tol, margin_samples=0), args.repeats
        )
        t_guaranteed, g = median_time(
            lambda: guaranteed_volume(robot, tol=args.tol, **tol_kw), args.repeats
        )
        sampled = perturbed_volumes(robot, n=args.robots, tol=args.tol, seed=0, **tol_kw)
        corner = evaluate_workspace(worst_vertex(robot, g), tol=args.tol, margin_samples=0).volume
        worst = min(float(sampled.min()), corner)
        rows.append(
            {
                "robot": robot.name,
                "volume": ws.volume,
                "seconds_volume": t_volume,
                "seconds_guaranteed": t_guaranteed,
                "time_ratio": t_guaranteed / t_volume,
                "guaranteed": g.guaranteed,
                "loss": g.loss,
                "sampled_min": float(sampled.min()),
                "worst_corner": corner,
                "below_every_robot": bool(g.guaranteed < worst),
                "loss_over_worst_loss": g.loss / (ws.volume - worst)
                if ws.volume > worst
                else None,
            }
        )
    out = {
        "machine": machine_label(),
        "anchors": args.anchors,
        "attachments": args.attachments,
        "tol": args.tol,
        "robots": args.robots,
        "rows": rows,
    }
    print(
        f"machine: {out['machine']}; tolerances +-{args.anchors:g} m anchors, "
        f"+-{args.attachments:g} m attachments, {args.robots} sampled robots, tol {args.tol:g}\n"
    )
    print(
        "| robot | volume m³ | guaranteed m³ | sampled min m³ | worst corner m³ | loss / worst "
        "loss | volume s | guaranteed s | ratio |\n|---|---|---|---|---|---|---|---|---|"
    )
    for r in rows:
        print(
            f"| {r['robot']} | {r['volume']:.4f} | {r['guaranteed']:.4f} | "
            f"{r['sampled_min']:.4f} | {r['worst_corner']:.4f} | {r['loss_over_worst_loss']:.2f} "
            f"| {r['seconds_volume']:.2f} | {r['seconds_guaranteed']:.2f} | "
            f"{r['time_ratio']:.1f} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
