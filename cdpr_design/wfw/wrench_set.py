"""The required wrench set: a box of external forces [N] and moments [N m], plus the weight.

Sign convention (consistent with :func:`cdpr_design.wrench.wrench_matrix`, whose columns
are the wrench about P of a unit tension): the platform is in equilibrium when

    W(p, R) t + w + w_g = 0,

where ``w`` is an external wrench applied to the platform (a process force, a
disturbance) and ``w_g = (0, 0, -mass g, 0, 0, 0)`` the platform's weight, acting at the
reference point P.  The cables must therefore produce every wrench of
``{-(w + w_g) : w in the box}``: :meth:`WrenchSet.cable_box` returns that box.

TOML layout (``--wrench-set FILE.toml``; every key optional)::

    force = [[-10.0, 10.0], [-10.0, 10.0], [-20.0, 20.0]]   # [N]: x, y, z ranges [lo, hi]
    moment = [[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0]]       # [N m] about P
    mass = 5.0          # [kg] platform mass, used when the robot file gives none
    gravity = 9.81      # [m/s^2], used when the robot file gives none
    tension = [0.0, 500.0]  # [N] per cable, used when the robot file gives none

The robot file's ``mass``, ``gravity`` and per-cable ``tension`` come first, then this
file's, then the defaults: mass 0, :data:`~cdpr_design.robot.GRAVITY`,
:data:`DEFAULT_TENSION`.  Tension limits follow the literature's ``0 <= t_min <= t_max``
(cables only pull; ``t_min > 0`` keeps them taut).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._files import read_toml
from ..errors import InputError, WrenchSetFileError
from ..robot import GRAVITY

__all__ = ["WrenchSet", "DEFAULT_TENSION", "tension_limits", "weight"]

#: Tension limits [N] of every cable when neither the robot file nor the wrench set gives any.
DEFAULT_TENSION = (0.0, 1000.0)

_KEYS = ("force", "moment", "mass", "gravity", "tension")


def _box(value, what: str, error=InputError) -> np.ndarray:
    """A (3, 2) array of [lo, hi] ranges from nested lists."""
    ok = isinstance(value, (list, tuple, np.ndarray)) and len(value) == 3
    rows = []
    if ok:
        for row in value:
            if not (
                isinstance(row, (list, tuple, np.ndarray))
                and len(row) == 2
                and all(
                    isinstance(v, (int, float, np.floating, np.integer))
                    and not isinstance(v, bool)
                    for v in row
                )
            ):
                ok = False
                break
            rows.append([float(v) for v in row])
    if not ok:
        raise error(f"{what}: expected three [lo, hi] ranges (x, y, z), got {value!r}")
    box = np.array(rows)
    if not np.all(np.isfinite(box)):
        raise error(f"{what}: expected finite numbers, got {box.tolist()}")
    bad = np.flatnonzero(box[:, 0] > box[:, 1])
    if bad.size:
        raise error(
            f"{what}: range {'xyz'[bad[0]]} must satisfy lo <= hi, got {box[bad[0]].tolist()}"
        )
    return box


def _number(value, what: str, error=InputError) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or value < 0
    ):
        raise error(f"{what}: expected a finite number >= 0, got {value!r}")
    return float(value)


def _tension(value, what: str, error=InputError) -> np.ndarray:
    if not (
        isinstance(value, (list, tuple, np.ndarray))
        and len(value) == 2
        and all(
            isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool)
            for v in value
        )
    ):
        raise error(f"{what}: expected [t_min, t_max] in N, got {value!r}")
    t = np.array([float(v) for v in value])
    if not np.all(np.isfinite(t)) or t[0] < 0 or t[0] > t[1]:
        raise error(f"{what}: expected finite 0 <= t_min <= t_max [N], got {t.tolist()}")
    return t


@dataclass(frozen=True)
class WrenchSet:
    """A box of external wrenches on the platform, with defaults for mass, gravity, tensions.

    Parameters
    ----------
    force : array_like, shape (3, 2) [N]
        ``[lo, hi]`` of the external force along x, y, z (zeros: no force).
    moment : array_like, shape (3, 2) [N m]
        ``[lo, hi]`` of the external moment about P.
    mass : float, optional [kg]
        Platform mass used when the robot gives none.
    gravity : float, optional [m/s^2]
    tension : (t_min, t_max), optional [N]
        Tension limits of every cable when the robot gives none.
    """

    force: np.ndarray = field(default_factory=lambda: np.zeros((3, 2)))
    moment: np.ndarray = field(default_factory=lambda: np.zeros((3, 2)))
    mass: float | None = None
    gravity: float | None = None
    tension: tuple | None = None
    origin: str = field(default="<memory>", compare=False)

    def __post_init__(self):
        where = self.origin
        object.__setattr__(self, "force", _box(self.force, f"{where}: key 'force'"))
        object.__setattr__(self, "moment", _box(self.moment, f"{where}: key 'moment'"))
        for key in ("mass", "gravity"):
            if getattr(self, key) is not None:
                object.__setattr__(self, key, _number(getattr(self, key), f"{where}: key {key!r}"))
        if self.tension is not None:
            object.__setattr__(
                self, "tension", tuple(_tension(self.tension, f"{where}: key 'tension'"))
            )

    @classmethod
    def zero(cls) -> "WrenchSet":
        """No external wrench (only the weight, if the robot has a mass)."""
        return cls()

    @classmethod
    def from_dict(cls, data: dict, origin: str = "<dict>") -> "WrenchSet":
        """Build from the TOML layout (module docstring); errors name ``origin`` and the key."""
        err = WrenchSetFileError
        unknown = sorted(set(data) - set(_KEYS))
        if unknown:
            raise err(f"{origin}: unknown key {unknown[0]!r} (allowed: {', '.join(_KEYS)})")
        zeros = np.zeros((3, 2))
        return cls(
            force=_box(data["force"], f"{origin}: key 'force'", err) if "force" in data else zeros,
            moment=_box(data["moment"], f"{origin}: key 'moment'", err)
            if "moment" in data
            else zeros,
            mass=_number(data["mass"], f"{origin}: key 'mass'", err) if "mass" in data else None,
            gravity=_number(data["gravity"], f"{origin}: key 'gravity'", err)
            if "gravity" in data
            else None,
            tension=tuple(_tension(data["tension"], f"{origin}: key 'tension'", err))
            if "tension" in data
            else None,
            origin=origin,
        )

    @classmethod
    def from_toml(cls, path) -> "WrenchSet":
        """Read a wrench-set TOML file; raises
        :class:`WrenchSetFileError` naming the file and the key."""
        return cls.from_dict(
            read_toml(path, WrenchSetFileError, "wrench-set file"), origin=str(Path(path))
        )

    def scaled(self, factor: float) -> "WrenchSet":
        """The same set with the force and moment boxes scaled by ``factor`` about zero."""
        return WrenchSet(
            self.force * factor,
            self.moment * factor,
            self.mass,
            self.gravity,
            self.tension,
            self.origin,
        )

    def cable_box(
        self, robot, mass: float | None = None, gravity: float | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The box of wrenches the cables must produce: centre (6,), half-widths (6,) [N, N m].

        ``-(w + w_g)`` over the external box ``w``; ``w_g`` is the weight of
        ``mass`` (argument, else the robot's, else this set's, else 0).
        """
        lo = np.concatenate([self.force[:, 0], self.moment[:, 0]])
        hi = np.concatenate([self.force[:, 1], self.moment[:, 1]])
        centre, half = -(lo + hi) / 2, (hi - lo) / 2
        centre = centre - weight(robot, self, mass, gravity)
        return centre, half

    def vertices(
        self, robot, mass: float | None = None, gravity: float | None = None
    ) -> np.ndarray:
        """The box's distinct vertices as cable wrenches, shape (k, 6), k <= 64 [N, N m]."""
        centre, half = self.cable_box(robot, mass, gravity)
        axes = np.flatnonzero(half > 0)
        signs = (
            np.array(np.meshgrid(*[[-1.0, 1.0]] * len(axes), indexing="ij"))
            .reshape(len(axes), -1)
            .T
        )
        out = np.tile(centre, (len(signs), 1))
        out[:, axes] += signs * half[axes]
        return out


def weight(
    robot,
    wrench_set: WrenchSet | None = None,
    mass: float | None = None,
    gravity: float | None = None,
) -> np.ndarray:
    """The platform's weight as a wrench about P, shape (6,) [N, N m]: (0, 0, -m g, 0, 0, 0)."""
    ws = wrench_set or WrenchSet()
    m = next((v for v in (mass, robot.mass, ws.mass) if v is not None), 0.0)
    g = next((v for v in (gravity, robot.gravity, ws.gravity) if v is not None), GRAVITY)
    if not (math.isfinite(m) and m >= 0 and math.isfinite(g) and g >= 0):
        raise InputError(f"mass and gravity must be finite and >= 0, got {m}, {g}")
    return np.array([0.0, 0.0, -m * g, 0.0, 0.0, 0.0])


def tension_limits(
    robot, wrench_set: WrenchSet | None = None, limits=None
) -> tuple[np.ndarray, np.ndarray]:
    """Per-cable tension limits (t_min (m,), t_max (m,)) [N]: ``limits`` (an (m, 2) array or
    one (2,) pair), else the robot's, else the wrench set's, else :data:`DEFAULT_TENSION`."""
    if limits is not None:
        t = np.asarray(limits, dtype=float)
        if t.shape == (2,):
            t = np.tile(t, (robot.m, 1))
        if (
            t.shape != (robot.m, 2)
            or not np.all(np.isfinite(t))
            or np.any(t[:, 0] < 0)
            or np.any(t[:, 0] > t[:, 1])
        ):
            raise InputError(
                f"tension limits must be ({robot.m}, 2) or (2,) finite [t_min, t_max] with "
                f"0 <= t_min <= t_max, got {limits!r}"
            )
    elif robot.tension_limits is not None:
        t = robot.tension_limits
    elif wrench_set is not None and wrench_set.tension is not None:
        t = np.tile(np.array(wrench_set.tension), (robot.m, 1))
    else:
        t = np.tile(np.array(DEFAULT_TENSION), (robot.m, 1))
    return np.array(t[:, 0], dtype=float), np.array(t[:, 1], dtype=float)
