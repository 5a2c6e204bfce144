"""Certified task boxes in the wrench-feasible workspace: cost, how often a proof comes, soundness.

1. The study task box of ``studies/interference_free_wfw.toml`` on IPAnema 2 with that
   study's wrench set, at one orientation: the certificate's median time over
   ``--repeats`` beside the 9 x 9 x 9 grid of point tests it replaces (same run).
2. ``--boxes`` random boxes about the WFW boundary of two perturbed robots (centres on the
   exact WFW cross-sections' loops, moved by up to twice the half-sizes of 1 to 30 cm):
   the answers' counts, the undecided share at ``--levels`` levels, and every proof checked
   at ``--points`` random poses of its box with the point test and, at the ``--lp`` poses
   of smallest margin, with the LP (cvxpy), which shares no code with the margin. A proof
   with a pose outside is unsound: the count must be 0.

Prints a markdown table; ``--json FILE`` writes the figures.

    OPENBLAS_NUM_THREADS=1 python benchmarks/certify_wfw.py \\
        --json benchmarks/results/certify_wfw.json
"""

from __future__ import annotations

import argparse
import json
import statistics

import numpy as np

from cdpr_design import Robot, library, wrench_matrix
from cdpr_design.closure.lp import lp_tension_margin
from cdpr_design.testing.timing import machine_label, median_time
from cdpr_design.wfw import WrenchSet, box_in_wfw, feasibility, trace_wfw_slice
from cdpr_design.wfw.capacity import margin_inputs

TASK_BOX = [-1.0, 1.0, -0.8, 0.8, 1.5, 3.0]
#: studies/interference_free_wfw.toml's [limits.wrench_set]
STUDY_SET = WrenchSet(
    force=[[-50.0, 50.0]] * 3, moment=[[-5.0, 5.0]] * 3, mass=10.0, tension=[10.0, 1500.0]
)
WRENCHES = WrenchSet(force=[[-20.0, 20.0]] * 3, moment=[[-2.0, 2.0]] * 3, mass=5.0)


def perturbed(seed: int) -> Robot:
    r = library.load("IPAnema 2")
    rng = np.random.default_rng(seed)
    return Robot(
        base=r.base + rng.uniform(-0.05, 0.05, r.base.shape),
        platform=r.platform + rng.uniform(-0.01, 0.01, r.platform.shape),
        name=f"IPAnema 2 perturbed {seed}",
    )


def grid_test(robot, box, wrench_set, n: int = 9) -> bool:
    """The sampled test the certificate replaces: every point of an n^3 grid feasible."""
    axes = [np.linspace(box[2 * k], box[2 * k + 1], n) for k in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return bool(feasibility(robot, pts, None, wrench_set).feasible.all())


def boundary_boxes(robot: Robot, n: int, rng) -> list[np.ndarray]:
    """Boxes about points of the exact WFW cross-sections' boundary at random heights."""
    room = robot.frame_box
    boxes = []
    while len(boxes) < n:
        sl = trace_wfw_slice(robot, float(rng.uniform(1.0, 4.0)), None, WRENCHES)
        pts = [p for loop in sl.loops for p in np.asarray(loop.points)]
        if not pts:
            continue
        h = rng.uniform(0.01, 0.3, 3)
        c = np.append(pts[rng.integers(len(pts))], sl.z) + rng.uniform(-2, 2, 3) * h
        c = np.clip(c, room[0], room[1])
        boxes.append(
            np.column_stack([np.maximum(c - h, room[0]), np.minimum(c + h, room[1])]).reshape(-1)
        )
    return boxes


def lp_slack(robot, positions) -> np.ndarray:
    t_min, t_max, c, h, L = margin_inputs(robot, WRENCHES, None, None, None, None)
    W = wrench_matrix(robot, positions, None, moment_scale=L)
    signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
    return lp_tension_margin(W, t_min, t_max, np.unique(c + h * signs, axis=0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--boxes", type=int, default=100, help="random boxes per perturbed robot")
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--lp", type=int, default=20, help="LP-checked poses per proof")
    ap.add_argument("--levels", type=int, default=8)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    robot = library.load("IPAnema 2")
    box_in_wfw(robot, TASK_BOX, None, STUDY_SET)  # first call: the kernels' load
    seconds, cert = median_time(lambda: box_in_wfw(robot, TASK_BOX, None, STUDY_SET), args.repeats)
    grid_seconds, grid = median_time(lambda: grid_test(robot, TASK_BOX, STUDY_SET), args.repeats)
    study = {
        "case": "IPAnema 2, interference_free_wfw task box and wrench set, one orientation",
        "status": cert.status,
        "seconds": seconds,
        "boxes": cert.boxes,
        "levels": cert.levels,
        "grid_answer": grid,
        "grid_seconds": grid_seconds,
    }
    rng = np.random.default_rng(0)
    harness = []
    for seed in (1, 2):
        r = perturbed(seed)
        counts, unsound, times = {"inside": 0, "outside": 0, "undecided": 0}, 0, []
        for box in boundary_boxes(r, args.boxes, rng):
            cert = box_in_wfw(r, box, None, WRENCHES, levels=args.levels)
            counts[cert.status] += 1
            times.append(cert.seconds)
            if cert.inside:
                p = rng.uniform(box[0::2], box[1::2], size=(args.points, 3))
                f = feasibility(r, p, None, WRENCHES)
                closest = p[np.argsort(f.margin)[: args.lp]]
                unsound += int(not f.feasible.all() or not (lp_slack(r, closest) > 0).all())
        harness.append(
            {
                "robot": r.name,
                **counts,
                "unsound": unsound,
                "undecided_share": counts["undecided"] / args.boxes,
                "median_seconds": statistics.median(times),
                "max_seconds": max(times),
            }
        )
    out = {"machine": machine_label(), "study_box": study, "boundary_boxes": harness}
    out["levels"] = args.levels
    print(f"machine: {out['machine']}\n")
    print(
        f"{study['case']}: {study['status']} in {seconds:.3f} s ({study['boxes']} boxes); "
        f"the 9^3 grid: {grid} in {grid_seconds:.4f} s\n"
    )
    print("| robot | inside | outside | undecided | unsound | median s | max s |")
    print("|---|---|---|---|---|---|---|")
    for h in harness:
        print(
            f"| {h['robot']} | {h['inside']} | {h['outside']} | {h['undecided']} | "
            f"{h['unsound']} | {h['median_seconds']:.4f} | {h['max_seconds']:.3f} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
