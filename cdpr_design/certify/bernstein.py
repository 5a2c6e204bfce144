"""Multivariate polynomials in the Bernstein basis of a box: coefficients, bounds, splits.

A polynomial of degree at most d_k in coordinate k is fixed by its values on the
equispaced grid of (d_0 + 1) x (d_1 + 1) x ... nodes of a box. Its Bernstein coefficients on
that box enclose its range (the polynomial is a convex combination of them at every
point), and de Casteljau's rule gives the coefficients on each half of the box exactly,
with no new evaluation. The functions work on stacks: the last ``len(degrees)`` axes are
the coefficients' indices, one per coordinate. The default degrees (3, 3, 3) are those of
the wrench matrix's minors in the position at a fixed orientation.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import numpy as np

__all__ = ["DEGREE", "grid", "from_values", "split", "bounds", "amplification", "AMPLIFICATION"]

#: Degree per coordinate of the minors in the position.
DEGREE = 3
CUBIC = (DEGREE,) * 3


@lru_cache(maxsize=None)
def _to_bernstein(n: int) -> np.ndarray:
    """The inverse of the collocation matrix: Bernstein coefficients from values at the
    n + 1 equispaced nodes of [0, 1]."""
    t = np.arange(n + 1) / n
    collocation = np.array(
        [[comb(n, k) * s**k * (1 - s) ** (n - k) for k in range(n + 1)] for s in t]
    )
    out = np.linalg.inv(collocation)
    out.setflags(write=False)
    return out


@lru_cache(maxsize=None)
def _halves(n: int) -> tuple[np.ndarray, np.ndarray]:
    """de Casteljau at t = 1/2: coefficients on [0, 1/2] and [1/2, 1] from those on [0, 1]."""
    lower = np.array([[comb(i, k) / 2**i for k in range(n + 1)] for i in range(n + 1)])
    return lower, lower[::-1, ::-1].copy()


def amplification(degrees=CUBIC) -> float:
    """How much an error in the grid values can grow in the coefficients (the product of
    the inverse collocation matrices' infinity norms)."""
    return float(np.prod([np.abs(_to_bernstein(n)).sum(axis=1).max() for n in degrees]))


#: :func:`amplification` of the trivariate cubics.
AMPLIFICATION = amplification()


def grid(lo, hi, degrees=CUBIC) -> np.ndarray:
    """The nodes of the box [lo, hi] (each (k,)): shape (d_0 + 1, ..., d_{k-1} + 1, k)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    axes = [lo[k] + np.arange(n + 1) / n * (hi[k] - lo[k]) for k, n in enumerate(degrees)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def from_values(values: np.ndarray, degrees=CUBIC) -> np.ndarray:
    """Bernstein coefficients from values on :func:`grid`'s nodes (same shape)."""
    out = np.asarray(values, dtype=float)
    first = out.ndim - len(degrees)
    for k, n in enumerate(degrees):
        ax = first + k
        out = np.moveaxis(np.tensordot(_to_bernstein(n), out, axes=([1], [ax])), 0, ax)
    return out


def split(coefficients: np.ndarray, axis: int, dims: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """The coefficients on the lower and the upper half of the box along ``axis`` (0 = the
    first of the ``dims`` coordinates)."""
    ax = coefficients.ndim - dims + axis
    lower_map, upper_map = _halves(coefficients.shape[ax] - 1)
    lower = np.moveaxis(np.tensordot(lower_map, coefficients, axes=([1], [ax])), 0, ax)
    upper = np.moveaxis(np.tensordot(upper_map, coefficients, axes=([1], [ax])), 0, ax)
    return lower, upper


def bounds(coefficients: np.ndarray, dims: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds (...) of each polynomial on its box: its extreme coefficients."""
    flat = coefficients.reshape(*coefficients.shape[: coefficients.ndim - dims], -1)
    return flat.min(axis=-1), flat.max(axis=-1)
