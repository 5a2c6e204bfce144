"""``cdpr-design optimise``: run or resume an anchor-layout study (optuna)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

__all__ = ["add_arguments", "run"]


def add_arguments(p) -> None:
    p.add_argument("study", metavar="STUDY.toml", help="study file (see studies/README.md)")
    budget = p.add_mutually_exclusive_group()
    budget.add_argument(
        "--trials", type=int, help="complete trials in the study, earlier runs included"
    )
    budget.add_argument(
        "--hours", type=float, help="time budget of this run [h], e.g. 10 for overnight"
    )
    p.add_argument(
        "--storage",
        metavar="URL",
        help="optuna RDB storage, e.g. postgresql://user@host/db "
        "(default: a journal file in the results folder)",
    )
    p.add_argument("--workers", type=int, default=1, help="local worker processes")
    p.add_argument("--seed", type=int, help="sampler seed (default: the study file's)")
    p.add_argument("--out", metavar="DIR", help="results folder (default: results/NAME)")


def run(args) -> int:
    from ..design.config import StudyConfig
    from ..design.study import format_status, run_study

    config = StudyConfig.from_toml(args.study)
    out = Path(args.out) if args.out else Path("results") / config.name
    tty = sys.stderr.isatty()
    last = [0.0]

    def progress(status):
        now = time.time()
        if tty:
            print("\r" + format_status(status).ljust(100), end="", file=sys.stderr, flush=True)
        elif now - last[0] >= 30 or status["done"] == status["target"]:
            print(format_status(status), file=sys.stderr, flush=True)
            last[0] = now

    summary = run_study(
        config,
        out,
        trials=args.trials,
        hours=args.hours,
        storage=args.storage,
        workers=args.workers,
        seed=args.seed,
        progress=progress,
    )
    if tty:
        print(file=sys.stderr)
    print(
        f"{config.name}: {summary.completed} complete trials ({summary.ran} in this run), "
        f"storage {summary.storage}"
    )
    if summary.best_trial is not None:
        print(f"  best volume {summary.best_volume:.6g} m³ (trial {summary.best_trial})")
    if summary.baseline_volume is not None:
        gain = f"; gain x{summary.gain:.3f}" if summary.gain else ""
        print(f"  best baseline volume {summary.baseline_volume:.6g} m³{gain}")
    print(
        f"  trial log: {out / 'trials'}, slices: {out / 'slices'}; best design: cdpr-design "
        f"best {out}"
    )
    if summary.interrupted:
        print("interrupted: run the same command to resume", file=sys.stderr)
        return 130
    return 0
