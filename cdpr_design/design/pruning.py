"""Multi-fidelity trials: a coarse evaluation first, and a pruner that stops hopeless ones.

With ``[optimiser] pruner`` set, each trial is first evaluated at ``prune_tol`` (default
10 × the study's tolerance: fewer cross-sections, a shallower search of the z-extent),
without the margin samples (for an orientation set, the set's own volume).  Its volume (the
bound rule) or score (the median rule) is reported to optuna as the trial's intermediate
value (step 0), with the volume's error estimate as the user attribute ``coarse_error``.  Then:

* ``"bound"`` (:class:`BoundPruner`): the trial stops when even an optimistic reading of
  the coarse volume, ``V + 3 * error + prune_tol * V``, is below the ``prune_top``-th best
  score of the complete trials with its cable count: such a design cannot enter its
  count's top ``prune_top`` (in a study of several counts, each is compared with its own
  best).  V is the WCW volume, which holds every limited volume; a WFW need not lie in
  the WCW, so a WFW objective is refused with this rule.
* ``"median"``: optuna's median rule on the coarse scores (the objective's volume at
  ``prune_tol``) of the earlier trials.

A stopped trial is logged (state ``PRUNED``, its coarse figures, ``feasible`` false and a
reason starting with "pruned:"); a trial that goes on is evaluated in full and logged as
usual.  The study's samplers learn from pruned trials through their intermediate values
(TPE by design, CMA-ES with ``consider_pruned_trials``).
"""

from __future__ import annotations

import optuna
from optuna.trial import TrialState

__all__ = ["BoundPruner", "make_pruner", "kth_best", "optimistic"]

#: Error estimates of the coarse volume added to it in the bound rule.
ERROR_FACTOR = 3.0


def optimistic(volume: float, error: float, prune_tol: float) -> float:
    """The largest volume [m³] a coarse evaluation leaves room for."""
    return volume + ERROR_FACTOR * error + prune_tol * volume


def kth_best(study, k: int, m: int | None = None) -> float | None:
    """The k-th best score of the study's complete trials, of ``m`` cables when given
    (None with fewer than k)."""
    scores = sorted(
        (
            t.values[0]
            for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
            if m is None or t.user_attrs.get("m") == m
        ),
        reverse=True,
    )
    return scores[k - 1] if len(scores) >= k else None


class BoundPruner(optuna.pruners.BasePruner):
    """Prune a trial whose optimistic coarse volume is below the ``top``-th best score of
    the trials with its cable count (a study of several compares each count's own best)."""

    def __init__(self, top: int, prune_tol: float):
        self.top, self.prune_tol = int(top), float(prune_tol)

    def prune(self, study, trial) -> bool:
        step = trial.last_step
        if step is None:
            return False
        best = kth_best(study, self.top, trial.user_attrs.get("m"))
        bound = optimistic(
            trial.intermediate_values[step],
            trial.user_attrs.get("coarse_error", 0.0),
            self.prune_tol,
        )
        return best is not None and bound < best


def make_pruner(config):
    """The optuna pruner of a study file's ``[optimiser] pruner``."""
    if config.pruner == "bound":
        return BoundPruner(config.prune_top, config.prune_tol)
    if config.pruner == "median":
        return optuna.pruners.MedianPruner(n_startup_trials=10, n_warmup_steps=0)
    return optuna.pruners.NopPruner()
