"""``cdpr-design refine``: polish a study's best
trials with the exact volume gradient (L-BFGS-B)."""

from __future__ import annotations

import sys

from ..errors import InputError

__all__ = ["add_arguments", "run"]


def add_arguments(p) -> None:
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument(
        "--trials", type=int, default=1, help="how many of the best trials to refine (default 1)"
    )
    p.add_argument(
        "--iterations", type=int, default=8, help="L-BFGS-B iterations per trial (default 8)"
    )
    p.add_argument(
        "--storage", metavar="URL", help="the study's RDB storage, if not the folder's journal"
    )


def run(args) -> int:
    from ..design.refine import refine_study

    if args.iterations < 1:
        raise InputError(f"--iterations: expected an integer >= 1, got {args.iterations}")
    done = refine_study(
        args.results,
        args.trials,
        storage=args.storage,
        iterations=args.iterations,
        progress=lambda msg: print(msg, file=sys.stderr, flush=True),
    )
    for r in done:
        status = f"gain x{r.gain:.4f}" if not r.reason else f"infeasible: {r.reason}"
        print(
            f"trial {r.from_trial} -> trial {r.trial_id}: volume {r.volume_before:.6g} -> "
            f"{r.volume_after:.6g} m³ ({status}; {r.iterations} iterations, {r.evaluations} "
            f"evaluations, {r.seconds:.0f} s)"
        )
    return 0
