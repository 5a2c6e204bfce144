"""Where a boundary loop of a cross-section shrinks to a point: critical heights of the
WCW's boundary surface, found in space without tracing.

A loop of the cross-section at height z is made of arcs of the curves f_S(x, y, z) = 0
(:mod:`.minors`: cubics in space).  Followed in z towards its end, it closes at a point
where, for the curves it is made of,

* three or more curves: they meet, f_S1 = f_S2 = f_S3 = 0 (a vertex of the WCW: a
  triangle shrinking);
* two curves: they meet and touch in the plane, f_1 = f_2 = 0 and
  (grad f_1 x grad f_2)_z = 0 (a lowest or highest point of an edge: a lens);
* one curve: its surface has a horizontal tangent plane there, f = f_x = f_y = 0 (an
  oval).

Newton on those three equations in (x, y, z), from the loop's centre at its height, gives
that point; the evaluator probes the cross-section on either side of it instead of
bisecting towards it, and the traces decide (an estimate that is wrong costs two probes,
and the bracket still shrinks).
"""

from __future__ import annotations

import numpy as np

from . import poly
from .minors import minors

__all__ = ["vanishing_point"]

#: Newton iterations, and the largest step (normalised units: the frame's scale is 1).
ITERATIONS = 40
MAX_STEP = 0.05
#: Converged when the step is below this (normalised units) ...
STEP_TOL = 1e-12
#: ... and every equation's value over its gradient's norm below this.
RESIDUAL_TOL = 1e-9


def _derivative(c: np.ndarray, axis: int) -> np.ndarray:
    """Coefficients (..., 4, 4, 4) of the derivative
    along ``axis`` (0, 1, 2) of trivariate cubics."""
    c = np.moveaxis(c, c.ndim - 3 + axis, 0)
    d = np.zeros_like(c)
    d[:3] = c[1:] * np.arange(1, 4).reshape((3,) + (1,) * (c.ndim - 1))
    return np.moveaxis(d, 0, d.ndim - 3 + axis)


#: The derivatives stacked by :func:`_stack`: value, gradient, Hessian (upper triangle).
_PARTS = ((), (0,), (1,), (2,), (0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


#: The exponents (i, j, k), i + j + k <= 3, of a cubic's monomials X^i Y^j Z^k.
_MONOMIALS = tuple((i, j, k) for i in range(4) for j in range(4 - i) for k in range(4 - i - j))


def _stack(C: np.ndarray) -> np.ndarray:
    """(k, 10, 20): each cubic's value and derivatives up to the second (``_PARTS``),
    as coefficients of ``_MONOMIALS``."""
    out = []
    for part in _PARTS:
        d = C
        for axis in part:
            d = _derivative(d, axis)
        out.append(d)
    stack = np.stack(out, axis=1)
    return np.stack([stack[:, :, i, j, k] for i, j, k in _MONOMIALS], axis=2)


def _at(stack: np.ndarray, P: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Values (k,), gradients (k, 3) and Hessians (k, 3, 3) of the stacked cubics at P
    (an elementwise product and numpy's own sum, no BLAS: the same bits on every machine)."""
    px, py, pz = poly.powers(P[0]), poly.powers(P[1]), poly.powers(P[2])
    m = np.array([px[i] * py[j] * pz[k] for i, j, k in _MONOMIALS])
    v = np.sum(stack * m, axis=2)
    return v[:, 0], v[:, 1:4], v[:, [[4, 5, 6], [5, 7, 8], [6, 8, 9]]]


def _solve3(A: np.ndarray, y: np.ndarray) -> np.ndarray | None:
    """x with A x = y for a 3 x 3 A, by Cramer's rule on :func:`.poly.det` (no LAPACK);
    None when singular."""
    M = np.repeat(A[None], 4, axis=0)
    for c in range(3):
        M[c + 1][:, c] = y
    d = poly.det(M)
    if not abs(d[0]) > 1e-300:
        return None
    return d[1:] / d[0]


def _equations(stack: np.ndarray, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Residuals (k,) and their Jacobian (k, 3) at normalised P."""
    f, g, H = _at(stack, P)
    if len(f) >= 3:
        return f, g
    if len(f) == 2:
        touch = g[0, 0] * g[1, 1] - g[0, 1] * g[1, 0]
        d_touch = H[0, 0] * g[1, 1] + g[0, 0] * H[1, 1] - H[0, 1] * g[1, 0] - g[0, 1] * H[1, 0]
        return np.r_[f, touch], np.vstack([g, d_touch])
    return np.r_[f, g[0, :2]], np.vstack([g, H[0, :2]])


def _gram(A: np.ndarray, y: np.ndarray | None = None) -> np.ndarray:
    """A^T A (3, 3), or A^T y (3,), by elementwise sums over the rows of A (k, 3)."""
    if y is None:
        return np.array([[float(np.sum(A[:, a] * A[:, b])) for b in range(3)] for a in range(3)])
    return np.array([float(np.sum(A[:, a] * y)) for a in range(3)])


def vanishing_point(robot, rotations: np.ndarray, curves, start) -> np.ndarray | None:
    """The point (x, y, z) [m] where a loop on these curves shrinks to a point, or two
    loops touch.

    ``curves`` are (orientation index into ``rotations`` (n, 3, 3), 0-based 6-set) pairs:
    the curves of the loop's arcs (of the two arcs that touch); ``start`` (x, y, z) [m] a
    point of a cross-section's plane near it.  Newton (Gauss-Newton for more than three
    curves, which meet at one point on symmetric robots), each equation scaled by its
    gradient's norm, on the equations of the module's docstring with the minors' fitted
    cubics (face factors divided out); None unless it converges to a point on every curve."""
    if not curves:
        return None
    cubics, fits = [], {}
    for o, S in curves:
        if o not in fits:
            fits[o] = minors(robot, rotations[o])
        s = fits[o].sets.index(tuple(S))
        if fits[o].zero[s]:
            return None
        cubics.append(fits[o].quotient[s])
    stack = _stack(np.array(cubics))
    centre, scale = (
        fits[curves[0][0]].centre,
        fits[curves[0][0]].scale,
    )  # the same for every orientation
    P = (np.asarray(start, dtype=float) - centre) / scale
    for _ in range(ITERATIONS):
        r, J = _equations(stack, P)
        w = 1.0 / np.maximum(np.sqrt(np.sum(J * J, axis=1)), 1e-300)
        A, y = J * w[:, None], -r * w
        if len(r) > 3:  # the normal equations (the rows are scaled to unit norm)
            A, y = _gram(A), _gram(A, y)
        step = _solve3(A, y)
        if step is None:
            return None
        size = float(np.sqrt(step @ step))
        if not np.isfinite(size):
            return None
        P = P + step * min(1.0, MAX_STEP / max(size, 1e-300))
        if size < STEP_TOL:
            break
    else:
        return None
    values, grads, _ = _at(stack, P)
    if not np.all(np.abs(values) <= RESIDUAL_TOL * np.sqrt(np.sum(grads * grads, axis=1))):
        return None
    return centre + scale * P
