"""``cdpr-design check``: wrench closure and its
margin at one pose or at the poses of a CSV file."""

from __future__ import annotations

import csv
import io
import json
import sys
from itertools import combinations
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError, TimeLimitReached, check_deadline
from . import _common
from ._time import time_limit

if TYPE_CHECKING:
    import numpy as np

__all__ = ["add_arguments", "run", "result", "text", "box_result", "box_text"]

POSE_COLUMNS = ("x", "y", "z", "roll", "pitch", "yaw")
#: Poses checked between two looks at the deadline (the margin solves an LP per pose).
CHUNK = 256


def add_arguments(p) -> None:
    _common.add_robot_arguments(p)
    p.add_argument("--pose", nargs=3, type=float, metavar=("X", "Y", "Z"), help="position [m]")
    _common.add_rotation_flags(p)
    p.add_argument(
        "--poses",
        metavar="FILE.csv",
        help="CSV with columns x,y,z[,roll,pitch,yaw] (the angles in the --euler convention)",
    )
    p.add_argument(
        "--box",
        nargs=6,
        type=float,
        metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
        help="prove the task box [m] inside the wrench-closure workspace, or find a pose of it "
        "outside",
    )
    p.add_argument(
        "--orientations",
        metavar="FILE.toml",
        help="with --box: an orientation set, FILE.toml or tilt:ANGLE (the box must be inside at "
        "every one)",
    )
    p.add_argument(
        "--tilt-range",
        nargs=3,
        metavar=("AXIS", "LO", "HI"),
        help="with --box: every tilt in [LO, HI] [deg] about AXIS (x, y or z) after the "
        "orientation, proven as a continuous range",
    )
    p.add_argument(
        "--box-levels",
        type=int,
        default=None,
        metavar="L",
        help="with --box: subdivision levels before the answer is left undecided (default 8)",
    )
    p.add_argument(
        "--out", metavar="OUT.csv", help="write the poses with wrench_closure and margin columns"
    )
    p.add_argument(
        "--wrench-set",
        metavar="FILE.toml",
        help="required wrench set: adds wrench_feasible, capacity_margin (with --box: the "
        "box is proven inside the wrench-feasible workspace)",
    )
    p.add_argument("--json", action="store_true")
    _common.add_time_limit(p)
    _common.add_limits_flags(p, lengths=False)


def read_poses(path: Path) -> tuple[list[str], list[list[str]], np.ndarray]:
    """The header, the rows and the poses (n, 6) =
    x, y, z [m], three angles [deg] of a CSV file."""
    import numpy as np

    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(
            f"{path}: cannot read poses file ({getattr(exc, 'strerror', None) or exc})"
        ) from None
    reader = csv.reader(io.StringIO(text))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError(
            f"{path}: empty file; expected a header with columns x,y,z[,roll,pitch,yaw]"
        ) from None
    missing = [c for c in ("x", "y", "z") if c not in header]
    if missing:
        raise InputError(
            f"{path}: missing column {missing[0]!r}; expected columns x,y,z,roll,pitch,yaw "
            "(angles in degrees, optional)"
        )
    cols = {c: header.index(c) for c in POSE_COLUMNS if c in header}
    rows, values = [], []
    for lineno, row in enumerate(reader, start=2):
        if not row or all(not v.strip() for v in row):
            continue
        if len(row) != len(header):
            raise InputError(
                f"{path}: line {lineno}: expected {len(header)} fields, got {len(row)}"
            )
        pose = []
        for c in POSE_COLUMNS:
            if c not in cols:
                pose.append(0.0)
                continue
            raw = row[cols[c]].strip()
            try:
                v = float(raw)
            except ValueError:
                raise InputError(
                    f"{path}: line {lineno}: column {c!r}: expected a number, got {raw!r}"
                ) from None
            if not np.isfinite(v):
                raise InputError(
                    f"{path}: line {lineno}: column {c!r}: expected a finite number, got {raw!r}"
                )
            pose.append(v)
        rows.append(row)
        values.append(pose)
    return header, rows, np.array(values, dtype=float).reshape(-1, 6)


def check_poses(robot, poses: np.ndarray, wrench_set=None, convention: str = "rpy") -> tuple:
    """Closure and margin for poses (n, 6) = x, y, z [m], three angles [deg] (in
    ``convention``); with a wrench set also wrench feasibility and the capacity margin
    [N] (else None, None)."""
    import numpy as np

    from ..closure import closure_margin, wrench_closure
    from ..rotation import euler

    inside = np.zeros(len(poses), dtype=bool)
    margin = np.zeros(len(poses))
    feasible = np.zeros(len(poses), dtype=bool) if wrench_set is not None else None
    capacity = np.zeros(len(poses)) if wrench_set is not None else None
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        R = euler(a, convention)
        inside[sel] = wrench_closure(robot, poses[sel, :3], R)
        margin[sel] = closure_margin(robot, poses[sel, :3], R)
        if wrench_set is not None:
            from ..wfw import feasibility

            f = feasibility(robot, poses[sel, :3], R, wrench_set)
            feasible[sel], capacity[sel] = f.feasible, f.margin
    return inside, margin, feasible, capacity


def check_chunks(robot, poses: np.ndarray, wrench_set, convention: str, deadline) -> tuple:
    """:func:`check_poses` in chunks of :data:`CHUNK` poses in file order, looking at the
    deadline before each; (done, (inside, margin, feasible, capacity)) with ``done`` the
    number of poses checked (all of them unless the time limit stopped it)."""
    import numpy as np

    parts = []
    done = 0
    try:
        for start in range(0, len(poses), CHUNK):
            check_deadline(deadline, f"after {start} of {len(poses)} poses")
            parts.append(check_poses(robot, poses[start : start + CHUNK], wrench_set, convention))
            done = min(start + CHUNK, len(poses))
        stopped = None
    except TimeLimitReached as exc:
        stopped = exc
    joined = tuple(
        None
        if parts and parts[0][k] is None
        else (
            np.concatenate([p[k] for p in parts])
            if parts
            else np.zeros(0, dtype=bool if k in (0, 2) else float)
        )
        for k in range(4)
    )
    if wrench_set is None:
        joined = joined[:2] + (None, None)
    return done, joined, stopped


def touching_pairs(robot, poses: np.ndarray, args, convention: str = "rpy"):
    """Per pose, the 1-based cable pairs that touch; None without --interference."""
    import numpy as np

    if not args.interference:
        return None
    from ..limits import interfering_pairs
    from ..rotation import euler

    pairs = list(combinations(range(1, robot.m + 1), 2))
    out = [[] for _ in range(len(poses))]
    if not len(poses):
        return out
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        hit = interfering_pairs(
            robot, poses[sel, :3], euler(a, convention), radius=args.cable_radius
        )
        for row, k in zip(hit, sel):
            out[k] = [pairs[n] for n in np.flatnonzero(row)]
    return out


def result(robot, args, wset, notes=()) -> dict:
    """The ``--json`` object of one ``--pose``."""
    import numpy as np

    from ..rotation import matrix_to_rpy

    _common.finite(args.pose, "--pose")
    R, desc = _common.orientation(args)
    pose = np.array([list(args.pose) + desc["angles"]])
    inside, margin, feasible, capacity = check_poses(robot, pose, wset, desc["euler"])
    pairs = touching_pairs(robot, pose, args, desc["euler"])
    rpy_deg = desc["angles"] if desc["euler"] == "rpy" else [float(a) for a in matrix_to_rpy(R)]
    out = {
        "robot": robot.name,
        "pose": list(args.pose),
        "rpy": list(rpy_deg),
        "euler": desc["euler"],
        "angles": desc["angles"],
        "wrench_closure": bool(inside[0]),
        "margin": float(margin[0]),
        "suspended": robot.suspended,
        "reason": None if inside[0] else _common.reason(robot, R, empty=True, position=args.pose),
        "notes": list(notes),
    }
    if wset is not None:
        out.update(wrench_feasible=bool(feasible[0]), capacity_margin=float(capacity[0]))
    if pairs is not None:
        out["interference"] = [list(p) for p in pairs[0]]
    return out


def text(out: dict, args) -> str:
    """The lines of one pose's :func:`result`."""
    state = "inside" if out["wrench_closure"] else "outside"
    words = _common.orientation_words({"euler": out["euler"], "angles": out["angles"]})
    lines = [
        f"{out['robot']}: pose {tuple(out['pose'])} m, {words}: {state} "
        f"the wrench-closure workspace (closure margin {out['margin']:.6g})"
    ]
    if out.get("reason"):
        lines.append(f"  why: {out['reason']}")
    if "wrench_feasible" in out:
        lines.append(
            f"  {'inside' if out['wrench_feasible'] else 'outside'} the wrench-feasible "
            f"workspace of {args.wrench_set} (capacity margin {out['capacity_margin']:.6g} N)"
        )
    if "interference" in out:
        touching = ", ".join(f"{i}-{j}" for i, j in out["interference"])
        lines.append(f"  cables touching (radius {args.cable_radius:g} m): {touching or 'none'}")
    if out["suspended"] and not out.get("reason"):
        lines.append(_common.empty_note(out["robot"], True))
    return "\n".join(lines)


#: The ``certificate`` values of ``check --box --json``, by certificate status.
CERTIFICATE = {"inside": "inside", "outside": "not_inside", "undecided": "undecided"}


def _tilt_range(args):
    """``--tilt-range AXIS LO HI`` as (axis, lo, hi), or None."""
    if args.tilt_range is None:
        return None
    axis, lo, hi = args.tilt_range
    if axis.lower() not in ("x", "y", "z"):
        raise InputError(f"--tilt-range: AXIS must be x, y or z, got {axis!r}")
    try:
        lo, hi = float(lo), float(hi)
    except ValueError:
        given = " ".join(args.tilt_range)
        raise InputError(
            f"--tilt-range: expected AXIS LO HI with angles in degrees, got {given}"
        ) from None
    return axis, lo, hi


def box_result(robot, args, wrench_set=None, notes=()) -> dict:
    """The ``--json`` object of ``--box``: the certificate of the task box, in the WCW, or
    in the WFW of ``wrench_set``."""
    from ..certify import box_in_workspace
    from ..certify.closure import LEVELS, as_box

    if args.rpy is not None and args.orientations is not None:
        raise InputError("check: give --rpy or --orientations with --box, not both")
    if args.euler is not None and args.orientations is not None:
        raise InputError(
            "--euler: goes with --rpy; an orientation file names its convention with euler = NAME"
        )
    levels = LEVELS if args.box_levels is None else args.box_levels
    if levels < 0:
        raise InputError(f"--box-levels: expected an integer >= 0, got {levels}")
    box = as_box(args.box, robot, "--box")
    tilt = _tilt_range(args)
    if args.orientations is not None:
        from ..orientations import orientation_set

        rotations, desc = (
            orientation_set(args.orientations),
            {"orientations": str(args.orientations)},
        )
    else:
        rotations, desc = _common.orientation(args)
    if wrench_set is None:
        cert = box_in_workspace(robot, box, rotations, tilt=tilt, levels=levels)
    else:
        from ..wfw import box_in_wfw

        cert = box_in_wfw(robot, box, rotations, wrench_set, tilt=tilt, levels=levels)
    c = cert.summary()
    return {
        "robot": robot.name,
        **desc,
        "certificate": CERTIFICATE[cert.status],
        "witness": c["witness"],
        "undecided_boxes": c["undecided_boxes"],
        "sub_boxes": cert.boxes,
        "seconds": cert.seconds,
        "workspace": "wrench-closure" if wrench_set is None else "wrench-feasible",
        "wrench_set": None if wrench_set is None else str(args.wrench_set),
        "tilt_range": None if tilt is None else [tilt[0], tilt[1], tilt[2]],
        "box_certificate": c,
        "notes": list(notes),
    }


def box_text(out: dict) -> str:
    """The lines of :func:`box_result`."""
    c = out["box_certificate"]
    where = (
        f"orientations of {out['orientations']}"
        if "orientations" in out
        else _common.orientation_words({"euler": out["euler"], "angles": out["angles"]})
    )
    if out["tilt_range"] is not None:
        axis, lo, hi = out["tilt_range"]
        where += f", tilted by {lo:g}..{hi:g} deg about {axis}"
    space = f"the {out['workspace']} workspace" + (
        f" of {out['wrench_set']}" if out["wrench_set"] else ""
    )
    lines = [f"{out['robot']}: task box {tuple(c['box'])} m, {where}:"]
    work = f"{c['boxes']} box(es), {c['levels']} level(s), {c['seconds']:.3g} s"
    if c["status"] == "inside":
        lines.append(f"  proven inside {space} ({work})")
    elif c["status"] == "outside":
        at = "" if "orientations" not in out else f" at orientation {c['witness_orientation'] + 1}"
        if c["witness_angle"] is not None:
            at += f" tilted by {c['witness_angle']:.6g} deg"
        lines.append(
            f"  not inside: the pose {tuple(round(v, 6) for v in c['witness'])} m{at} is outside "
            f"{space} ({work})"
        )
    else:
        lines.append(
            f"  undecided: {len(c['undecided_boxes'])} sub-box(es) left neither proven inside nor "
            f"holding an outside pose ({work}); --box-levels gives more levels"
        )
    if c["degenerate_subsets"]:
        lines.append(
            f"  {c['degenerate_subsets']} five-cable subset(s) span no hyperplane on some box "
            "(shared or aligned attachments) and take no part in the proof"
        )
    return "\n".join(lines)


def run(args) -> int:
    seconds = _common.time_limit_value(args)
    with time_limit(seconds) as limit:
        return _run(args, limit)


def _run(args, limit) -> int:
    import numpy as np

    loaded = _common.load(args)
    robot = loaded.robot
    wset = _common.wrench_set(args.wrench_set)
    _common.limits_args(args)
    if sum(a is not None for a in (args.pose, args.poses, args.box)) != 1:
        raise InputError(
            "check: give exactly one of --pose X Y Z, --poses FILE.csv or --box XMIN XMAX "
            "YMIN YMAX ZMIN ZMAX"
        )
    if args.box is None and (
        args.orientations is not None or args.box_levels is not None or args.tilt_range
    ):
        raise InputError("check: --orientations, --tilt-range and --box-levels go with --box")
    convention = _common.euler_flag(args)
    if args.box is not None:
        if args.interference:
            raise InputError("check: --interference goes with --pose or --poses")
        _common.finite(args.box, "--box")
        _common.announce(loaded.notes)
        out = box_result(robot, args, wset, loaded.notes)
        print(json.dumps(out) if args.json else box_text(out))
        return 0
    if args.pose is not None:
        _common.orientation(args)  # checks --rpy and --euler before anything is printed
        _common.finite(args.pose, "--pose")
        _common.announce(loaded.notes)
        out = result(robot, args, wset, loaded.notes)
        print(json.dumps(out) if args.json else text(out, args))
        return 0
    if args.rpy is not None:
        raise InputError(
            "check: --rpy goes with --pose; with --poses the angles are the file's "
            "roll,pitch,yaw columns"
        )
    path = Path(args.poses)
    header, rows, poses = read_poses(path)
    total = len(rows)
    _common.announce(loaded.notes)
    if convention != "rpy":
        from ..rotation import EULER_CONVENTIONS

        _common.announce(
            [
                "the roll,pitch,yaw columns are read as the angles (a, b, c) of --euler "
                f"{convention}: {EULER_CONVENTIONS[convention]}"
            ]
        )
    done, (inside, margin, feasible, capacity), stopped = check_chunks(
        robot, poses, wset, convention, limit.at
    )
    limit.commit()
    rows, poses = rows[:done], poses[:done]
    pairs = touching_pairs(robot, poses, args, convention)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    columns = (
        ("wrench_closure", "margin")
        + (("wrench_feasible", "capacity_margin") if wset is not None else ())
        + (("interference",) if pairs is not None else ())
    )
    extra = [c for c in columns if c not in header]
    writer.writerow(header + extra)
    for k, (row, ins, mar) in enumerate(zip(rows, inside, margin)):
        row = list(row)
        values = [("wrench_closure", str(bool(ins)).lower()), ("margin", repr(float(mar)))]
        if wset is not None:
            values += [
                ("wrench_feasible", str(bool(feasible[k])).lower()),
                ("capacity_margin", repr(float(capacity[k]))),
            ]
        if pairs is not None:  # the touching pairs, e.g. "4-6;2-8" (empty: none)
            values.append(("interference", ";".join(f"{i}-{j}" for i, j in pairs[k])))
        for name, value in values:
            if name in header:
                row[header.index(name)] = value
            else:
                row.append(value)
        writer.writerow(row)
    if stopped is not None:
        limit_seconds = _common.time_limit_value(args)
        if args.out:  # no partial output file
            print(
                f"cdpr-design: {_common.limit_reason(stopped, limit_seconds)} ({done} of {total} "
                f"poses checked); {args.out} not written",
                file=sys.stderr,
            )
        else:
            sys.stdout.write(out.getvalue())
            print(
                f"cdpr-design: {_common.limit_reason(stopped, limit_seconds)}: the rows above "
                f"are the first {done} of {total} poses",
                file=sys.stderr,
            )
        return 3
    if args.out:
        from .._files import write_text_atomic

        write_text_atomic(Path(args.out), out.getvalue())
        print(
            f"{len(rows)} poses, {int(inside.sum())} inside; written to {args.out}",
            file=sys.stderr,
        )
    else:
        sys.stdout.write(out.getvalue())
    if len(poses) and not inside.any():
        from ..rotation import euler

        angles = np.unique(poses[:, 3:], axis=0)[:50]
        why = _common.reason(robot, euler(angles, convention), empty=True)
        if why:
            print(f"cdpr-design: no pose inside: {why}", file=sys.stderr)
    elif robot.suspended:
        print(_common.empty_note(robot.name, True), file=sys.stderr)
    return 0
