"""The Gauss–Newton refinement of a line factor of a
curve (:mod:`~cdpr_design.section.curves`), compiled."""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["refine_line"]


@njit(cache=True, nogil=True)
def _poly2(C, x, y):
    """f(x, y) for C (4, 4) (coefficient of x^i y^j), Horner in x, then in y."""
    acc = 0.0
    for j in range(3, -1, -1):
        a = C[0, j] + x * (C[1, j] + x * (C[2, j] + x * C[3, j]))
        acc = a + y * acc
    return acc


@njit(cache=True, nogil=True)
def _line_residual(C, phi, s0, out):
    """f at four points of the line (cos phi, sin phi) . p = s0, into out (4,)."""
    n0, n1 = np.cos(phi), np.sin(phi)
    for k in range(4):
        t = 1.5 * (-1.0 + 2.0 * k / 3.0)
        out[k] = _poly2(C, s0 * n0 - t * n1, s0 * n1 + t * n0)


@njit(cache=True, nogil=True)
def refine_line(C, phi, s0, iters):
    """Gauss–Newton on (phi, s0) so that the line (cos phi, sin phi) . p = s0 lies on the
    curve C (4, 4); returns (phi, s0, largest residual on the line)."""
    h = 1e-7
    r, rp, rs = np.empty(4), np.empty(4), np.empty(4)
    for _ in range(iters):
        _line_residual(C, phi, s0, r)
        _line_residual(C, phi + h, s0, rp)
        _line_residual(C, phi, s0 + h, rs)
        a = b = d = g0 = g1 = 0.0
        for k in range(4):
            j0, j1 = (rp[k] - r[k]) / h, (rs[k] - r[k]) / h
            a += j0 * j0
            b += j0 * j1
            d += j1 * j1
            g0 -= j0 * r[k]
            g1 -= j1 * r[k]
        den = a * d - b * b
        if den == 0:
            break
        st0, st1 = (d * g0 - b * g1) / den, (a * g1 - b * g0) / den
        if not (np.isfinite(st0) and np.isfinite(st1)) or max(abs(st0), abs(st1)) > 0.1:
            break
        phi, s0 = phi + st0, s0 + st1
        if max(abs(st0), abs(st1)) < 1e-15:
            break
    _line_residual(C, phi, s0, r)
    return phi, s0, np.abs(r).max()
