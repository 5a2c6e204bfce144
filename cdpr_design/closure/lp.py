"""The LP reference test and the closure margin (the LP form of wrench closure), by Clarabel.

For a wrench matrix W (6 x m) with columns normalised to unit length, solve::

    maximise    s
    subject to  W t = 0,   t_i >= s  (i = 1..m),   sum(t) = 1

and return the **margin** ``m * s*``:

* ``m * s* = 1`` when equal tensions balance (``t = 1/m``), its largest value;
* ``m * s* > 0`` exactly when some strictly positive ``t`` balances, i.e. (with
  rank W = 6) inside the wrench-closure workspace;
* ``m * s* <= 0`` outside, with no lower bound (balancing may need large negative
  tensions: about -100 for CAROCA 5 cm below its anchor plane).  Where rank W < 6
  (below), the margin is ``min(m s*, 0)``: a rank-deficient W cannot give closure
  even when a positive ``t`` balances.
* :data:`INFEASIBLE` (-1.0) when the LP is infeasible: no null vector of W has a
  non-zero sum, so no positive one exists (outside).  Ordinary outside margins can
  take the same value; the sign is what matters.

Rank: ``rank W < 6`` when the smallest singular value of the normalised W is at most
``rank_tol`` (default :data:`DEFAULT_RANK_TOL`) times the largest (numpy SVD).

The margin LP goes to Clarabel directly, in its own standard form: a modelling layer
between would cost more per pose than the solve of an LP this small, for the same
margins.  Clarabel's default tolerances (about 1e-8 on the duality gap and residuals)
bound the margin's accuracy: its sign is reliable where ``|margin| > 1e-6``.  Where
Clarabel calls its own answer inaccurate (near-degenerate LPs: poses within ~1e-9 of the
boundary), the LP is solved again by HiGHS's dual simplex (scipy), which ends on a
vertex, so no inaccurate figure and no solver warning comes out.

:func:`lp_tension_margin` is the LP reference of the wrench-feasibility test
(:mod:`cdpr_design.wfw.capacity`): the largest ``s`` such that every target wrench
``v_k`` is ``W t_k`` with ``t_min + s <= t_k <= t_max - s``.  One cvxpy problem is built per thread
and per m, with a ``Parameter`` for W (DPP), and re-solved for each pose.  This is the only module
that imports cvxpy, and only there (its import, ~0.5 s, is not the margin's).
"""

from __future__ import annotations

import logging
import threading
import warnings
from typing import TYPE_CHECKING

import clarabel
import numpy as np
import scipy.sparse

if TYPE_CHECKING:
    import cvxpy as cp

__all__ = ["lp_margin", "lp_tension_margin", "DEFAULT_RANK_TOL", "INFEASIBLE"]

log = logging.getLogger(__name__)

#: Relative singular-value tolerance for rank W = 6.
DEFAULT_RANK_TOL = 1e-10
#: Margin returned when the LP is infeasible.
INFEASIBLE = -1.0

_local = threading.local()


def _solve_with(problem: cp.Problem, solver: str) -> None:
    """One solve; cvxpy's "Solution may be inaccurate" warning is not raised (the caller
    reads the status and re-solves instead)."""
    with warnings.catch_warnings():
        warnings.filterwarnings(
            "ignore", message="Solution may be inaccurate", category=UserWarning
        )
        problem.solve(solver=solver)


def _solve(problem: cp.Problem, s: cp.Variable) -> float:
    """``s*`` of ``problem`` by Clarabel; where Clarabel reports an inaccurate optimum or
    infeasibility (near-degenerate LPs, e.g. a pose within ~1e-9 of the boundary), by
    HiGHS's simplex instead, which ends on a vertex; :data:`INFEASIBLE` when infeasible,
    NaN (logged) if neither solver decides."""
    import cvxpy as cp

    for solver in (cp.CLARABEL, cp.HIGHS):
        try:
            _solve_with(problem, solver)
        except cp.error.SolverError as exc:  # pragma: no cover - solver breakdown
            log.debug("%s failed on the LP (%s)", solver, exc)
            continue
        if problem.status == cp.INFEASIBLE:
            return INFEASIBLE
        if problem.status == cp.OPTIMAL and s.value is not None:
            return float(s.value)
    log.warning(
        "the LP is undecided by Clarabel and HiGHS (last status %r); margin set to NaN",
        problem.status,
    )
    return float("nan")


def _margin_lp(Wn: np.ndarray) -> tuple:
    """The margin LP of one normalised W (6, m) in Clarabel's form ``min q.x`` subject to
    ``A x + r = b``, r in the cones, with x = (t, s): (q, A, b, cones)."""
    m = Wn.shape[1]
    A = np.zeros((7 + m, m + 1))
    A[:6, :m] = Wn  # W t = 0
    A[6, :m] = 1.0  # sum t = 1
    A[7:, :m] = -np.eye(m)  # s - t_i <= 0
    A[7:, m] = 1.0
    b = np.zeros(7 + m)
    b[6] = 1.0
    q = np.zeros(m + 1)
    q[m] = -1.0  # maximise s
    return q, A, b, [clarabel.ZeroConeT(7), clarabel.NonnegativeConeT(m)]


_SETTINGS = clarabel.DefaultSettings()
_SETTINGS.verbose = False


def _margin_s(Wn: np.ndarray) -> float:
    """``s*`` of the margin LP of a normalised W (6, m) by Clarabel; where Clarabel reports
    anything but an accurate optimum or infeasibility (near-degenerate LPs, e.g. a pose
    within ~1e-9 of the boundary), by HiGHS's dual simplex instead; :data:`INFEASIBLE`
    when infeasible, NaN (logged) if neither solver decides."""
    q, A, b, cones = _margin_lp(Wn)
    n = len(q)
    solution = clarabel.DefaultSolver(
        scipy.sparse.csc_matrix((n, n)), q, scipy.sparse.csc_matrix(A), b, cones, _SETTINGS
    ).solve()
    if solution.status == clarabel.SolverStatus.Solved:
        return float(solution.x[-1])
    if solution.status == clarabel.SolverStatus.PrimalInfeasible:
        return INFEASIBLE
    from scipy.optimize import linprog

    simplex = linprog(
        q, A_ub=A[7:], b_ub=b[7:], A_eq=A[:7], b_eq=b[:7], bounds=(None, None), method="highs-ds"
    )
    if simplex.status == 0:
        return float(simplex.x[-1])
    if simplex.status == 2:
        return INFEASIBLE
    log.warning(
        "the LP is undecided by Clarabel (%s) and HiGHS (%s); margin set to NaN",
        solution.status,
        simplex.message,
    )
    return float("nan")


def lp_margin(W: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL) -> np.ndarray:
    """Closure margins ``m * s*`` of a stack of wrench matrices (see the module docstring).

    Parameters
    ----------
    W : array_like, shape (n, 6, m) or (6, m)
        Wrench matrices; columns are normalised to unit length here (any positive
        scaling of the moment rows changes the margin's value, not its sign).
    rank_tol : float
        Relative singular-value tolerance of the rank test.

    Returns
    -------
    margin : ndarray, shape (n,)
        At most 1; > 0 inside the WCW, <= 0 outside, :data:`INFEASIBLE` (-1.0) for
        an infeasible LP, NaN if the solvers break down (logged).
    """
    W = np.asarray(W, dtype=float)
    if W.ndim == 2:
        W = W[None]
    n, rows, m = W.shape
    if rows != 6:
        raise ValueError(f"Expected wrench matrices of shape (n, 6, m), got {W.shape}")
    norm = np.linalg.norm(W, axis=1, keepdims=True)
    Wn = W / np.where(norm > 0, norm, 1.0)
    sv = np.linalg.svd(Wn, compute_uv=False)  # (n, 6), descending
    full_rank = sv[:, -1] > rank_tol * sv[:, 0]
    out = np.empty(n)
    for i in range(n):
        value = _margin_s(Wn[i])
        if value == INFEASIBLE:
            out[i] = INFEASIBLE
            continue
        margin = m * value
        out[i] = margin if full_rank[i] else min(margin, 0.0)
    return out


def _tension_problem(m: int, k: int):
    """The parametrised feasibility LP for m cables and k targets (cached per thread)."""
    cache = getattr(_local, "tension_problems", None)
    if cache is None:
        cache = _local.tension_problems = {}
    if (m, k) not in cache:
        import cvxpy as cp

        W = cp.Parameter((6, m), name="W")
        V = cp.Parameter((6, k), name="V")
        lo = cp.Parameter(m, name="t_min")
        hi = cp.Parameter(m, name="t_max")
        T = cp.Variable((m, k), name="T")
        s = cp.Variable(name="s")
        cons = [W @ T == V]
        for j in range(k):
            cons += [T[:, j] >= lo + s, T[:, j] <= hi - s]
        problem = cp.Problem(cp.Maximize(s), cons)
        assert problem.is_dpp()
        cache[(m, k)] = (problem, W, V, lo, hi, s)
    return cache[(m, k)]


def lp_tension_margin(W: np.ndarray, t_min, t_max, targets) -> np.ndarray:
    """LP reference of wrench feasibility: the tension slack ``s*`` [N] per pose.

    ``s* = max s`` subject to ``W t_k = v_k`` and ``t_min + s <= t_k <= t_max - s`` for
    every target ``v_k`` (one tension vector per target, a common slack).  ``s* > 0``
    exactly when every target is produced by tensions strictly inside the limits (for
    a box of targets given by its vertices: the box is inside the available wrench
    set, with full-rank W); ``s* < 0`` when some target needs tensions beyond them;
    ``-inf`` when some target is not in the range of W.  Reliable in sign where
    ``|s*| > 1e-6 (t_max - t_min)``.

    Parameters
    ----------
    W : array_like, shape (n, 6, m) or (6, m)
    t_min, t_max : array_like, shape (m,) [N]
    targets : array_like, shape (k, 6)
        Wrenches the cables must produce (same row scaling as W).
    """
    import cvxpy as cp

    W = np.asarray(W, dtype=float)
    if W.ndim == 2:
        W = W[None]
    V = np.asarray(targets, dtype=float).T
    n, _, m = W.shape
    problem, pw, pv, plo, phi, s = _tension_problem(m, V.shape[1])
    pv.value, plo.value, phi.value = (
        V,
        np.asarray(t_min, dtype=float),
        np.asarray(t_max, dtype=float),
    )
    out = np.empty(n)
    for i in range(n):
        pw.value = W[i]
        value = _solve(problem, s)
        out[i] = -np.inf if value == INFEASIBLE and problem.status == cp.INFEASIBLE else value
    return out
