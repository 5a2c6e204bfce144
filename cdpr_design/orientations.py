"""Orientation sets: finite sets of platform orientations.

A finite set approximates the total-orientation workspace of a continuous range of
orientations: a position in the workspace of every orientation of the set may still
fail for an orientation between them.  Refine the set to tighten the approximation.

Specs accepted by :func:`orientation_set`:

* ``None``: the identity;
* a rotation matrix (3, 3) or a stack (n, 3, 3);
* ``("tilt", angle)`` or ``"tilt:ANGLE"``: the identity and ± angle [deg] about x, y
  and z (7 orientations); ``"tilt"`` alone uses 10°;
* ``{"grid": {"roll": [lo, hi, n], "pitch": [...], "yaw": [...]}}``: a roll/pitch/yaw
  grid [deg] (missing axes are 0);
* ``{"rpy": [[r, p, y], ...]}``: explicit roll/pitch/yaw triples [deg];
* a TOML file with one of the tables above (``tilt = 10``, ``[grid]``, ``rpy = [...]``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._files import read_toml
from .errors import InputError
from .rotation import as_rotation, matrix_to_rpy, rpy

__all__ = ["orientation_set", "tilt_set", "rpy_grid", "orientation_file", "describe"]


def tilt_set(angle: float = 10.0) -> np.ndarray:
    """The identity and ± angle [deg] about x, y and z: (7, 3, 3)."""
    a = float(angle)
    triples = [(0, 0, 0), (a, 0, 0), (-a, 0, 0), (0, a, 0), (0, -a, 0), (0, 0, a), (0, 0, -a)]
    return rpy(*np.array(triples, dtype=float).T)


def rpy_grid(roll=(0, 0, 1), pitch=(0, 0, 1), yaw=(0, 0, 1)) -> np.ndarray:
    """All combinations of roll, pitch, yaw on ``linspace(lo, hi, n)`` grids [deg]: (N, 3, 3)."""
    axes = []
    for name, spec in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
        if len(spec) != 3 or int(spec[2]) != spec[2] or spec[2] < 1 or not np.all(np.isfinite(spec[:2])):
            raise InputError(f"grid {name}: expected [lo, hi, n] with finite lo, hi and integer n >= 1, got {list(spec)}")
        axes.append(np.linspace(spec[0], spec[1], int(spec[2])))
    r, p, y = (g.ravel() for g in np.meshgrid(*axes, indexing="ij"))
    return rpy(r, p, y)


def orientation_set(spec=None) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of an orientation spec (see the module docstring)."""
    if spec is None:
        return np.eye(3)[None]
    if isinstance(spec, (str, Path)) and str(spec).lower().endswith(".toml"):
        return orientation_file(spec)
    if isinstance(spec, str):
        name, _, arg = spec.partition(":")
        if name.strip().lower() != "tilt":
            raise InputError(f"unknown orientation set {spec!r}; expected 'tilt' or 'tilt:ANGLE'")
        try:
            return tilt_set(float(arg) if arg else 10.0)
        except ValueError:
            raise InputError(f"orientation set {spec!r}: ANGLE must be a number") from None
    if isinstance(spec, tuple) and len(spec) == 2 and isinstance(spec[0], str):
        return orientation_set(f"{spec[0]}:{spec[1]}")
    if isinstance(spec, dict):
        return _from_table(spec, "orientations")
    R = np.asarray(spec, dtype=float)
    if R.shape == (3, 3):
        return as_rotation(R)[None]
    if R.ndim == 3 and R.shape[1:] == (3, 3) and len(R) >= 1:
        return np.stack([as_rotation(r) for r in R])
    raise InputError(f"orientations: expected a rotation (3, 3), a stack (n, 3, 3) or a named set, got shape {R.shape}")


def _from_table(data: dict, where: str) -> np.ndarray:
    keys = set(data)
    allowed = {"tilt", "grid", "rpy"}
    if not keys or keys - allowed or len(keys) > 1:
        raise InputError(f"{where}: expected exactly one of 'tilt', 'grid' or 'rpy', got {sorted(keys)}")
    if "tilt" in data:
        a = data["tilt"]
        if isinstance(a, bool) or not isinstance(a, (int, float)) or not np.isfinite(a):
            raise InputError(f"{where}: 'tilt': expected an angle in degrees, got {a!r}")
        return tilt_set(a)
    if "grid" in data:
        g = data["grid"]
        if not isinstance(g, dict) or set(g) - {"roll", "pitch", "yaw"}:
            raise InputError(f"{where}: 'grid': expected a table with roll/pitch/yaw = [lo, hi, n]")
        return rpy_grid(**{k: tuple(v) for k, v in g.items()})
    triples = np.asarray(data["rpy"], dtype=float) if _numeric(data["rpy"]) else None
    if triples is None or triples.ndim != 2 or triples.shape[1] != 3 or len(triples) == 0 or not np.all(np.isfinite(triples)):
        raise InputError(f"{where}: 'rpy': expected a list of [roll, pitch, yaw] triples in degrees")
    return rpy(*triples.T)


def _numeric(x) -> bool:
    try:
        np.asarray(x, dtype=float)
        return True
    except (TypeError, ValueError):
        return False


def orientation_file(path) -> np.ndarray:
    """Read an orientation set from a TOML file (``tilt = 10``, ``[grid]`` or ``rpy``)."""
    return _from_table(read_toml(path, InputError, "orientations file"), str(Path(path)))


def describe(R: np.ndarray) -> list[list[float]]:
    """Roll, pitch, yaw [deg] of each rotation, for reports and JSON."""
    return np.round(matrix_to_rpy(np.asarray(R).reshape(-1, 3, 3)), 12).tolist()
