"""Samplers on evidence: best volume against wall time for each sampler, at equal wall time.

Every (sampler, seed) pair runs the study as a real ``cdpr-design optimise`` command for the
same wall time with the same workers, in its own results folder; the runs alternate
between samplers (seed-major order, the sampler order rotated per seed) so that a change in
machine load is shared.  Variants: ``random``, ``tpe`` (multivariate TPE with the constant
liar for parallel workers), ``cmaes`` (optuna's CmaEsSampler) and ``NAME+polish`` (the
sampler with ``polish_every`` / ``polish_top``: the exact volume gradient polishes the best
designs during the run).  Prints a markdown table (median and min-max over seeds of the
best volume at a quarter, half and all of the time, and the trials completed) and draws
the median curves with their spread.  ``--without-baselines`` leaves the study's baseline
trials out of the curves (a polish of a baseline stays in): where no sampler beats the
baseline, what each finds on its own.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/samplers.py studies/quickstart.toml \\
        --minutes 2.5 --seeds 0 1 2 --out results/bench_samplers
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
VARIANTS = ("random", "tpe", "cmaes", "tpe+polish")
FRACTIONS = (0.25, 0.5, 1.0)


def study_variant(study: dict, variant: str, seed: int, polish_every: int, minutes: float) -> dict:
    """The study file of one run: its sampler, seed, polish settings and time budget."""
    data = json.loads(json.dumps(study))
    op = data.setdefault("optimiser", {})
    sampler, _, extra = variant.partition("+")
    op.update(sampler=sampler, seed=seed)
    op.pop("trials", None)
    op["hours"] = minutes / 60
    for key in ("polish_every", "polish_top", "polish_iterations"):
        op.pop(key, None)
    if extra == "polish":
        op.update(polish_every=polish_every, polish_top=1, polish_iterations=4)
    data["optimiser"] = op
    return data


def run(study_path: Path, out: Path, minutes: float, workers: int) -> float:
    """Run one study for ``minutes`` (its output in
    ``out``.log); returns the UNIX time it started."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    started = time.time()
    with open(out.with_suffix(".log"), "w") as log:
        subprocess.run(
            [
                sys.executable,
                "-m",
                "cdpr_design.cli",
                "optimise",
                str(study_path),
                "--hours",
                repr(minutes / 60),
                "--workers",
                str(workers),
                "--out",
                str(out),
            ],
            check=True,
            env=env,
            cwd=ROOT,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    return started


def best_curve(
    out: Path, started: float, grid: np.ndarray, baselines: bool = True
) -> tuple[np.ndarray, int]:
    """Best feasible volume so far at each time of ``grid`` [s after start] (without the
    baseline trials unless ``baselines``), and the trials done."""
    from cdpr_design.design import log

    rows = log.read_trials(out)
    rows = rows[rows["state"] == "COMPLETE"]
    if not baselines:
        rows = rows[rows["baseline"].isna() | (rows["baseline"] == "")]
    if rows.empty:
        return np.zeros_like(grid), 0
    t = np.array([r.timestamp() - started for r in rows["finished"]])
    v = np.where(rows["feasible"], rows["volume"], 0.0)
    order = np.argsort(t)
    best = np.maximum.accumulate(v[order])
    idx = np.searchsorted(t[order], grid, side="right") - 1
    return np.where(idx >= 0, best[np.maximum(idx, 0)], 0.0), len(rows)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study", type=Path)
    ap.add_argument("--minutes", type=float, default=2.5, help="wall time of each run")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--polish-every", type=int, default=40, help="polish_every of the +polish variants"
    )
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "bench_samplers")
    ap.add_argument(
        "--without-baselines",
        action="store_true",
        help="curves of the sampled (and polished) trials only",
    )
    args = ap.parse_args(argv)
    study = tomllib.loads(args.study.read_text(encoding="utf-8"))
    args.out.mkdir(parents=True, exist_ok=True)
    grid = np.linspace(0, args.minutes * 60, 121)
    curves = {v: [] for v in args.variants}
    trials = {v: [] for v in args.variants}
    for k, seed in enumerate(args.seeds):
        order = args.variants[k % len(args.variants) :] + args.variants[: k % len(args.variants)]
        for variant in order:
            import tomli_w

            name = f"{variant.replace('+', '_')}_seed{seed}"
            path = args.out / f"{name}.toml"
            path.write_text(
                tomli_w.dumps(study_variant(study, variant, seed, args.polish_every, args.minutes))
            )
            started = run(path, args.out / name, args.minutes, args.workers)
            curve, n = best_curve(
                args.out / name, started, grid, baselines=not args.without_baselines
            )
            curves[variant].append(curve)
            trials[variant].append(n)
            print(
                f"{variant} seed {seed}: best {curve[-1]:.6g} m³ after {n} trials",
                file=sys.stderr,
                flush=True,
            )
    np.savez(args.out / "curves.npz", grid=grid, **{v: np.array(c) for v, c in curves.items()})
    print(table(args, grid, curves, trials))
    figure(args, grid, curves)
    return 0


def table(args, grid, curves, trials) -> str:
    head = [f"best at {f:g} × {args.minutes:g} min [m³]" for f in FRACTIONS]
    left_out = ", baselines left out" if args.without_baselines else ""
    lines = [
        f"{args.study.name}, {args.workers} workers, seeds {' '.join(map(str, args.seeds))}: "
        f"median (min–max){left_out}",
        "",
        "| sampler | " + " | ".join(head) + " | trials |",
        "|---|" + "---:|" * (len(head) + 1),
    ]
    for v, cs in curves.items():
        c = np.array(cs)
        cells = []
        for f in FRACTIONS:
            col = c[:, int(round(f * (len(grid) - 1)))]
            cells.append(f"{np.median(col):.5g} ({col.min():.5g}–{col.max():.5g})")
        n = np.array(trials[v])
        cells.append(f"{np.median(n):.0f} ({n.min()}–{n.max()})")
        lines.append(f"| {v} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure(args, grid, curves) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for v, cs in curves.items():
        c = np.array(cs)
        (line,) = ax.plot(grid / 60, np.median(c, axis=0), lw=1.8, label=v)
        ax.fill_between(
            grid / 60, c.min(axis=0), c.max(axis=0), color=line.get_color(), alpha=0.15
        )
    finals = [np.array(c)[:, -1].min() for c in curves.values() if len(c)]
    if finals and min(finals) > 0:  # from just below the worst final best: the gains are a few %
        ax.set_ylim(bottom=0.97 * min(finals))
    ax.set_xlabel("wall time [min]")
    ax.set_ylabel("best volume so far [m³]")
    ax.set_title(
        f"{args.study.name}: median and min–max over {len(args.seeds)} seeds", fontsize=10
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(args.out / "samplers.png", dpi=110)


if __name__ == "__main__":
    sys.exit(main())
