"""Orientation sets as design variables: the set's centre (mounting rotation) and extent.

A study's ``[orientations]`` table is an orientation file (``tilt = A``, ``[grid]`` or
``rpy = [...]``, see :mod:`cdpr_design.orientations`) or, with design variables::

    [orientations]
    tilt_range = [0, 30]      # parameter "tilt": the set is tilt_set(tilt) [deg]
    mount_yaw = [-45, 45]     # parameter "mount_yaw" [deg] (also mount_roll, mount_pitch;
    mount_roll = 5            #   a number fixes that angle)
    scale = [0.5, 1.5]        # with [grid] or rpy: parameter "orientation_scale" multiplies
                              #   every angle of the set
    euler = "xyz"             # optional: the convention of the rpy / [grid] angles (see
                              #   cdpr_design.rotation; mount_* angles are always rpy)

The set of a trial is ``{T_k M}``: each orientation ``T_k`` of the extent-scaled set applied
after the mounting rotation ``M = rpy(mount_roll, mount_pitch, mount_yaw)``, so ``M`` is
the platform's nominal orientation (how its attachments are mounted) and ``T_k`` are
rotations about the frame's fixed axes, as a task would specify them.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError, StudyFileError
from ..orientations import describe, orientation_angles, orientation_set, tilt_set
from ..rotation import euler, matrix_to_rpy, rpy
from .parameter import Parameter

__all__ = ["OrientationSpace", "MOUNT_AXES"]

MOUNT_AXES = ("roll", "pitch", "yaw")
_RANGE_KEYS = {"tilt_range", "scale", *(f"mount_{a}" for a in MOUNT_AXES)}


class OrientationSpace:
    """The orientation set of a study as a function of its parameters (see the module docstring).

    Parameters
    ----------
    table : dict or None
        The study file's ``[orientations]`` table (None: the identity).
    where : str
        Names the study file in error messages.
    """

    def __init__(self, table: dict | None, where: str = "<study>"):
        table = dict(table or {})
        self.where = where
        unknown = sorted(set(table) - _RANGE_KEYS - {"tilt", "grid", "rpy", "euler"})
        if unknown:
            raise StudyFileError(
                f"{where}: unknown key 'orientations.{unknown[0]}'; expected tilt, grid or rpy "
                f"(a fixed set, with optionally euler), or {', '.join(sorted(_RANGE_KEYS))}"
            )
        ranges = {k: table.pop(k) for k in list(table) if k in _RANGE_KEYS}
        self.tilt_range = None
        if "tilt_range" in ranges:
            if table:
                raise StudyFileError(
                    f"{where}: 'orientations.tilt_range' replaces {sorted(table)[0]!r}: "
                    "give one of them"
                )
            self.tilt_range = self._range(ranges["tilt_range"], "tilt_range", lo=0.0, hi=90.0)
            self.base, self.angles, self.convention = None, None, "rpy"
        else:
            try:
                self.base = orientation_set(table) if table else np.eye(3)[None]
                # the angles the scale multiplies, in the table's convention (tilt: rpy)
                angles, self.convention = (
                    orientation_angles(table, "orientations") if table else (None, "rpy")
                )
            except InputError as exc:
                raise StudyFileError(f"{where}: {exc}") from None
            self.angles = matrix_to_rpy(self.base) if angles is None else angles
        self.scale = None
        if "scale" in ranges:
            if self.tilt_range is not None or not table:
                raise StudyFileError(
                    f"{where}: 'orientations.scale': needs a fixed set to scale ([grid], "
                    "rpy or tilt)"
                )
            self.scale = self._range(ranges["scale"], "scale", lo=0.0, hi=math.inf)
        self.mount_spec = {}  # axis -> fixed angle or (lo, hi)
        for a in MOUNT_AXES:
            value = ranges.get(f"mount_{a}", 0.0)
            if (
                isinstance(value, (int, float))
                and not isinstance(value, bool)
                and math.isfinite(value)
            ):
                self.mount_spec[a] = float(value)
            else:
                self.mount_spec[a] = self._range(value, f"mount_{a}", lo=-180.0, hi=180.0)
        self.parameters = self._parameters()

    def _range(self, value, key: str, lo: float, hi: float) -> tuple[float, float]:
        ok = (
            isinstance(value, list)
            and len(value) == 2
            and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                for v in value
            )
        )
        if not ok or not lo <= value[0] < value[1] <= hi:
            raise StudyFileError(
                f"{self.where}: 'orientations.{key}': expected [low, high] with "
                f"{lo:g} <= low < high <= {hi:g}, got {value!r}"
            )
        return float(value[0]), float(value[1])

    def _parameters(self) -> tuple[Parameter, ...]:
        out = []
        if self.tilt_range is not None:
            out.append(Parameter("tilt", *self.tilt_range))
        if self.scale is not None:
            out.append(Parameter("orientation_scale", *self.scale))
        out += [
            Parameter(f"mount_{a}", *self.mount_spec[a])
            for a in MOUNT_AXES
            if isinstance(self.mount_spec[a], tuple)
        ]
        return tuple(out)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def variable(self) -> bool:
        """Whether the set depends on parameters."""
        return bool(self.parameters)

    def mount_angles(self, params: dict) -> tuple[float, float, float]:
        """Roll, pitch, yaw [deg] of the mounting rotation of ``params``."""
        return tuple(
            float(params[f"mount_{a}"])
            if isinstance(self.mount_spec[a], tuple)
            else self.mount_spec[a]
            for a in MOUNT_AXES
        )

    def mount(self, params: dict | None = None) -> np.ndarray:
        """The mounting rotation M (3, 3) of ``params``."""
        return rpy(*self.mount_angles(params or {}))

    def rotations(self, params: dict | None = None, tilt: float | None = None) -> np.ndarray:
        """The orientation set (n, 3, 3) of ``params`` (repeated orientations once); ``tilt``
        [deg] overrides the tilt parameter."""
        params = params or {}
        if self.tilt_range is not None:
            T = tilt_set(float(params["tilt"]) if tilt is None else float(tilt))
        elif self.scale is not None:
            T = euler(float(params["orientation_scale"]) * self.angles, self.convention)
        else:
            T = self.base
        R = T @ self.mount(params)
        keep = [k for k in range(len(R)) if not any(np.array_equal(R[k], R[j]) for j in range(k))]
        return R[keep]  # tilt 0: the identity once

    def nominal(self, tilt: float | None = None) -> dict:
        """Parameters of the reference set: no mounting rotation (or the nearest bound),
        scale 1 (or the nearest bound), the tilt ``tilt`` (default: the range's upper end)."""
        out = {}
        for p in self.parameters:
            if p.name == "tilt":
                value = p.high if tilt is None else tilt
            elif p.name == "orientation_scale":
                value = 1.0
            else:
                value = 0.0
            out[p.name] = float(np.clip(value, p.low, p.high))
        return out

    def table(self, params: dict) -> dict:
        """The orientation set of ``params`` as an
        orientation-file table (``rpy = [...]``) [deg]."""
        return {"rpy": describe(self.rotations(params))}
