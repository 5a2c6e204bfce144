"""The WFW's speed targets, side by side with the WCW in one run.

Rows (each timed ``--repeats`` times after a warm-up call, medians; wall seconds, and CPU
seconds of this process for the WireX row):

* ``section-ip2``: IPAnema 2 at z = 3 m with ``examples/wrench_set.toml``: the exact WFW
  cross-section (given the WCW cross-section, as ``slice --wrench-set`` runs it) beside the
  exact WCW cross-section of the same pose; target: WFW <= 3x WCW.  Its area against the
  row-wise path (``method="rows"``) at tol 1e-10, computed once, untimed.
* ``section-cross8``: the same for the perturbed crossed 8-cable robot tilted by
  rpy (4, -3, 8) deg at the middle of its z bound, with a box of forces ±5 % and moments
  ±0.5 % (times the platform scale) of its largest tension.
* ``volume-ip2``: IPAnema 2's WFW volume with ``examples/wrench_set.toml`` at tol 1e-6
  (target 2 s) and 1e-4, beside its WCW volume at the same tolerance.
* ``tilt10``: the same at tol 1e-4 over the ``tilt:10`` set (7 orientations; target 10 s).
* ``wirex``: WireX's IPAnema 1 design, tensions [1, 10] N, no wrench, no weight, at tol
  1e-4: CPU seconds (target 5) and the volume (WireX's Dykstra hull converges to
  9.773–9.781 m³).
* ``limits``: the baseline trial of ``studies/interference_free_wfw.toml`` (IPAnema 2
  fitted to the study's space, the limited WFW objective) at tol 1e-3 (target 3 s); its
  CPU seconds too (``process_seconds``: what a loaded machine stretches less).
* ``limits-exact``: IPAnema 2's WFW cross-sections (``examples/wrench_set.toml``) cut by
  length limits on the exact arcs, against the polygon path on chords within 1e-10 of
  the arcs (the reference) and within 1e-7 (as the limited WFW was cut before the arcs):
  the largest differences from the reference and ``limits_area_error`` (untimed).

Writes the rows with a provenance record to ``--json`` (default
``benchmarks/results/wfw.json``).  ``--baseline PATH`` names the JSON of a run of this
script on another tree (e.g. a worktree of the main branch, run just before on the same
machine): its provenance and rows are kept under ``"baseline"``, and each row gains
``baseline_seconds`` and ``speedup`` (its primary figure: the WFW's seconds, per tolerance
for the volumes; CPU seconds for WireX).  Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/wfw.py \\
        [--rows section-ip2,wirex] [--repeats 3]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import time
from dataclasses import replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
JSON_DEFAULT = HERE / "results" / "wfw.json"
ROWS = (
    "section-ip2",
    "section-cross8",
    "volume-ip2",
    "tilt10",
    "wirex",
    "limits",
    "limits-exact",
)
#: WireX's converged bracket for its IPAnema 1 design [m³].
WIREX_BRACKET = (9.773, 9.781)


def _timed(fn, repeats: int, cpu: bool = False) -> tuple[float, list, object]:
    clock = time.process_time if cpu else time.perf_counter
    runs, out = [], None
    for _ in range(repeats):
        t = clock()
        out = fn()
        runs.append(clock() - t)
    return statistics.median(runs), runs, out


def _section_row(name, robot, z, R, ws, repeats) -> dict:
    from cdpr_design import trace_slice
    from cdpr_design.wfw.section import trace_wfw_slice

    wcw = trace_slice(robot, z + 1e-3, R)  # warm-up: the compiled kernels
    trace_wfw_slice(robot, z + 1e-3, R, ws, wcw=wcw)
    wcw_s, wcw_runs, wcw = _timed(lambda: trace_slice(robot, z, R), repeats)
    wfw_s, wfw_runs, wfw = _timed(lambda: trace_wfw_slice(robot, z, R, ws, wcw=wcw), repeats)
    rows = trace_wfw_slice(robot, z, R, ws, wcw=wcw, method="rows", tol=1e-10)
    return {
        "row": name,
        "what": f"WFW cross-section, {robot.name}, z = {z:g} m",
        "target": "<= 3x the WCW's",
        "wfw_seconds": wfw_s,
        "wfw_runs": wfw_runs,
        "wcw_seconds": wcw_s,
        "wcw_runs": wcw_runs,
        "ratio": wfw_s / wcw_s,
        "met": wfw_s <= 3 * wcw_s,
        "wfw_area": wfw.area,
        "wcw_area": wcw.area,
        "arcs": len(wfw.arcs),
        "unclosed": wfw.unclosed,
        "rows_area": rows.area,
        "rows_area_error": rows.area_error,
        "rel_difference_from_rows": abs(wfw.area - rows.area) / rows.area
        if rows.area > 0
        else None,
    }


def _volume_row(
    name, robot, orientations, ws, tols, target, repeats, label=None, **options
) -> dict:
    from cdpr_design import evaluate_workspace
    from cdpr_design.wfw import wfw_volume

    wfw_volume(robot, orientations, ws, tol=1e-2, **options)  # warm-up
    out = {
        "row": name,
        "what": f"WFW volume, {robot.name}" + (f", {label}" if label else ""),
        "target": f"<= {target:g} s at tol {tols[0]:g}",
        "tols": {},
    }
    for tol in tols:
        wfw_s, wfw_runs, w = _timed(
            lambda: wfw_volume(robot, orientations, ws, tol=tol, **options), repeats
        )
        wcw_s, wcw_runs, v = _timed(
            lambda: evaluate_workspace(robot, orientations, tol=tol, margin_samples=0), repeats
        )
        out["tols"][f"{tol:g}"] = {
            "wfw_seconds": wfw_s,
            "wfw_runs": wfw_runs,
            "wfw_volume": w.volume,
            "wfw_volume_error": w.volume_error,
            "cross_sections": w.evaluations,
            "unclosed": w.unclosed,
            "wcw_seconds": wcw_s,
            "wcw_runs": wcw_runs,
            "wcw_volume": v.volume,
        }
    first = out["tols"][f"{tols[0]:g}"]
    out.update(wfw_seconds=first["wfw_seconds"], met=first["wfw_seconds"] <= target)
    return out


def _wirex_row(repeats) -> dict:
    from cdpr_design.testing.robots import wirex_ipanema1
    from cdpr_design.wfw import WrenchSet, wfw_volume

    robot = wirex_ipanema1()
    wfw_volume(robot, None, WrenchSet(), tol=1e-2, mass=0.0)  # warm-up
    cpu, runs, w = _timed(
        lambda: wfw_volume(robot, None, WrenchSet(), tol=1e-4, mass=0.0), repeats, cpu=True
    )
    inside = WIREX_BRACKET[0] <= w.volume <= WIREX_BRACKET[1]
    return {
        "row": "wirex",
        "what": "WFW volume, WireX IPAnema 1 design, [1, 10] N, tol 1e-4",
        "target": "<= 5 CPU s, inside 9.773-9.781 m³",
        "cpu_seconds": cpu,
        "cpu_runs": runs,
        "volume": w.volume,
        "volume_error": w.volume_error,
        "cross_sections": w.evaluations,
        "unclosed": w.unclosed,
        "inside_bracket": inside,
        "met": cpu <= 5.0 and inside,
    }


def _limits_row(repeats) -> dict:
    from cdpr_design import library
    from cdpr_design.design import fit_to_boxes
    from cdpr_design.design.objective import evaluate_design
    from cdpr_design.testing.studies import load_study

    config = replace(load_study("interference_free_wfw"), tol=1e-3, log_slices="none")
    robot = library.load("IPAnema 2")
    design = config.designs[robot.m]
    params, _ = design.project(fit_to_boxes(robot, design.frame, design.platform))
    evaluate_design(replace(config, tol=1e-2), design, params)  # warm-up
    runs, cpu_runs = [], []
    for _ in range(repeats):  # wall and CPU seconds of each run (the CPU's: under load too)
        t, c = time.perf_counter(), time.process_time()
        outcome = evaluate_design(config, design, params, name="IPAnema 2")
        runs.append(time.perf_counter() - t)
        cpu_runs.append(time.process_time() - c)
    sec = statistics.median(runs)
    row = outcome.row
    return {
        "row": "limits",
        "what": "limits study baseline trial (limited WFW), tol 1e-3",
        "target": "<= 3 s",
        "seconds": sec,
        "runs": runs,
        "process_seconds": statistics.median(cpu_runs),
        "process_runs": cpu_runs,
        "objective": outcome.values[0],
        "wfw_volume": row.get("wfw_volume"),
        "limited_wfw_volume": row.get("limited_wfw_volume"),
        "reason": row.get("reason"),
        "met": sec <= 3.0,
    }


def _limits_exact_row() -> dict:
    import numpy as np

    from cdpr_design import library
    from cdpr_design.limits import limit_section
    from cdpr_design.wfw import WrenchSet, trace_wfw_slice
    from cdpr_design.wfw.trace import dense_geometry
    from cdpr_design.workspace.records import geometry_record

    keys = ("interference_free_area", "collision_free_area", "length_limited_area")
    robot = library.load("IPAnema 2")
    example = WrenchSet.from_toml(ROOT / "examples" / "wrench_set.toml")
    cases = []
    for z, lengths in ((1.5, [2.0, 6.0]), (3.0, [1.5, 6.5]), (2.0, [0.3, 9.0])):
        sl = trace_wfw_slice(robot, z, None, example)

        def areas(ls):
            return np.array([getattr(ls, k) for k in keys], dtype=float)

        def polygon(tol):
            g = dense_geometry(sl, tol * sl.context.size)
            ls = limit_section(robot, geometry_record(z, g), np.eye(3), lengths=lengths)
            return sl.area - (g.area - areas(ls))

        arcs = limit_section(robot, sl, np.eye(3), lengths=lengths)
        ref, old = polygon(1e-10), polygon(1e-7)
        cases.append(
            {
                "z": z,
                "lengths": lengths,
                "wfw_area": sl.area,
                "length_limited_area": arcs.length_limited_area,
                "arcs_minus_reference": float(np.max(np.abs(areas(arcs) - ref))),
                "polygon_1e-7_minus_reference": float(np.max(np.abs(old - ref))),
                "limits_area_error": arcs.area_error,
            }
        )
    worst = max(c["arcs_minus_reference"] for c in cases)
    return {
        "row": "limits-exact",
        "what": "limited WFW areas on the arcs vs a 1e-10 polygon",
        "target": "limits_area_error ~0",
        "cases": cases,
        "seconds": 0.0,
        "worst_arcs_minus_reference": worst,
        "worst_polygon_1e-7_minus_reference": max(
            c["polygon_1e-7_minus_reference"] for c in cases
        ),
        "objective": worst,
        "reason": "",
        "met": max(c["limits_area_error"] for c in cases) < 1e-12 * robot.length_scale**2,
    }


def measure(row: str, repeats: int) -> dict:
    from cdpr_design import library, rpy
    from cdpr_design.testing.robots import perturbed_robot
    from cdpr_design.wfw import WrenchSet

    example = WrenchSet.from_toml(ROOT / "examples" / "wrench_set.toml")
    if row == "section-ip2":
        return _section_row(row, library.load("IPAnema 2"), 3.0, None, example, repeats)
    if row == "section-cross8":
        robot = perturbed_robot()
        R = rpy(4.0, -3.0, 8.0)
        a = robot.base - robot.platform @ R.T
        z = float(0.5 * (a[:, 2].min() + a[:, 2].max()))
        t = float(robot.tension_limits[:, 1].max()) if robot.tension_limits is not None else 1000.0
        f, m = 0.05 * t, 0.005 * t * robot.platform_scale
        ws = WrenchSet(force=[[-f, f]] * 3, moment=[[-m, m]] * 3)
        return _section_row(row, robot, z, R, ws, repeats)
    if row == "volume-ip2":
        return _volume_row(
            row, library.load("IPAnema 2"), None, example, (1e-6, 1e-4), 2.0, repeats
        )
    if row == "tilt10":
        from cdpr_design.orientations import orientation_set

        return _volume_row(
            row,
            library.load("IPAnema 2"),
            orientation_set("tilt:10"),
            example,
            (1e-4,),
            10.0,
            repeats,
            label="tilt:10 (7 orientations)",
        )
    if row == "wirex":
        return _wirex_row(repeats)
    if row == "limits":
        return _limits_row(repeats)
    if row == "limits-exact":
        return _limits_exact_row()
    raise SystemExit(f"unknown row {row!r}; rows: {', '.join(ROWS)}")


def _git(*args: str) -> str | None:
    try:
        return subprocess.run(
            ["git", "-C", str(ROOT), *args], capture_output=True, text=True, check=True
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def provenance() -> dict:
    """Machine, versions, the measured tree (its commit's date and subject) and date of the run."""
    from importlib.metadata import version

    status = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "tree": _git("log", "-1", "--format=%cI %s"),  # the measured tree: its date, subject
        "modified": None if status is None else bool(status),
        "machine": {
            "cores": os.cpu_count(),
            "system": platform.system(),
            "processor": platform.processor(),
            "load_average": [round(x, 2) for x in os.getloadavg()],
        },
        "python": platform.python_version(),
        "numpy": version("numpy"),
        "numba": version("numba"),
        "openblas_num_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
    }


def line(r: dict) -> str:
    """One markdown row of a measured row."""
    if "cases" in r:
        fig = (
            f"arcs within {r['worst_arcs_minus_reference']:.1e} m² of the 1e-10 polygon, "
            f"the 1e-7 polygon within {r['worst_polygon_1e-7_minus_reference']:.1e} m²; "
            f"limits_area_error <= {max(c['limits_area_error'] for c in r['cases']):.1e} m²"
        )
    elif "ratio" in r:
        fig = (
            f"WFW {r['wfw_seconds'] * 1e3:.3g} ms, WCW {r['wcw_seconds'] * 1e3:.3g} ms "
            f"({r['ratio']:.2f}x); area {r['wfw_area']:.10g} m², "
            f"{r['rel_difference_from_rows']:.1e} rel. from rows"
        )
    elif "tols" in r:
        fig = "; ".join(
            f"tol {k}: WFW {v['wfw_seconds']:.3g} s ({v['wfw_volume']:.10g} m³, "
            f"{v['cross_sections']} cross-sections), WCW {v['wcw_seconds']:.3g} s"
            for k, v in r["tols"].items()
        )
    elif "cpu_seconds" in r:
        fig = (
            f"{r['cpu_seconds']:.3g} CPU s, {r['volume']:.8g} m³ "
            f"({'inside' if r['inside_bracket'] else 'outside'} the bracket)"
        )
    else:
        fig = f"{r['seconds']:.3g} s, objective {r['objective']:.8g} m³" + (
            f" ({r['reason']})" if r["reason"] else ""
        )
    return f"| {r['what']} | {r['target']} | {fig} | {'yes' if r['met'] else 'no'} |"


def primary(r: dict) -> float:
    """The row's primary figure [s]."""
    for key in ("wfw_seconds", "cpu_seconds", "seconds"):
        if key in r:
            return r[key]
    raise KeyError(r["row"])


def compare(rows: list, baseline: dict) -> None:
    """Add ``baseline_seconds`` and ``speedup`` to the rows measured in ``baseline`` too."""
    old = {r["row"]: r for r in baseline["rows"]}
    for r in rows:
        b = old.get(r["row"])
        if b is None or not primary(r):  # not in the baseline, or an untimed row
            continue
        r["baseline_seconds"] = primary(b)
        r["speedup"] = primary(b) / primary(r)
        for tol, v in r.get("tols", {}).items():
            if tol in b.get("tols", {}):
                v["baseline_seconds"] = b["tols"][tol]["wfw_seconds"]
                v["speedup"] = v["baseline_seconds"] / v["wfw_seconds"]
                v["baseline_volume"] = b["tols"][tol]["wfw_volume"]
                v["baseline_cross_sections"] = b["tols"][tol]["cross_sections"]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", default=",".join(ROWS))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", type=Path, default=JSON_DEFAULT, metavar="PATH")
    ap.add_argument("--baseline", type=Path, default=None, metavar="PATH")
    args = ap.parse_args(argv)
    baseline = None
    if args.baseline is not None:
        try:
            baseline = json.loads(args.baseline.read_text(encoding="utf-8"))
            baseline["rows"] = list(baseline["rows"])
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise SystemExit(f"{args.baseline}: not a JSON of benchmarks/wfw.py ({exc})")
    rows = args.rows.split(",")
    unknown = [r for r in rows if r not in ROWS]
    if unknown:
        raise SystemExit(f"unknown row(s) {', '.join(unknown)}; rows: {', '.join(ROWS)}")
    record = {"provenance": provenance(), "settings": {"repeats": args.repeats}, "rows": []}
    print(f"{os.cpu_count()} cores; {args.repeats} runs per row after a warm-up; medians")
    print("| what | target | measured | met |\n|---|---|---|---|")
    for row in rows:
        record["rows"].append(measure(row, args.repeats))
        print(line(record["rows"][-1]), flush=True)
    if baseline is not None:
        compare(record["rows"], baseline)
        record["baseline"] = baseline
        for r in record["rows"]:
            if "speedup" in r:
                print(f"{r['row']}: {r['speedup']:.2f}x the baseline's speed")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.json.with_name(args.json.name + ".tmp")
    tmp.write_text(
        json.dumps(record, indent=1, ensure_ascii=False, default=float) + "\n", encoding="utf-8"
    )
    tmp.replace(args.json)
    print(f"rows written to {args.json}")


if __name__ == "__main__":
    main()
