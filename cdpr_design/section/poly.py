"""Bivariate polynomials of degree <= 3 as dense (4, 4) coefficient arrays.

``C[i, j]`` is the coefficient of ``u**i * v**j`` (zero where i + j > 3).  Pure array
functions, batched over leading axes where it matters.

Determinism: the tracer's data path (minors, curve coefficients, roots, areas) uses
elementwise numpy arithmetic only, never BLAS or LAPACK, whose kernels round differently
on different CPUs and thread counts: :func:`interpolate_tensor` fits with a constant
interpolation matrix computed in exact rational arithmetic, :func:`det` eliminates with
partial pivoting elementwise, :func:`matvec` multiplies small matrices by sums in a fixed
order.  The same input then gives the same bits on every machine of this class.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import numpy as np
from numpy.polynomial import polynomial as P

from . import kernels

__all__ = [
    "EXPONENTS",
    "interpolate_tensor",
    "chebyshev_points",
    "det",
    "matvec",
    "evaluate",
    "degree",
    "degree_in_v",
    "degrees_in_v",
    "normalise",
    "coefficients_in_v",
    "roots_in_v",
    "sample_nodes",
]

#: Monomials (i, j) of total degree <= 3: u**i v**j.
EXPONENTS = np.array([(i, d - i) for d in range(4) for i in range(d, -1, -1)])


@lru_cache(maxsize=8)
def _sample_nodes(half_width: float) -> np.ndarray:
    t = half_width * np.cos(np.pi * (np.arange(4) + 0.5) / 4)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    out = np.stack([uu.ravel(), vv.ravel()], axis=1)
    out.setflags(write=False)
    return out


def sample_nodes(half_width: float = 1.25) -> np.ndarray:
    """A 4 x 4 tensor grid of Chebyshev points on [-w, w]^2, shape (16, 2).

    Enough to fit a cubic (10 coefficients) by least squares with 6 checks to spare.
    """
    return _sample_nodes(float(half_width))


def chebyshev_points(half_width: float = 1.25) -> np.ndarray:
    """The 4 Chebyshev points of the first kind on [-w, w], descending (the sample grids' axes)."""
    return half_width * np.cos(np.pi * (np.arange(4) + 0.5) / 4)


@lru_cache(maxsize=8)
def interpolation_matrix(half_width: float = 1.25) -> np.ndarray:
    """A (4, 4): monomial coefficients c = A @ y of the cubic through (t_k, y_k), t the
    Chebyshev points; inverted in exact rational arithmetic from the float points, so
    the constant is the same on every machine."""
    t = [Fraction(float(x)) for x in chebyshev_points(half_width)]
    M = [
        [ti**j for j in range(4)] + [Fraction(int(i == k)) for k in range(4)]
        for i, ti in enumerate(t)
    ]
    for c in range(4):  # Gauss-Jordan
        piv = next(r for r in range(c, 4) if M[r][c] != 0)
        M[c], M[piv] = M[piv], M[c]
        M[c] = [x / M[c][c] for x in M[c]]
        for r in range(4):
            if r != c and M[r][c] != 0:
                f = M[r][c]
                M[r] = [a - f * b for a, b in zip(M[r], M[c])]
    A = np.array([[float(M[i][4 + k]) for k in range(4)] for i in range(4)])
    A.setflags(write=False)
    return A


def _contract(A: np.ndarray, Y: np.ndarray, axis: int) -> np.ndarray:
    """sum_k A[i, k] Y[..., k, ...] along ``axis``, elementwise in a fixed order."""
    Y = np.moveaxis(Y, axis, -1)
    out = A[:, 0] * Y[..., 0:1]
    for k in range(1, A.shape[1]):
        out = out + A[:, k] * Y[..., k : k + 1]
    return np.moveaxis(out, -1, axis)


def interpolate_tensor(
    values: np.ndarray, dims: int, half_width: float = 1.25
) -> tuple[np.ndarray, np.ndarray]:
    """Exact tensor-product interpolation on the 4^dims Chebyshev grid.

    Parameters
    ----------
    values : ndarray, shape (..., 4, ..., 4)
        Samples on the grid of :func:`chebyshev_points` (last ``dims`` axes), e.g. the
        16 rows of :func:`sample_nodes` reshaped to (4, 4).
    dims : 2 or 3

    Returns
    -------
    C : ndarray, shape (..., 4, ..., 4)
        Monomial coefficients, those of total degree > 3 set to zero.
    residual : ndarray
        Largest dropped coefficient relative to the largest kept one (~1e-15 when the
        samples come from a polynomial of total degree <= 3).
    """
    A = interpolation_matrix(half_width)
    C = np.asarray(values, dtype=float)
    for ax in range(C.ndim - dims, C.ndim):
        C = _contract(A, C, ax)
    idx = np.indices((4,) * dims).sum(axis=0)
    high = idx > 3
    lead = C.shape[: C.ndim - dims]
    flat = C.reshape(lead + (-1,))
    big = np.abs(flat[..., ~high.ravel()]).max(axis=-1, initial=0.0)
    small = np.abs(flat[..., high.ravel()]).max(axis=-1, initial=0.0)
    residual = np.where(big > 0, small / np.where(big > 0, big, 1.0), 0.0)
    return np.where(high, 0.0, C), residual


def det(M: np.ndarray) -> np.ndarray:
    """Determinants of a stack of square matrices (..., n, n): Gaussian elimination with
    partial pivoting, elementwise (no LAPACK)."""
    M = np.array(M, dtype=float, copy=True)
    n = M.shape[-1]
    if kernels.COMPILED:
        return kernels.det(M.reshape(-1, n, n)).reshape(M.shape[:-2])
    out = np.ones(M.shape[:-2])
    for k in range(n):
        col = np.abs(M[..., k:, k])
        p = k + np.argmax(col, axis=-1)
        swap = p != k
        if swap.any():
            rows_k = M[..., k, :].copy()
            rows_p = np.take_along_axis(M, p[..., None, None].repeat(n, -1), axis=-2)[..., 0, :]
            M[..., k, :] = rows_p
            np.put_along_axis(M, p[..., None, None].repeat(n, -1), rows_k[..., None, :], axis=-2)
            out = np.where(swap, -out, out)
        piv = M[..., k, k]
        out = out * piv
        safe = np.where(piv != 0, piv, 1.0)
        if k + 1 < n:
            f = M[..., k + 1 :, k] / safe[..., None]
            M[..., k + 1 :, k + 1 :] = (
                M[..., k + 1 :, k + 1 :] - f[..., None] * M[..., k, None, k + 1 :]
            )
    return out


def matvec(points: np.ndarray, M: np.ndarray) -> np.ndarray:
    """points (..., k) times M.T (M: (r, k)) -> (..., r), by sums in a fixed order (no BLAS)."""
    points = np.asarray(points, dtype=float)
    out = points[..., 0:1] * M[:, 0]
    for j in range(1, M.shape[1]):
        out = out + points[..., j : j + 1] * M[:, j]
    return out


def evaluate(C: np.ndarray, u, v) -> np.ndarray:
    """f(u, v) for one polynomial C (4, 4); u, v broadcast."""
    return P.polyval2d(u, v, C)


def degree(C: np.ndarray, tol: float = 1e-11) -> int:
    """Total degree, ignoring coefficients below tol times the largest (-1 for zero)."""
    return int(degrees(C, tol)[0])


@lru_cache(maxsize=64)
def _rotation_terms(delta: float) -> np.ndarray:
    """(4, 4, 4, 4): the coefficients of (c u - s v)^i (s u + c v)^j, c, s = cos, sin delta."""
    c, s = np.cos(delta), np.sin(delta)
    a = np.zeros((4, 4))  # c u - s v
    b = np.zeros((4, 4))  # s u + c v
    a[1, 0], a[0, 1], b[1, 0], b[0, 1] = c, -s, s, c
    one = np.zeros((4, 4))
    one[0, 0] = 1.0
    out = np.zeros((4, 4, 4, 4))
    pa = one
    for i in range(4):
        t = pa
        for j in range(4 - i):
            out[i, j] = t
            t = _product(t, b)
        pa = _product(pa, a)
    out.setflags(write=False)
    return out


def _product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Product of two bivariate polynomials (4, 4), terms of total degree > 3 dropped."""
    out = np.zeros((4, 4))
    for i, j in zip(*np.nonzero(p)):
        for k, m in zip(*np.nonzero(q)):
            if i + k + j + m <= 3:
                out[i + k, j + m] += p[i, j] * q[k, m]
    return out


def rotate(C: np.ndarray, delta: float) -> np.ndarray:
    """Coefficients (n, 4, 4) of f(c u - s v, s u + c v) for cubics C (n, 4, 4), c, s =
    cos, sin delta [rad]: the curves in a frame turned by delta.  Sums in a fixed order."""
    T = _rotation_terms(float(delta))
    out = np.zeros(C.shape)
    for i in range(4):
        for j in range(4 - i):
            out += C[:, i, j, None, None] * T[i, j]
    return out


def degrees(C: np.ndarray, tol: float = 1e-11) -> np.ndarray:
    """:func:`degree` of a stack (n, 4, 4): (n,) int."""
    A = np.abs(np.asarray(C, dtype=float)).reshape(-1, 4, 4)
    big = A > tol * A.max(axis=(1, 2), initial=0.0)[:, None, None]
    return np.where(big, np.indices((4, 4)).sum(axis=0), -1).max(axis=(1, 2), initial=-1)


def degrees_in_v(C: np.ndarray, tol: float = 1e-11) -> np.ndarray:
    """:func:`degree_in_v` of a stack (n, 4, 4): (n,) int."""
    C = np.abs(np.asarray(C, dtype=float)).reshape(-1, 4, 4)
    big = (C > tol * C.max(axis=(1, 2))[:, None, None]).any(
        axis=1
    )  # (n, 4): some u^i v^j with this j
    return np.where(big.any(axis=1), 3 - np.argmax(big[:, ::-1], axis=1), -1)


def degree_in_v(C: np.ndarray, tol: float = 1e-11) -> int:
    """Degree in v, ignoring coefficients below tol times the largest (-1 for zero)."""
    return int(degrees_in_v(C, tol)[0])


def normalise(C: np.ndarray) -> np.ndarray:
    """C divided by its largest-magnitude coefficient (so that coefficient is +1)."""
    flat = C.ravel()
    return C / flat[np.argmax(np.abs(flat))]


def coefficients_in_v(C: np.ndarray, u) -> np.ndarray:
    """a_j(u) with f(u, v) = sum_j a_j(u) v**j: shape (4,) + u.shape."""
    return P.polyval(np.asarray(u, dtype=float), C)


def roots_in_v(C: np.ndarray, u, dv: int) -> np.ndarray:
    """All complex roots v of f(u, .) (degree dv in v) at each u: shape u.shape + (dv,)."""
    u = np.asarray(u, dtype=float)
    a = np.moveaxis(coefficients_in_v(C, u), 0, -1)
    return roots_from_coefficients(a, dv)


def spread(n: int, k: int) -> np.ndarray:
    """At most ``k`` indices spread evenly over range(n), first and last included."""
    return np.unique(np.linspace(0, n - 1, min(n, k)).round().astype(int))


# -- batched helpers: one polynomial per row ------------------------------------------
_POW = np.arange(4)


def powers(x) -> np.ndarray:
    """x**0..3, shape x.shape + (4,)."""
    x = np.asarray(x, dtype=float)
    out = np.empty(x.shape + (4,))
    out[..., 0] = 1.0
    out[..., 1] = x
    np.multiply(x, x, out=out[..., 2])
    np.multiply(out[..., 2], x, out=out[..., 3])
    return out


def d_du(C: np.ndarray) -> np.ndarray:
    """Coefficients of the u-derivative, same shape (..., 4, 4)."""
    out = np.zeros_like(C)
    out[..., :3, :] = C[..., 1:, :] * _POW[1:, None]
    return out


def d_dv(C: np.ndarray) -> np.ndarray:
    """Coefficients of the v-derivative, same shape (..., 4, 4)."""
    out = np.zeros_like(C)
    out[..., :, :3] = C[..., :, 1:] * _POW[1:]
    return out


def evaluate_rows(C: np.ndarray, u, v) -> np.ndarray:
    """f_n(u_n, v_n) for stacks C (N, 4, 4), u (N, ...), v (N, ...) of matching shape.

    Horner in v of the coefficients a_j(u), in a fixed order, elementwise (as
    :func:`evaluate_grid`: an einsum would group its sums by the CPU's SIMD width)."""
    a = coefficients_rows(C, u)
    v = np.asarray(v, dtype=float)
    return ((a[..., 3] * v + a[..., 2]) * v + a[..., 1]) * v + a[..., 0]


def evaluate_grid(C: np.ndarray, u, v) -> np.ndarray:
    """f_c(u_p, v_p) for a stack C (N, 4, 4) at every point (u, v) (P,): shape (N, P).

    The 16 terms are added in a fixed order, elementwise (einsum's reductions group
    their partial sums by the CPU's SIMD width: other bits without AVX-512)."""
    U, V = powers(u), powers(v)
    out = np.zeros((len(C), len(U)))
    for i in range(4):
        for j in range(4):
            out += C[:, i, j][:, None] * (U[:, i] * V[:, j])[None, :]
    return out


def coefficients_rows(C: np.ndarray, u) -> np.ndarray:
    """a_j(u) for stacks C (N, 4, 4) and u (N, ...): shape (N, ..., 4), by Horner in u."""
    C = np.asarray(C, dtype=float)
    u = np.asarray(u, dtype=float)
    c = C.reshape(C.shape[:1] + (1,) * (u.ndim - 1) + (4, 4))  # (N, 1.., 4 [i], 4 [j])
    x = u[..., None]
    return ((c[..., 3, :] * x + c[..., 2, :]) * x + c[..., 1, :]) * x + c[..., 0, :]


def roots_from_coefficients(a: np.ndarray, d: int) -> np.ndarray:
    """Roots of sum_j a[..., j] x**j of degree d (a[..., d] != 0): shape (..., d), complex.

    Closed forms, vectorised: the stable quadratic formula for d = 2, Cardano's formula
    (the larger cube root first, the other from the product) for d = 3, each root then
    polished by two Newton steps.  A vanishing leading coefficient gives nan.
    """
    a = np.asarray(a, dtype=float)
    if d == 0:
        return np.zeros(a.shape[:-1] + (0,), dtype=complex)
    if kernels.COMPILED and d in (1, 2, 3):
        flat = np.ascontiguousarray(a.reshape(-1, a.shape[-1]))
        return kernels.roots(flat, d).reshape(a.shape[:-1] + (d,))
    with np.errstate(divide="ignore", invalid="ignore"):
        monic = a[..., :d] / a[..., d : d + 1]
        if d == 1:
            return (-monic).astype(complex)
        if d == 2:
            b, c = monic[..., 1], monic[..., 0]
            disc = np.sqrt((b * b - 4 * c).astype(complex))
            s = np.where(b.real >= 0, 1.0, -1.0)
            q = -(b + s * disc) / 2
            r = np.stack([q, np.where(q != 0, c / np.where(q != 0, q, 1), 0.0)], axis=-1)
        elif d == 3:
            b, c, e = monic[..., 2], monic[..., 1], monic[..., 0]
            p = c - b * b / 3
            q = 2 * (b * b * b) / 27 - b * c / 3 + e
            disc = np.sqrt((q * q / 4 + (p * p * p) / 27).astype(complex))
            w = -q / 2 + np.where((-q / 2 * disc.real) >= 0, disc, -disc)
            A = w ** (1 / 3)
            B = np.where(A != 0, -p / (3 * np.where(A != 0, A, 1)), 0.0)
            om = np.exp(2j * np.pi / 3)
            r3 = np.stack([A + B, om * A + B / om, A / om + om * B], axis=-1) - (b / 3)[..., None]
            # one real root, the largest in magnitude among the (nearly) real ones, polished;
            # the other two from the deflated quadratic (a double root next to a large one
            # stays accurate)
            realish = np.abs(r3.imag) <= 1e-6 * (1 + np.abs(r3.real))
            pick = np.argmax(np.where(realish, np.abs(r3.real), -1.0), axis=-1)
            x = np.take_along_axis(r3.real, pick[..., None], axis=-1)[..., 0]
            for _ in range(
                3
            ):  # a step is taken only where it lowers |f|: at a double root f' is rounding
                f = ((x + b) * x + c) * x + e
                df = (3 * x + 2 * b) * x + c
                step = np.where(df != 0, f / np.where(df != 0, df, 1), 0.0)
                y = x - step
                better = np.abs(((y + b) * y + c) * y + e) < np.abs(f)
                x = np.where(
                    np.isfinite(step) & (np.abs(step) < 1e-2 * (1 + np.abs(x))) & better, y, x
                )
            # the quadratic x^2 + pp x + qq left: backward deflation (from the constant term)
            # when x is the largest root, forward (from the top) when it is smaller than
            # the other two, where dividing by it would amplify rounding
            big = np.abs(x) > 1e-300
            qq = np.where(big, -e / np.where(big, x, 1), 0.0)
            largest = big & (x * x >= np.abs(qq))
            pp = np.where(largest, (qq - c) / np.where(largest, x, 1), b + x)
            qq = np.where(largest, qq, c + (b + x) * x)
            dq = np.sqrt((pp * pp - 4 * qq).astype(complex))
            sgn = np.where(pp >= 0, 1.0, -1.0)
            t = -(pp + sgn * dq) / 2
            r = np.stack(
                [x.astype(complex), t, np.where(t != 0, qq / np.where(t != 0, t, 1), 0.0)], axis=-1
            )
            return r
        else:
            raise ValueError(f"degree {d} > 3")
        for _ in range(2):  # each step taken only where it lowers |value|
            val = np.zeros_like(r)
            der = np.zeros_like(r)
            for j in range(d, -1, -1):
                coef = 1.0 if j == d else monic[..., j][..., None]
                der = der * r + val
                val = val * r + coef
            step = np.where(der != 0, val / np.where(der != 0, der, 1), 0.0)
            x = r - step
            after = np.zeros_like(r)
            for j in range(d, -1, -1):
                after = after * x + (1.0 if j == d else monic[..., j][..., None])
            ok = (
                np.isfinite(step)
                & (np.abs(step) < 1e-2 * (1 + np.abs(r)))
                & (np.abs(after) < np.abs(val))
            )
            r = np.where(ok, x, r)
    return r
