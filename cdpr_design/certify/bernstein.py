"""Trivariate cubic polynomials in the Bernstein basis of a box: coefficients, bounds, splits.

A polynomial of degree at most 3 in each coordinate is fixed by its values on the 4 x 4 x 4
equispaced grid of a box. Its Bernstein coefficients on that box enclose its range (the
polynomial is a convex combination of them at every point), and de Casteljau's rule gives
the coefficients on each half of the box exactly, with no new evaluation. The functions
work on stacks: the last three axes are the coefficients' (x, y, z) indices.
"""

from __future__ import annotations

from math import comb

import numpy as np

__all__ = ["DEGREE", "grid", "from_values", "split", "bounds", "AMPLIFICATION"]

#: Degree per coordinate.
DEGREE = 3
_T = np.arange(DEGREE + 1) / DEGREE
#: Collocation matrix: the Bernstein basis polynomials (columns) at the grid nodes (rows).
_COLLOCATION = np.array(
    [[comb(DEGREE, k) * t**k * (1 - t) ** (DEGREE - k) for k in range(DEGREE + 1)] for t in _T]
)
_TO_BERNSTEIN = np.linalg.inv(_COLLOCATION)
#: How much an error in the grid values can grow in the coefficients (the inverse's
#: infinity norm, per coordinate, cubed).
AMPLIFICATION = float(np.abs(_TO_BERNSTEIN).sum(axis=1).max() ** 3)
# de Casteljau at t = 1/2: coefficients on [0, 1/2] and [1/2, 1] from those on [0, 1]
_LOWER = np.array([[comb(i, k) / 2**i for k in range(DEGREE + 1)] for i in range(DEGREE + 1)])
_UPPER = _LOWER[::-1, ::-1]


def grid(lo, hi) -> np.ndarray:
    """The 4 x 4 x 4 nodes of the box [lo, hi] (each
    (3,) [m]): shape (4, 4, 4, 3), indexed (x, y, z)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    axes = [lo[k] + _T * (hi[k] - lo[k]) for k in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def from_values(values: np.ndarray) -> np.ndarray:
    """Bernstein coefficients (..., 4, 4, 4) from values (..., 4, 4, 4) on :func:`grid`'s nodes."""
    return np.einsum(
        "ai,bj,ck,...ijk->...abc", _TO_BERNSTEIN, _TO_BERNSTEIN, _TO_BERNSTEIN, values
    )


def split(coefficients: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """The coefficients on the lower and the upper half
    of the box along ``axis`` (0, 1, 2 = x, y, z)."""
    ax = coefficients.ndim - 3 + axis
    lower = np.moveaxis(np.tensordot(_LOWER, coefficients, axes=([1], [ax])), 0, ax)
    upper = np.moveaxis(np.tensordot(_UPPER, coefficients, axes=([1], [ax])), 0, ax)
    return lower, upper


def bounds(coefficients: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds (...) of each polynomial on its box: its extreme coefficients."""
    flat = coefficients.reshape(*coefficients.shape[:-3], -1)
    return flat.min(axis=-1), flat.max(axis=-1)
