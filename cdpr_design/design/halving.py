"""Successive halving between cable counts: the trials of a study of several counts
allocated by rungs of decreasing tolerance (``[optimiser] allocation = "halving"``).

Rung r (r = 0 .. R - 1, R = ``len(halving_tols)``) evaluates its trials at
``halving_tols[r]``; the last rung, R, at the study's ``[evaluation] tol``, for as long
as the study runs.  Rung 0 holds every cable count; each later rung the better half
(rounded up) of the previous one's counts, ranked by the best score each reached there
(ties: the fewer cables).  A rung r < R is a block of consecutive trial numbers,
``halving_trials * 2**r`` per count, its counts taken in turn: the budget per rung stays
about even while the counts halve.

The schedule is a function of the trial numbers and the scores of the finished trials of
earlier rungs only, so a study is the same for a seed whatever its workers' timing: a
trial numbered past a rung's block waits until every trial of that block is finished
(complete, pruned or failed) before its count is chosen.  A trial enqueued with its count
(a baseline, a retry, a polished design) keeps it; its tolerance is its rung's.
"""

from __future__ import annotations

import math
import time
from typing import NamedTuple

__all__ = ["Rung", "ALLOCATIONS", "rung_of", "survivors", "trial_rung"]

#: ``[optimiser] allocation``: counts in equal turns, or by successive halving.
ALLOCATIONS = ("turns", "halving")

#: Seconds between two looks at the storage while a rung's block is not finished.
POLL_SECONDS = 1.0


class Rung(NamedTuple):
    """A rung: its index, tolerance, cable counts, first trial number and number of
    trials (None: the last rung, unbounded)."""

    index: int
    tol: float
    counts: tuple
    start: int
    size: int | None

    def count_of(self, number: int) -> int:
        """The cable count of trial ``number`` of this rung (the counts in turn)."""
        return self.counts[(number - self.start) % len(self.counts)]


def survivors(counts: tuple, scores: dict) -> tuple:
    """The better half (rounded up) of ``counts`` by their best ``scores[m]`` (a count
    without one ranks last; ties: the fewer cables), in increasing m."""
    ranked = sorted(counts, key=lambda m: (-scores.get(m, -math.inf), m))
    return tuple(sorted(ranked[: math.ceil(len(counts) / 2)]))


def rung_of(config, number: int, block_scores) -> Rung:
    """The rung of trial ``number`` of ``config``'s study.

    ``block_scores(start, stop)`` gives ``{m: best score}`` over the trials numbered
    ``start <= n < stop`` once all of them are finished (it may wait for them)."""
    counts, start = tuple(config.cable_counts), 0
    for r, tol in enumerate(config.halving_tols):
        size = config.halving_trials * 2**r * len(counts)
        if number < start + size:
            return Rung(r, tol, counts, start, size)
        counts = survivors(counts, block_scores(start, start + size))
        start += size
    return Rung(len(config.halving_tols), config.tol, counts, start, None)


def trial_rung(config, study, number: int, poll: float = POLL_SECONDS) -> Rung:
    """:func:`rung_of` on an optuna ``study``: waits (polling the storage every ``poll``
    seconds) until a needed block's trials are all finished."""
    from optuna.trial import TrialState

    def block_scores(lo: int, hi: int) -> dict:
        while True:
            trials = [t for t in study.get_trials(deepcopy=False) if lo <= t.number < hi]
            if len(trials) == hi - lo and all(t.state.is_finished() for t in trials):
                break
            time.sleep(poll)
        best: dict = {}
        for t in trials:
            if t.state == TrialState.COMPLETE and "m" in t.user_attrs:
                m, score = int(t.user_attrs["m"]), float(t.values[0])
                best[m] = max(best.get(m, -math.inf), score)
        return best

    return rung_of(config, number, block_scores)
