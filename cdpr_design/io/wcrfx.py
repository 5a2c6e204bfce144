"""Import a WireX / WireLib robot file (``*.wcrfx``) as a :class:`~cdpr_design.robot.Robot`.

The layout (gldkhoward/WireX, ``config/robots/*.wcrfx``)::

    <models version="0.31">
      <robot name="SEGESTA" author="Uni. Duisburg" motionpattern="3R3T">
        <geometry>
          <chain id="1" winchtype="...">
            <base x="-0.415" y="-0.315" z="0.0" a11="1" ... radius="0.025" />
            <platform x="-0.0525" y="-0.1" z="0.0" a11="1" ... />
          </chain>
          ...
        </geometry>
        <application min_cable_load="40" max_cable_load="1000" />
      </robot>
    </models>

``base`` points are in the world frame, ``platform`` points in the platform frame, in
metres (SI units).  Rotations (``a11`` ... ``a33``), winches, cables and other metadata
are ignored.  What the import simplifies it says in
:attr:`Imported.notes <cdpr_design.io._xml.Imported>`: a ``base`` with a ``radius`` is a
pulley, taken as a fixed anchor at the base point (WireX's default, point-shaped
kinematics does the same; with its pulley kinematics the cable leaves up to twice the
radius away); a motion pattern other than 3R3T is still modelled in 6 DOF; a file of
several robots is read for its first.

Names: several WireX files name their robot after another one (COPacabana_Handling.wcrfx
and COPacabana_Inspection.wcrfx hold a robot named "IPAnema", WDPSS.wcrfx one named
"IPAnema 2"), so the robot is named after the file unless its inner name is the file's
(ignoring case and characters other than letters and digits), and the inner name is
kept in brackets: ``"WDPSS (inner name IPAnema 2)"``.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import RobotFileError
from ..robot import Robot, suspended_layout
from ._xml import Imported, cables_phrase, finite_number, metres, parse_xml

__all__ = ["read_wcrfx", "import_wcrfx", "wcrfx_robots", "WcrfxRobot"]

_KIND = "WireX robot file"


def read_wcrfx(path) -> Robot:
    """Read the first robot of a WireX ``.wcrfx`` file.

    Parameters
    ----------
    path : str or Path
        The ``.wcrfx`` file.

    Returns
    -------
    Robot
        One cable per ``chain`` element, in file order: base anchors and platform
        attachments [m] from the ``x``/``y``/``z`` attributes of its ``base`` and
        ``platform`` children.  Tension limits [N] are the ``min_cable_load`` and
        ``max_cable_load`` of the ``application`` element when both are given;
        ``suspended`` by :func:`~cdpr_design.robot.suspended_layout`.  The name is the
        robot's ``name`` attribute when it is the file's name, else the file stem
        followed by the inner name (see the module docstring); cables are named
        ``"chain <id>"``.  :func:`import_wcrfx` also gives what the import simplified.

    Raises
    ------
    RobotFileError
        Naming the file, the chain and the field: unreadable or malformed XML, no
        ``robot`` or no ``chain`` element, a missing ``base``/``platform`` element or
        coordinate, non-numeric, NaN or infinite values, bad cable loads; and the checks
        of :class:`Robot` (at least 7 cables, no two identical cables).

    Examples
    --------
    >>> robot = read_wcrfx("Segesta.wcrfx")  # doctest: +SKIP
    >>> robot.m  # doctest: +SKIP
    8
    """
    return import_wcrfx(path).robot


class WcrfxRobot(NamedTuple):
    """One ``robot`` element of a WireX file, as ``cdpr-design robots FILE`` lists it.

    Attributes
    ----------
    name : str
         : Its ``name`` attribute ("" if absent).
    inner_name : str
         : Its number of cables (``chain`` elements).
    m : int
         : Its ``motionpattern`` attribute ("" if absent).
    motion_pattern : str
    """

    #: The name the import gives it (see :func:`read_wcrfx`).
    name: str
    #: Its ``name`` attribute ("" if absent).
    inner_name: str
    #: Its number of cables (``chain`` elements).
    m: int
    #: Its ``motionpattern`` attribute ("" if absent).
    motion_pattern: str


def _robot_elements(path: Path) -> list[ET.Element]:
    root = parse_xml(path, _KIND)
    robots = [root] if root.tag == "robot" else root.findall("robot")
    if not robots:
        raise RobotFileError(f"{path}: <{root.tag}>: no <robot> element (expected a {_KIND})")
    return robots


def _key(name: str) -> str:
    return re.sub(r"[^0-9a-z]", "", name.lower())


def _name(inner: str, path: Path) -> str:
    """The inner name when it is the file's, else the file stem with the inner name kept."""
    stem = path.stem
    if not inner:
        return stem
    return inner if _key(inner) == _key(stem) else f"{stem} (inner name {inner})"


def wcrfx_robots(path) -> list[WcrfxRobot]:
    """The robots of a WireX file, in file order (:func:`read_wcrfx` reads the first).

    Raises
    ------
    RobotFileError
        If the file cannot be read or holds no ``robot`` element.
    """
    path = Path(path)
    return [
        WcrfxRobot(
            _name(el.get("name") or "", path),
            el.get("name") or "",
            len(list(el.iter("chain"))),
            el.get("motionpattern") or "",
        )
        for el in _robot_elements(path)
    ]


def import_wcrfx(path) -> Imported:
    """:func:`read_wcrfx`, with the notes on what the import simplified.

    Returns
    -------
    Imported
        The robot and one line per simplification (pulleys taken as fixed anchors, with
        the largest displacement that neglects; a motion pattern other than 3R3T; the
        robots of the file not read).
    """
    path = Path(path)
    robots = _robot_elements(path)
    robot_el = robots[0]
    chains = list(robot_el.iter("chain"))
    if not chains:
        raise RobotFileError(f"{path}: <robot>: no cables (no <chain> element)")

    base, platform, names, radii = [], [], [], {}
    for i, chain in enumerate(chains, start=1):
        chain_id = chain.get("id")
        what = f"{path}: chain {i}" + (f" (id {chain_id!r})" if chain_id is not None else "")
        base.append(_point(chain, "base", what))
        platform.append(_point(chain, "platform", what))
        names.append(f"chain {chain_id}" if chain_id else f"chain {i}")
        radius = chain.find("base").get("radius")
        if radius is not None:
            r = finite_number(radius, f"{what}: <base>: attribute 'radius'")
            if r > 0:
                radii[i] = r
    if len(set(names)) != len(names):
        names = [f"chain {i}" for i in range(1, len(chains) + 1)]

    inner = robot_el.get("name") or ""
    author = robot_el.get("author")
    robot = Robot(
        base=np.array(base),
        platform=np.array(platform),
        name=_name(inner, path),
        source=f"{_KIND} {path.name}"
        + (f", robot {inner!r}" if inner else "")
        + (f" (author: {author})" if author else ""),
        cable_names=tuple(names),
        tension_limits=_loads(robot_el, path, len(chains)),
        suspended=suspended_layout(base, platform),
        origin=str(path),
    )
    m, notes = len(chains), []
    if radii:
        notes.append(
            f"{cables_phrase(radii, m).replace('cable', 'chain')} "
            f"leave{'s' if len(radii) in (1, m) else ''} the frame over pulleys (<base radius> "
            f"{metres(radii.values())}), modelled as fixed anchors at the base points, as "
            "WireX's default kinematics does: with its pulley kinematics the cable leaves up to "
            f"{2 * max(radii.values()):.4g} m (twice the radius) from them"
        )
    pattern = robot_el.get("motionpattern")
    if pattern and pattern != "3R3T":
        notes.append(
            f"the robot's motion pattern is {pattern}; it is modelled as a 6-DOF (3R3T) platform"
        )
    if len(robots) > 1:
        notes.append(
            f"the file holds {len(robots)} robots; the first is read (`cdpr-design robots "
            f"{path}` lists them)"
        )
    return Imported(robot, tuple(notes))


def _point(chain: ET.Element, tag: str, what: str) -> list[float]:
    """The x, y, z attributes [m] of the child ``tag`` of a chain."""
    el = chain.find(tag)
    if el is None:
        raise RobotFileError(f"{what}: missing element <{tag}>")
    coords = []
    for axis in "xyz":
        text = el.get(axis)
        if text is None:
            raise RobotFileError(f"{what}: <{tag}>: missing attribute {axis!r}")
        coords.append(finite_number(text, f"{what}: <{tag}>: attribute {axis!r}"))
    return coords


def _loads(robot_el: ET.Element, path: Path, m: int) -> np.ndarray | None:
    """Tension limits (m, 2) [N] from ``<application>``, or None when not both given."""
    app = robot_el.find("application")
    if app is None or app.get("min_cable_load") is None or app.get("max_cable_load") is None:
        return None
    lo = finite_number(
        app.get("min_cable_load"), f"{path}: <application>: attribute 'min_cable_load'"
    )
    hi = finite_number(
        app.get("max_cable_load"), f"{path}: <application>: attribute 'max_cable_load'"
    )
    if not 0 <= lo <= hi:
        raise RobotFileError(
            f"{path}: <application>: 0 <= min_cable_load <= max_cable_load must hold, got "
            f"{lo:g}, {hi:g}"
        )
    return np.tile([lo, hi], (m, 1))
