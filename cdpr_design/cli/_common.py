"""What the commands share: reading a robot, checking flag values, the orientation, time
limit and limits flags, the notes and reasons the commands print.

Imports of the library, and of numpy, stay inside the functions, so that building the
parser (and ``cdpr-design --help``) loads none of them.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from ..errors import InputError

__all__ = [
    "FIGURES",
    "ROBOT_HELP",
    "add_robot_arguments",
    "load",
    "announce",
    "add_rotation_flags",
    "euler_flag",
    "orientation",
    "orientation_words",
    "finite",
    "wrench_set",
    "check_suffix",
    "empty_note",
    "add_limits_flags",
    "limits_args",
    "add_time_limit",
    "time_limit_value",
    "limit_reason",
    "reason",
]

#: Figure files the commands write, by suffix.
FIGURES = {".png", ".svg", ".pdf"}
#: The ROBOT argument's help.
ROBOT_HELP = (
    "robot file (.toml, CASPR .xml, WireX .wcrfx), CASPR FILE.xml#SET, or library name "
    "(`cdpr-design robots FILE` lists a file's cable sets)"
)
#: The --euler flag's help: the conventions and where their angles come from.
EULER_HELP = (
    "convention of the --rpy angles (a, b, c) [deg]: rpy (default) R = Rz(c)·Ry(b)·Rx(a), roll "
    "pitch yaw; xyz R = Rx(a)·Ry(b)·Rz(c), CASPR's SPATIAL_EULER_XYZ; zyx R = Rz(a)·Ry(b)·Rx(c), "
    "WireX's getMatrixFromXYZ (its orientation dialog, Euler_a..c); wirex-py R = "
    "Rz(c)·Ry(-b)·Rx(a), WireX's Python setRotationXYZ(x, y, z)"
)


# -- the robot -----------------------------------------------------------------------------
def add_robot_arguments(p, **kwargs) -> None:
    """The ROBOT argument and ``--cable-set``."""
    p.add_argument("robot", metavar="ROBOT", help=ROBOT_HELP, **kwargs)
    p.add_argument(
        "--cable-set",
        metavar="NAME",
        help="the CASPR cable set to read (default: the file's default_cable_set; also "
        "FILE.xml#NAME)",
    )


def load(args):
    """The ROBOT argument (and ``--cable-set``) as an :class:`~cdpr_design.io.Imported`:
    the robot and the notes on what its import simplified (not printed yet)."""
    from ..io import CableSetError, open_robot

    cable_set = getattr(args, "cable_set", None)
    if cable_set is not None and not cable_set.strip():
        raise InputError("--cable-set: expected a cable set name, got an empty string")
    try:
        return open_robot(args.robot, cable_set=cable_set)
    except CableSetError as exc:
        raise InputError(
            exc.message("choose one with --cable-set NAME (or FILE.xml#NAME)")
        ) from None


def announce(notes) -> None:
    """Print the import's notes on stderr, one line each (after the flags are checked, so
    that bad input still gives one line)."""
    for note in notes:
        print(f"note: {note}", file=sys.stderr)


# -- orientations --------------------------------------------------------------------------
def add_rotation_flags(p, what: str = "platform orientation") -> None:
    """``--rpy A B C`` and ``--euler CONVENTION``."""
    p.add_argument(
        "--rpy",
        nargs=3,
        type=float,
        metavar=("R", "P", "Y"),
        help=f"{what}: three angles [deg], roll pitch yaw unless --euler says otherwise",
    )
    p.add_argument("--euler", metavar="CONVENTION", help=EULER_HELP)


def euler_flag(args) -> str:
    """The ``--euler`` convention (default ``rpy``), checked."""
    from ..rotation import euler_convention

    value = getattr(args, "euler", None)
    return "rpy" if value is None else euler_convention(value, "--euler")


def orientation(args, needs_angles: bool = True):
    """The rotation (3, 3) of ``--rpy`` in the ``--euler`` convention (identity without
    ``--rpy``), and its description: ``{"euler": NAME, "angles": [a, b, c]}``.

    With ``needs_angles``, ``--euler`` without ``--rpy`` is refused (it would change nothing).
    """
    import numpy as np

    from ..rotation import euler

    convention = euler_flag(args)
    finite(args.rpy, "--rpy")
    if args.rpy is None:
        if needs_angles and getattr(args, "euler", None) is not None:
            raise InputError("--euler: goes with --rpy A B C (the angles it names)")
        return np.eye(3), {"euler": convention, "angles": [0.0, 0.0, 0.0]}
    angles = [float(a) for a in args.rpy]
    return euler(angles, convention), {"euler": convention, "angles": angles}


def orientation_words(desc: dict) -> str:
    """``"rpy (1.0, 2.0, 3.0) deg [R = Rz(yaw)·Ry(pitch)·Rx(roll)]"`` for a header."""
    from ..rotation import EULER_CONVENTIONS

    name = desc["euler"]
    label = "rpy" if name == "rpy" else f"euler {name}"
    return f"{label} {tuple(desc['angles'])} deg [{EULER_CONVENTIONS[name]}]"


# -- time limit ----------------------------------------------------------------------------
def add_time_limit(p) -> None:
    """``--time-limit S``."""
    p.add_argument(
        "--time-limit",
        type=float,
        metavar="S",
        help="stop after S seconds with exit code 3, printing what was done (no output file is "
        "written)",
    )


def time_limit_value(args) -> float | None:
    """The ``--time-limit`` [s], checked (None: no limit)."""
    value = getattr(args, "time_limit", None)
    if value is not None and not (math.isfinite(value) and value > 0):
        raise InputError(f"--time-limit: expected a number of seconds > 0, got {value:g}")
    return value


def limit_reason(exc, seconds: float) -> str:
    """The one-line reason of a :class:`~cdpr_design.errors.TimeLimitReached`, with the limit."""
    return exc.reason.replace("time limit reached", f"time limit of {seconds:g} s reached", 1)


# -- reasons -------------------------------------------------------------------------------
def reason(robot, rotations, *, empty: bool, position=None, z_range=None) -> str | None:
    """Why a result is degenerate, in one line (None when nothing needs explaining).

    A wrench matrix of rank < 6 at every pose (:func:`~cdpr_design.closure.degeneracy`);
    at one ``position``, a singular pose; a suspended design: its empty workspace, or the
    thin layer next to its anchors that it has.
    """
    from ..closure.degeneracy import degeneracy, pose_rank

    d = degeneracy(robot, rotations)
    if d is not None:
        return d.reason
    if position is not None:
        import numpy as np

        R = np.asarray(rotations).reshape(-1, 3, 3)[0]
        try:
            r = pose_rank(robot, position, R)
        except InputError:
            return "the position is on a cable anchor (a cable of zero length)"
        if r < 6:
            return (
                f"the wrench matrix has rank {r} at this pose: a singular pose (rank 6 at poses "
                "nearby)"
            )
    if robot.suspended:
        return suspended_reason(robot, empty, z_range)
    return None


def suspended_reason(robot, empty: bool, z_range=None) -> str:
    """The suspended design's line: its anchor layer, and what that leaves."""
    from ..robot import anchor_layer

    _, thickness, extent = anchor_layer(robot.base, robot.platform)
    layer = (
        f"its anchors and attachments span a layer {thickness:.3g} m thick across {extent:.3g} m"
    )
    if empty:
        return (
            f"suspended design ({layer}): away from the anchors every cable pulls towards them, "
            "so there is no wrench-closure pose here"
        )
    where = f" (z from {z_range[0]:.6g} to {z_range[1]:.6g} m)" if z_range else ""
    return (
        f"suspended design ({layer}): only the thin layer next to the anchors{where}, where the "
        "platform reaches them, is in the wrench-closure workspace"
    )


def finite(values, flag: str):
    """``values`` of ``flag`` (None: not given), if they are all finite."""
    if values is not None and not all(map(math.isfinite, values)):
        raise InputError(f"{flag}: expected finite numbers, got {values}")
    return values


def wrench_set(path):
    """The ``--wrench-set`` file, or None."""
    if path is None:
        return None
    from ..wfw import WrenchSet

    return WrenchSet.from_toml(path)


def check_suffix(flag: str, value, suffixes) -> None:
    """Reject an output file name with the wrong suffix before any work is done."""
    if value and Path(value).suffix.lower() not in suffixes:
        raise InputError(
            f"{flag}: expected a {' or '.join(sorted(suffixes))} file name, got {value!r}"
        )


def empty_note(name: str, suspended: bool) -> str:
    """The note printed for a robot marked as a suspended design ("" otherwise)."""
    if not suspended:
        return ""
    return (
        f"{name} is marked as a suspended design: it has no wrench-closure pose below its anchors "
        "(a thin layer next to the anchor plane can still be in the WCW)"
    )


# -- limits (interference, collisions, lengths) ----------------------------------------
def add_limits_flags(p, lengths: bool = True) -> None:
    """``--interference`` and ``--cable-radius``; with
    ``lengths`` also ``--lengths`` and ``--home``."""
    p.add_argument(
        "--interference",
        action="store_true",
        help="cable-cable interference"
        + (", cable-body collisions and cable lengths" if lengths else ""),
    )
    p.add_argument(
        "--cable-radius",
        type=float,
        default=0.0,
        metavar="R",
        help="cable radius [m]: cables interfere closer than 2 R (default 0)",
    )
    if lengths:
        p.add_argument(
            "--lengths",
            nargs=2,
            type=float,
            metavar=("LMIN", "LMAX"),
            help="cable length range [m] for every cable (default: the robot file's 'length')",
        )
        p.add_argument(
            "--home",
            nargs=2,
            type=float,
            metavar=("X", "Y"),
            help="home position of the interference-free region (default: the cross-section's "
            "centroid)",
        )


def limits_args(args) -> None:
    """Validate the limits flags before any work; they need --interference."""
    from ..limits.interference import check_radius

    finite([args.cable_radius], "--cable-radius")
    if args.cable_radius < 0:
        raise InputError(f"--cable-radius: expected a radius >= 0 [m], got {args.cable_radius:g}")
    check_radius(args.cable_radius)
    lengths, home = getattr(args, "lengths", None), getattr(args, "home", None)
    finite(lengths, "--lengths")
    finite(home, "--home")
    if lengths is not None and not (0 <= lengths[0] <= lengths[1]):
        raise InputError(f"--lengths: expected 0 <= LMIN <= LMAX [m], got {lengths}")
    if not args.interference and (args.cable_radius or lengths is not None or home is not None):
        raise InputError("--cable-radius, --lengths and --home go with --interference")
