"""Polishing a study's best designs while it runs.

After every ``polish_every`` sampled trials, the ``polish_top`` best feasible designs are
refined with the exact volume gradient (:func:`.refine.refine_params`) and enqueued as
new trials marked ``refined_from``; the next trial any worker asks for runs them.  The
rounds and the designs are claimed through study attributes, so workers sharing one
study (on one machine or on many) do not polish the same design twice.  A claim names its
worker while the polish runs and reads :data:`DONE` after it; the claims of a worker that
died mid-polish are released (:func:`release_claims`) by the run that sees it die or by
the resume, so that the polish is done again.
"""

from __future__ import annotations

import sys
import time
from functools import partial

from .config import StudyConfig
from .objective import Sandbox
from .refine import refine_params
from .trial import worker_name

__all__ = [
    "polish_due",
    "polish_round",
    "polished_waiting",
    "release_claims",
    "POLISH_OF",
    "POLISH_ROUND",
    "DONE",
]


def polished_waiting(study) -> bool:
    """Whether a polished design waits in the queue (enqueued, not yet asked for)."""
    from optuna.trial import TrialState

    return any(
        "refined_from" in t.user_attrs
        for t in study.get_trials(deepcopy=False, states=(TrialState.WAITING,))
    )


#: Study attribute POLISH_OF + N, the worker's name: trial N's polish is claimed by that worker
#: (from its start, so that no round polishes N again while it runs); :data:`DONE` once it
#: ended (no round polishes N again: a polish that gains nothing enqueues nothing, and the
#: same start would give the same result).  None: released (the polish stopped at the
#: study's deadline, or its worker died), a later round polishes it.
POLISH_OF = "polish_of_"
#: Study attribute POLISH_ROUND + R: the worker running
#: round R, :data:`DONE` after it, None released.
POLISH_ROUND = "polish_round_"
#: The value of a claim whose polish (or round) has ended.
DONE = "done"


def polish_due(config: StudyConfig, study) -> list:
    """The trials to polish now: after every ``polish_every`` sampled (not polished)
    trials, complete or pruned, the ``polish_top`` best feasible complete ones whose
    polish no worker has claimed (:data:`POLISH_OF`), sampled designs before polished
    ones (which are polished again only when no sampled design is left); they are
    claimed here.  (Pruned trials count: under the bound pruner nearly every sampled
    design is pruned, and a count of complete ones alone would put the first polish off
    for most of a study.)

    Each round is claimed by one worker (a study attribute ``polish_round_N`` naming it,
    read back after writing: two workers that write in the same instant may both polish,
    which costs time, not correctness).  A polish outlasts the round: the other worker
    may reach the next one meanwhile, and then polishes the next best design instead."""
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False)
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    sampled = [
        t
        for t in trials
        if t.state in (TrialState.COMPLETE, TrialState.PRUNED)
        and t.user_attrs.get("refined_from") is None
    ]
    rounds = len(sampled) // config.polish_every
    key = f"{POLISH_ROUND}{rounds}"
    if rounds == 0 or study.user_attrs.get(key) is not None:
        return []
    study.set_user_attr(key, worker_name())
    if study.user_attrs.get(key) != worker_name():
        return []
    claimed = {
        int(k[len(POLISH_OF) :])
        for k, v in study.user_attrs.items()
        if k.startswith(POLISH_OF) and v
    }
    claimed |= {
        t.user_attrs.get("refined_from") for t in trials
    }  # polished by `refine` or before the claims
    # sampled designs first: a polished design is already near a local optimum, so
    # polishing it again climbs little, while a sampled one can climb far
    best = sorted(
        (t for t in complete if t.user_attrs.get("feasible") and t.number not in claimed),
        key=lambda t: (t.user_attrs.get("refined_from") is not None, -t.values[0], t.number),
    )[: config.polish_top]
    for t in best:
        study.set_user_attr(f"{POLISH_OF}{t.number}", worker_name())
    return best


def release_claims(study, dead) -> list[int]:
    """Release the polish claims (rounds and designs) held by workers for which
    ``dead(name)`` is true: their polish was under way when they died.  The trials whose
    claims were released."""
    released = []
    for key, value in study.user_attrs.items():
        if (
            not key.startswith((POLISH_OF, POLISH_ROUND))
            or value in (None, DONE)
            or not dead(value)
        ):
            continue
        study.set_user_attr(key, None)
        if key.startswith(POLISH_OF):
            released.append(int(key[len(POLISH_OF) :]))
    return sorted(released)


def polish_round(config: StudyConfig, study, sandbox: Sandbox, deadline: float | None) -> None:
    """Polish the trials that are due (:func:`polish_due`) with the exact volume gradient
    (:func:`~cdpr_design.design.refine.refine_params`, in the sandbox: at most 3 evaluations
    per iteration, each under ``max_seconds``, and stopped at the study's ``deadline``
    [epoch s]) and enqueue each result as a trial with
    ``refined_from``; the next trials asked for, by any worker, run them.  A polish that
    sees nothing better than its start enqueues nothing, and that trial is not polished again."""
    _polish(config, study, sandbox, deadline, polish_due(config, study))
    _end_round(study)  # (a worker that dies mid-round leaves its claims to release_claims)


def _end_round(study) -> None:
    """Mark this worker's rounds done (its claimed designs are marked as each ends)."""
    for key, value in study.user_attrs.items():
        if key.startswith(POLISH_ROUND) and value == worker_name():
            study.set_user_attr(key, DONE)


def _polish(
    config: StudyConfig, study, sandbox: Sandbox, deadline: float | None, due: list
) -> None:
    for k, t in enumerate(due):
        left = None if deadline is None else deadline - time.time()
        if left is not None and left <= 0:
            for rest in due[k:]:  # released: a resumed study polishes them
                study.set_user_attr(f"{POLISH_OF}{rest.number}", None)
            return
        m = int(t.user_attrs["m"])
        design, prefix = config.designs[m], config.param_prefix(m)
        params = {k[len(prefix) :]: v for k, v in t.params.items()}
        limit = (
            None
            if config.max_seconds is None
            else 3 * config.polish_iterations * config.max_seconds
        )
        by_deadline = left is not None and (
            limit is None or left < limit
        )  # the study's end comes first
        try:
            new, _, _ = sandbox.run(
                partial(refine_params, iterations=config.polish_iterations),
                (config, design, params),
                left if by_deadline else limit,
            )
        except Exception as exc:  # noqa: BLE001 - a polish that fails leaves the study as it was
            if by_deadline and isinstance(exc, TimeoutError):
                print(
                    f"polish of trial {t.number} stopped at the study's deadline", file=sys.stderr
                )
                for rest in due[k:]:  # released: a resumed study polishes them
                    study.set_user_attr(f"{POLISH_OF}{rest.number}", None)
                return
            print(
                f"polish of trial {t.number} skipped: {type(exc).__name__}: {exc}", file=sys.stderr
            )
            study.set_user_attr(f"{POLISH_OF}{t.number}", DONE)
            continue
        if new != params:  # else no better design seen: nothing to run
            study.enqueue_trial(
                {prefix + k: v for k, v in new.items()},
                user_attrs={"m": m, "refined_from": t.number},
            )
        study.set_user_attr(f"{POLISH_OF}{t.number}", DONE)
