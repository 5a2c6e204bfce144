"""The workspace mesh (``volume --mesh``) on library robots: closed, and its volume against
the evaluator's, without and with the robot (cross-sections added where needed).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_mesh.py [--cases 0 1 ...]

The last two cases have holes: IPAnema 2 at an orientation where a cross-section has two
components and a hole, and the 8-cable box robot of :func:`cdpr_design.testing.robots.hole_robot`.
"""

from __future__ import annotations

import argparse
import time

import trimesh

from cdpr_design import evaluate_workspace, load_robot, rpy
from cdpr_design.testing.robots import HOLE_CASE, hole_robot
from cdpr_design.workspace.mesh import surface_mesh

CASES = [  # robot, orientation (None, rpy tuple [deg] or a named set), tol, z_range
    ("IPAnema 2", None, 1e-4),
    ("Example spatial cross_8_cables", None, 1e-4),
    ("Example spatial basic_7_cables", None, 1e-4),
    ("Example spatial cross_8_cables", (10, 10, 0), 1e-4),
    ("Example spatial cross_8_cables", "tilt:5", 1e-4),
    ("CoGiRo", None, 1e-3),
    ("EndlessZ-PaperIAK2013", None, 1e-3),
    ("SEGESTA", None, 1e-3),
    ("IPAnema 2", (20.370550012418754, 34.89912234561929, -1.7014862139951248), 1e-3),
    ("hole_robot", HOLE_CASE[0], 1e-3, (2.6, 3.1)),
]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, nargs="*", help="indices into CASES (default: all)")
    args = ap.parse_args()
    print(
        "| robot | orientations | tol | components / hole loops | V evaluator m³ | ± rel | "
        "mesh/V - 1 (stacked) | mesh/V - 1 (refined) | added | capped | triangles | closed "
        "| mesh s |"
    )
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for name, orient, tol, *z_range in [CASES[k] for k in args.cases] if args.cases else CASES:
        robot = hole_robot() if name == "hole_robot" else load_robot(name)
        o = rpy(*orient) if isinstance(orient, tuple) else orient
        ws = evaluate_workspace(
            robot, o, tol=tol, z_range=z_range[0] if z_range else None, margin_samples=0
        )
        plain = surface_mesh(ws)
        t0 = time.perf_counter()
        mesh = surface_mesh(ws, robot)
        seconds = time.perf_counter() - t0
        tm = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=False)
        closed = tm.is_watertight and tm.is_winding_consistent and tm.volume > 0
        label = (
            "identity"
            if orient is None
            else (
                orient
                if isinstance(orient, str)
                else "rpy (" + ", ".join(f"{a:.3g}" for a in orient) + ")°"
            )
        )
        if z_range:
            label += f", z {z_range[0][0]:g}..{z_range[0][1]:g} m"
        holes = sum(h for r in ws.slices for _, h, _ in r.loops)
        print(
            f"| {robot.name} | {label} | {tol:g} | {ws.components} / {holes} | {ws.volume:.6f} | "
            f"{ws.volume_error / ws.volume:.1e} | {plain.volume / ws.volume - 1:+.1e} | "
            f"{tm.volume / ws.volume - 1:+.1e} | {mesh.refined} | {len(mesh.capped)} | "
            f"{len(mesh.faces)} | {'yes' if closed else 'NO'} | {seconds:.1f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
