"""The minors f_S(x, y, z) in space, once per orientation, and the flat faces they vanish on.

``f_S`` is the determinant of the six unnormalised columns ``[l_i ; (R b_i) x l_i]``,
i in S: a polynomial of degree <= 3 in the position, which vanishes where the six
columns are linearly dependent.  It is fitted once per
orientation as a trivariate cubic in normalised coordinates ``X = (p - centre) / scale``
(exact tensor interpolation on a 4 x 4 x 4 Chebyshev grid, elementwise and so the same on
every machine; the dropped coefficients of degree > 3 check the degree bound), and every
cross-section substitutes its height instead of refitting.

**Flat faces.**  Where k >= 4 cables are horizontal in one plane z = c (cable i is
horizontal at ``c = A_iz - (R b_i)_z``), their four coplanar lines are linearly
dependent, so every 6-set containing four of them has ``f_S(x, y, c) = 0`` for all
(x, y): near the plane ``f_S`` is tiny and its curve is decided by rounding.  Those
factors are divided out exactly (synthetic division in Z, the remainder is the
vanishing restriction), ``f_S = (Z - C)^k g_S``: the curve of ``g_S`` at a height near
the face is computed to full precision, and the sign of ``f_S`` is that of ``g_S``
times ``sign(Z - C)^k``.  At the face height itself such an ``f_S`` vanishes
identically on the plane (a zero curve).  The face heights are events of the
evaluator: the cross-section's area jumps there.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations

import numpy as np

from . import poly

__all__ = ["Minors", "minors", "face_heights", "set_values", "ZERO_TOL"]

#: A minor whose values stay below this fraction of the Hadamard bound (product of the
#: column norms) is identically zero (in space, or on a plane): ~50 eps, the rounding of a
#: 6 x 6 determinant.  Real minors can be far below the bound but stay above it (cables
#: sharing an attachment point on a flat platform: ~3e-13; identically zero ones: < 1e-17).
ZERO_TOL = 1e-14
#: Cables horizontal at heights closer than this fraction of the frame scale share a plane.
FACE_TOL = 1e-12


@lru_cache(maxsize=1)
def _nodes3() -> np.ndarray:
    t = poly.chebyshev_points(1.25)
    g = np.stack(np.meshgrid(t, t, t, indexing="ij"), axis=-1).reshape(-1, 3)
    g.setflags(write=False)
    return g


def _columns(
    robot, rotation: np.ndarray, positions: np.ndarray, scale: float, reference=None
) -> np.ndarray:
    """Unnormalised, scaled columns [l / s ; (R b - r) x l / (s lp)] at world positions, (n, m, 6).

    Moments are taken about ``P + r`` (``r`` in world axes, default 0): moving the
    reference point multiplies W by a unimodular matrix, so no 6 x 6 minor changes.
    """
    rb = poly.matvec(robot.platform, rotation)
    l = robot.base[None] - positions[:, None, :] - rb[None]
    lp = robot.platform_scale
    arm = rb if reference is None else rb - reference
    return np.concatenate([l / scale, np.cross(arm[None], l) / (scale * lp)], axis=2)


def _references(robot, rotation: np.ndarray, sets: list) -> tuple[np.ndarray, np.ndarray]:
    """Moment reference of each 6-set: the attachment point shared by most of its cables.

    Cables pulling on one attachment point have concurrent lines; with moments about that
    point their moment rows are exactly zero, and their minors (often ~1e-12 of the
    Hadamard bound about P) are computed to full relative precision.
    Returns the distinct references (k, 3) [m, world axes] and each set's index (nS,).
    """
    rb = poly.matvec(robot.platform, rotation)
    key = np.round(robot.platform / (1e-12 * robot.platform_scale)).astype(np.int64)
    _, point = np.unique(key, axis=0, return_inverse=True)
    point = point.ravel()
    refs, index = [np.zeros(3)], []
    where = {}
    for S in sets:
        counts = np.bincount(point[list(S)])
        j = int(np.argmax(counts))
        if counts[j] < 2:
            index.append(0)
            continue
        if j not in where:
            where[j] = len(refs)
            refs.append(rb[int(np.flatnonzero(point == j)[0])])
        index.append(where[j])
    return np.array(refs), np.array(index, dtype=int)


def set_values(
    robot,
    rotation: np.ndarray,
    positions: np.ndarray,
    scale: float,
    sets: list,
    refs: np.ndarray,
    index: np.ndarray,
    values: bool = True,
) -> tuple[np.ndarray | None, np.ndarray]:
    """f_S (scaled columns, each set about its own moment reference) and its Hadamard bound
    at world positions: two arrays (nS, n); the first None unless ``values``."""
    S = np.array(sets)
    hadamard = np.zeros((len(sets), len(positions)))
    dets = np.zeros_like(hadamard) if values else None
    for k in np.unique(index):
        sel = np.flatnonzero(index == k)
        cols = _columns(robot, rotation, positions, scale, refs[k])
        if values:
            dets[sel] = poly.det(np.swapaxes(cols[:, S[sel], :], -1, -2)).T
        hadamard[sel] = np.prod(np.linalg.norm(cols, axis=2)[:, S[sel]], axis=2).T
    return dets, hadamard


def _divide_z(c: np.ndarray, root: float) -> tuple[np.ndarray, np.ndarray]:
    """Divide c[..., i, j, k] (coefficient of X^i Y^j Z^k)
    by (Z - root): quotient, remainder (..., 4, 4)."""
    q = np.zeros_like(c)
    acc = np.zeros(c.shape[:-1])
    for k in range(3, -1, -1):  # Horner from the top power of Z
        acc = c[..., k] + root * acc
        if k > 0:
            q[..., k - 1] = acc
    return q, acc


def face_heights(robot, rotation: np.ndarray) -> list[tuple[float, tuple]]:
    """Planes z = c [m] where >= 4 cables are horizontal: [(c, cables (0-based)), ...], sorted."""
    h = robot.base[:, 2] - poly.matvec(robot.platform, rotation)[:, 2]
    order = np.argsort(h, kind="stable")
    tol = FACE_TOL * robot.length_scale
    groups, cur = [], [order[0]]
    for i in order[1:]:
        if h[i] - h[cur[-1]] <= tol:
            cur.append(i)
        else:
            groups.append(cur)
            cur = [i]
    groups.append(cur)
    return [
        (float(np.mean(h[g])), tuple(sorted(int(i) for i in g))) for g in groups if len(g) >= 4
    ]


@dataclass(frozen=True)
class Minors:
    """All f_S of one robot at one orientation, as trivariate cubics with face factors removed.

    ``quotient[s]`` holds g_S (coefficients (4, 4, 4) of X^i Y^j Z^k, normalised
    coordinates ``X = (p - centre) / scale``) with ``f_S = prod_f (Z - C_f)^power[s, f] g_S``.

    Attributes
    ----------
    sets : list
        C(m, 6) tuples of 0-based cable indices
    centre : np.ndarray
        (3,) [m]
    scale : float
        [m]
    quotient : np.ndarray
        (nS, 4, 4, 4)
    zero : np.ndarray
        (nS,) bool: identically zero in space
    faces : tuple
        Face heights [m]
    face_cables : tuple
        Cables horizontal on each face (0-based)
    power : np.ndarray
        (nS, n_faces) int
    residual : float
        Largest relative fit residual
    references : np.ndarray
        (k, 3) moment reference points [m, world axes]
    reference_index : np.ndarray
        (nS,) each set's reference
    """

    sets: list  # C(m, 6) tuples of 0-based cable indices
    centre: np.ndarray  # (3,) [m]
    scale: float  # [m]
    quotient: np.ndarray  # (nS, 4, 4, 4)
    zero: np.ndarray  # (nS,) bool: identically zero in space
    faces: tuple  # face heights [m]
    face_cables: tuple  # cables horizontal on each face (0-based)
    power: np.ndarray  # (nS, n_faces) int
    residual: float  # largest relative fit residual
    references: np.ndarray  # (k, 3) moment reference points [m, world axes]
    reference_index: np.ndarray  # (nS,) each set's reference

    def plane(self, z: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Restriction to the plane z [m]: g_S(X, Y) coefficients (nS, 4, 4), the sign factor
        of f_S / g_S there (nS,), and which f_S vanish identically on the plane (nS,)."""
        Z = (z - self.centre[2]) / self.scale
        zp = (1.0, Z, Z * Z, Z * Z * Z)
        G = (
            self.quotient[..., 0]
            + self.quotient[..., 1] * zp[1]
            + self.quotient[..., 2] * zp[2]
            + self.quotient[..., 3] * zp[3]
        )
        sign = np.ones(len(self.sets))
        on_face = np.zeros(len(self.sets), dtype=bool)
        for f, c in enumerate(self.faces):
            k = self.power[:, f]
            if z == c:
                on_face |= k > 0
            else:
                sign *= np.where(k % 2 == 1, np.sign(Z - (c - self.centre[2]) / self.scale), 1.0)
        return G, sign, self.zero | on_face

    def in_plane(self, G: np.ndarray, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
        """Evaluate plane polynomials G (nS, 4, 4) at normalised (X, Y) (n,): (n, nS)."""
        px, py = poly.powers(X), poly.powers(Y)
        out = 0.0
        for i in range(4):
            for j in range(4 - i):
                out = out + G[None, :, i, j] * (px[:, i] * py[:, j])[:, None]
        return out * np.ones((len(X), len(G)))


def _key(robot, R):
    return (
        robot.base.tobytes(),
        robot.platform.tobytes(),
        np.ascontiguousarray(R, dtype=float).tobytes(),
    )


_CACHE: dict = {}
_CACHE_SIZE = 16


def minors(robot, rotation: np.ndarray) -> Minors:
    """The :class:`Minors` of ``robot`` at ``rotation`` (cached per process: reused along z)."""
    key = _key(robot, rotation)
    hit = _CACHE.get(key)
    if hit is not None:
        return hit
    out = _fit_minors(robot, np.asarray(rotation, dtype=float))
    if len(_CACHE) >= _CACHE_SIZE:
        _CACHE.pop(next(iter(_CACHE)))
    _CACHE[key] = out
    return out


def _fit_minors(robot, R: np.ndarray) -> Minors:
    lo, hi = robot.base.min(axis=0), robot.base.max(axis=0)
    centre = (lo + hi) / 2
    scale = robot.length_scale
    nodes = _nodes3()
    sets = list(combinations(range(robot.m), 6))
    refs, index = _references(robot, R, sets)
    dets, hadamard = set_values(
        robot, R, centre + scale * nodes, scale, sets, refs, index
    )  # (nS, 64)
    zero = np.all(np.abs(dets) <= ZERO_TOL * hadamard, axis=1)
    Q, residual = poly.interpolate_tensor(dets.reshape(len(sets), 4, 4, 4), 3)
    residual = np.where(zero, 0.0, residual)
    Q[zero] = 0.0
    faces = face_heights(robot, R)
    power = np.zeros((len(sets), len(faces)), dtype=int)
    size = hadamard.max(axis=1)  # the minor's scale over the fitted region
    for f, (c, _) in enumerate(faces):
        C = (c - centre[2]) / scale
        for _ in range(3):
            q, r = _divide_z(Q, C)
            # r(X, Y) = f_S(X, Y, C): vanishing at 16 plane nodes to ZERO_TOL means it is zero
            t = 1.25 * np.cos(np.pi * (np.arange(4) + 0.5) / 4)
            X, Y = np.meshgrid(t, t, indexing="ij")
            rv = np.einsum("sij,ni,nj->sn", r, poly.powers(X.ravel()), poly.powers(Y.ravel()))
            vanish = ~zero & np.all(np.abs(rv) <= ZERO_TOL * size[:, None], axis=1)
            if not vanish.any():
                break
            Q[vanish] = q[vanish]
            power[vanish, f] += 1
    return Minors(
        sets=sets,
        centre=centre,
        scale=float(scale),
        quotient=Q,
        zero=zero,
        faces=tuple(c for c, _ in faces),
        face_cables=tuple(g for _, g in faces),
        power=power,
        residual=float(residual.max()) if len(residual) else 0.0,
        references=refs,
        reference_index=index,
    )
