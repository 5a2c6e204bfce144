"""Import a CASPR cables file (``*_cables.xml``) as a :class:`~cdpr_design.robot.Robot`.

CASPR (darwinlau/CASPR) describes the cables of a model in a file like::

    <cables default_cable_set="original">
      <cable_set id="original">
        <cable_ideal name="cable 1" attachment_reference="joint">
          <properties>
            <force_min>0.0</force_min>
            <force_max>200</force_max>
          </properties>
          <attachments>
            <attachment><link>0</link><location>-4.0 3.0 5.0</location></attachment>
            <attachment><link>1</link><location>-0.65 0.125 0.25</location></attachment>
          </attachments>
        </cable_ideal>
        ...
      </cable_set>
    </cables>

Link 0 is the base (world frame), link 1 the platform (platform frame); locations are
in metres.  A ``base_rotating_pulley`` attachment counts as the base anchor at its
``fixed_location``.  Every ``cable_*`` element of the chosen set that has
``<attachments>`` is a cable (``cable_ideal`` and the other CASPR cable kinds alike);
its elastic properties are ignored.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..errors import RobotFileError
from ..robot import Robot
from ._xml import finite_number, finite_numbers, parse_xml

__all__ = ["read_caspr_xml"]

_KIND = "CASPR cables file"


def read_caspr_xml(path, cable_set: str | None = None) -> Robot:
    """Read one cable set of a CASPR cables file.

    Parameters
    ----------
    path : str or Path
        The CASPR cables XML file.
    cable_set : str, optional
        The ``id`` of the ``cable_set`` to read; defaults to the root attribute
        ``default_cable_set`` (or to the only set when the file has one).

    Returns
    -------
    Robot
        Base anchors and platform attachments [m]; cable names from the ``name``
        attributes; tension limits [N] from ``force_min``/``force_max`` when every
        cable gives both.  The name is the file name without ``_cables``, followed by
        the set id when it is not the file's default set.

    Raises
    ------
    RobotFileError
        Naming the file, the cable set, the cable and the field: unreadable or
        malformed XML, unknown cable set, no cables, a missing or non-numeric
        ``link``/``location``, NaN or infinite values, a cable without exactly one base
        and one platform attachment, bad force limits; and the checks of
        :class:`Robot` (at least 7 cables, no two identical cables).

    Examples
    --------
    >>> robot = read_caspr_xml("IPAnema_2_cables.xml")  # doctest: +SKIP
    >>> robot.m  # doctest: +SKIP
    8
    """
    path = Path(path)
    root = parse_xml(path, _KIND)
    if root.tag != "cables":
        raise RobotFileError(f"{path}: expected a {_KIND} with root element <cables>, got <{root.tag}>")
    chosen = _choose_set(root, path, cable_set)
    set_id = chosen.get("id", "")
    where = f"{path}: cable set {set_id!r}"

    cables = [
        el for el in chosen
        if isinstance(el.tag, str) and el.tag.startswith("cable") and (el.tag == "cable_ideal" or el.find("attachments") is not None)
    ]
    if not cables:
        raise RobotFileError(f"{where}: no cables (no <cable_ideal> or other <cable_*> element with <attachments>)")

    base, platform, names, limits = [], [], [], []
    for i, el in enumerate(cables, start=1):
        label = el.get("name")
        what = f"{where}, cable {i}" + (f" ({label!r})" if label else "")
        a, b = _attachments(el, what)
        base.append(a)
        platform.append(b)
        names.append(label if label else f"cable {i}")
        limits.append(_force_limits(el, what))

    tension = np.array(limits) if all(t is not None for t in limits) else None
    default = root.get("default_cable_set")
    stem = path.stem.removesuffix("_cables").replace("_", " ").strip() or path.stem
    name = stem if set_id == default or (default is None and len(root.findall("cable_set")) == 1) else f"{stem} {set_id}"
    return Robot(
        base=np.array(base),
        platform=np.array(platform),
        name=name,
        source=f"{_KIND} {path.name}, cable set {set_id!r}",
        cable_names=tuple(names),
        tension_limits=tension,
        origin=f"{path} (cable set {set_id!r})",
    )


def _choose_set(root: ET.Element, path: Path, cable_set: str | None) -> ET.Element:
    """The ``cable_set`` element to read (by argument, default attribute, or the only one)."""
    sets = root.findall("cable_set")
    if not sets:
        raise RobotFileError(f"{path}: <cables>: no <cable_set> element")
    ids = ", ".join(repr(s.get("id", "")) for s in sets)
    if cable_set is not None:
        wanted, origin = cable_set, "requested cable set"
    else:
        wanted, origin = root.get("default_cable_set"), "attribute 'default_cable_set'"
        if wanted is None:
            if len(sets) == 1:
                return sets[0]
            raise RobotFileError(
                f"{path}: <cables>: missing attribute 'default_cable_set' and several cable sets ({ids}); "
                "choose one with cable_set="
            )
    for s in sets:
        if s.get("id") == wanted:
            return s
    raise RobotFileError(f"{path}: <cables>: {origin} {wanted!r} is not in the file (cable sets: {ids})")


def _child_text(el: ET.Element, tag: str, what: str) -> str:
    """Text of the child ``tag`` of ``el``; error if the child is missing."""
    child = el.find(tag)
    if child is None:
        raise RobotFileError(f"{what}: missing field {tag!r}")
    return child.text or ""


def _attachments(el: ET.Element, what: str) -> tuple[list[float], list[float]]:
    """The base anchor and the platform attachment [m] of one cable element."""
    atts = el.find("attachments")
    if atts is None:
        raise RobotFileError(f"{what}: missing field 'attachments'")
    points: dict[int, list[list[float]]] = {0: [], 1: []}
    for j, att in enumerate((a for a in atts if isinstance(a.tag, str)), start=1):
        at = f"{what}, attachment {j}"
        if att.tag == "attachment":
            link_text = _child_text(att, "link", at).strip()
            if link_text not in ("0", "1"):
                raise RobotFileError(
                    f"{at}: field 'link': expected 0 (base) or 1 (platform) for a single-platform robot, got {link_text!r}"
                )
            link = int(link_text)
            points[link].append(finite_numbers(_child_text(att, "location", at), 3, f"{at}: field 'location'"))
        elif att.tag == "base_rotating_pulley":
            points[0].append(finite_numbers(_child_text(att, "fixed_location", at), 3, f"{at} (base_rotating_pulley): field 'fixed_location'"))
        else:
            raise RobotFileError(f"{at}: unsupported attachment element <{att.tag}> (expected <attachment> or <base_rotating_pulley>)")
    if len(points[0]) != 1 or len(points[1]) != 1:
        raise RobotFileError(
            f"{what}: field 'attachments': expected one attachment on link 0 (base) and one on link 1 (platform), "
            f"got {len(points[0])} on the base and {len(points[1])} on the platform"
        )
    return points[0][0], points[1][0]


def _force_limits(el: ET.Element, what: str) -> list[float] | None:
    """``[force_min, force_max]`` [N] of one cable, or None when not both given."""
    props = el.find("properties")
    if props is None:
        return None
    lo, hi = props.find("force_min"), props.find("force_max")
    if lo is None or hi is None:
        return None
    fmin = finite_number(lo.text, f"{what}: field 'force_min'")
    fmax = finite_number(hi.text, f"{what}: field 'force_max'")
    if not 0 <= fmin <= fmax:
        raise RobotFileError(f"{what}: fields 'force_min', 'force_max': 0 <= force_min <= force_max must hold, got {fmin:g}, {fmax:g}")
    return [fmin, fmax]
