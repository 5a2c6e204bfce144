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
in metres.  Every ``cable_*`` element of the chosen set that has ``<attachments>`` is a
cable (``cable_ideal`` and the other CASPR cable kinds alike, their elastic properties
ignored).

What the import simplifies, it says in :attr:`Imported.notes <cdpr_design.io._xml.Imported>`
(one line each):

- a ``base_rotating_pulley`` counts as the base anchor at its ``fixed_location``, a
  ``screw_base_rotating_pulley`` at its ``constant_winch_point``: the point where the
  cable leaves such a pulley moves with the cable's direction, up to twice the pulley
  radius away (and a screw-driven pulley also travels along its winch);
- cable kinds other than ``cable_ideal`` (e.g. passive springs) are counted as cables;
- when the model's bodies file (``*_bodies.xml`` beside it) has more than one moving
  link, only link 1, the one the cables pull, is modelled; when link 1 is not a
  6-DOF (``SPATIAL_*``) joint, the platform is still modelled as free in 6 DOF.

Platform points given relative to the centre of mass (``attachment_reference="com"``)
are moved to the joint frame by link 1's ``com_location`` when the bodies file gives it,
so that positions are those of the joint, as in CASPR's pose ``q``.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import RobotFileError
from ..robot import MIN_CABLES, Robot, suspended_layout
from ._xml import Imported, cables_phrase, finite_number, finite_numbers, metres, parse_xml

__all__ = ["read_caspr_xml", "import_caspr_xml", "caspr_cable_sets", "CableSet", "CableSetError"]

_KIND = "CASPR cables file"
_PULLEYS = {"base_rotating_pulley", "screw_base_rotating_pulley"}


class CableSet(NamedTuple):
    """One ``cable_set`` of a CASPR cables file, as ``cdpr-design robots FILE`` lists it.

    Attributes
    ----------
    id : str
         : Its number of cables.
    m : int
         : Whether it is the file's default set (``default_cable_set``, or the only set).
    default : bool
         : How many of its cables leave the frame over rotating pulleys.
    pulleys : int
         : The links its cables attach to (0: the base).
    links : tuple[int, ...]
         : Why it cannot be read as a 6-DOF cable robot ("" when it can).
    problem : str
    """

    #: The set's ``id``.
    id: str
    #: Its number of cables.
    m: int
    #: Whether it is the file's default set (``default_cable_set``, or the only set).
    default: bool
    #: How many of its cables leave the frame over rotating pulleys.
    pulleys: int
    #: The links its cables attach to (0: the base).
    links: tuple[int, ...]
    #: Why it cannot be read as a 6-DOF cable robot ("" when it can).
    problem: str


class CableSetError(RobotFileError):
    """No cable set was named where the file needs one, or the one named is not there.

    Its message lists the file's cable sets with their cable counts; :meth:`message`
    words the request for a caller (the CLI names its ``--cable-set`` flag).
    """

    def __init__(self, path: Path, problem: str, sets: list[CableSet]):
        self.path, self.problem, self.sets = path, problem, sets
        super().__init__(self.message())

    def message(self, how: str = "name one") -> str:
        """``PATH: PROBLEM; HOW: 'a' (8 cables), 'b' (12 cables)``."""
        listing = ", ".join(f"{s.id!r} ({s.m} cables)" for s in self.sets)
        return f"{self.path}: {self.problem}; {how}: {listing}"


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
        cable gives both; ``suspended`` by :func:`~cdpr_design.robot.suspended_layout`.
        The name is the file name without ``_cables``, followed by the set id when it
        is not the file's default set.  :func:`import_caspr_xml` also gives what the
        import simplified.

    Raises
    ------
    CableSetError
        No set named in a file of several sets without a default, or an unknown set:
        the message lists the sets with their cable counts.
    RobotFileError
        Naming the file, the cable set, the cable and the field: unreadable or
        malformed XML, no cables, a missing or non-numeric ``link``/``location``, NaN
        or infinite values, a cable without exactly one base and one platform
        attachment, bad force limits; and the checks of :class:`Robot` (at least 7
        cables, no two identical cables).

    Examples
    --------
    >>> robot = read_caspr_xml("IPAnema_2_cables.xml")  # doctest: +SKIP
    >>> robot.m  # doctest: +SKIP
    8
    """
    return import_caspr_xml(path, cable_set).robot


def caspr_cable_sets(path) -> list[CableSet]:
    """The cable sets of a CASPR cables file, in file order.

    Raises
    ------
    RobotFileError
        If the file cannot be read, is not a cables file or has no cable set.
    """
    path = Path(path)
    root = _root(path)
    return _sets(root, path)


def import_caspr_xml(path, cable_set: str | None = None) -> Imported:
    """:func:`read_caspr_xml`, with the notes on what the import simplified.

    Returns
    -------
    Imported
        The robot and one line per simplification (rotating pulleys taken as fixed
        anchors, with the largest displacement that neglects; cables of other kinds;
        the links the cables do not pull; a joint with fewer than 6 DOF).
    """
    path = Path(path)
    root = _root(path)
    chosen = _choose_set(root, path, cable_set)
    set_id = chosen.get("id", "")
    where = f"{path}: cable set {set_id!r}"

    cables = _cables(chosen)
    if not cables:
        raise RobotFileError(
            f"{where}: no cables (no <cable_ideal> or other <cable_*> element with <attachments>)"
        )
    bodies = _bodies(path)

    base, platform, names, limits, pulleys, kinds = [], [], [], [], [], {}
    for i, el in enumerate(cables, start=1):
        label = el.get("name")
        what = f"{where}, cable {i}" + (f" ({label!r})" if label else "")
        a, b, pulley = _attachments(el, what)
        if (
            el.get("attachment_reference") == "com"
            and bodies is not None
            and bodies.com is not None
        ):
            b = list(np.add(b, bodies.com))  # to the joint frame: positions are the joint's
        base.append(a)
        platform.append(b)
        names.append(label if label else f"cable {i}")
        limits.append(_force_limits(el, what))
        if pulley is not None:
            pulleys.append((i, pulley))
        if el.tag != "cable_ideal":
            kinds.setdefault(el.tag, []).append(i)

    tension = np.array(limits) if all(t is not None for t in limits) else None
    default = root.get("default_cable_set")
    stem = path.stem.removesuffix("_cables").replace("_", " ").strip() or path.stem
    name = (
        stem
        if set_id == default or (default is None and len(root.findall("cable_set")) == 1)
        else f"{stem} {set_id}"
    )
    robot = Robot(
        base=np.array(base),
        platform=np.array(platform),
        name=name,
        source=f"{_KIND} {path.name}, cable set {set_id!r}",
        cable_names=tuple(names),
        tension_limits=tension,
        suspended=suspended_layout(base, platform),
        origin=f"{path} (cable set {set_id!r})",
    )
    m = len(cables)
    notes = _pulley_notes(pulleys, m)
    notes += [
        f"{cables_phrase(idx, m)} {'is a' if len(idx) in (1, m) else 'are'} <{tag}> "
        f"element{'' if len(idx) in (1, m) else 's'}, counted as cables that pull (their "
        "elastic properties are ignored)"
        for tag, idx in kinds.items()
    ]
    if bodies is not None:
        notes += bodies.notes()
    return Imported(robot, tuple(notes))


# -- the file's structure ------------------------------------------------------------------
def _root(path: Path) -> ET.Element:
    root = parse_xml(path, _KIND)
    if root.tag != "cables":
        raise RobotFileError(
            f"{path}: expected a {_KIND} with root element <cables>, got <{root.tag}>"
        )
    return root


def _cables(set_el: ET.Element) -> list[ET.Element]:
    """The cable elements of a set: ``cable_ideal`` and
    the other ``cable_*`` kinds with attachments."""
    return [
        el
        for el in set_el
        if isinstance(el.tag, str)
        and el.tag.startswith("cable")
        and (el.tag == "cable_ideal" or el.find("attachments") is not None)
    ]


def _sets(root: ET.Element, path: Path) -> list[CableSet]:
    sets = root.findall("cable_set")
    if not sets:
        raise RobotFileError(f"{path}: <cables>: no <cable_set> element")
    default = root.get("default_cable_set")
    out = []
    for s in sets:
        cables = _cables(s)
        links, pulleys = set(), 0
        for el in cables:
            for att in el.iter():
                if att.tag == "link" and (att.text or "").strip().isdigit():
                    links.add(int(att.text.strip()))
                elif att.tag in _PULLEYS:
                    links.add(0)
                    pulleys += 1
        problem = ""
        if len(cables) < MIN_CABLES:
            problem = f"fewer than {MIN_CABLES} cables"
        elif not links <= {0, 1}:
            problem = (
                f"cables on links {', '.join(map(str, sorted(links)))}: not a single platform"
            )
        sid = s.get("id", "")
        out.append(
            CableSet(
                sid,
                len(cables),
                sid == default or (default is None and len(sets) == 1),
                pulleys,
                tuple(sorted(links)),
                problem,
            )
        )
    return out


def _choose_set(root: ET.Element, path: Path, cable_set: str | None) -> ET.Element:
    """The ``cable_set`` element to read (by argument, default attribute, or the only one)."""
    sets = root.findall("cable_set")
    if not sets:
        raise RobotFileError(f"{path}: <cables>: no <cable_set> element")
    if cable_set is not None:
        wanted, problem = cable_set, f"no cable set {cable_set!r}"
    else:
        wanted = root.get("default_cable_set")
        problem = f"the default_cable_set {wanted!r} is not in the file"
        if wanted is None:
            if len(sets) == 1:
                return sets[0]
            raise CableSetError(
                path, "several cable sets and no default_cable_set", _sets(root, path)
            )
    for s in sets:
        if s.get("id") == wanted:
            return s
    raise CableSetError(path, problem, _sets(root, path))


def _child_text(el: ET.Element, tag: str, what: str) -> str:
    """Text of the child ``tag`` of ``el``; error if the child is missing."""
    child = el.find(tag)
    if child is None:
        raise RobotFileError(f"{what}: missing field {tag!r}")
    return child.text or ""


def _optional_number(el: ET.Element, tag: str, what: str) -> float | None:
    child = el.find(tag)
    return None if child is None else finite_number(child.text, f"{what}: field {tag!r}")


def _attachments(el: ET.Element, what: str) -> tuple[list[float], list[float], tuple | None]:
    """The base anchor and the platform attachment [m] of one cable element, and its
    pulley: None, or (kind, pulley radius [m] or None, screw travel per metre of cable
    [m/m] or None)."""
    atts = el.find("attachments")
    if atts is None:
        raise RobotFileError(f"{what}: missing field 'attachments'")
    points: dict[int, list[list[float]]] = {0: [], 1: []}
    pulley = None
    for j, att in enumerate((a for a in atts if isinstance(a.tag, str)), start=1):
        at = f"{what}, attachment {j}"
        if att.tag == "attachment":
            link_text = _child_text(att, "link", at).strip()
            if link_text not in ("0", "1"):
                raise RobotFileError(
                    f"{at}: field 'link': expected 0 (base) or 1 (platform) for a "
                    f"single-platform robot, got {link_text!r}"
                )
            link = int(link_text)
            points[link].append(
                finite_numbers(_child_text(att, "location", at), 3, f"{at}: field 'location'")
            )
        elif att.tag == "base_rotating_pulley":
            at = f"{at} (base_rotating_pulley)"
            points[0].append(
                finite_numbers(
                    _child_text(att, "fixed_location", at), 3, f"{at}: field 'fixed_location'"
                )
            )
            pulley = (att.tag, _optional_number(att, "pulley_radius", at), None)
        elif att.tag == "screw_base_rotating_pulley":
            at = f"{at} (screw_base_rotating_pulley)"
            points[0].append(
                finite_numbers(
                    _child_text(att, "constant_winch_point", at),
                    3,
                    f"{at}: field 'constant_winch_point'",
                )
            )
            groove, drum = (
                _optional_number(att, "winch_groove_width", at),
                _optional_number(att, "winch_radius", at),
            )
            travel = (
                groove / (2 * np.pi * drum) if groove is not None and drum else None
            )  # per metre wound
            pulley = (att.tag, _optional_number(att, "pulley_radius", at), travel)
        else:
            raise RobotFileError(
                f"{at}: unsupported attachment element <{att.tag}> (expected <attachment>, "
                "<base_rotating_pulley> or <screw_base_rotating_pulley>)"
            )
    if len(points[0]) != 1 or len(points[1]) != 1:
        raise RobotFileError(
            f"{what}: field 'attachments': expected one attachment on link 0 (base) and one on "
            f"link 1 (platform), got {len(points[0])} on the base and {len(points[1])} on "
            "the platform"
        )
    return points[0][0], points[1][0], pulley


def _pulley_notes(pulleys: list, m: int) -> list[str]:
    """One line per kind of rotating pulley: taken as a fixed anchor, and how far off that is."""
    notes = []
    for kind, anchor in (
        ("base_rotating_pulley", "fixed_location"),
        ("screw_base_rotating_pulley", "constant_winch_point"),
    ):
        found = [(i, r, t) for i, (k, r, t) in pulleys if k == kind]
        if not found:
            continue
        idx = [i for i, _, _ in found]
        radii = [r for _, r, _ in found if r is not None]
        text = (
            f"{cables_phrase(idx, m)} leave{'s' if len(idx) in (1, m) else ''} the frame over "
            f"{'screw-driven ' if kind.startswith('screw') else ''}rotating pulleys (<{kind}>), "
            f"modelled as fixed anchors at their {anchor}"
        )
        if radii:
            text += (
                f": the cable leaves the pulley (radius {metres(radii)}) up to "
                f"{2 * max(radii):.4g} m (twice the radius) from it, depending on the "
                "cable's direction"
            )
        travels = [t for _, _, t in found if t is not None]
        if travels:
            text += (
                f", and the pulley travels along its winch by {max(travels):.3g} m per metre of "
                "cable wound (from its winch_groove_width and winch_radius)"
            )
        notes.append(text)
    return notes


class _Bodies(NamedTuple):
    """What a model's bodies file says about the platform: its moving links and link 1's
    centre of mass [m] (None if not given)."""

    links: list[tuple[str, str, str]]  # (num, name, joint type) of each moving link
    com: list[float] | None

    def notes(self) -> list[str]:
        out = []
        if len(self.links) > 1:
            others = ", ".join(f"{n!r}" if n else f"link {k}" for k, n, _ in self.links[1:4]) + (
                ", ..." if len(self.links) > 4 else ""
            )
            first = self.links[0][1]
            out.append(
                f"the CASPR model has {len(self.links)} moving links: only the cable "
                "platform (link 1"
                + (f", {first!r}" if first else "")
                + f") is modelled, not the links it carries ({others})"
            )
        joint = self.links[0][2] if self.links else ""
        if joint and not joint.upper().startswith("SPATIAL"):
            out.append(
                f"link 1's joint in the CASPR model is {joint} (fewer than 6 DOF); the platform "
                "is modelled as free in 6 DOF"
            )
        return out


def _bodies(cables_path: Path) -> _Bodies | None:
    """The bodies file beside a cables file (``X_cables.xml`` -> ``X_bodies.xml``), or None
    when there is none or it cannot be read (it only adds notes)."""
    if not cables_path.stem.endswith("_cables"):
        return None
    path = cables_path.with_name(
        cables_path.stem.removesuffix("_cables") + "_bodies" + cables_path.suffix
    )
    try:
        root = ET.fromstring(path.read_bytes())
    except (OSError, ET.ParseError):
        return None
    links_el = root.find("links")
    if links_el is None:
        return None
    links = []
    com = None
    for el in links_el:
        if not (isinstance(el.tag, str) and el.tag.startswith("link")):
            continue
        joint = el.find("joint")
        links.append(
            (
                el.get("num", ""),
                el.get("name", ""),
                joint.get("type", "") if joint is not None else "",
            )
        )
        if len(links) == 1:
            text = el.findtext("physical/com_location")
            try:
                com = finite_numbers(text, 3, "com_location") if text is not None else None
            except RobotFileError:
                com = None
    return _Bodies(links, com)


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
        raise RobotFileError(
            f"{what}: fields 'force_min', 'force_max': 0 <= force_min <= force_max must "
            f"hold, got {fmin:g}, {fmax:g}"
        )
    return [fmin, fmax]
