"""Cable vectors and the wrench matrix, batched over poses (GUIDE §2).

``l_i = A_i - p - R b_i``, ``u_i = l_i / |l_i|`` and the wrench matrix column
``w_i = [u_i ; (R b_i) x u_i]``: the force and the moment about P of a unit tension.
"""

from __future__ import annotations

import numpy as np

from .errors import InputError

__all__ = ["wrench_matrix", "cable_vectors", "as_positions", "as_rotations"]


def as_positions(positions) -> np.ndarray:
    """Validate positions: returns float array (n, 3) [m]; a single (3,) becomes (1, 3)."""
    p = np.asarray(positions, dtype=float)
    if p.ndim == 1:
        p = p[None, :]
    if p.ndim != 2 or p.shape[1] != 3:
        raise InputError(f"Expected positions of shape (n, 3), got {np.shape(positions)}")
    if not np.all(np.isfinite(p)):
        raise InputError("positions must be finite")
    return p


def as_rotations(rotation, n: int) -> np.ndarray:
    """Rotation argument -> (3, 3) or (n, 3, 3); ``None`` is the identity."""
    if rotation is None:
        return np.eye(3)
    R = np.asarray(rotation, dtype=float)
    if R.shape == (3, 3) or R.shape == (n, 3, 3):
        return R
    raise InputError(f"Expected rotation of shape (3, 3) or ({n}, 3, 3), got {R.shape}")


def cable_vectors(robot, positions, rotation=None) -> tuple[np.ndarray, np.ndarray]:
    """Cable vectors and rotated attachments.

    Returns
    -------
    l : ndarray, shape (n, m, 3) [m]
        ``A_i - p - R b_i``.
    rb : ndarray, shape (n, m, 3) or (1, m, 3) [m]
        ``R b_i`` in the world frame.
    """
    p = as_positions(positions)
    R = as_rotations(rotation, len(p))
    rb = np.einsum("...jk,mk->...mj", R, robot.platform)
    if rb.ndim == 2:
        rb = rb[None]
    l = robot.base[None, :, :] - p[:, None, :] - rb
    return l, rb


def wrench_matrix(robot, positions, rotation=None, moment_scale: float = 1.0) -> np.ndarray:
    """Wrench matrices of ``robot`` at ``positions``.

    Parameters
    ----------
    robot : Robot
    positions : array_like, shape (n, 3) or (3,) [m]
    rotation : array_like, shape (3, 3) or (n, 3, 3), optional
        Platform orientation; identity by default.
    moment_scale : float [m]
        The moment rows are divided by it (1 gives the plain wrench matrix; any
        positive value leaves the null space, and so wrench closure, unchanged).

    Returns
    -------
    W : ndarray, shape (n, 6, m)
        Columns ``[u_i ; (R b_i) x u_i]`` (force [-], moment [m] / moment_scale).
    """
    p = as_positions(positions)
    R = as_rotations(rotation, len(p))
    if R.ndim == 3:
        l, rb = cable_vectors(robot, p, R)
        length = np.sqrt(np.einsum("nmk,nmk->nm", l, l))
        if np.any(length == 0):
            raise InputError("a position coincides with a cable anchor (zero cable length)")
        u = l / length[..., None]
        W = np.empty((len(l), 6, robot.m))
        W[:, :3, :] = np.swapaxes(u, 1, 2)
        W[:, 3:, :] = np.swapaxes(np.cross(rb, u), 1, 2) / moment_scale
        return W
    # One orientation: component-wise over (n, m) arrays, much faster than cross/einsum.
    rb = robot.platform @ R.T  # (m, 3)
    a = robot.base - rb  # A_i - R b_i
    W = np.empty((len(p), 6, robot.m))
    lx = a[:, 0] - p[:, 0:1]
    ly = a[:, 1] - p[:, 1:2]
    lz = a[:, 2] - p[:, 2:3]
    length2 = lx * lx + ly * ly + lz * lz
    if not np.all(length2 > 0):
        raise InputError("a position coincides with a cable anchor (zero cable length)")
    inv = 1.0 / np.sqrt(length2)
    ux, uy, uz = lx * inv, ly * inv, lz * inv
    W[:, 0], W[:, 1], W[:, 2] = ux, uy, uz
    bx, by, bz = rb[:, 0] / moment_scale, rb[:, 1] / moment_scale, rb[:, 2] / moment_scale
    W[:, 3] = by * uz - bz * uy
    W[:, 4] = bz * ux - bx * uz
    W[:, 5] = bx * uy - by * ux
    return W
