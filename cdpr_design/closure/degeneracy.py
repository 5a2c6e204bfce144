"""Why a robot has no wrench-closure pose at all: a wrench matrix of rank < 6 everywhere.

Wrench closure needs rank W = 6.  Some layouts never reach it: every cable attached at
one platform point (a point mass: rank 3), the attachments on one line (no moment about
it: rank 5), or cable lines that meet in one point at every position (anchors that are
a scaled copy of the attachments: rank 3).  Their workspace is empty for a reason that
no tolerance or resolution changes, and :func:`degeneracy` names it.

The rank is generic: a polynomial condition that holds at a few positions in general
position holds everywhere, and one that fails at one of them fails almost everywhere;
so the rank at a handful of seeded positions around the frame is the rank "at every
pose" of that orientation.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..rotation import as_rotation, as_rotation_stack, matrix_to_rpy
from ..wrench import wrench_matrix

__all__ = ["Degeneracy", "degeneracy", "pose_rank", "RANK_TOL"]

#: A singular value below this fraction of the largest one counts as zero.
RANK_TOL = 1e-9
#: Positions sampled per orientation.
SAMPLES = 12


class Degeneracy(NamedTuple):
    """A wrench matrix of rank < 6 at every position of some orientations.

    Attributes
    ----------
    rank : int
         : Why, in words ("" when no simple cause is recognised).
    cause : str
         : The indices of the orientations of the set where it holds.
    orientations : tuple[int, ...]
         : The number of orientations in the set.
    n_orientations : int
         : Roll, pitch, yaw [deg] of the first of them.
    rpy : tuple[float, float, float]
         : Whether the cause holds at every orientation (a point mass, collinear attachments).
    structural : bool
    """

    #: The rank of W at every position (of the orientations below).
    rank: int
    #: Why, in words ("" when no simple cause is recognised).
    cause: str
    #: The indices of the orientations of the set where it holds.
    orientations: tuple[int, ...]
    #: The number of orientations in the set.
    n_orientations: int
    #: Roll, pitch, yaw [deg] of the first of them.
    rpy: tuple[float, float, float]
    #: Whether the cause holds at every orientation (a point mass, collinear attachments).
    structural: bool = False

    @property
    def reason(self) -> str:
        """One line, e.g. ``"the wrench matrix has rank 3 at every pose: all cables attach
        at one platform point (a point mass): no moment can be balanced"``."""
        if self.structural:
            where = "every pose"
        elif self.n_orientations > 1:
            where = (
                f"every position of orientation {self.orientations[0] + 1} of the set "
                f"(rpy {tuple(round(a, 6) for a in self.rpy)} deg)"
            )
        else:
            where = "every position of this orientation"
        return f"the wrench matrix has rank {self.rank} at {where}" + (
            f": {self.cause}" if self.cause else ""
        )


def _rank(W: np.ndarray) -> np.ndarray:
    s = np.linalg.svd(W, compute_uv=False)
    return (s > RANK_TOL * s[..., :1]).sum(axis=-1)


def _samples(robot, n: int, seed: int) -> np.ndarray:
    box = robot.frame_box
    centre, half = box.mean(axis=0), (box[1] - box[0]) / 2
    half = np.maximum(half, 0.1 * robot.length_scale)  # flat frames: leave their plane
    return centre + np.random.default_rng(seed).uniform(-0.8, 0.8, (n, 3)) * half


def pose_rank(robot, position, rotation=None) -> int:
    """The rank of the wrench matrix at one pose (singular values below :data:`RANK_TOL`
    times the largest count as zero; moment rows scaled by the platform scale)."""
    W = wrench_matrix(
        robot,
        np.asarray(position, dtype=float).reshape(1, 3),
        as_rotation(rotation),
        moment_scale=robot.platform_scale,
    )
    return int(_rank(W)[0])


def degeneracy(
    robot, rotations=None, *, samples: int = SAMPLES, seed: int = 0
) -> Degeneracy | None:
    """Whether (and why) the wrench matrix has rank < 6 at every position.

    Parameters
    ----------
    robot : Robot
    rotations : array_like, shape (3, 3) or (n, 3, 3), optional
        The orientation or the orientation set (identity by default).
    samples : int
        Positions sampled per orientation (seeded, around the frame).
    seed : int

    Returns
    -------
    Degeneracy or None
        None when the rank is 6 at some sampled position of every orientation;
        otherwise the lowest rank found, its cause and the orientations it holds for
        (the set's workspace is then empty).

    Examples
    --------
    >>> import numpy as np
    >>> from cdpr_design import library
    >>> robot = library.load("IPAnema 2")
    >>> degeneracy(robot) is None
    True
    >>> print(degeneracy(robot.replace(platform=np.zeros((8, 3)))).reason)
    ... # doctest: +NORMALIZE_WHITESPACE
    the wrench matrix has rank 3 at every pose: all cables attach at one platform point
    (a point mass): no moment can be balanced
    """
    Rs = as_rotation_stack(rotations)
    p = _samples(robot, samples, seed)
    ranks = []
    for R in Rs:
        try:
            ranks.append(
                int(_rank(wrench_matrix(robot, p, R, moment_scale=robot.platform_scale)).max())
            )
        except ValueError:  # a sample on an anchor (zero cable length): resample
            ranks.append(
                int(
                    _rank(
                        wrench_matrix(
                            robot,
                            _samples(robot, samples, seed + 1),
                            R,
                            moment_scale=robot.platform_scale,
                        )
                    ).max()
                )
            )
    ranks = np.array(ranks)
    if ranks.min() >= 6:
        return None
    low = int(ranks.min())
    which = tuple(int(j) for j in np.flatnonzero(ranks == low))
    R = Rs[which[0]]
    cause, structural = _cause(robot, R, p)
    return Degeneracy(
        low, cause, which, len(Rs), tuple(float(a) for a in matrix_to_rpy(R)), structural
    )


def _cause(robot, R: np.ndarray, positions: np.ndarray) -> tuple[str, bool]:
    """The recognised cause of a rank deficiency at rotation R ("" if none), and whether
    it holds at every orientation."""
    scale = robot.length_scale
    b = robot.platform
    spread = np.linalg.svd(b - b.mean(axis=0), compute_uv=False)
    if spread[0] <= 1e-9 * scale:
        return (
            "all cables attach at one platform point (a point mass): no moment can be balanced",
            True,
        )
    if spread[1] <= 1e-9 * scale:
        return (
            "the platform attachments lie on one line: no moment about that line can be balanced",
            True,
        )
    rb = b @ R.T
    # anchors a scaled copy of the rotated attachments, A = k R b + c: every cable line
    # passes through one point, whatever the position
    X = np.column_stack([rb.ravel(), np.tile(np.eye(3), (robot.m, 1))])
    fit, *_ = np.linalg.lstsq(X, robot.base.ravel(), rcond=None)
    if np.abs(X @ fit - robot.base.ravel()).max() <= 1e-9 * scale:
        return (
            "the anchors are a scaled copy of the attachments at this orientation (A = "
            f"{fit[0]:.6g} R b + c), so all cables meet in one point at every position"
        ), False
    if all(_concurrent(robot, rb, p, scale) for p in positions):
        return "all cables meet in one point at every position", False
    return "", False


def _concurrent(robot, rb: np.ndarray, p: np.ndarray, scale: float) -> bool:
    """Whether the cable lines at position p pass through one point (to 1e-9 of the scale)."""
    start = p + rb
    d = robot.base - start
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    P = np.eye(3)[None] - d[:, :, None] * d[:, None, :]  # projectors across each line
    x = np.linalg.lstsq(P.sum(axis=0), np.einsum("nij,nj->i", P, start), rcond=None)[0]
    return bool(np.abs(np.einsum("nij,nj->ni", P, x - start)).max() <= 1e-9 * scale)
