"""Compiled capacity margin (numba): :func:`.capacity.zonotope_margin` pose by pose.

The same computation as the numpy path (the tests compare them): for every 5-subset,
Householder QR of the six-by-five submatrix gives the unit normal (the sixth column of
Q) and the 5-volume (the product of R's diagonal over the column norms); the margin is
the smallest ``reach - offset`` over the kept subsets.  Selected unless
``CDPR_DESIGN_KERNELS=numpy``, like :mod:`cdpr_design.section.kernels`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..section.kernels import COMPILED

__all__ = ["COMPILED", "margins"]


@njit(cache=True, nogil=True)
def _normal(W, cols, A, v, normal):
    """Unit normal of the five columns ``cols`` of W (6, m) into ``normal``; returns the
    5-volume of the unit columns (0 if a column vanishes)."""
    volume = 1.0
    for j in range(5):
        s = 0.0
        for i in range(6):
            A[i, j] = W[i, cols[j]]
            s += A[i, j] * A[i, j]
        if s == 0.0:
            return 0.0
        volume /= math.sqrt(s)
    for k in range(5):  # Householder reflector k on rows k..5, stored in v[k]
        s = 0.0
        for i in range(k, 6):
            s += A[i, k] * A[i, k]
        alpha = math.sqrt(s)
        if A[k, k] > 0:
            alpha = -alpha
        for i in range(6):
            v[k, i] = 0.0
        for i in range(k, 6):
            v[k, i] = A[i, k]
        v[k, k] -= alpha
        vv = 0.0
        for i in range(k, 6):
            vv += v[k, i] * v[k, i]
        volume *= abs(alpha)
        if vv == 0.0:
            continue
        for j in range(k, 5):
            d = 0.0
            for i in range(k, 6):
                d += v[k, i] * A[i, j]
            f = 2.0 * d / vv
            for i in range(k, 6):
                A[i, j] -= f * v[k, i]
    for i in range(6):
        normal[i] = 0.0
    normal[5] = 1.0
    for k in range(4, -1, -1):  # Q e_6 = H_0 H_1 ... H_4 e_6
        vv = 0.0
        d = 0.0
        for i in range(k, 6):
            vv += v[k, i] * v[k, i]
            d += v[k, i] * normal[i]
        if vv == 0.0:
            continue
        f = 2.0 * d / vv
        for i in range(k, 6):
            normal[i] -= f * v[k, i]
    return volume


@njit(cache=True, nogil=True)
def margins(W, five, mid, spread, q, half, rank_tol, margin, subset):
    """Capacity margins of W (n, 6, m) into ``margin``
    (n,), binding subsets into ``subset`` (n,)."""
    n, _, m = W.shape
    A = np.empty((6, 5))
    v = np.empty((5, 6))
    normal = np.empty(6)
    for p in range(n):
        Wp = W[p]
        best = np.inf
        which = -1
        for c in range(five.shape[0]):
            volume = _normal(Wp, five[c], A, v, normal)
            if not volume > rank_tol:
                continue
            reach = 0.0
            centre = 0.0
            for i in range(m):
                d = 0.0
                for r in range(6):
                    d += normal[r] * Wp[r, i]
                reach += abs(d) * spread[i]
                centre += d * mid[i]
            for r in range(6):
                reach -= abs(normal[r]) * half[r]
                centre -= normal[r] * q[p, r]
            s = reach - abs(centre)
            if s < best:
                best = s
                which = c
        margin[p] = best if which >= 0 else -np.inf
        subset[p] = which
