"""The workspace mesh (``volume --mesh``) on library robots: closed, and its volume against
the evaluator's, without and with the robot (cross-sections added where needed).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_mesh.py [--quick]
"""

from __future__ import annotations

import argparse
import time

import trimesh

from cdpr_design import Robot, evaluate_workspace, rpy
from cdpr_design.workspace.mesh import surface_mesh

CASES = [
    ("IPAnema 2", None, 1e-4),
    ("Example spatial cross_8_cables", None, 1e-4),
    ("Example spatial basic_7_cables", None, 1e-4),
    ("Example spatial cross_8_cables", (10, 10, 0), 1e-4),
    ("Example spatial cross_8_cables", "tilt:5", 1e-4),
    ("CoGiRo", None, 1e-3),
    ("EndlessZ-PaperIAK2013", None, 1e-3),
    ("SEGESTA", None, 1e-3),
]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the first three cases only")
    args = ap.parse_args()
    print("| robot | orientations | tol | V evaluator m³ | ± rel | mesh/V - 1 (stacked) | mesh/V - 1 (refined) "
          "| added | capped | triangles | closed | mesh s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for name, orient, tol in CASES[:3] if args.quick else CASES:
        robot = Robot.load(name)
        o = rpy(*orient) if isinstance(orient, tuple) else orient
        ws = evaluate_workspace(robot, o, tol=tol, margin_samples=0)
        plain = surface_mesh(ws)
        t0 = time.perf_counter()
        mesh = surface_mesh(ws, robot)
        seconds = time.perf_counter() - t0
        tm = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=False)
        closed = tm.is_watertight and tm.is_winding_consistent and tm.volume > 0
        label = "identity" if orient is None else (orient if isinstance(orient, str) else f"rpy {orient}°")
        print(f"| {name} | {label} | {tol:g} | {ws.volume:.6f} | {ws.volume_error / ws.volume:.1e} "
              f"| {plain.volume / ws.volume - 1:+.1e} | {tm.volume / ws.volume - 1:+.1e} | {mesh.refined} "
              f"| {len(mesh.capped)} | {len(mesh.faces)} | {'yes' if closed else 'NO'} | {seconds:.1f} |", flush=True)


if __name__ == "__main__":
    main()
