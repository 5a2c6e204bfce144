"""Every real peer robot file from the command line: load, check, slice and volume.

The files are the regression set under ``tests/data/peers/`` (CASPR cables files with
every cable set of >= 7 cables on a single platform, and every WireX ``.wcrfx`` file).
For each (file, cable set): the import in-process (its seconds, cables, notes), then
``cdpr-design check`` at the frame's centre, ``slice`` at the frame's mid-height and
``volume --tol 1e-3``, each as its own process with ``--time-limit`` (seconds are wall
time, the interpreter's start included, as a user sees them; the processes' CPU seconds
are recorded beside them, which a loaded machine inflates less).  Writes JSON (one row per
case, and the machine, versions and measured tree) and prints a markdown table::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/peer_files.py \\
        [--out FILE.json] [--time-limit 30] [--only NAME]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PEERS = ROOT / "tests" / "data" / "peers"
DEFAULT_OUT = ROOT / "benchmarks" / "results" / "peer_files.json"


def cases() -> list[tuple[Path, str | None]]:
    """(file, cable set or None) of every CASPR set a
    6-DOF platform can read, and every WireX file."""
    from cdpr_design.io import robot_file_contents

    out = []
    for path in sorted((PEERS / "caspr").rglob("*_cables.xml")):
        out += [(path, s.id) for s in robot_file_contents(path).cable_sets if not s.problem]
    out += [(path, None) for path in sorted((PEERS / "wirex").rglob("*.wcrfx"))]
    return out


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def cli(*argv, limit: float) -> tuple[int, dict | None, str, float, float]:
    """(exit code, the JSON printed, stderr, wall seconds, CPU seconds) of one
    ``cdpr-design`` run."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", PYTHONPATH=str(ROOT))
    t0, cpu0 = time.perf_counter(), _children_cpu()
    try:  # the command's own --time-limit stops it; this timeout only catches a hang past it
        p = subprocess.run(
            [
                sys.executable,
                "-m",
                "cdpr_design.cli",
                *map(str, argv),
                "--json",
                "--time-limit",
                str(limit),
            ],
            capture_output=True,
            text=True,
            env=env,
            timeout=limit + 60,
        )
        code, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as exc:
        code, out, err = -9, "", f"hung past the time limit ({exc})"
    seconds, cpu = time.perf_counter() - t0, _children_cpu() - cpu0
    try:
        data = json.loads(out) if out.strip() else None
    except json.JSONDecodeError:
        data = None
    return code, data, err.strip(), seconds, cpu


def measure(path: Path, cable_set: str | None, limit: float) -> dict:
    """One row: the import, then check, slice and volume from the command line."""
    from cdpr_design.errors import CdprError
    from cdpr_design.io import open_robot

    row = {"file": str(path.relative_to(PEERS)), "set": cable_set}
    t0 = time.perf_counter()
    try:
        loaded = open_robot(path, cable_set=cable_set)
    except CdprError as exc:
        row.update(load_s=time.perf_counter() - t0, m=None, load_error=str(exc), reason=str(exc))
        return row
    robot = loaded.robot
    row.update(
        load_s=time.perf_counter() - t0,
        m=robot.m,
        name=robot.name,
        suspended=robot.suspended,
        notes=list(loaded.notes),
    )
    spec = [path] + (["--cable-set", cable_set] if cable_set else [])
    centre = robot.frame_box.mean(axis=0)
    for name, argv in (
        ("check", ["check", *spec, "--pose", *centre]),
        ("slice", ["slice", *spec, "--z", centre[2]]),
        ("volume", ["volume", *spec, "--tol", "1e-3"]),
    ):
        code, data, err, seconds, cpu = cli(*argv, limit=limit)
        row[f"{name}_s"], row[f"{name}_cpu_s"], row[f"{name}_exit"] = seconds, cpu, code
        row[f"{name}_reason"] = (data or {}).get("reason")
        if code not in (0, 3):
            row[f"{name}_error"] = err.splitlines()[-1] if err else ""
        if name == "check" and data:
            row.update(wrench_closure=data.get("wrench_closure"), margin=data.get("margin"))
        if name == "slice" and data:
            row["area"] = data.get("area")
        if name == "volume" and data:
            row.update(
                volume=data.get("volume"),
                volume_error=data.get("volume_error"),
                volume_estimate=data.get("volume_estimate"),
                complete=data.get("complete"),
            )
    row["reason"] = row.get("volume_reason") or row.get("slice_reason") or row.get("check_reason")
    return row


def provenance() -> dict:
    tree = subprocess.run(
        ["git", "-C", str(ROOT), "log", "-1", "--format=%cI %s"], capture_output=True, text=True
    ).stdout.strip()  # the measured tree: its commit's date and subject
    import numpy

    return {
        "machine": platform.node(),
        "cpu": platform.processor() or platform.machine(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "tree": tree,
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
        "load_average": os.getloadavg(),
    }


def table(rows: list[dict]) -> str:
    def s(v):
        return "" if v is None else f"{v:.1f}"

    def status(r, k):
        code = r.get(f"{k}_exit")
        return s(r.get(f"{k}_s")) + ("" if code in (0, None) else f" (exit {code})")

    lines = [
        "| file | set | m | load s | check s | slice s | volume s | volume CPU s | volume m³ "
        "| reason |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        vol = r.get("volume")
        vol = (
            f"{vol:.6g}"
            if vol is not None
            else ("incomplete" if r.get("complete") is False else "")
        )
        lines.append(
            f"| {r['file']} | {r['set'] or ''} | {r['m'] or ''} | {r['load_s']:.3f} | "
            f"{status(r, 'check')} | {status(r, 'slice')} | {status(r, 'volume')} | "
            f"{s(r.get('volume_cpu_s'))} | {vol} | "
            f"{r.get('reason') or ''} |"
        )
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--out",
        type=Path,
        default=DEFAULT_OUT,
        help=f"JSON file (default {DEFAULT_OUT.relative_to(ROOT)})",
    )
    ap.add_argument(
        "--time-limit", type=float, default=30.0, help="seconds per command (default 30)"
    )
    ap.add_argument("--only", help="only the files whose path contains this text")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    rows = []
    for path, cable_set in cases():
        if args.only and args.only not in str(path):
            continue
        rows.append(measure(path, cable_set, args.time_limit))
        r = rows[-1]
        print(
            f"{r['file']} {r['set'] or ''}: "
            + ", ".join(
                f"{k} {r[k + '_s']:.1f} s" for k in ("check", "slice", "volume") if k + "_s" in r
            ),
            file=sys.stderr,
            flush=True,
        )
    from cdpr_design._files import write_text_atomic

    write_text_atomic(
        args.out,
        json.dumps(
            {"provenance": provenance(), "time_limit": args.time_limit, "rows": rows}, indent=1
        )
        + "\n",
    )
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
