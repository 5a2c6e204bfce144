"""Orientations: roll/pitch/yaw in degrees, rotation matrices and quaternions.

Convention: ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``, rotations about the
fixed x, then y, then z axes — scipy's ``Rotation.from_euler("xyz", ..., degrees=True)``.
Quaternions are scalar-last ``(x, y, z, w)`` like scipy's.  All functions accept
stacks over leading axes.

Angles pasted from other tools follow their own conventions; :func:`euler` and
:func:`matrix_to_euler` take one of :data:`EULER_CONVENTIONS` by name (``Rx``, ``Ry``,
``Rz`` are the right-handed rotations about the world axes, angles in degrees):

============ ================================== ==============================================
name         rotation of angles (a, b, c)       where the angles come from
============ ================================== ==============================================
``rpy``      ``Rz(c) · Ry(b) · Rx(a)``          this toolkit: (roll, pitch, yaw); WireX's
                                                platform transformator (da, db, dc)
``xyz``      ``Rx(a) · Ry(b) · Rz(c)``          CASPR's SPATIAL_EULER_XYZ joint (its q in
                                                radians, converted to degrees)
``zyx``      ``Rz(a) · Ry(b) · Rx(c)``          WireX's ``getMatrixFromXYZ(a, b, c)``: its
                                                orientation dialog, the pose evaluator's
                                                Euler_a, Euler_b, Euler_c, the C++ API
``wirex-py`` ``Rz(c) · Ry(-b) · Rx(a)``         WireX's Python ``setRotationXYZ(x, y, z)``,
                                                ``setFrameRotationXYZ`` and
                                                ``getFrameRotationXYZ`` (which pass
                                                ``(z, -y, x)`` to ``getMatrixFromXYZ``)
============ ================================== ==============================================

In scipy's terms ``rpy`` is ``from_euler("xyz", (a, b, c))`` (extrinsic), ``xyz`` is
``from_euler("XYZ", (a, b, c))`` and ``zyx`` is ``from_euler("ZYX", (a, b, c))``
(intrinsic).  Mind the case: scipy's lower-case ``"xyz"`` is this module's ``rpy``.
"""

from __future__ import annotations

import numpy as np

from .errors import InputError

__all__ = [
    "rpy",
    "matrix_to_rpy",
    "quaternion_to_matrix",
    "matrix_to_quaternion",
    "as_rotation",
    "as_rotation_stack",
    "EULER_CONVENTIONS",
    "euler",
    "matrix_to_euler",
    "euler_convention",
]

#: The Euler-angle conventions by name: the rotation of the angles (a, b, c), in words.
EULER_CONVENTIONS = {
    "rpy": "R = Rz(yaw)·Ry(pitch)·Rx(roll)",
    "xyz": "R = Rx(a)·Ry(b)·Rz(c)",
    "zyx": "R = Rz(a)·Ry(b)·Rx(c)",
    "wirex-py": "R = Rz(c)·Ry(-b)·Rx(a)",
}


def rpy(roll, pitch, yaw) -> np.ndarray:
    """Rotation matrix from roll, pitch, yaw.

    Parameters
    ----------
    roll, pitch, yaw : array_like, broadcastable [deg]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> np.allclose(rpy(0, 0, 90) @ [1, 0, 0], [0, 1, 0])
    True

    The angles broadcast, so one call gives a stack of rotations:

    >>> rpy([0, 10, 20], 0, 0).shape
    (3, 3, 3)
    """
    r, p, y = np.broadcast_arrays(
        *(np.deg2rad(np.asarray(a, dtype=float)) for a in (roll, pitch, yaw))
    )
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    R = np.empty(r.shape + (3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def matrix_to_rpy(R) -> np.ndarray:
    """Roll, pitch, yaw [deg], shape (..., 3), of rotation matrices (..., 3, 3).

    Pitch is in [-90, 90]; at gimbal lock (|pitch| = 90) roll is set to 0.
    """
    R = np.asarray(R, dtype=float)
    pitch = np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0))
    lock = np.abs(R[..., 2, 0]) > 1.0 - 1e-12
    roll = np.where(lock, 0.0, np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    yaw = np.where(
        lock, np.arctan2(-R[..., 0, 1], R[..., 1, 1]), np.arctan2(R[..., 1, 0], R[..., 0, 0])
    )
    return np.rad2deg(np.stack([roll, pitch, yaw], axis=-1))


def quaternion_to_matrix(q) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of quaternions (..., 4), scalar-last, any norm > 0."""
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (4,):
        raise InputError(f"Expected a quaternion of shape (..., 4), got {q.shape}")
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(norm == 0) or not np.all(np.isfinite(q)):
        raise InputError("quaternion must be finite and non-zero")
    x, y, z, w = np.moveaxis(q / norm, -1, 0)
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def matrix_to_quaternion(R) -> np.ndarray:
    """Unit quaternions (..., 4), scalar-last with w >= 0, of rotation matrices (..., 3, 3)."""
    R = np.asarray(R, dtype=float)
    m = R.reshape(-1, 3, 3)
    tr = np.trace(m, axis1=1, axis2=2)
    # Candidates 4x^2, 4y^2, 4z^2, 4w^2; take the largest for stability (Shepperd's method).
    d = np.stack(
        [1 + 2 * m[:, 0, 0] - tr, 1 + 2 * m[:, 1, 1] - tr, 1 + 2 * m[:, 2, 2] - tr, 1 + tr], axis=1
    )
    k = np.argmax(d, axis=1)
    q = np.empty((len(m), 4))
    s = np.sqrt(np.maximum(d[np.arange(len(m)), k], 1e-300))
    for idx in range(4):
        sel = k == idx
        if not np.any(sel):
            continue
        a, ss = m[sel], s[sel]
        if idx == 0:
            q[sel] = np.stack(
                [
                    ss,
                    (a[:, 0, 1] + a[:, 1, 0]) / ss,
                    (a[:, 0, 2] + a[:, 2, 0]) / ss,
                    (a[:, 2, 1] - a[:, 1, 2]) / ss,
                ],
                1,
            )
        elif idx == 1:
            q[sel] = np.stack(
                [
                    (a[:, 0, 1] + a[:, 1, 0]) / ss,
                    ss,
                    (a[:, 1, 2] + a[:, 2, 1]) / ss,
                    (a[:, 0, 2] - a[:, 2, 0]) / ss,
                ],
                1,
            )
        elif idx == 2:
            q[sel] = np.stack(
                [
                    (a[:, 0, 2] + a[:, 2, 0]) / ss,
                    (a[:, 1, 2] + a[:, 2, 1]) / ss,
                    ss,
                    (a[:, 1, 0] - a[:, 0, 1]) / ss,
                ],
                1,
            )
        else:
            q[sel] = np.stack(
                [
                    (a[:, 2, 1] - a[:, 1, 2]) / ss,
                    (a[:, 0, 2] - a[:, 2, 0]) / ss,
                    (a[:, 1, 0] - a[:, 0, 1]) / ss,
                    ss,
                ],
                1,
            )
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q *= np.where(q[:, 3:] < 0, -1.0, 1.0)
    return q.reshape(R.shape[:-2] + (4,))


def as_rotation(rotation) -> np.ndarray:
    """Validate one rotation matrix (3, 3); ``None`` means the identity.

    Raises :class:`InputError` unless the matrix is finite and orthonormal with det +1
    (to 1e-9).
    """
    if rotation is None:
        return np.eye(3)
    R = np.asarray(rotation, dtype=float)
    if R.shape != (3, 3):
        raise InputError(f"Expected a rotation matrix of shape (3, 3), got {R.shape}")
    if not np.all(np.isfinite(R)):
        raise InputError("rotation matrix must be finite")
    if np.max(np.abs(R @ R.T - np.eye(3))) > 1e-9 or np.linalg.det(R) < 0:
        raise InputError("rotation matrix must be orthonormal with determinant +1 (to 1e-9)")
    return R


def as_rotation_stack(rotation) -> np.ndarray:
    """Validate one rotation (3, 3) or a stack of them (n, 3, 3), n >= 1; ``None`` means
    the identity.  Returns a stack (n, 3, 3); raises as :func:`as_rotation` does."""
    R = np.asarray(np.eye(3) if rotation is None else rotation, dtype=float)
    if R.ndim == 3 and len(R):
        return np.stack([as_rotation(r) for r in R])
    return as_rotation(R)[None]


def euler_convention(name, where: str = "euler") -> str:
    """``name`` if it is one of :data:`EULER_CONVENTIONS`; ``where`` prefixes the error.

    Raises
    ------
    InputError
        Naming the conventions, for any other value (names are lower case: scipy's
        ``"XYZ"`` and ``"xyz"`` mean different rotations).
    """
    if isinstance(name, str) and name in EULER_CONVENTIONS:
        return name
    names = ", ".join(EULER_CONVENTIONS)
    hint = (
        " (names are lower case: scipy's 'XYZ' and 'xyz' are different rotations)"
        if isinstance(name, str) and name.lower() in EULER_CONVENTIONS
        else ""
    )
    raise InputError(f"{where}: expected one of {names}, got {name!r}{hint}")


def _axis(axis: int, angle_deg) -> np.ndarray:
    """Rotations (..., 3, 3) about world axis ``axis`` (0, 1, 2) by ``angle_deg``."""
    t = np.deg2rad(np.asarray(angle_deg, dtype=float))
    c, s = np.cos(t), np.sin(t)
    R = np.zeros(t.shape + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3  # cyclic: R[j, i] = sin for every axis
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., j, i] = s
    R[..., i, j] = -s
    return R


def euler(angles, convention: str = "rpy") -> np.ndarray:
    """Rotation matrices of Euler angles in a named convention.

    Parameters
    ----------
    angles : array_like, shape (..., 3) [deg]
        The angles (a, b, c) in the order the convention names them (``rpy``: roll,
        pitch, yaw).
    convention : str
        One of :data:`EULER_CONVENTIONS` (see the module docstring).

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> np.allclose(euler([10, 20, 30], "rpy"), rpy(10, 20, 30))
    True
    >>> np.allclose(euler([30, 20, 10], "zyx"), rpy(10, 20, 30))
    True
    """
    convention = euler_convention(convention)
    a = np.asarray(angles, dtype=float)
    if a.shape[-1:] != (3,):
        raise InputError(f"Expected Euler angles of shape (..., 3), got {a.shape}")
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    if convention == "rpy":
        return rpy(x, y, z)
    if convention == "xyz":
        return _axis(0, x) @ _axis(1, y) @ _axis(2, z)
    if convention == "zyx":
        return _axis(2, x) @ _axis(1, y) @ _axis(0, z)
    return _axis(2, z) @ _axis(1, -y) @ _axis(0, x)  # wirex-py


def matrix_to_euler(R, convention: str = "rpy") -> np.ndarray:
    """Euler angles (..., 3) [deg] of rotation matrices (..., 3, 3) in a named convention.

    The middle angle is in [-90, 90]; at gimbal lock (middle angle ±90) one of the
    outer angles is set to 0.  ``euler(matrix_to_euler(R, c), c)`` is ``R`` for every convention.
    """
    convention = euler_convention(convention)
    R = np.asarray(R, dtype=float)
    if convention == "rpy":
        return matrix_to_rpy(R)
    if convention == "zyx":  # Rz(a)·Ry(b)·Rx(c) = rpy(c, b, a)
        return matrix_to_rpy(R)[..., ::-1]
    if convention == "wirex-py":  # Rz(c)·Ry(-b)·Rx(a) = rpy(a, -b, c)
        return matrix_to_rpy(R) * np.array([1.0, -1.0, 1.0])
    # xyz: R = Rx(a)·Ry(b)·Rz(c), so R^T = Rz(-c)·Ry(-b)·Rx(-a) = rpy(-a, -b, -c)
    return -matrix_to_rpy(np.swapaxes(R, -1, -2))
