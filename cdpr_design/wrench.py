"""Cable vectors and the wrench matrix, batched over poses.

With base anchors ``A_i`` (world frame), platform attachments ``b_i`` (platform frame) and
the pose (p, R) of the platform's reference point P: ``l_i = A_i - p - R b_i``,
``u_i = l_i / |l_i|`` and the wrench matrix column ``w_i = [u_i ; (R b_i) x u_i]``: the force
and the moment about P of a unit tension.
"""

from __future__ import annotations

import numpy as np

from .errors import InputError

__all__ = ["wrench_matrix", "cable_vectors", "as_positions", "as_rotations"]


def as_positions(positions) -> np.ndarray:
    """Validate positions: returns float array (n, 3) [m]; a single (3,) becomes (1, 3)."""
    try:
        p = np.asarray(positions, dtype=float)
    except (TypeError, ValueError):
        raise InputError("positions must be numbers of shape (n, 3) [m]") from None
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
        With one orientation, W is a view of ``(6, m, n)`` memory (poses last, the
        layout of :mod:`cdpr_design.closure.nullspace`), not C-contiguous; use
        ``np.ascontiguousarray`` where the memory layout matters.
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
    # One orientation: component-wise over (m, n) arrays, poses last (long contiguous
    # loops, one temporary), much faster than cross/einsum; the result is a (n, 6, m)
    # view of (6, m, n) memory, the layout of the null-space test.  Each entry is
    # computed by the same floating-point operations, in the same order, as before
    # this layout was introduced, so the values are bitwise unchanged.
    rb = robot.platform @ R.T  # (m, 3)
    a = robot.base - rb  # A_i - R b_i
    buf = np.empty((6, robot.m, len(p)))
    q = p.T
    lx, ly, lz = buf[0], buf[1], buf[2]
    np.subtract(a[:, 0:1], q[0], out=lx)
    np.subtract(a[:, 1:2], q[1], out=ly)
    np.subtract(a[:, 2:3], q[2], out=lz)
    t = np.multiply(lx, lx)
    t += np.multiply(ly, ly, out=buf[3])
    t += np.multiply(lz, lz, out=buf[3])  # length^2
    if not np.all(t > 0):
        raise InputError("a position coincides with a cable anchor (zero cable length)")
    np.sqrt(t, out=t)
    np.divide(1.0, t, out=t)
    ux, uy, uz = np.multiply(lx, t, out=lx), np.multiply(ly, t, out=ly), np.multiply(lz, t, out=lz)
    bx, by, bz = rb[:, 0:1] / moment_scale, rb[:, 1:2] / moment_scale, rb[:, 2:3] / moment_scale
    np.multiply(by, uz, out=buf[3])
    buf[3] -= np.multiply(bz, uy, out=t)
    np.multiply(bz, ux, out=buf[4])
    buf[4] -= np.multiply(bx, uz, out=t)
    np.multiply(bx, uy, out=buf[5])
    buf[5] -= np.multiply(by, ux, out=t)
    return buf.transpose(2, 0, 1)
