"""``cdpr-design check``: wrench closure and its margin at one pose or at the poses of a CSV file."""

from __future__ import annotations

import csv
import io
import json
import sys
from itertools import combinations
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError
from . import _common

if TYPE_CHECKING:
    import numpy as np

__all__ = ["add_arguments", "run", "result", "text"]

POSE_COLUMNS = ("x", "y", "z", "roll", "pitch", "yaw")


def add_arguments(p) -> None:
    p.add_argument("robot", metavar="ROBOT", help=_common.ROBOT_HELP)
    p.add_argument("--pose", nargs=3, type=float, metavar=("X", "Y", "Z"), help="position [m]")
    p.add_argument("--rpy", nargs=3, type=float, metavar=("R", "P", "Y"), help="roll pitch yaw [deg]")
    p.add_argument("--poses", metavar="FILE.csv", help="CSV with columns x,y,z[,roll,pitch,yaw]")
    p.add_argument("--out", metavar="OUT.csv", help="write the poses with wrench_closure and margin columns")
    p.add_argument("--wrench-set", metavar="FILE.toml", help="required wrench set: adds wrench_feasible, capacity_margin")
    p.add_argument("--json", action="store_true")
    _common.add_limits_flags(p, lengths=False)


def read_poses(path: Path) -> tuple[list[str], list[list[str]], np.ndarray]:
    """The header, the rows and the poses (n, 6) = x, y, z [m], roll, pitch, yaw [deg] of a CSV file."""
    import numpy as np

    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{path}: cannot read poses file ({exc.strerror or exc})") from None
    reader = csv.reader(io.StringIO(text))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError(f"{path}: empty file; expected a header with columns x,y,z[,roll,pitch,yaw]") from None
    missing = [c for c in ("x", "y", "z") if c not in header]
    if missing:
        raise InputError(f"{path}: missing column {missing[0]!r}; expected columns x,y,z,roll,pitch,yaw (angles in degrees, optional)")
    cols = {c: header.index(c) for c in POSE_COLUMNS if c in header}
    rows, values = [], []
    for lineno, row in enumerate(reader, start=2):
        if not row or all(not v.strip() for v in row):
            continue
        if len(row) != len(header):
            raise InputError(f"{path}: line {lineno}: expected {len(header)} fields, got {len(row)}")
        pose = []
        for c in POSE_COLUMNS:
            if c not in cols:
                pose.append(0.0)
                continue
            raw = row[cols[c]].strip()
            try:
                v = float(raw)
            except ValueError:
                raise InputError(f"{path}: line {lineno}: column {c!r}: expected a number, got {raw!r}") from None
            if not np.isfinite(v):
                raise InputError(f"{path}: line {lineno}: column {c!r}: expected a finite number, got {raw!r}")
            pose.append(v)
        rows.append(row)
        values.append(pose)
    return header, rows, np.array(values, dtype=float).reshape(-1, 6)


def check_poses(robot, poses: np.ndarray, wrench_set=None) -> tuple:
    """Closure and margin for poses (n, 6) = x, y, z [m], roll, pitch, yaw [deg]; with a
    wrench set also wrench feasibility and the capacity margin [N] (else None, None)."""
    import numpy as np

    from ..closure import closure_margin, wrench_closure
    from ..rotation import rpy

    inside = np.zeros(len(poses), dtype=bool)
    margin = np.zeros(len(poses))
    feasible = np.zeros(len(poses), dtype=bool) if wrench_set is not None else None
    capacity = np.zeros(len(poses)) if wrench_set is not None else None
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        R = rpy(*a)
        inside[sel] = wrench_closure(robot, poses[sel, :3], R)
        margin[sel] = closure_margin(robot, poses[sel, :3], R)
        if wrench_set is not None:
            from ..wfw import feasibility

            f = feasibility(robot, poses[sel, :3], R, wrench_set)
            feasible[sel], capacity[sel] = f.feasible, f.margin
    return inside, margin, feasible, capacity


def touching_pairs(robot, poses: np.ndarray, args):
    """Per pose, the 1-based cable pairs that touch; None without --interference."""
    import numpy as np

    if not args.interference:
        return None
    from ..limits import interfering_pairs
    from ..rotation import rpy

    pairs = list(combinations(range(1, robot.m + 1), 2))
    out = [[] for _ in range(len(poses))]
    if not len(poses):
        return out
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        hit = interfering_pairs(robot, poses[sel, :3], rpy(*a), radius=args.cable_radius)
        for row, k in zip(hit, sel):
            out[k] = [pairs[n] for n in np.flatnonzero(row)]
    return out


def result(robot, args, wset) -> dict:
    """The ``--json`` object of one ``--pose``."""
    import numpy as np

    _common.finite(args.pose, "--pose")
    _common.finite(args.rpy, "--rpy")
    rpy_deg = args.rpy if args.rpy is not None else [0.0, 0.0, 0.0]
    pose = np.array([list(args.pose) + list(rpy_deg)])
    inside, margin, feasible, capacity = check_poses(robot, pose, wset)
    pairs = touching_pairs(robot, pose, args)
    out = {"robot": robot.name, "pose": list(args.pose), "rpy": list(rpy_deg),
           "wrench_closure": bool(inside[0]), "margin": float(margin[0]), "suspended": robot.suspended}
    if wset is not None:
        out.update(wrench_feasible=bool(feasible[0]), capacity_margin=float(capacity[0]))
    if pairs is not None:
        out["interference"] = [list(p) for p in pairs[0]]
    return out


def text(out: dict, args) -> str:
    """The lines of one pose's :func:`result`."""
    state = "inside" if out["wrench_closure"] else "outside"
    lines = [f"{out['robot']}: pose {tuple(out['pose'])} m, rpy {tuple(out['rpy'])} deg: {state} "
             f"the wrench-closure workspace (closure margin {out['margin']:.6g})"]
    if "wrench_feasible" in out:
        lines.append(f"  {'inside' if out['wrench_feasible'] else 'outside'} the wrench-feasible workspace of "
                     f"{args.wrench_set} (capacity margin {out['capacity_margin']:.6g} N)")
    if "interference" in out:
        touching = ", ".join(f"{i}-{j}" for i, j in out["interference"])
        lines.append(f"  cables touching (radius {args.cable_radius:g} m): {touching or 'none'}")
    if out["suspended"]:
        lines.append(_common.empty_note(out["robot"], True))
    return "\n".join(lines)


def run(args) -> int:
    import numpy as np

    robot = _common.robot(args.robot)
    wset = _common.wrench_set(args.wrench_set)
    _common.limits_args(args)
    if (args.pose is None) == (args.poses is None):
        raise InputError("check: give exactly one of --pose X Y Z or --poses FILE.csv")
    if args.pose is not None:
        out = result(robot, args, wset)
        print(json.dumps(out) if args.json else text(out, args))
        return 0
    if args.rpy is not None:
        raise InputError("check: --rpy goes with --pose; with --poses the angles are the file's roll,pitch,yaw columns")
    path = Path(args.poses)
    header, rows, poses = read_poses(path)
    empty = (np.zeros(0, bool), np.zeros(0)) + ((np.zeros(0, bool), np.zeros(0)) if wset is not None else (None, None))
    inside, margin, feasible, capacity = check_poses(robot, poses, wset) if len(poses) else empty
    pairs = touching_pairs(robot, poses, args)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    columns = ("wrench_closure", "margin") + (("wrench_feasible", "capacity_margin") if wset is not None else ()) \
        + (("interference",) if pairs is not None else ())
    extra = [c for c in columns if c not in header]
    writer.writerow(header + extra)
    for k, (row, ins, mar) in enumerate(zip(rows, inside, margin)):
        row = list(row)
        values = [("wrench_closure", str(bool(ins)).lower()), ("margin", repr(float(mar)))]
        if wset is not None:
            values += [("wrench_feasible", str(bool(feasible[k])).lower()), ("capacity_margin", repr(float(capacity[k])))]
        if pairs is not None:  # the touching pairs, e.g. "4-6;2-8" (empty: none)
            values.append(("interference", ";".join(f"{i}-{j}" for i, j in pairs[k])))
        for name, value in values:
            if name in header:
                row[header.index(name)] = value
            else:
                row.append(value)
        writer.writerow(row)
    if args.out:
        from .._files import write_text_atomic

        write_text_atomic(Path(args.out), out.getvalue())
        print(f"{len(rows)} poses, {int(inside.sum())} inside; written to {args.out}", file=sys.stderr)
    else:
        sys.stdout.write(out.getvalue())
    if robot.suspended:
        print(_common.empty_note(robot.name, True), file=sys.stderr)
    return 0
