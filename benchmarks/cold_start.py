"""Cold start of the command line: what a user waits for before the first answer.

For each tree (this checkout and, with ``--baseline DIR``, another one, e.g. a worktree
of main), in alternating runs so that both see the same machine load:

* ``help``: wall time of ``cdpr-design --help`` in a fresh process;
* ``volume``: wall time of ``cdpr-design volume IPAnema-2 --tol 1e-6 --json`` in a fresh
  process, and its volume;
* ``in_process``: the same command run a second time inside one process (the first run
  loads the modules and the kernels), timed alone: the volume's own cost.

Each process runs the console script's entry point (``cdpr_design.cli.main``) with the
tree first on ``PYTHONPATH``.  The targets: ``volume <= in_process + 0.5 s`` and
``help <= 0.3 s`` (medians).  Run::

    git worktree add /tmp/base main          # the tree to compare with
    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/cold_start.py --baseline /tmp/base

It writes ``benchmarks/results/cold_start.json`` (``--json``), which
``benchmarks/render.py`` renders into the benchmarks page.  A tree's first process
(not timed) compiles or loads whatever the tree caches.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from cdpr_design.testing.timing import machine_label  # noqa: E402

JSON_DEFAULT = HERE / "results" / "cold_start.json"
VOLUME = ["volume", "IPAnema-2", "--tol", "1e-6", "--json"]
HELP_TARGET = 0.3
VOLUME_EXCESS = 0.5

ENTRY = "import sys; from cdpr_design.cli import main; sys.exit(main())"

# the command twice in one process: the second run timed, and what the process loaded
IN_PROCESS = """
import contextlib, io, json, sys, time
from cdpr_design.cli import main
for _ in range(2):
    out = io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(out):
        code = main({argv!r})
    seconds = time.perf_counter() - t0
kernels = sys.modules.get("cdpr_design.section.kernels")
print(json.dumps({{
    "seconds": seconds,
    "code": code,
    "volume": json.loads(out.getvalue())["volume"],
    "numba_imported": "numba" in sys.modules,
    "ahead": bool(getattr(kernels, "AHEAD", False)),
    "heavy": sorted(m for m in ("cvxpy", "casadi", "matplotlib", "pandas", "optuna", "shapely",
                                "scipy", "numba") if m in sys.modules),
}}))
"""


def _env(tree: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(tree)
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    return env


def _run(tree: Path, code: str, args: list[str]) -> tuple[float, str]:
    """Wall seconds of a fresh ``python -c code args`` in ``tree``, and its stdout."""
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", code, *args],
        cwd=tree,
        env=_env(tree),
        capture_output=True,
        text=True,
        check=True,
    )
    return time.perf_counter() - t0, done.stdout


def measure(tree: Path) -> dict:
    """One run of each measurement in ``tree``."""
    help_s, _ = _run(tree, ENTRY, ["--help"])
    volume_s, out = _run(tree, ENTRY, VOLUME)
    _, inside = _run(tree, IN_PROCESS.format(argv=VOLUME), [])
    inside = json.loads(inside)
    return {
        "help": help_s,
        "volume": volume_s,
        "in_process": inside["seconds"],
        "volume_value": json.loads(out)["volume"],
        "in_process_value": inside["volume"],
        "numba_imported": inside["numba_imported"],
        "ahead": inside["ahead"],
        "heavy": inside["heavy"],
    }


def summary(runs: list[dict]) -> dict:
    """Medians of the runs of one tree and the targets they meet."""
    med = {k: statistics.median(r[k] for r in runs) for k in ("help", "volume", "in_process")}
    return {
        "median": med,
        "runs": runs,
        "excess": med["volume"] - med["in_process"],
        "help_met": med["help"] <= HELP_TARGET,
        "volume_met": med["volume"] <= med["in_process"] + VOLUME_EXCESS,
        "volume_value": runs[-1]["volume_value"],
        "numba_imported": runs[-1]["numba_imported"],
        "ahead": runs[-1]["ahead"],
        "heavy": runs[-1]["heavy"],
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs per tree (median)")
    ap.add_argument("--baseline", type=Path, help="another checkout, timed in alternating runs")
    ap.add_argument("--json", type=Path, default=JSON_DEFAULT, help="where to write the record")
    args = ap.parse_args(argv)
    trees = {"this": ROOT}
    if args.baseline is not None:
        trees["baseline"] = args.baseline.resolve()
    for tree in trees.values():  # not timed: caches compiled or loaded
        _run(tree, ENTRY, VOLUME)
    runs: dict[str, list] = {name: [] for name in trees}
    for i in range(args.repeats):
        order = list(trees) if i % 2 == 0 else list(trees)[::-1]
        for name in order:
            runs[name].append(measure(trees[name]))
            r = runs[name][-1]
            print(
                f"{name:8s} help {r['help']:.3f} s  volume {r['volume']:.3f} s  "
                f"in-process {r['in_process']:.3f} s",
                file=sys.stderr,
            )
    record = {
        "provenance": {
            "machine": machine_label(),
            "cores": os.cpu_count(),
            "load_average": list(os.getloadavg()),
            "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "repeats": args.repeats,
            "command": "cdpr-design " + " ".join(VOLUME),
        },
        "targets": {"help_seconds": HELP_TARGET, "volume_excess_seconds": VOLUME_EXCESS},
        "trees": {name: summary(r) for name, r in runs.items()},
    }
    if "baseline" in record["trees"]:
        a = record["trees"]["this"]["volume_value"]
        b = record["trees"]["baseline"]["volume_value"]
        record["volume_relative_difference"] = abs(a - b) / abs(b)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {args.json}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
