"""What the commands share: reading a robot, checking flag values, the limits flags.

Imports of the library, and of numpy, stay inside the functions, so that building the
parser (and ``cdpr-design --help``) loads none of them.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import InputError

__all__ = ["FIGURES", "ROBOT_HELP", "robot", "rotation", "finite", "wrench_set", "check_suffix", "empty_note",
           "add_limits_flags", "limits_args"]

#: Figure files the commands write, by suffix.
FIGURES = {".png", ".svg", ".pdf"}
#: The ROBOT argument's help.
ROBOT_HELP = "robot file (.toml, CASPR .xml, WireX .wcrfx) or library name"


def robot(spec: str):
    """The ROBOT argument: a robot file or a bundled robot's name."""
    from ..io import load_robot

    return load_robot(spec)


def rotation(rpy_deg):
    """The rotation (3, 3) of an ``--rpy R P Y`` flag [deg] (None: the identity)."""
    import numpy as np

    from ..rotation import rpy

    if rpy_deg is None:
        return np.eye(3)
    return rpy(*rpy_deg)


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
        raise InputError(f"{flag}: expected a {' or '.join(sorted(suffixes))} file name, got {value!r}")


def empty_note(name: str, suspended: bool) -> str:
    """The note printed for a robot marked as a suspended design ("" otherwise)."""
    if not suspended:
        return ""
    return (f"{name} is marked as a suspended design: it has no wrench-closure pose below its anchors "
            "(a thin layer next to the anchor plane can still be in the WCW)")


# -- limits (interference, collisions, lengths) ----------------------------------------
def add_limits_flags(p, lengths: bool = True) -> None:
    """``--interference`` and ``--cable-radius``; with ``lengths`` also ``--lengths`` and ``--home``."""
    p.add_argument("--interference", action="store_true",
                   help="cable-cable interference" + (", cable-body collisions and cable lengths" if lengths else ""))
    p.add_argument("--cable-radius", type=float, default=0.0, metavar="R",
                   help="cable radius [m]: cables interfere closer than 2 R (default 0)")
    if lengths:
        p.add_argument("--lengths", nargs=2, type=float, metavar=("LMIN", "LMAX"),
                       help="cable length range [m] for every cable (default: the robot file's 'length')")
        p.add_argument("--home", nargs=2, type=float, metavar=("X", "Y"),
                       help="home position of the interference-free region (default: the cross-section's centroid)")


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
