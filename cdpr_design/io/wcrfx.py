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
metres (SI units).  Rotations (``a11`` ... ``a33``), radii, winches, cables and other
metadata are ignored.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..errors import RobotFileError
from ..robot import Robot
from ._xml import finite_number, parse_xml

__all__ = ["read_wcrfx"]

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
        ``max_cable_load`` of the ``application`` element when both are given.  The
        name is the robot's ``name`` attribute (the file stem if absent); cables are
        named ``"chain <id>"``.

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
    path = Path(path)
    root = parse_xml(path, _KIND)
    robot_el = root if root.tag == "robot" else root.find("robot")
    if robot_el is None:
        raise RobotFileError(f"{path}: <{root.tag}>: no <robot> element (expected a {_KIND})")
    chains = list(robot_el.iter("chain"))
    if not chains:
        raise RobotFileError(f"{path}: <robot>: no cables (no <chain> element)")

    base, platform, names = [], [], []
    for i, chain in enumerate(chains, start=1):
        chain_id = chain.get("id")
        what = f"{path}: chain {i}" + (f" (id {chain_id!r})" if chain_id is not None else "")
        base.append(_point(chain, "base", what))
        platform.append(_point(chain, "platform", what))
        names.append(f"chain {chain_id}" if chain_id else f"chain {i}")
    if len(set(names)) != len(names):
        names = [f"chain {i}" for i in range(1, len(chains) + 1)]

    name = robot_el.get("name") or path.stem
    author = robot_el.get("author")
    return Robot(
        base=np.array(base),
        platform=np.array(platform),
        name=name,
        source=f"{_KIND} {path.name}" + (f" (author: {author})" if author else ""),
        cable_names=tuple(names),
        tension_limits=_loads(robot_el, path, len(chains)),
        origin=str(path),
    )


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
    lo = finite_number(app.get("min_cable_load"), f"{path}: <application>: attribute 'min_cable_load'")
    hi = finite_number(app.get("max_cable_load"), f"{path}: <application>: attribute 'max_cable_load'")
    if not 0 <= lo <= hi:
        raise RobotFileError(
            f"{path}: <application>: 0 <= min_cable_load <= max_cable_load must hold, got {lo:g}, {hi:g}"
        )
    return np.tile([lo, hi], (m, 1))
