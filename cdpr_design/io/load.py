"""One entry point for every robot a user can name: a file of any supported format or a
bundled robot.

:func:`load_robot` dispatches on the file suffix to the robot's own TOML format
(:meth:`Robot.from_toml <cdpr_design.robot.Robot.from_toml>`), the CASPR and WireX
importers of this package, and otherwise looks the name up in
:mod:`cdpr_design.library`.  It lives here, above both, so that :mod:`cdpr_design.robot`
knows only its own format.
"""

from __future__ import annotations

from pathlib import Path

from .. import library
from ..errors import RobotFileError
from ..robot import Robot
from .caspr_xml import read_caspr_xml
from .wcrfx import read_wcrfx

__all__ = ["load_robot"]

#: The reader of each robot-file suffix.
_READERS = {".toml": Robot.from_toml, ".xml": read_caspr_xml, ".wcrfx": read_wcrfx}


def load_robot(spec) -> Robot:
    """A robot from a file or a bundled robot's name.

    Parameters
    ----------
    spec : str or path
        A robot file (``.toml``, CASPR ``.xml``, WireX ``.wcrfx``; any other existing
        file is read as TOML) or a library name (matched as :func:`cdpr_design.library.load`
        matches it).

    Returns
    -------
    Robot

    Raises
    ------
    RobotFileError
        If a file with one of those suffixes does not exist or cannot be read.
    InputError
        If ``spec`` is neither a file nor a bundled robot's name.

    Examples
    --------
    >>> from cdpr_design.io import load_robot
    >>> load_robot("IPAnema 2").m
    8
    """
    path = Path(spec)
    suffix = path.suffix.lower()
    if suffix in _READERS or path.exists():
        if not path.exists():
            raise RobotFileError(f"{path}: no such robot file")
        return _READERS.get(suffix, Robot.from_toml)(path)
    return library.load(str(spec))
