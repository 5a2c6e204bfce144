"""``cdpr-design demo``: closure, one exact cross-section and the workspace of a bundled robot."""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError, TimeLimitReached
from . import _common
from ._time import time_limit

__all__ = ["add_arguments", "run"]


def add_arguments(p) -> None:
    _common.add_robot_arguments(p, nargs="?", default="IPAnema 2")
    p.add_argument("--tol", type=float, default=1e-4, help="relative tolerance of the volume")
    p.add_argument("--out", default="results/demo", help="folder for the figures and the slices")
    _common.add_time_limit(p)


def run(args) -> int:
    seconds = _common.time_limit_value(args)
    with time_limit(seconds) as limit:
        try:
            return _run(args, limit)
        except TimeLimitReached as exc:
            reason = _common.limit_reason(exc, seconds)
    print(f"\nstopped: {reason}; no file written")
    print(f"cdpr-design: {reason}; no file written", file=sys.stderr)
    return 3


def _run(args, limit) -> int:
    from ..closure import closure_margin, wrench_closure
    from ..report.figures import plot_slice, plot_workspace
    from ..section import trace_slice
    from ..workspace import evaluate_workspace

    if not (0 < args.tol < 1):
        raise InputError(f"--tol: expected 0 < T < 1, got {args.tol}")
    loaded = _common.load(args)
    robot = loaded.robot
    _common.announce(loaded.notes)
    out = Path(args.out)
    box = robot.frame_box
    centre = box.mean(axis=0)
    half = (box[1] - box[0]) / 2
    print(
        f"{robot.name}: {robot.m} cables, frame {' × '.join(f'{s:g}' for s in robot.frame_size)} m"
    )
    print(f"source: {robot.source}")
    poses = [
        centre,
        centre + 0.5 * half * [1, 0, 0],
        centre + 0.9 * half * [1, 1, 1],
        centre + [0, 0, 1.5 * half[2]],
    ]
    inside = wrench_closure(robot, poses)
    margin = closure_margin(robot, poses)
    print("\nwrench closure at identity orientation:")
    for p, ins, mar in zip(poses, inside, margin):
        print(
            f"  p = ({p[0]:7.3f}, {p[1]:7.3f}, {p[2]:7.3f}) m   "
            f"{'inside ' if ins else 'outside'}   margin {mar:+.4f}"
        )
    sl = trace_slice(robot, float(centre[2]))  # as the slice command and the evaluators trace
    print(
        f"\nexact cross-section at z = {centre[2]:g} m: area {sl.area:.10g} m², {len(sl.loops)} "
        f"loop(s), {sl.arrangement.n_components} curves, {sl.seconds * 1e3:.0f} ms"
    )
    for k, lp in enumerate(sl.loops):
        print(
            f"  loop {k}: {'hole' if lp.hole else 'outer'}, arcs on 6-sets "
            + ", ".join("".join(str(i) for i in a.combination) for a in lp.arcs)
        )
    why = _common.reason(robot, None, empty=sl.empty) if sl.empty else None
    if why:
        print(f"  why: {why}")
    ws = evaluate_workspace(robot, None, tol=args.tol, margin_samples=32, deadline=limit.at)
    if ws.empty:
        print("\nworkspace: empty" + (" (suspended design)" if robot.suspended else ""))
        why = _common.reason(robot, None, empty=True)
        if why:
            print(f"  why: {why}")
    else:
        print(
            f"\nworkspace at identity orientation (tol {args.tol:g}): volume {ws.volume:.6g} m³ "
            f"± {ws.volume_error:.1g}, z {ws.z_range[0]:.4g} .. {ws.z_range[1]:.4g} m, "
            f"bounding box x {ws.bbox[0, 0]:.3f} .. {ws.bbox[1, 0]:.3f}, y {ws.bbox[0, 1]:.3f} "
            f".. {ws.bbox[1, 1]:.3f} m, mean closure margin {ws.mean_margin:.3f}; "
            f"{ws.evaluations} cross-sections in {ws.seconds:.1f} s"
        )
    limit.commit()
    plot_slice(
        sl, out / "slice.png", title=f"{robot.name}, z = {centre[2]:g} m (identity orientation)"
    )
    plot_workspace(ws, out / "workspace.png", title=f"{robot.name}: wrench-closure workspace")
    ws.to_parquet(out / "slices.parquet")
    print(f"\nwritten: {out / 'slice.png'}, {out / 'workspace.png'}, {out / 'slices.parquet'}")
    return 0
