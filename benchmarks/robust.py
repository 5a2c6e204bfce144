"""Guaranteed volume under mounting tolerances against robots built within them.

For IPAnema 2 and a design drawn from the overnight study's space (the first of its
uniform samples with a workspace above 1 m³), at +-``--anchors`` per base anchor
coordinate and +-``--attachments`` per attachment coordinate: the nominal volume's time
and the guaranteed volume's (medians over ``--repeats``, after a first call that compiles
the derivatives), the guaranteed volume beside the minimum over ``--robots`` Latin
hypercube samples and the first-order worst corner, and how the guaranteed loss compares
with the worst loss seen (target: the guarantee below every robot, its loss within 2x).

The guarantee is the volume of the positions inside every robot's workspace, which is less
than the least robot's volume.  So the script also estimates that common volume by Monte
Carlo over the same robots (``--points`` uniform positions in the nominal workspace's
bounding box, each kept while the null-space point test finds it inside every sampled
robot and the worst corner: no tracing), and compares the guaranteed loss with the common
volume's loss (an upper bound of the true common volume, so the ratio bounds how
pessimistic the first-order inset is).

    OPENBLAS_NUM_THREADS=1 python benchmarks/robust.py --json benchmarks/results/robust.json
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from cdpr_design import evaluate_workspace, library, wrench_closure
from cdpr_design.robust import guaranteed_volume, perturbed_robots, worst_vertex
from cdpr_design.testing.robots import sampled_designs
from cdpr_design.testing.timing import machine_label, median_time


def overnight_design():
    for robot in sampled_designs(8, 40, seed=0, study="overnight_anchor_layout"):
        if evaluate_workspace(robot, tol=1e-2, margin_samples=0).volume > 1.0:
            return robot
    raise RuntimeError("no sampled overnight design with a workspace above 1 m³ in 40 draws")


def common_loss(nominal, robots, bbox, points: int, seed: int = 0) -> tuple[float, float, float]:
    """Monte Carlo over ``points`` uniform positions in ``bbox`` ((2, 3) [m]): the nominal
    volume, the volume lost by keeping only the positions inside every one of ``robots``
    too, and that loss's standard error [m³]."""
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(bbox, dtype=float)
    p = lo + (hi - lo) * rng.uniform(size=(points, 3))
    box = float(np.prod(hi - lo))
    inside = wrench_closure(nominal, p)
    common = inside.copy()
    for robot in robots:
        common[common] = wrench_closure(robot, p[common])
    lost = float(np.mean(inside & ~common))
    return box * float(inside.mean()), box * lost, box * np.sqrt(lost * (1 - lost) / points)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--anchors", type=float, default=5e-3)
    ap.add_argument("--attachments", type=float, default=1e-3)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--robots", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--points", type=int, default=200_000)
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
        robots = perturbed_robots(robot, n=args.robots, seed=0, **tol_kw)
        sampled = np.array(
            [evaluate_workspace(r, tol=args.tol, margin_samples=0).volume for r in robots]
        )
        vertex = worst_vertex(robot, g)
        corner = evaluate_workspace(vertex, tol=args.tol, margin_samples=0).volume
        worst = min(float(sampled.min()), corner)
        mc_volume, mc_loss, mc_error = common_loss(robot, [*robots, vertex], ws.bbox, args.points)
        rows.append(
            {
                "robot": robot.name,
                "volume": ws.volume,
                "seconds_volume": t_volume,
                "seconds_guaranteed": t_guaranteed,
                "time_ratio": t_guaranteed / t_volume,
                "guaranteed": g.guaranteed,
                "loss": g.loss,
                "loss_error": g.loss_error,
                "sampled_min": float(sampled.min()),
                "worst_corner": corner,
                "below_every_robot": bool(g.guaranteed < worst),
                "loss_over_worst_loss": g.loss / (ws.volume - worst)
                if ws.volume > worst
                else None,
                "monte_carlo_volume": mc_volume,
                "common_loss": mc_loss,
                "common_loss_error": mc_error,
                "below_common_volume": bool(g.loss > mc_loss - 3 * mc_error),
                "loss_over_common_loss": g.loss / mc_loss if mc_loss > 0 else None,
            }
        )
    out = {
        "machine": machine_label(),
        "anchors": args.anchors,
        "attachments": args.attachments,
        "tol": args.tol,
        "robots": args.robots,
        "points": args.points,
        "rows": rows,
    }
    print(
        f"machine: {out['machine']}; tolerances +-{args.anchors:g} m anchors, "
        f"+-{args.attachments:g} m attachments, {args.robots} sampled robots, tol {args.tol:g}\n"
    )
    print(
        "| robot | volume m³ | guaranteed m³ | sampled min m³ | worst corner m³ | loss / worst "
        "loss | common loss m³ | loss / common loss | volume s | guaranteed s | ratio |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|"
    )
    for r in rows:
        print(
            f"| {r['robot']} | {r['volume']:.4f} | {r['guaranteed']:.4f} | "
            f"{r['sampled_min']:.4f} | {r['worst_corner']:.4f} | {r['loss_over_worst_loss']:.2f} "
            f"| {r['common_loss']:.4f} ± {r['common_loss_error']:.4f} | "
            f"{r['loss_over_common_loss']:.2f} | {r['seconds_volume']:.2f} | "
            f"{r['seconds_guaranteed']:.2f} | {r['time_ratio']:.1f} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
