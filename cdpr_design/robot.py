"""The robot model: an immutable value with base anchors and platform attachments.

A :class:`Robot` holds, per cable i, the base anchor ``A_i`` (world frame) and the
platform attachment ``b_i`` (platform frame), both in metres.  Robots are read from and
written to TOML files (the layout below); CASPR XML and WireX ``.wcrfx`` files are
imported by :mod:`cdpr_design.io`, bundled robots are found by name in
:mod:`cdpr_design.library`, and :func:`cdpr_design.io.load_robot` takes either.

TOML layout::

    name = "IPAnema 2"
    units = "m"                      # or "mm" (converted to m on load)
    source = "where the numbers come from"
    suspended = false                # optional: true marks a design with an empty WCW
    mass = 12.5                      # optional: platform mass [kg], weight along -z at P
    gravity = 9.81                   # optional: [m/s^2], default 9.81
    notes = "..."                    # optional
    [frame]                          # optional box [m]
    min = [-4.0, -3.0, 0.0]
    max = [4.0, 3.0, 5.0]
    [[cable]]
    name = "c1"                      # optional
    base = [-4.0, 3.0, 5.0]          # A_i, world frame
    platform = [-0.65, 0.125, 0.25]  # b_i, platform frame
    tension = [0.0, 200.0]           # optional [N]: min, max
    length = [0.5, 9.0]              # optional [m]: L_min, L_max (every cable or none)

Optional bodies for the collision limits (:mod:`cdpr_design.limits.collisions`)::

    [platform_body]                  # box in the platform frame [m]; default: the
    min = [-0.7, -0.15, 0.2]         # convex hull of the attachments
    max = [0.7, 0.15, 0.8]
    [[frame_body]]                   # boxes fixed in the world frame [m] (frame
    min = [-4.0, -3.0, 0.0]          # members, obstacles)
    max = [4.0, -2.8, 0.5]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._files import read_toml, write_text_atomic
from .errors import RobotFileError

__all__ = [
    "Robot",
    "MIN_CABLES",
    "GRAVITY",
    "SUSPENDED_THICKNESS",
    "anchor_layer",
    "suspended_layout",
]

#: A 6-DOF platform needs at least 7 cables for wrench closure (m >= n + 1 = 7).
MIN_CABLES = 7
#: Gravitational acceleration [m/s^2] of the platform's weight when the file gives none.
GRAVITY = 9.81
#: A layout is a suspended design when its anchor layer (:func:`anchor_layer`) is thinner
#: than this fraction of the anchors' extent.
SUSPENDED_THICKNESS = 0.2

_TOP_KEYS = {
    "name",
    "units",
    "source",
    "suspended",
    "notes",
    "frame",
    "cable",
    "platform_body",
    "frame_body",
    "mass",
    "gravity",
}
_CABLE_KEYS = {"name", "base", "platform", "tension", "length"}
_UNITS = {"m": 1.0, "mm": 1e-3}


def anchor_layer(base, platform) -> tuple[np.ndarray, float, float]:
    """The layer across the anchors' flattest direction, where some cable can pull back.

    Along the direction ``n`` in which the anchors are flattest (their smallest
    principal axis), a platform whose attachments all lie beyond every anchor is pulled
    towards the anchors by every cable: nothing balances a push away from them, so the
    wrench-closure workspace (at the reference orientation) lies in the layer where the
    attachments reach the anchors, of thickness at most the anchors' spread along ``n``
    plus the attachments'.

    Parameters
    ----------
    base, platform : array_like, shape (m, 3) [m]
        Base anchors (world frame) and platform attachments (platform frame).

    Returns
    -------
    normal : ndarray, shape (3,)
        ``n``, a unit vector.
    thickness : float [m]
        The anchors' spread plus the attachments' spread along ``n``.
    extent : float [m]
        The anchors' spread along their largest principal axis.
    """
    base, platform = np.asarray(base, dtype=float), np.asarray(platform, dtype=float)
    _, _, axes = np.linalg.svd(base - base.mean(axis=0))
    n = axes[-1] * (1.0 if axes[-1][np.argmax(np.abs(axes[-1]))] > 0 else -1.0)
    thickness = float(np.ptp(base @ n) + np.ptp(platform @ n))
    return n, thickness, float(np.ptp(base @ axes[0]))


def suspended_layout(base, platform) -> bool:
    """Whether a layout is a suspended (planar-anchor) design: one whose wrench-closure
    workspace is empty but for a thin layer next to the anchors.

    True when :func:`anchor_layer`'s thickness is below :data:`SUSPENDED_THICKNESS` times
    the anchors' extent: anchors in (or near) one plane, the platform hanging from them.
    It is how the bundled library's suspended designs are laid out (their ``suspended``
    flag comes from the peers' own classification, and this rule reproduces it), and what
    the importers set :attr:`Robot.suspended` from.

    Examples
    --------
    >>> import numpy as np
    >>> corners = np.array([[x, y, 0.0] for x in (-2, 2) for y in (-2, 2)])
    >>> platform = 0.1 * corners
    >>> suspended_layout(corners + [0, 0, 3], platform)  # four anchors on a ceiling
    True
    >>> suspended_layout(  # a frame
    ...     np.vstack([corners, corners + [0, 0, 3]]), np.vstack([platform, platform])
    ... )
    False
    """
    _, thickness, extent = anchor_layer(base, platform)
    return bool(thickness < SUSPENDED_THICKNESS * extent)


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Robot:
    """A cable robot: ``m`` cables, base anchors and platform attachments [m].

    Parameters
    ----------
    base : array_like, shape (m, 3) [m]
        Base anchors ``A_i`` in the world frame.
    platform : array_like, shape (m, 3) [m]
        Platform attachments ``b_i`` in the platform frame.
    name, source, notes : str
    cable_names : tuple of str, optional
    tension_limits : array_like, shape (m, 2) [N], optional
    frame : array_like, shape (2, 3) [m], optional
        Frame box ``[min, max]``; defaults to the bounding box of the base anchors.
    suspended : bool
        Marks a design known to have an empty wrench-closure workspace.
    cable_lengths : array_like, shape (m, 2) [m], optional
        Length range ``[L_min, L_max]`` of each cable.
    platform_body : array_like, shape (2, 3) [m], optional
        Box ``[min, max]`` of the platform's body in the platform frame (default for the
        collision limits: the convex hull of the attachments).
    frame_bodies : array_like, shape (k, 2, 3) [m], optional
        Boxes ``[min, max]`` fixed in the world frame that cables must not cut.
    mass : float, optional [kg]
        Platform mass; its weight acts along -z at the reference point P.
    gravity : float, optional [m/s^2]
        Gravitational acceleration of the weight (:data:`GRAVITY` when not given).

    Examples
    --------
    >>> from cdpr_design import Robot, library
    >>> ip2 = library.load("IPAnema 2")
    >>> robot = Robot(base=ip2.base, platform=ip2.platform, name="my copy")
    >>> robot.m, robot.frame_size.tolist()
    (8, [8.0, 6.0, 4.0])
    >>> robot.replace(name="renamed").name
    'renamed'

    Bad input is refused with a message that says what must hold:

    >>> Robot(base=ip2.base[:6], platform=ip2.platform[:6])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    cdpr_design.errors.RobotFileError: <memory>: 6 cables given; ... needs at least 7 cables
    """

    base: np.ndarray
    platform: np.ndarray
    name: str = "robot"
    source: str = ""
    notes: str = ""
    cable_names: tuple[str, ...] | None = None
    tension_limits: np.ndarray | None = None
    frame: np.ndarray | None = None
    suspended: bool = False
    origin: str = field(default="<memory>", compare=False)
    cable_lengths: np.ndarray | None = None
    platform_body: np.ndarray | None = None
    frame_bodies: np.ndarray | None = None
    mass: float | None = None
    gravity: float | None = None

    def __post_init__(self):
        where = self.origin
        base, platform = (
            _points(self.base, "base", where),
            _points(self.platform, "platform", where),
        )
        if base.shape != platform.shape:
            raise RobotFileError(
                f"{where}: 'base' has {len(base)} cables but 'platform' has {len(platform)}"
            )
        m = len(base)
        if m < MIN_CABLES:
            raise RobotFileError(
                f"{where}: {m} cables given; the wrench-closure workspace of a 6-DOF platform "
                f"needs at least {MIN_CABLES} cables"
            )
        key = np.concatenate([base, platform], axis=1)
        for i in range(m):
            same = np.flatnonzero(np.all(key[i + 1 :] == key[i], axis=1))
            if same.size:
                raise RobotFileError(
                    f"{where}: cable {i + 2 + same[0]} is identical to cable {i + 1} "
                    "(same base anchor and same platform attachment)"
                )
        object.__setattr__(self, "base", _frozen(base))
        object.__setattr__(self, "platform", _frozen(platform))
        if self.cable_names is not None:
            names = tuple(str(n) for n in self.cable_names)
            if len(names) != m:
                raise RobotFileError(f"{where}: {len(names)} cable names for {m} cables")
            object.__setattr__(self, "cable_names", names)
        if self.tension_limits is not None:
            t = np.asarray(self.tension_limits, dtype=float)
            if (
                t.shape != (m, 2)
                or not np.all(np.isfinite(t))
                or np.any(t[:, 0] > t[:, 1])
                or np.any(t < 0)
            ):
                raise RobotFileError(
                    f"{where}: tension limits must be (m, 2) finite [min, max] with 0 <= "
                    "min <= max"
                )
            object.__setattr__(self, "tension_limits", _frozen(t))
        for key in ("mass", "gravity"):
            value = getattr(self, key)
            if value is not None:
                if (
                    isinstance(value, bool)
                    or not isinstance(value, (int, float))
                    or not math.isfinite(value)
                    or value < 0
                ):
                    raise RobotFileError(
                        f"{where}: field {key!r}: expected a finite number >= 0, got {value!r}"
                    )
                object.__setattr__(self, key, float(value))
        if self.frame is not None:
            f = np.asarray(self.frame, dtype=float)
            if f.shape != (2, 3) or not np.all(np.isfinite(f)) or np.any(f[0] > f[1]):
                raise RobotFileError(
                    f"{where}: field 'frame': expected min and max of 3 finite numbers with "
                    "min <= max"
                )
            object.__setattr__(self, "frame", _frozen(f))
        _check_limits(self, m, where)

    # -- derived values ---------------------------------------------------------------
    @property
    def m(self) -> int:
        """Number of cables."""
        return len(self.base)

    @property
    def frame_box(self) -> np.ndarray:
        """Frame box, shape (2, 3) [m]: the given frame or the base anchors' bounding box."""
        if self.frame is not None:
            return self.frame
        return np.stack([self.base.min(axis=0), self.base.max(axis=0)])

    @property
    def frame_size(self) -> np.ndarray:
        """Edge lengths (3,) [m] of the frame box."""
        box = self.frame_box
        return box[1] - box[0]

    @property
    def length_scale(self) -> float:
        """Characteristic length [m]: half the largest extent of the base anchors (> 0)."""
        extent = float(np.ptp(self.base, axis=0).max()) / 2.0
        return extent if extent > 0 else max(float(np.abs(self.platform).max()), 1.0)

    @property
    def platform_scale(self) -> float:
        """Characteristic platform length [m]: largest |b_i|, or the frame scale if all b_i = 0."""
        r = float(np.linalg.norm(self.platform, axis=1).max())
        return r if r > 1e-9 * self.length_scale else self.length_scale

    def __eq__(self, other):
        if not isinstance(other, Robot):
            return NotImplemented

        def same(a, b):
            if a is None or b is None:
                return a is b
            return np.array_equal(a, b)

        return (
            self.name == other.name
            and self.source == other.source
            and self.notes == other.notes
            and self.cable_names == other.cable_names
            and self.suspended == other.suspended
            and np.array_equal(self.base, other.base)
            and np.array_equal(self.platform, other.platform)
            and same(self.tension_limits, other.tension_limits)
            and same(self.frame, other.frame)
            and same(self.cable_lengths, other.cable_lengths)
            and same(self.platform_body, other.platform_body)
            and same(self.frame_bodies, other.frame_bodies)
            and self.mass == other.mass
            and self.gravity == other.gravity
        )

    def __hash__(self):
        return hash((self.name, self.base.tobytes(), self.platform.tobytes()))

    def __repr__(self):
        size = " x ".join(f"{s:g}" for s in self.frame_size)
        return (
            f"Robot({self.name!r}, m={self.m}, frame {size} "
            f"m{', suspended' if self.suspended else ''})"
        )

    def replace(self, **changes) -> "Robot":
        """A copy with some fields changed (validated again)."""
        fields = dict(
            base=self.base,
            platform=self.platform,
            name=self.name,
            source=self.source,
            notes=self.notes,
            cable_names=self.cable_names,
            tension_limits=self.tension_limits,
            frame=self.frame,
            suspended=self.suspended,
            cable_lengths=self.cable_lengths,
            platform_body=self.platform_body,
            frame_bodies=self.frame_bodies,
            mass=self.mass,
            gravity=self.gravity,
        )
        fields.update(changes)
        return Robot(**fields)

    # -- files ------------------------------------------------------------------------
    @classmethod
    def from_toml(cls, path) -> "Robot":
        """Read a robot TOML file; raises :class:`RobotFileError` naming file, cable and field."""
        return cls.from_dict(read_toml(path, RobotFileError, "robot file"), origin=str(path))

    @classmethod
    def from_dict(cls, data: dict, origin: str = "<dict>") -> "Robot":
        """Build a robot from the parsed TOML layout (see the module docstring)."""
        unknown = sorted(set(data) - _TOP_KEYS)
        if unknown:
            raise RobotFileError(
                f"{origin}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(_TOP_KEYS))})"
            )
        units = data.get("units", "m")
        if not isinstance(units, str) or units not in _UNITS:
            raise RobotFileError(f"{origin}: field 'units': expected 'm' or 'mm', got {units!r}")
        scale = _UNITS[units]
        for key in ("name", "source", "notes"):
            if key in data and not isinstance(data[key], str):
                raise RobotFileError(
                    f"{origin}: field {key!r}: expected a string, got {type(data[key]).__name__}"
                )
        if "suspended" in data and not isinstance(data["suspended"], bool):
            raise RobotFileError(f"{origin}: field 'suspended': expected true or false")
        cables = data.get("cable")
        if not isinstance(cables, list) or not all(isinstance(c, dict) for c in cables):
            raise RobotFileError(f"{origin}: expected [[cable]] tables with 'base' and 'platform'")
        if not cables:
            raise RobotFileError(
                f"{origin}: no cables given; the wrench-closure workspace of a 6-DOF platform "
                f"needs at least {MIN_CABLES} cables"
            )
        base, platform, names, tension, length = [], [], [], [], []
        for i, cable in enumerate(cables, start=1):
            unknown = sorted(set(cable) - _CABLE_KEYS)
            if unknown:
                raise RobotFileError(
                    f"{origin}: cable {i}: unknown key {unknown[0]!r} (allowed: "
                    f"{', '.join(sorted(_CABLE_KEYS))})"
                )
            for key in ("base", "platform"):
                if key not in cable:
                    raise RobotFileError(f"{origin}: cable {i}: missing field {key!r}")
            base.append(_vector(cable["base"], f"{origin}: cable {i}: field 'base'", 3))
            platform.append(
                _vector(cable["platform"], f"{origin}: cable {i}: field 'platform'", 3)
            )
            names.append(cable.get("name"))
            if "tension" in cable:
                t = _vector(cable["tension"], f"{origin}: cable {i}: field 'tension'", 2)
                if t[0] < 0 or t[0] > t[1]:
                    raise RobotFileError(
                        f"{origin}: cable {i}: field 'tension': expected 0 <= min <= max, "
                        f"got {t.tolist()}"
                    )
                tension.append(t)
            if "length" in cable:
                ell = _vector(cable["length"], f"{origin}: cable {i}: field 'length'", 2)
                if ell[0] < 0 or ell[0] > ell[1]:
                    raise RobotFileError(
                        f"{origin}: cable {i}: field 'length': expected 0 <= L_min <= L_max "
                        f"[{units}], got {ell.tolist()}"
                    )
                length.append(ell)
            for n in names[-1:]:
                if n is not None and not isinstance(n, str):
                    raise RobotFileError(f"{origin}: cable {i}: field 'name': expected a string")
        if any(n is None for n in names) and not all(n is None for n in names):
            raise RobotFileError(f"{origin}: field 'name': give a name to every cable or to none")
        if tension and len(tension) != len(cables):
            raise RobotFileError(
                f"{origin}: field 'tension': give limits for every cable or for none"
            )
        if length and len(length) != len(cables):
            raise RobotFileError(
                f"{origin}: field 'length': give [L_min, L_max] for every cable or for none "
                f"({len(length)} of {len(cables)} cables have one)"
            )
        platform_body = (
            _box_table(data["platform_body"], f"{origin}: field 'platform_body'") * scale
            if "platform_body" in data
            else None
        )
        frame_bodies = None
        if "frame_body" in data:
            fb = data["frame_body"]
            if not isinstance(fb, list) or not fb:
                raise RobotFileError(
                    f"{origin}: field 'frame_body': expected [[frame_body]] tables with "
                    "'min' and 'max'"
                )
            frame_bodies = (
                np.stack(
                    [_box_table(b, f"{origin}: frame_body {k}") for k, b in enumerate(fb, start=1)]
                )
                * scale
            )
        frame = None
        if "frame" in data:
            f = data["frame"]
            if not isinstance(f, dict) or set(f) != {"min", "max"}:
                raise RobotFileError(
                    f"{origin}: field 'frame': expected a table with exactly 'min' and 'max'"
                )
            frame = (
                np.stack(
                    [
                        _vector(f["min"], f"{origin}: field 'frame.min'", 3),
                        _vector(f["max"], f"{origin}: field 'frame.max'", 3),
                    ]
                )
                * scale
            )
        return cls(
            base=np.array(base) * scale,
            platform=np.array(platform) * scale,
            name=data.get("name", Path(origin).stem),
            source=data.get("source", ""),
            notes=data.get("notes", ""),
            cable_names=None if names[0] is None else tuple(names),
            tension_limits=np.array(tension) if tension else None,
            frame=frame,
            suspended=data.get("suspended", False),
            mass=data.get("mass"),
            gravity=data.get("gravity"),
            origin=origin,
            cable_lengths=np.array(length) * scale if length else None,
            platform_body=platform_body,
            frame_bodies=frame_bodies,
        )

    def to_dict(self) -> dict:
        """The TOML layout of this robot (units "m"); floats round-trip exactly."""
        data: dict = {"name": self.name, "units": "m", "source": self.source}
        if self.suspended:
            data["suspended"] = True
        if self.notes:
            data["notes"] = self.notes
        for key in ("mass", "gravity"):
            if getattr(self, key) is not None:
                data[key] = getattr(self, key)
        if self.frame is not None:
            data["frame"] = {"min": self.frame[0].tolist(), "max": self.frame[1].tolist()}
        if self.platform_body is not None:
            data["platform_body"] = {
                "min": self.platform_body[0].tolist(),
                "max": self.platform_body[1].tolist(),
            }
        if self.frame_bodies is not None:
            data["frame_body"] = [
                {"min": b[0].tolist(), "max": b[1].tolist()} for b in self.frame_bodies
            ]
        cables = []
        for i in range(self.m):
            c: dict = {}
            if self.cable_names is not None:
                c["name"] = self.cable_names[i]
            c["base"] = self.base[i].tolist()
            c["platform"] = self.platform[i].tolist()
            if self.tension_limits is not None:
                c["tension"] = self.tension_limits[i].tolist()
            if self.cable_lengths is not None:
                c["length"] = self.cable_lengths[i].tolist()
            cables.append(c)
        data["cable"] = cables
        return data

    def to_toml(self, path=None) -> str:
        """TOML text of this robot; written atomically to ``path`` when given."""
        import tomli_w

        text = tomli_w.dumps(self.to_dict())
        if path is not None:
            write_text_atomic(Path(path), text)
        return text


def _points(a, field_name: str, where: str) -> np.ndarray:
    try:
        arr = np.asarray(a, dtype=float)
    except (TypeError, ValueError):
        raise RobotFileError(f"{where}: field {field_name!r}: expected numbers") from None
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise RobotFileError(
            f"{where}: field {field_name!r}: expected shape (m, 3), got {arr.shape}"
        )
    bad = np.flatnonzero(~np.all(np.isfinite(arr), axis=1))
    if bad.size:
        raise RobotFileError(
            f"{where}: cable {bad[0] + 1}: field {field_name!r}: expected finite numbers, "
            f"got {arr[bad[0]].tolist()}"
        )
    return arr


def _vector(value, what: str, n: int) -> np.ndarray:
    if (
        not isinstance(value, list)
        or len(value) != n
        or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    ):
        raise RobotFileError(f"{what}: expected a list of {n} numbers, got {value!r}")
    if not all(math.isfinite(v) for v in value):
        raise RobotFileError(f"{what}: expected finite numbers, got {value!r}")
    return np.array(value, dtype=float)


def _box_table(table, what: str) -> np.ndarray:
    if not isinstance(table, dict) or set(table) != {"min", "max"}:
        raise RobotFileError(f"{what}: expected a table with exactly 'min' and 'max'")
    box = np.stack(
        [_vector(table["min"], f"{what}.min", 3), _vector(table["max"], f"{what}.max", 3)]
    )
    if np.any(box[0] >= box[1]):
        raise RobotFileError(
            f"{what}: expected min < max in x, y and z, got min {box[0].tolist()}, max "
            f"{box[1].tolist()}"
        )
    return box


def _check_limits(robot: "Robot", m: int, where: str) -> None:
    """Validate and freeze the optional length ranges and bodies."""
    if robot.cable_lengths is not None:
        ell = np.asarray(robot.cable_lengths, dtype=float)
        if ell.shape != (m, 2):
            raise RobotFileError(
                f"{where}: field 'length': expected {m} [L_min, L_max] pairs (one per "
                f"cable), got shape {ell.shape}"
            )
        bad = np.flatnonzero(
            ~np.all(np.isfinite(ell), axis=1) | (ell[:, 0] < 0) | (ell[:, 0] > ell[:, 1])
        )
        if bad.size:
            raise RobotFileError(
                f"{where}: cable {bad[0] + 1}: field 'length': expected finite 0 <= L_min <= "
                f"L_max, got {ell[bad[0]].tolist()}"
            )
        object.__setattr__(robot, "cable_lengths", _frozen(ell))
    if robot.platform_body is not None:
        b = np.asarray(robot.platform_body, dtype=float)
        if b.shape != (2, 3) or not np.all(np.isfinite(b)) or np.any(b[0] >= b[1]):
            raise RobotFileError(
                f"{where}: field 'platform_body': expected min and max of 3 finite numbers "
                "with min < max"
            )
        object.__setattr__(robot, "platform_body", _frozen(b))
    if robot.frame_bodies is not None:
        b = np.asarray(robot.frame_bodies, dtype=float)
        if (
            b.ndim != 3
            or b.shape[1:] != (2, 3)
            or not np.all(np.isfinite(b))
            or np.any(b[:, 0] >= b[:, 1])
        ):
            raise RobotFileError(
                f"{where}: field 'frame_body': expected boxes of min and max, 3 finite "
                "numbers each, min < max"
            )
        object.__setattr__(robot, "frame_bodies", _frozen(b))
