"""``cdpr-design volume``: volume and shape of the WCW over an orientation set."""

from __future__ import annotations

import json
import sys

from ..errors import InputError
from . import _common

__all__ = ["add_arguments", "run", "result", "text"]

#: The limited volumes' keys and their names in the text.
LIMITED = {"interference_free": "interference-free", "collision_free": "collision-free",
           "length_limited": "length-limited", "limited": "all limits"}


def add_arguments(p) -> None:
    p.add_argument("robot", metavar="ROBOT", help=_common.ROBOT_HELP)
    p.add_argument("--rpy", nargs=3, type=float, metavar=("R", "P", "Y"), help="one orientation [deg]")
    p.add_argument("--orientations", metavar="FILE.toml", help="orientation set: tilt = A, [grid] or rpy = [...]")
    p.add_argument("--tol", type=float, default=1e-4, help="relative tolerance of the volume (default 1e-4)")
    p.add_argument("--task-box", nargs=6, type=float, metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"))
    p.add_argument("--z-range", nargs=2, type=float, metavar=("ZMIN", "ZMAX"), help="restrict to these heights [m]")
    p.add_argument("--workers", type=int, default=1, help="processes tracing cross-sections")
    p.add_argument("--margin-samples", type=int, default=64, help="positions sampled for the mean closure margin")
    p.add_argument("--orientation-volumes", action="store_true",
                   help="also each orientation's own volume (traces every orientation; the set's volume does not need them)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--slices-out", metavar="FILE.parquet", help="boundary points of every cross-section")
    p.add_argument("--plot", metavar="FILE.png", help="stacked cross-sections in 3-D beside the area profile")
    _common.add_limits_flags(p)
    p.add_argument("--wrench-set", metavar="FILE.toml", help="also the wrench-feasible volume for this required wrench set")
    p.add_argument("--mesh", metavar="FILE.stl", help="closed triangulated surface of the workspace (.stl, .ply or .obj) for CAD")


def progress_bar(quiet: bool):
    """A progress bar of the cross-sections on a terminal's stderr (None when ``quiet`` or not a terminal)."""
    if quiet or not sys.stderr.isatty():
        return None
    from tqdm import tqdm

    bar = tqdm(desc="cross-sections", unit="slice", file=sys.stderr, leave=False)

    class _Bar:
        def update(self, n):
            bar.update(n - bar.n)

        def close(self):
            bar.close()

    return _Bar()


def result(args) -> dict:
    """Evaluate the workspace the flags ask for (writing the files they name); its ``--json`` object."""
    from ..workspace import evaluate_workspace

    robot = _common.robot(args.robot)
    if args.rpy is not None and args.orientations is not None:
        raise InputError("volume: give --rpy or --orientations, not both")
    _common.finite(args.rpy, "--rpy")
    _common.finite(args.task_box, "--task-box")
    _common.finite(args.z_range, "--z-range")
    if not (0 < args.tol < 1):
        raise InputError(f"--tol: expected 0 < T < 1, got {args.tol}")
    _common.check_suffix("--slices-out", args.slices_out, {".parquet"})
    _common.check_suffix("--plot", args.plot, _common.FIGURES)
    _common.limits_args(args)
    if args.interference and args.orientations is not None:
        raise InputError("volume: --interference takes one orientation (--rpy), not --orientations")
    wset = _common.wrench_set(args.wrench_set)
    if args.mesh:
        from ..workspace.mesh import MESH_SUFFIXES

        _common.check_suffix("--mesh", args.mesh, set(MESH_SUFFIXES))
    if args.orientations is not None:
        from ..orientations import orientation_file

        orientations = orientation_file(args.orientations)
    else:
        orientations = _common.rotation(args.rpy)
    bar = progress_bar(args.json)
    try:
        ws = evaluate_workspace(robot, orientations, tol=args.tol, z_range=args.z_range, task_box=args.task_box,
                                workers=args.workers, orientation_volumes=args.orientation_volumes,
                                margin_samples=args.margin_samples, progress=bar.update if bar else None)
    finally:
        if bar:
            bar.close()
    mesh = None
    if args.mesh:  # before any file is written: an empty workspace has no surface
        from ..workspace.mesh import surface_mesh

        if ws.empty:
            raise InputError(f"--mesh {args.mesh}: the workspace is empty, there is no surface to write")
        mesh = surface_mesh(ws, robot)
    if args.slices_out:
        ws.to_parquet(args.slices_out)
    if args.plot:
        from ..report.figures import plot_workspace

        plot_workspace(ws, args.plot, title=f"{robot.name}: wrench-closure workspace")
    if mesh is not None:
        from ..workspace.mesh import write_mesh

        write_mesh(mesh, args.mesh)
    summary = ws.summary()
    summary["suspended"] = robot.suspended
    if args.interference:
        from ..limits.volume import limited_volumes

        limited = limited_volumes(robot, orientations, tol=args.tol, radius=args.cable_radius, lengths=args.lengths,
                                  home=args.home, workspace=ws)
        summary.update(limited.summary())
    if wset is not None:
        from ..wfw.volume import wfw_volume

        summary.update(wfw_volume(robot, orientations, wset, tol=args.tol, z_range=args.z_range).summary())
    if mesh is not None:
        summary["mesh"] = {"file": str(args.mesh), "vertices": int(len(mesh.vertices)), "triangles": int(len(mesh.faces)),
                           "volume": mesh.volume, "levels": int(len(mesh.levels)), "refined": mesh.refined,
                           "capped": [list(c) for c in mesh.capped]}
    return summary


def text(s: dict, args) -> str:
    """The lines of :func:`result`."""
    import numpy as np

    lines = [f"{s['robot']}: {len(s['orientations_rpy'])} orientation(s), tol {args.tol:g}"]
    if s["volume"] <= 0:
        lines.append("  empty: no wrench-closure position" + (" (suspended design)" if s["suspended"] else ""))
    else:
        lines.append(f"  volume {s['volume']:.8g} m³ (estimated error {s['volume_error']:.2g} m³)")
        lines.append(f"  z from {s['z_range'][0]:.6g} to {s['z_range'][1]:.6g} m; {s['components']} component(s), "
                     f"{s['holes']} hole(s)")
        lines.append(f"  centroid {np.round(s['centroid'], 6).tolist()} m; bounding box {np.round(s['bbox'], 6).tolist()} m")
        if s["mean_margin"] is not None:
            lines.append(f"  mean closure margin {s['mean_margin']:.4g}")
    if len(s["orientations_rpy"]) > 1 and args.orientation_volumes:
        for rpy_deg, v in zip(s["orientations_rpy"], s["orientation_volumes"]):
            lines.append(f"    rpy {tuple(round(a, 6) for a in rpy_deg)} deg: {float('nan') if v is None else v:.8g} m³")
    if "task_box" in s:
        lines.append(f"  task box {'fits' if s['task_box_fits'] else 'does not fit'}; largest scale about its centre "
                     f"{s['task_box_scale']:.4g}")
    lines.append(f"  {s['evaluations']} cross-sections traced in {s['seconds']:.2f} s")
    if "limited_volume" in s:
        for key, name in LIMITED.items():
            v = s[f"{key}_volume"]
            if v is not None:
                lines.append(f"  {name} volume {v:.8g} m³ (estimated error {s['limited_volume_errors'][key]:.2g} m³)")
        lines.append(f"  limits integrated on {s['limited_heights']} cross-sections in {s['limited_seconds']:.2f} s")
    if "wrench_feasible_volume" in s:
        lines.append(f"  wrench-feasible volume {s['wrench_feasible_volume']:.8g} m³ (estimated error "
                     f"{s['wrench_feasible_volume_error']:.2g} m³; {s['wrench_feasible_cross_sections']} cross-sections "
                     f"in {s['wrench_feasible_seconds']:.2f} s)")
        if s["wrench_feasible_seed"] == "bounds":
            lines.append("  (the required wrenches do not contain zero: the WFW may leave the WCW; counted within the "
                         "cross-sections' bounds and the anchors' z bound or --z-range only)")
    for flag, value in (("slices", args.slices_out), ("figure", args.plot)):
        if value:
            lines.append(f"  {flag} written to {value}")
    if "mesh" in s:
        mesh = s["mesh"]
        lines.append(f"  mesh written to {args.mesh}: {mesh['triangles']} triangles, {mesh['levels']} cross-sections "
                     f"({mesh['refined']} added), volume {mesh['volume']:.8g} m³ "
                     f"({(mesh['volume'] / s['volume'] - 1):+.2g} relative to the evaluator's)"
                     + (f"; {len(mesh['capped'])} change(s) of topology capped" if mesh["capped"] else ""))
    return "\n".join(lines)


def run(args) -> int:
    out = result(args)
    print(json.dumps(out) if args.json else text(out, args))
    return 0
