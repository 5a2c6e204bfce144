"""One entry point for every robot a user can name: a file of any supported format or a
bundled robot.

:func:`load_robot` dispatches on the file suffix to the robot's own TOML format
(:meth:`Robot.from_toml <cdpr_design.robot.Robot.from_toml>`), the CASPR and WireX
importers of this package, and otherwise looks the name up in
:mod:`cdpr_design.library`; :func:`open_robot` also returns what an import simplified,
and :func:`robot_file_contents` what a file holds (a CASPR file's cable sets, a WireX
file's robots).  It lives here, above both, so that :mod:`cdpr_design.robot` knows only
its own format.

A CASPR cable set is named with ``cable_set=`` or in the spec itself, after a ``#``:
``"XL_Laser_cables.xml#darwin_model"``.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from .. import library
from ..errors import RobotFileError
from ..robot import Robot
from ._xml import Imported
from .caspr_xml import CableSet, caspr_cable_sets, import_caspr_xml
from .wcrfx import WcrfxRobot, import_wcrfx, wcrfx_robots

__all__ = [
    "load_robot",
    "open_robot",
    "split_spec",
    "robot_file_contents",
    "FileContents",
    "Imported",
]

#: The file formats by suffix: what the format is called.
_FORMATS = {".toml": "robot TOML file", ".xml": "CASPR cables file", ".wcrfx": "WireX robot file"}


def split_spec(spec, cable_set: str | None = None) -> tuple[Path, str | None]:
    """The file and the cable set of a spec ``FILE`` or ``FILE#SET`` (with ``cable_set``).

    A ``#`` counts as the separator only when the whole spec is not an existing file.

    Raises
    ------
    RobotFileError
        If the spec names a set after ``#`` and ``cable_set`` names another one.
    """
    path = Path(spec)
    text = str(spec)
    if "#" in text and not path.exists():
        head, _, tail = text.rpartition("#")
        if tail and cable_set is not None and tail != cable_set:
            raise RobotFileError(
                f"{head}: two cable sets named: {tail!r} after '#' and {cable_set!r}"
            )
        return Path(head), (tail or None) if cable_set is None else cable_set
    return path, cable_set


def open_robot(spec, *, cable_set: str | None = None) -> Imported:
    """A robot from a file or a bundled robot's name, with what its import simplified.

    Parameters
    ----------
    spec : str or path
        A robot file (``.toml``, CASPR ``.xml``, WireX ``.wcrfx``; any other existing
        file is read as TOML), a CASPR file and cable set ``FILE.xml#SET``, or a library
        name (matched as :func:`cdpr_design.library.load` matches it).
    cable_set : str, optional
        The CASPR cable set to read (the file's default otherwise).

    Returns
    -------
    Imported
        The robot and the import's notes (none for TOML files and bundled robots).

    Raises
    ------
    RobotFileError
        If a file with one of those suffixes does not exist or cannot be read, or a
        cable set is named for a file that has none.
    CableSetError
        For a CASPR file that needs a cable set named, or an unknown set (the message
        lists the file's sets and their cable counts).
    InputError
        If ``spec`` is neither a file nor a bundled robot's name.
    """
    path, cable_set = split_spec(spec, cable_set)
    suffix = path.suffix.lower()
    if suffix in _FORMATS or path.exists():
        if not path.exists():
            raise RobotFileError(f"{path}: no such robot file")
        if suffix == ".xml":
            return import_caspr_xml(path, cable_set)
        if cable_set is not None:
            raise RobotFileError(
                f"{path}: cable set {cable_set!r} named, but a "
                f"{_FORMATS.get(suffix, 'robot TOML file')} has no cable sets (only CASPR "
                "cables files do)"
            )
        if suffix == ".wcrfx":
            return import_wcrfx(path)
        return Imported(Robot.from_toml(path))
    if cable_set is not None:
        raise RobotFileError(
            f"{spec}: cable set {cable_set!r} named, but this is not a CASPR cables file (.xml)"
        )
    return Imported(library.load(str(spec)))


def load_robot(spec, *, cable_set: str | None = None) -> Robot:
    """A robot from a file or a bundled robot's name (:func:`open_robot` without the notes).

    Examples
    --------
    >>> from cdpr_design.io import load_robot
    >>> load_robot("IPAnema 2").m
    8
    """
    return open_robot(spec, cable_set=cable_set).robot


class FileContents(NamedTuple):
    """What a robot file holds: its format and its cable sets or robots.

    Attributes
    ----------
    path : Path
         : "CASPR cables file", "WireX robot file" or "robot TOML file".
    kind : str
         : A CASPR file's cable sets (empty otherwise).
    cable_sets : tuple[CableSet, ...]
         : A WireX file's robots, or a TOML file's one robot as a WcrfxRobot-like row.
    robots : tuple[WcrfxRobot, ...]
    """

    #: The file.
    path: Path
    #: "CASPR cables file", "WireX robot file" or "robot TOML file".
    kind: str
    #: A CASPR file's cable sets (empty otherwise).
    cable_sets: tuple[CableSet, ...] = ()
    #: A WireX file's robots, or a TOML file's one robot as a WcrfxRobot-like row.
    robots: tuple[WcrfxRobot, ...] = ()


def robot_file_contents(path) -> FileContents:
    """The cable sets of a CASPR file, or the robots of a WireX file (or a TOML file's robot).

    Raises
    ------
    RobotFileError
        If the file does not exist or cannot be read.
    """
    path = Path(path)
    if not path.exists():
        raise RobotFileError(f"{path}: no such robot file")
    suffix = path.suffix.lower()
    if suffix == ".xml":
        return FileContents(path, _FORMATS[".xml"], cable_sets=tuple(caspr_cable_sets(path)))
    if suffix == ".wcrfx":
        return FileContents(path, _FORMATS[".wcrfx"], robots=tuple(wcrfx_robots(path)))
    robot = Robot.from_toml(path)
    return FileContents(
        path, _FORMATS[".toml"], robots=(WcrfxRobot(robot.name, robot.name, robot.m, ""),)
    )
