"""Certified task boxes: how fast the proofs come, how often they come, and that they hold.

1. Time of a certified answer for IPAnema 2's study task box
   (``studies/interference_free_wfw.toml``) at one orientation and for ``tilt:10`` (the
   overnight study's set), median over ``--repeats``; the proven largest scale beside the
   sampled one (``evaluate_workspace(task_box=...)``) at tol 1e-4.
2. ``--boxes`` random boxes about the WCW boundary of two perturbed robots (centres on
   the exact cross-sections' loops, moved by up to twice the half-sizes of 1 to 30 cm): the
   answers' counts, the undecided share at ``--levels`` levels, and every proof checked by
   ``--points`` random poses of its box with the hyperplane point test (a proof with an outside
   pose is unsound: the count must be 0).

Prints a markdown table; ``--json FILE`` writes the figures.

    OPENBLAS_NUM_THREADS=1 python benchmarks/certify.py --json benchmarks/results/certify.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from cdpr_design import Robot, evaluate_workspace, library, trace_slice, wrench_closure
from cdpr_design.certify import box_in_workspace, largest_certified_scale
from cdpr_design.testing.timing import machine_label, median_time

TASK_BOX = [-1.0, 1.0, -0.8, 0.8, 1.5, 3.0]


def perturbed(name: str, seed: int) -> Robot:
    r = library.load(name)
    rng = np.random.default_rng(seed)
    return Robot(
        base=r.base + rng.uniform(-0.05, 0.05, r.base.shape),
        platform=r.platform + rng.uniform(-0.01, 0.01, r.platform.shape),
        name=f"{r.name} perturbed {seed}",
    )


def boundary_boxes(robot: Robot, n: int, rng) -> list[np.ndarray]:
    """Boxes about points of the exact cross-sections' boundary at random heights."""
    ws = evaluate_workspace(robot, tol=1e-3, margin_samples=0)
    lo_z, hi_z = ws.z_range
    room = robot.frame_box + np.array([[-1.0], [1.0]]) * float(
        np.linalg.norm(robot.platform, axis=1).max()
    )
    boxes = []
    while len(boxes) < n:
        sl = trace_slice(robot, float(rng.uniform(lo_z, hi_z)))
        pts = [p for loop in sl.loops for p in np.asarray(loop.points)]
        if not pts:
            continue
        h = rng.uniform(0.01, 0.3, 3)
        c = (
            np.append(pts[rng.integers(len(pts))], sl.z) + rng.uniform(-2, 2, 3) * h
        )  # up to two sizes off
        boxes.append(
            np.column_stack([np.maximum(c - h, room[0]), np.minimum(c + h, room[1])]).reshape(-1)
        )
    return boxes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--boxes", type=int, default=100, help="random boxes per perturbed robot")
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--levels", type=int, default=8)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    robot = library.load("IPAnema 2")
    box_in_workspace(robot, TASK_BOX)  # first call: numpy's and the LP's imports
    rows = []
    for label, R in (("one orientation", None), ("tilt:10", "tilt:10")):
        seconds, cert = median_time(lambda: box_in_workspace(robot, TASK_BOX, R), args.repeats)
        rows.append(
            {
                "case": f"IPAnema 2, study task box, {label}",
                "status": cert.status,
                "seconds": seconds,
                "boxes": cert.boxes,
                "target_seconds": 0.5 if R is None else 3.0,
            }
        )
    ws = evaluate_workspace(robot, tol=1e-4, task_box=TASK_BOX, margin_samples=0)
    step = 1e-3
    t0 = time.perf_counter()
    scale, _ = largest_certified_scale(robot, TASK_BOX, step=step, upper=2 * ws.task_box_scale)
    scale_row = {
        "sampled_scale": ws.task_box_scale,
        "certified_scale": scale,
        "step": step,
        "seconds": time.perf_counter() - t0,
        "within_step": bool(
            0 <= ws.task_box_scale - scale <= 2 * step * max(1.0, ws.task_box_scale)
        ),
    }
    rng = np.random.default_rng(0)
    harness = []
    for seed, name in ((1, "IPAnema 2"), (2, "IPAnema 2")):
        r = perturbed(name, seed)
        counts, unsound, times = {"inside": 0, "outside": 0, "undecided": 0}, 0, []
        for box in boundary_boxes(r, args.boxes, rng):
            cert = box_in_workspace(r, box, levels=args.levels)
            counts[cert.status] += 1
            times.append(cert.seconds)
            if cert.inside:
                p = rng.uniform(box[0::2], box[1::2], size=(args.points, 3))
                unsound += int(not wrench_closure(r, p, method="hyperplane").all())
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
    out = {
        "machine": machine_label(),
        "answers": rows,
        "largest_scale": scale_row,
        "boundary_boxes": harness,
        "levels": args.levels,
    }
    print(f"machine: {out['machine']}\n")
    print("| case | answer | median s | target s | boxes |\n|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['case']} | {r['status']} | {r['seconds']:.4f} | {r['target_seconds']} | "
            f"{r['boxes']} |"
        )
    print(
        f"\nlargest scale: certified {scale:.4f}, sampled {ws.task_box_scale:.4f} (step {step}), "
        f"{scale_row['seconds']:.2f} s\n"
    )
    print(
        "| robot | inside | outside | undecided | unsound | median s | max s "
        "|\n|---|---|---|---|---|---|---|"
    )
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
