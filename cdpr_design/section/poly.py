"""Bivariate polynomials of degree <= 3 as dense (4, 4) coefficient arrays.

``C[i, j]`` is the coefficient of ``u**i * v**j`` (zero where i + j > 3).  Pure array
functions, batched over leading axes where it matters.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial import polynomial as P

__all__ = [
    "EXPONENTS", "fit", "evaluate", "gradient", "degree", "degree_in_v", "normalise",
    "coefficients_in_v", "roots_in_v", "sample_nodes",
]

#: Monomials (i, j) of total degree <= 3: u**i v**j.
EXPONENTS = np.array([(i, d - i) for d in range(4) for i in range(d, -1, -1)])


def sample_nodes(half_width: float = 1.25) -> np.ndarray:
    """A 4 x 4 tensor grid of Chebyshev points on [-w, w]^2, shape (16, 2).

    Enough to fit a cubic (10 coefficients) by least squares with 6 checks to spare.
    """
    t = half_width * np.cos(np.pi * (np.arange(4) + 0.5) / 4)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    return np.stack([uu.ravel(), vv.ravel()], axis=1)


def _vandermonde(u, v) -> np.ndarray:
    return (np.asarray(u)[..., None] ** EXPONENTS[:, 0]) * (np.asarray(v)[..., None] ** EXPONENTS[:, 1])


def fit(nodes: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares cubic through values at nodes.

    Parameters
    ----------
    nodes : ndarray, shape (k, 2), k >= 10
    values : ndarray, shape (..., k)

    Returns
    -------
    C : ndarray, shape (..., 4, 4)
    residual : ndarray, shape (...)
        Largest |fit - value| at the nodes, relative to the largest |value|.
    """
    V = _vandermonde(nodes[:, 0], nodes[:, 1])  # (k, 10)
    vals = np.asarray(values, dtype=float)
    flat = vals.reshape(-1, vals.shape[-1])
    coef, *_ = np.linalg.lstsq(V, flat.T, rcond=None)  # (10, n)
    fitted = (V @ coef).T
    scale = np.abs(flat).max(axis=1)
    residual = np.abs(fitted - flat).max(axis=1) / np.where(scale > 0, scale, 1.0)
    C = np.zeros((flat.shape[0], 4, 4))
    C[:, EXPONENTS[:, 0], EXPONENTS[:, 1]] = coef.T
    return C.reshape(vals.shape[:-1] + (4, 4)), residual.reshape(vals.shape[:-1])


def evaluate(C: np.ndarray, u, v) -> np.ndarray:
    """f(u, v) for one polynomial C (4, 4); u, v broadcast."""
    return P.polyval2d(u, v, C)


def gradient(C: np.ndarray, u, v) -> tuple[np.ndarray, np.ndarray]:
    """(f_u, f_v) at (u, v)."""
    return P.polyval2d(u, v, P.polyder(C, axis=0)), P.polyval2d(u, v, P.polyder(C, axis=1))


def degree(C: np.ndarray, tol: float = 1e-11) -> int:
    """Total degree, ignoring coefficients below tol times the largest (-1 for zero)."""
    big = np.abs(C) > tol * np.abs(C).max() if np.any(C) else np.zeros_like(C, dtype=bool)
    i, j = np.nonzero(big)
    return int((i + j).max()) if i.size else -1


def degree_in_v(C: np.ndarray, tol: float = 1e-11) -> int:
    """Degree in v, ignoring coefficients below tol times the largest."""
    big = np.abs(C) > tol * np.abs(C).max()
    j = np.nonzero(big.any(axis=0))[0]
    return int(j.max()) if j.size else -1


def normalise(C: np.ndarray) -> np.ndarray:
    """C divided by its largest-magnitude coefficient (so that coefficient is +1)."""
    flat = C.ravel()
    return C / flat[np.argmax(np.abs(flat))]


def coefficients_in_v(C: np.ndarray, u) -> np.ndarray:
    """a_j(u) with f(u, v) = sum_j a_j(u) v**j: shape (4,) + u.shape."""
    return P.polyval(np.asarray(u, dtype=float), C)


def roots_in_v(C: np.ndarray, u, dv: int) -> np.ndarray:
    """All complex roots v of f(u, .) (degree dv in v) at each u: shape u.shape + (dv,).

    Batched companion-matrix eigenvalues; a vanishing leading coefficient gives
    infinite roots (masked as nan).
    """
    u = np.asarray(u, dtype=float)
    a = np.moveaxis(coefficients_in_v(C, u), 0, -1)[..., : dv + 1]  # (..., dv+1), low -> high
    if dv == 0:
        return np.zeros(u.shape + (0,), dtype=complex)
    lead = a[..., dv]
    with np.errstate(divide="ignore", invalid="ignore"):
        monic = a[..., :dv] / lead[..., None]
    if dv == 1:
        return (-monic).astype(complex)
    comp = np.zeros(u.shape + (dv, dv))
    comp[..., 0, :] = -monic[..., ::-1]
    comp[..., np.arange(1, dv), np.arange(dv - 1)] = 1.0
    bad = ~np.all(np.isfinite(comp), axis=(-2, -1))
    comp[bad] = 0.0
    r = np.linalg.eigvals(comp)
    r[bad] = np.nan
    return r
