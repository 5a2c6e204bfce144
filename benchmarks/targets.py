"""The evaluator's speed targets (cross-sections, volumes, orientation sets), side by side
with a baseline checkout in one run.

Each row runs in its own process, ``--repeats`` times, alternating between this checkout
and the baseline (``--baseline DIR``: a tree with ``cdpr_design/``, e.g. from
``git archive <rev> | tar -x -C DIR``), so both see the same machine load.  Prints a
markdown table of median seconds (what a row measures is timed inside the process:
imports and the first compilation of the kernels are excluded by a warm-up call) and
writes the rows with a provenance record (machine, Python, numpy and numba versions,
the measured tree, date) to ``--json`` (default ``benchmarks/results/targets.json``), from
which ``benchmarks/render.py`` renders the documentation's benchmarks page and the
README's figures.  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/targets.py \\
        [--baseline /tmp/base] [--rows m8,tilt5]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

#: name: (what it measures, target seconds or None)
ROWS = {
    "m8": ("cross-section, perturbed m = 8", 0.010),
    "m8-pruned": ("cross-section, perturbed m = 8, candidate curves", 0.010),
    "grid200": ("200 x 200 grid, m = 8, fastest point test", None),
    "m10": ("cross-section, perturbed m = 10 (candidates)", 0.100),
    "m12": ("cross-section, perturbed m = 12 (candidates)", 0.300),
    "ip2-1e-6": ("volume, IPAnema 2, tol 1e-6", 0.5),
    "cross8-1e-6": ("volume, perturbed crossed 8-cable, tol 1e-6", 0.5),
    "ip2-1e-4": ("volume, IPAnema 2, tol 1e-4", None),
    "tilt5": ("volume, IPAnema 2, tilt:5, tol 1e-4", 5.0),
    "tilt10": ("volume, IPAnema 2, tilt:10, tol 1e-4", 5.0),
    "m12-volume": ("volume, perturbed m = 12, tol 1e-4", 10.0),
    "xl-0.2": ("cross-section, CASPR XL_Laser darwin_model (m = 12, posts), z = 0.2", None),
    "xl-1.19": ("cross-section, CASPR XL_Laser darwin_model, z = 1.19", None),
    "xl-volume-1e-2": ("volume, CASPR XL_Laser darwin_model, tol 1e-2", None),
    "xl-volume-1e-3": ("volume, CASPR XL_Laser darwin_model, tol 1e-3", 30.0),
    "overnight-23": ("23 set cross-sections, a sampled overnight design (7 orientations)", None),
    "overnight-gradient": ("volume gradient, the same design (the polish's, tol 1e-2)", None),
}

#: name: unit of the row's value (an area, or a volume: the gradient row gives its volume)
AREA_ROWS = ("m8", "m8-pruned", "grid200", "m10", "m12", "overnight-23")
VALUE_UNITS = {name: "m²" if name in AREA_ROWS else "m³" for name in ROWS}
JSON_DEFAULT = HERE / "results" / "targets.json"


def overnight_design():
    """The sixth design drawn (numpy seed 1) from the overnight study's space (8 cables on
    IPAnema 2's side faces, the +-10 deg set): a design the optimiser samples, ~1 m³."""
    import numpy as np

    from cdpr_design.design import StudyConfig

    config = StudyConfig.from_toml(ROOT / "studies" / "overnight_anchor_layout.toml")
    space = config.design_for_trial(0)
    rng = np.random.default_rng(1)
    for _ in range(6):
        params = {p.name: float(rng.uniform(p.low, p.high)) for p in space.parameters}
    return space.robot(params), space.rotations(params)


def _measure(row: str) -> dict:
    """Run one row in this process: {"seconds": ..., "value": ...}."""
    import numpy as np

    from cdpr_design import evaluate_workspace, library, rpy, trace_slice
    from cdpr_design.testing.reference import grid_area
    from cdpr_design.testing.robots import generic_robot, perturbed_robot

    R, z = rpy(4.0, -3.0, 8.0), 3.0

    def slice_row(m, prune, repeats):
        robot = generic_robot(m)
        trace_slice(robot, z + 0.01, R, prune=prune)  # warm-up: fits and compiled kernels
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            s = trace_slice(robot, z, R, prune=prune)
            times.append(time.perf_counter() - t)
        return statistics.median(times), s.area

    def volume_row(robot, orientations, tol):
        trace_slice(robot, float(np.mean(robot.base[:, 2])), prune=True)  # warm-up
        t = time.perf_counter()
        w = evaluate_workspace(robot, orientations, tol=tol, margin_samples=0)
        return time.perf_counter() - t, w.volume

    if row in ("m8", "m8-pruned"):
        sec, val = slice_row(8, row == "m8-pruned", 9)
    elif row == "grid200":
        robot = generic_robot(8)
        bounds = trace_slice(robot, z, R, prune=False).bounds
        grid_area(robot, z, R, bounds, 20)
        t = time.perf_counter()
        val = grid_area(robot, z, R, bounds, 200)
        sec = time.perf_counter() - t
    elif row == "m10":
        sec, val = slice_row(10, True, 5)
    elif row == "m12":
        sec, val = slice_row(12, True, 3)
    elif row == "ip2-1e-6":
        sec, val = volume_row(library.load("IPAnema 2"), None, 1e-6)
    elif row == "ip2-1e-4":
        sec, val = volume_row(library.load("IPAnema 2"), None, 1e-4)
    elif row == "cross8-1e-6":
        sec, val = volume_row(perturbed_robot(), None, 1e-6)
    elif row in ("tilt5", "tilt10"):
        sec, val = volume_row(library.load("IPAnema 2"), "tilt:" + row[4:], 1e-4)
    elif row == "overnight-23":
        robot, Rs = overnight_design()
        lo, hi = robot.base[:, 2].min(), robot.base[:, 2].max()
        trace_slice(robot, float((lo + hi) / 2), Rs, prune=True)  # warm-up (the evaluator prunes)
        t = time.perf_counter()
        val = sum(
            trace_slice(robot, float(z), Rs, prune=True).area
            for z in np.linspace(lo, hi, 25)[1:-1]
        )
        sec = time.perf_counter() - t
    elif row == "overnight-gradient":
        from cdpr_design.gradient import volume_gradient

        robot, Rs = overnight_design()
        ws = evaluate_workspace(robot, Rs, tol=1e-3, margin_samples=0)  # as refine_params has it
        volume_gradient(robot, Rs, workspace=ws, tol=0.5)  # warm-up: the compiled minors
        t = time.perf_counter()
        val = volume_gradient(robot, Rs, workspace=ws, tol=1e-2).volume
        sec = time.perf_counter() - t
    elif row.startswith("xl-"):
        from cdpr_design.io import read_caspr_xml

        xl = read_caspr_xml(
            ROOT
            / "tests"
            / "data"
            / "peers"
            / "caspr"
            / "indev_models"
            / "CUHK"
            / "PoCaBot_family"
            / "XL_Laser"
            / "XL_Laser_cables.xml",
            cable_set="darwin_model",
        )
        if row.startswith("xl-volume"):
            sec, val = volume_row(xl, None, float(row[len("xl-volume-") :]))
        else:
            trace_slice(xl, 1.0, prune=True)  # warm-up
            t = time.perf_counter()
            val = trace_slice(xl, float(row[3:]), prune=True).area
            sec = time.perf_counter() - t
    elif row == "m12-volume":
        sec, val = volume_row(generic_robot(12), rpy(4.0, -3.0, 8.0), 1e-4)
    else:
        raise SystemExit(f"unknown row {row!r}; rows: {', '.join(ROWS)}")
    import cdpr_design

    return {"seconds": sec, "value": float(val), "code": cdpr_design.__file__}


def _run(tree: Path, row: str, timeout: float) -> dict | None:
    env = dict(os.environ, PYTHONPATH=str(tree), OPENBLAS_NUM_THREADS="1")
    try:
        out = subprocess.run(
            [sys.executable, str(Path(__file__)), "--child", row],
            env=env,
            cwd=tree,
            capture_output=True,
            text=True,
            timeout=timeout,
            check=True,
        )
    except subprocess.TimeoutExpired:
        return None
    got = json.loads(out.stdout.strip().splitlines()[-1])
    if not Path(got["code"]).resolve().is_relative_to(tree):
        raise SystemExit(f"{row}: ran {got['code']}, not the code in {tree}")
    return got


def _git(*args: str) -> str | None:
    try:
        return subprocess.run(
            ["git", "-C", str(ROOT), *args], capture_output=True, text=True, check=True
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def provenance() -> dict:
    """Where and on what the rows were measured: machine, versions, the tree (its commit's date
    and subject), date."""
    from importlib.metadata import PackageNotFoundError, version

    def _version(package):
        try:
            return version(package)
        except PackageNotFoundError:
            return None

    status = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "tree": _git("log", "-1", "--format=%cI %s"),  # the measured tree: its date, subject
        "modified": None if status is None else bool(status),
        "machine": {
            "cpu": _cpu_model(),
            "cores": os.cpu_count(),
            "system": platform.system(),
            "load_average": [round(x, 2) for x in os.getloadavg()]
            if hasattr(os, "getloadavg")
            else None,
        },
        "python": platform.python_version(),
        "numpy": _version("numpy"),
        "numba": _version("numba"),
        "openblas_num_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", type=Path, help="a checkout to compare against")
    ap.add_argument("--rows", default=",".join(ROWS))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument(
        "--timeout",
        type=float,
        default=300.0,
        help="seconds per run (longer: reported as > timeout)",
    )
    ap.add_argument(
        "--json",
        type=Path,
        default=JSON_DEFAULT,
        metavar="PATH",
        help="write the rows and their provenance here "
        f"(default {JSON_DEFAULT.relative_to(ROOT)})",
    )
    ap.add_argument("--no-json", action="store_true", help="print the table only")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(_measure(args.child)))
        return
    rows = args.rows.split(",")
    unknown = [r for r in rows if r not in ROWS]
    if unknown:
        raise SystemExit(f"unknown row(s) {', '.join(unknown)}; rows: {', '.join(ROWS)}")
    record = {
        "provenance": provenance(),
        "settings": {
            "repeats": args.repeats,
            "timeout": args.timeout,
            "baseline": None if args.baseline is None else str(args.baseline),
        },
        "rows": [],
    }
    trees = [("this checkout", ROOT)] + (
        [("baseline", args.baseline.resolve())] if args.baseline else []
    )
    print(f"machine: {os.cpu_count()} cores; {args.repeats} alternating runs per row; medians")
    header = (
        "| what | target | "
        + " | ".join(f"{n} [s]" for n, _ in trees)
        + " | value (this checkout) |"
    )
    lines = [header, "|" + "---|" * (header.count("|") - 1)]
    for row in rows:
        got = {n: [] for n, _ in trees}
        for _ in range(args.repeats):
            for name, tree in trees:
                got[name].append(_run(tree, row, args.timeout))
        cells, seconds = [], {}
        for name, _ in trees:
            ok = [g for g in got[name] if g is not None]
            seconds[name] = {
                "median": statistics.median(g["seconds"] for g in ok) if ok else None,
                "runs": [None if g is None else g["seconds"] for g in got[name]],
            }
            cells.append(f"> {args.timeout:.0f}" if not ok else f"{seconds[name]['median']:.4g}")
        ok = [g for g in got[trees[0][0]] if g is not None]
        value = f"{ok[-1]['value']:.10g}" if ok else "-"
        what, target = ROWS[row]
        lines.append(
            f"| {what} | {'-' if target is None else f'<= {target:g}'} | "
            + " | ".join(cells)
            + f" | {value} |"
        )
        print(lines[-1], flush=True)
        record["rows"].append(
            {
                "row": row,
                "what": what,
                "target_seconds": target,
                "seconds": seconds["this checkout"]["median"],
                "runs": seconds["this checkout"]["runs"],
                "baseline": seconds.get("baseline"),
                "value": ok[-1]["value"] if ok else None,
                "value_unit": VALUE_UNITS[row],
            }
        )
    print()
    print("\n".join(lines))
    if not args.no_json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        tmp = args.json.with_name(args.json.name + ".tmp")
        tmp.write_text(json.dumps(record, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        tmp.replace(args.json)
        print(f"rows written to {args.json}")


if __name__ == "__main__":
    main()
