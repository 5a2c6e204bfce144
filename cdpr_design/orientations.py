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

A table may name the Euler convention of its angles, ``euler = "xyz"`` (one of
:data:`~cdpr_design.rotation.EULER_CONVENTIONS`; default ``"rpy"``), to paste angles from
CASPR (``xyz``) or WireX (``zyx``, ``wirex-py``).  Then each ``rpy`` triple is the angles
(a, b, c) of that convention, and ``[grid]`` takes ``a``, ``b``, ``c`` ranges instead of
roll, pitch, yaw.  ``tilt`` sets are rotations about one axis each, the same in every
convention: ``euler`` does not go with them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._files import read_toml
from .errors import InputError
from .rotation import as_rotation, euler, euler_convention, matrix_to_rpy, rpy

__all__ = [
    "orientation_set",
    "tilt_set",
    "rpy_grid",
    "orientation_file",
    "orientation_angles",
    "describe",
]


def tilt_set(angle: float = 10.0) -> np.ndarray:
    """The identity and ± angle [deg] about x, y and z: (7, 3, 3)."""
    a = float(angle)
    triples = [(0, 0, 0), (a, 0, 0), (-a, 0, 0), (0, a, 0), (0, -a, 0), (0, 0, a), (0, 0, -a)]
    return rpy(*np.array(triples, dtype=float).T)


def rpy_grid(roll=(0, 0, 1), pitch=(0, 0, 1), yaw=(0, 0, 1)) -> np.ndarray:
    """All combinations of roll, pitch, yaw on ``linspace(lo, hi, n)`` grids [deg]: (N, 3, 3)."""
    return rpy(*_grid_angles((("roll", roll), ("pitch", pitch), ("yaw", yaw))).T)


def _grid_angles(specs) -> np.ndarray:
    """All combinations (N, 3) of three ``(name, [lo, hi, n])`` linspace grids [deg]."""
    axes = []
    for name, spec in specs:
        if (
            len(spec) != 3
            or int(spec[2]) != spec[2]
            or spec[2] < 1
            or not np.all(np.isfinite(spec[:2]))
        ):
            raise InputError(
                f"grid {name}: expected [lo, hi, n] with finite lo, hi and integer n >= 1, "
                f"got {list(spec)}"
            )
        axes.append(np.linspace(spec[0], spec[1], int(spec[2])))
    return np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)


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
    raise InputError(
        "orientations: expected a rotation (3, 3), a stack (n, 3, 3) or a named set, got "
        f"shape {R.shape}"
    )


def _from_table(data: dict, where: str) -> np.ndarray:
    angles, convention = orientation_angles(data, where)
    if angles is None:
        return tilt_set(data["tilt"])
    return euler(angles, convention)


#: The ``[grid]`` keys of each convention: roll, pitch, yaw for ``rpy``, else a, b, c.
_GRID_KEYS = {"rpy": ("roll", "pitch", "yaw")}


def orientation_angles(data: dict, where: str = "orientations") -> tuple:
    """The angles (n, 3) [deg] of a ``grid`` or ``rpy`` table and their convention.

    Parameters
    ----------
    data : dict
        An orientation table (``tilt``, ``[grid]`` or ``rpy``, and optionally ``euler``).
    where : str
        Prefixes the error messages (the file, or the study's table).

    Returns
    -------
    angles : ndarray, shape (n, 3) [deg], or None for a ``tilt`` table
    convention : str
        The table's ``euler`` (default ``"rpy"``).

    Raises
    ------
    InputError
        For anything but exactly one of ``tilt``, ``grid``, ``rpy`` (plus ``euler``),
        an unknown convention, ``euler`` with ``tilt``, or malformed values.
    """
    keys = set(data) - {"euler"}
    allowed = {"tilt", "grid", "rpy"}
    if not keys or keys - allowed or len(keys) > 1:
        raise InputError(
            f"{where}: expected exactly one of 'tilt', 'grid' or 'rpy' (and optionally 'euler'), "
            f"got {sorted(data)}"
        )
    convention = euler_convention(data.get("euler", "rpy"), f"{where}: 'euler'")
    if "tilt" in data:
        if "euler" in data:
            raise InputError(
                f"{where}: 'euler' goes with 'rpy' or 'grid' angles; a 'tilt' set is the same in "
                "every convention"
            )
        a = data["tilt"]
        if isinstance(a, bool) or not isinstance(a, (int, float)) or not np.isfinite(a):
            raise InputError(f"{where}: 'tilt': expected an angle in degrees, got {a!r}")
        return None, convention
    if "grid" in data:
        names = _GRID_KEYS.get(convention, ("a", "b", "c"))
        g = data["grid"]
        if not isinstance(g, dict) or set(g) - set(names):
            raise InputError(
                f"{where}: 'grid': expected a table with {'/'.join(names)} = [lo, hi, n]"
                + (f" (the angles of convention {convention!r})" if convention != "rpy" else "")
            )
        specs = []
        for name in names:
            spec = g.get(name, [0, 0, 1])
            if not isinstance(spec, (list, tuple)) or not _numeric(spec):
                raise InputError(f"{where}: grid {name}: expected [lo, hi, n], got {spec!r}")
            specs.append((name, tuple(spec)))
        return _grid_angles(specs), convention
    triples = np.asarray(data["rpy"], dtype=float) if _numeric(data["rpy"]) else None
    if (
        triples is None
        or triples.ndim != 2
        or triples.shape[1] != 3
        or len(triples) == 0
        or not np.all(np.isfinite(triples))
    ):
        what = (
            "[roll, pitch, yaw]"
            if convention == "rpy"
            else f"[a, b, c] (convention {convention!r})"
        )
        raise InputError(f"{where}: 'rpy': expected a list of {what} triples in degrees")
    return triples, convention


def _numeric(x) -> bool:
    try:
        np.asarray(x, dtype=float)
        return True
    except (TypeError, ValueError):
        return False


def orientation_file(path) -> np.ndarray:
    """Read an orientation set from a TOML file (``tilt = 10``, ``[grid]`` or ``rpy``, and
    optionally ``euler = "xyz"``)."""
    return _from_table(read_toml(path, InputError, "orientations file"), str(Path(path)))


def describe(R: np.ndarray) -> list[list[float]]:
    """Roll, pitch, yaw [deg] of each rotation, for reports and JSON."""
    return np.round(matrix_to_rpy(np.asarray(R).reshape(-1, 3, 3)), 12).tolist()
