"""The point tests' layout of curve coefficients, without numba: the kernels read it
compiled ahead (:mod:`.aot`) or just in time (:mod:`.signs`)."""

from __future__ import annotations

import numpy as np

__all__ = ["MONOMIALS", "terms"]

#: The ten monomials u^i v^j of a cubic, (i, j), in the order of :func:`terms`' rows.
MONOMIALS = ((0, 0), (0, 1), (0, 2), (0, 3), (1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (3, 0))


def terms(C: np.ndarray) -> np.ndarray:
    """The point tests' layout of curve coefficients C (n_o, n_s, 4, 4): (n_o, 10, n_s),
    one row per monomial (:data:`MONOMIALS`), so that a point's n_s values are one
    vectorised loop."""
    i, j = np.array(MONOMIALS).T
    return np.ascontiguousarray(np.moveaxis(np.asarray(C, dtype=float)[:, :, i, j], 2, 1))
