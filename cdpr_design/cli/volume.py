"""``cdpr-design volume``: volume and shape of the WCW over an orientation set."""

from __future__ import annotations

import json
import sys

from ..errors import InputError, TimeLimitReached
from . import _common
from ._time import time_limit

__all__ = ["add_arguments", "run", "result", "text"]

#: The limited volumes' keys and their names in the text.
LIMITED = {
    "interference_free": "interference-free",
    "collision_free": "collision-free",
    "length_limited": "length-limited",
    "limited": "all limits",
}


def add_arguments(p) -> None:
    _common.add_robot_arguments(p)
    _common.add_rotation_flags(p, "one orientation")
    p.add_argument(
        "--orientations",
        metavar="FILE.toml",
        help="orientation set: tilt = A, [grid] or rpy = [...] (and euler = CONVENTION for their "
        "angles)",
    )
    p.add_argument(
        "--tol", type=float, default=1e-4, help="relative tolerance of the volume (default 1e-4)"
    )
    p.add_argument(
        "--task-box", nargs=6, type=float, metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX")
    )
    p.add_argument(
        "--z-range",
        nargs=2,
        type=float,
        metavar=("ZMIN", "ZMAX"),
        help="restrict to these heights [m]",
    )
    p.add_argument("--workers", type=int, default=1, help="processes tracing cross-sections")
    p.add_argument(
        "--margin-samples",
        type=int,
        default=64,
        help="positions sampled for the mean closure margin",
    )
    p.add_argument(
        "--orientation-volumes",
        action="store_true",
        help="also each orientation's own volume (traces every orientation; the set's volume "
        "does not need them)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--slices-out", metavar="FILE.parquet", help="boundary points of every cross-section"
    )
    p.add_argument(
        "--plot", metavar="FILE.png", help="stacked cross-sections in 3-D beside the area profile"
    )
    _common.add_limits_flags(p)
    p.add_argument(
        "--wrench-set",
        metavar="FILE.toml",
        help="also the wrench-feasible volume for this required wrench set",
    )
    p.add_argument(
        "--tolerance",
        nargs=2,
        metavar=("DA", "DB"),
        help="mounting tolerances [m]: +-DA per base anchor coordinate, +-DB per attachment "
        "coordinate; adds the volume guaranteed for every robot built within them",
    )
    p.add_argument(
        "--method",
        choices=("arcs", "rows"),
        default="arcs",
        help="wrench-feasible volume on exact cross-sections (default) or row-wise ones",
    )
    p.add_argument(
        "--mesh",
        metavar="FILE.stl",
        help="closed triangulated surface of the workspace (.stl, .ply or .obj) for CAD",
    )
    _common.add_time_limit(p)


def progress_bar(quiet: bool):
    """A progress bar of the cross-sections on a terminal's
    stderr (None when ``quiet`` or not a terminal)."""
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


def prepare(args):
    """The robot (with its notes), the orientations and their description, and the
    wrench set, every flag checked before any work."""
    loaded = _common.load(args)
    if args.rpy is not None and args.orientations is not None:
        raise InputError("volume: give --rpy or --orientations, not both")
    if args.euler is not None and args.orientations is not None:
        raise InputError(
            "--euler: goes with --rpy; an orientation file names its convention with euler = NAME"
        )
    R, desc = _common.orientation(args)
    _common.finite(args.task_box, "--task-box")
    _common.finite(args.z_range, "--z-range")
    if not (0 < args.tol < 1):
        raise InputError(f"--tol: expected 0 < T < 1, got {args.tol}")
    _common.check_suffix("--slices-out", args.slices_out, {".parquet"})
    _common.check_suffix("--plot", args.plot, _common.FIGURES)
    _common.limits_args(args)
    if args.interference and args.orientations is not None:
        raise InputError(
            "volume: --interference takes one orientation (--rpy), not --orientations"
        )
    wset = _common.wrench_set(args.wrench_set)
    if args.mesh:
        from ..workspace.mesh import MESH_SUFFIXES

        _common.check_suffix("--mesh", args.mesh, set(MESH_SUFFIXES))
    if args.tolerance is not None:
        from ..robust import tolerances

        args.tolerance = tolerances(*args.tolerance, where="--tolerance")
    if args.orientations is not None:
        from ..orientations import orientation_file

        orientations = orientation_file(args.orientations)
    else:
        orientations = R
    return loaded, orientations, desc, wset


def result(args, prepared=None, limit=None) -> dict:
    """Evaluate the workspace the flags ask for (writing the files they name); its ``--json``
    object.

    Raises
    ------
    TimeLimitReached
        Past ``deadline`` (checked before every cross-section) or on the alarm of
        ``--time-limit``, with the evaluator's partial workspace; no file is written.
    """
    from ..errors import check_deadline
    from ..workspace import evaluate_workspace

    loaded, orientations, desc, wset = prepared or prepare(args)
    robot = loaded.robot
    deadline = limit.at if limit is not None else None
    bar = progress_bar(args.json)
    terms = None
    if args.tolerance is not None:  # the guaranteed volume's inset, on the volume's own nodes
        from ..robust import tolerance_terms

        terms = tolerance_terms(
            robot, orientations, anchors=args.tolerance[0], attachments=args.tolerance[1]
        )
    try:
        ws = evaluate_workspace(
            robot,
            orientations,
            tol=args.tol,
            z_range=args.z_range,
            task_box=args.task_box,
            workers=args.workers,
            orientation_volumes=args.orientation_volumes,
            margin_samples=args.margin_samples,
            progress=bar.update if bar else None,
            deadline=deadline,
            section_terms=terms,
        )
    finally:
        if bar:
            bar.close()
    summary = ws.summary()
    summary["complete"] = True
    summary["suspended"] = robot.suspended
    if args.orientations is None:
        summary.update(euler=desc["euler"], angles=desc["angles"])
    summary["reason"] = (
        _common.reason(robot, ws.orientations, empty=ws.empty, z_range=ws.z_range)
        if ws.empty or robot.suspended
        else None
    )
    summary["notes"] = list(loaded.notes)
    limited = wfw = mesh = robust = None
    try:  # past the deadline now, the workspace is what the command had
        check_deadline(
            deadline, "after the workspace"
        )  # nothing more is started past the deadline
        if args.tolerance is not None:
            from ..robust import guaranteed_volume

            robust = guaranteed_volume(
                robot,
                orientations,
                anchors=args.tolerance[0],
                attachments=args.tolerance[1],
                tol=args.tol,
                workspace=ws,
            )
        if args.interference:
            from ..limits.volume import limited_volumes

            limited = limited_volumes(
                robot,
                orientations,
                tol=args.tol,
                radius=args.cable_radius,
                lengths=args.lengths,
                home=args.home,
                workspace=ws,
            )
        if wset is not None:
            from ..wfw.volume import wfw_volume

            wfw = wfw_volume(
                robot, orientations, wset, tol=args.tol, z_range=args.z_range, method=args.method
            )
        if args.mesh:  # before any file is written: an empty workspace has no surface
            from ..workspace.mesh import surface_mesh

            if ws.empty:
                raise InputError(
                    f"--mesh {args.mesh}: the workspace is empty, there is no surface to write"
                )
            check_deadline(deadline, "after the workspace, before its surface mesh")
            mesh = surface_mesh(ws, robot)
        check_deadline(deadline, "after the computation, before the files")
    except TimeLimitReached as exc:
        exc.summary = dict(summary, complete=False)
        raise
    if limit is not None:
        limit.commit()  # all files or none
    if args.slices_out:
        ws.to_parquet(args.slices_out)
    if args.plot:
        from ..report.figures import plot_workspace

        plot_workspace(ws, args.plot, title=f"{robot.name}: wrench-closure workspace")
    if mesh is not None:
        from ..workspace.mesh import write_mesh

        write_mesh(mesh, args.mesh)
    if robust is not None:
        summary.update(robust.summary())
    if limited is not None:
        summary.update(limited.summary())
    if wfw is not None:
        summary.update(wfw.summary())
    if mesh is not None:
        summary["mesh"] = {
            "file": str(args.mesh),
            "vertices": int(len(mesh.vertices)),
            "triangles": int(len(mesh.faces)),
            "volume": mesh.volume,
            "levels": int(len(mesh.levels)),
            "refined": mesh.refined,
            "capped": [list(c) for c in mesh.capped],
        }
    return summary


def text(s: dict, args) -> str:
    """The lines of :func:`result`."""
    import numpy as np

    n = len(s["orientations_rpy"])
    which = (
        _common.orientation_words({"euler": s["euler"], "angles": s["angles"]})
        if "euler" in s
        else f"{n} orientation(s) of {args.orientations}"
    )
    lines = [f"{s['robot']}: {which}, tol {args.tol:g}"]
    if (
        not s.get("complete", True) and s.get("volume") is not None
    ):  # the workspace done, not what follows
        lines.append(
            f"  volume {s['volume']:.8g} m³ (estimated error {s['volume_error']:.2g} m³); "
            f"incomplete after it: {s['reason']}"
        )
        return "\n".join(lines)
    if not s.get("complete", True):
        lines.append(f"  incomplete: {s['reason']}")
        lines.append(
            f"  {len(s['heights'])} cross-sections of the set traced in {s['seconds']:.2f} s; "
            f"volume about {s['volume_estimate']:.6g} m³ (estimated error "
            f"{s['volume_error']:.2g} m³; between {s['volume_bounds'][0]:.6g} and "
            f"{s['volume_bounds'][1]:.6g} m³ whatever lies between them)"
        )
        return "\n".join(lines)
    if s["volume"] <= 0:
        lines.append(
            "  empty: no wrench-closure position"
            + (" (suspended design)" if s["suspended"] else "")
        )
    else:
        lines.append(f"  volume {s['volume']:.8g} m³ (estimated error {s['volume_error']:.2g} m³)")
        lines.append(
            f"  z from {s['z_range'][0]:.6g} to {s['z_range'][1]:.6g} m; {s['components']} "
            f"component(s), {s['holes']} hole(s)"
        )
        lines.append(
            f"  centroid {np.round(s['centroid'], 6).tolist()} m; bounding box "
            f"{np.round(s['bbox'], 6).tolist()} m"
        )
        if s["mean_margin"] is not None:
            lines.append(f"  mean closure margin {s['mean_margin']:.4g}")
    if len(s["orientations_rpy"]) > 1 and args.orientation_volumes:
        for rpy_deg, v in zip(s["orientations_rpy"], s["orientation_volumes"]):
            lines.append(
                f"    rpy {tuple(round(a, 6) for a in rpy_deg)} deg: "
                f"{float('nan') if v is None else v:.8g} m³"
            )
    if "guaranteed_volume" in s:
        da, db = s["tolerance"]
        within = f"anchors +-{da:g} m, attachments +-{db:g} m per coordinate"
        if s["empty_under_tolerance"]:
            lines.append(
                f"  guaranteed volume 0 m³: empty under tolerance ({within}; first-order loss "
                f"{s['tolerance_loss']:.6g} m³)"
            )
        else:
            lines.append(
                f"  guaranteed volume {s['guaranteed_volume']:.8g} m³ for every robot built "
                f"within {within} (first-order worst-case loss {s['tolerance_loss']:.6g} m³, "
                f"{s['seconds_tolerance']:.2f} s)"
            )
    if "task_box" in s:
        lines.append(
            f"  task box {'fits' if s['task_box_fits'] else 'does not fit'}; largest scale about "
            f"its centre {s['task_box_scale']:.4g}"
        )
    if s.get("reason"):
        lines.append(f"  why: {s['reason']}")
    lines.append(f"  {s['evaluations']} cross-sections traced in {s['seconds']:.2f} s")
    if "limited_volume" in s:
        for key, name in LIMITED.items():
            v = s[f"{key}_volume"]
            if v is not None:
                lines.append(
                    f"  {name} volume {v:.8g} m³ (estimated error "
                    f"{s['limited_volume_errors'][key]:.2g} m³)"
                )
        lines.append(
            f"  limits integrated on {s['limited_heights']} cross-sections in "
            f"{s['limited_seconds']:.2f} s"
        )
    if "wrench_feasible_volume" in s:
        kind = "exact" if s.get("wrench_feasible_method") == "arcs" else "row-wise"
        if s["wrench_feasible_volume"] <= 0:
            lines.append(
                f"  wrench-feasible: empty (no position holds the required wrenches; "
                f"{s['wrench_feasible_cross_sections']} cross-sections in "
                f"{s['wrench_feasible_seconds']:.2f} s)"
            )
        else:
            lines.append(
                f"  wrench-feasible volume {s['wrench_feasible_volume']:.8g} m³ (estimated error "
                f"{s['wrench_feasible_volume_error']:.2g} m³; "
                f"{s['wrench_feasible_cross_sections']} {kind} cross-sections in "
                f"{s['wrench_feasible_seconds']:.2f} s)"
            )
        if s.get("wrench_feasible_unclosed"):
            lines.append(
                f"  warning: {s['wrench_feasible_unclosed']} boundary loop(s) did not close"
            )
        if s["wrench_feasible_seed"] == "bounds":
            lines.append(
                "  (the required wrenches do not contain zero: the WFW may leave the WCW; "
                "counted within the cross-sections' bounds and the anchors' z bound or "
                "--z-range only)"
            )
    for flag, value in (("slices", args.slices_out), ("figure", args.plot)):
        if value:
            lines.append(f"  {flag} written to {value}")
    if "mesh" in s:
        mesh = s["mesh"]
        lines.append(
            f"  mesh written to {args.mesh}: {mesh['triangles']} triangles, {mesh['levels']} "
            f"cross-sections ({mesh['refined']} added), volume {mesh['volume']:.8g} m³ "
            f"({(mesh['volume'] / s['volume'] - 1):+.2g} relative to the evaluator's)"
            + (f"; {len(mesh['capped'])} change(s) of topology capped" if mesh["capped"] else "")
        )
    return "\n".join(lines)


def run(args) -> int:
    seconds = _common.time_limit_value(args)
    with time_limit(seconds) as limit:
        prepared = prepare(args)
        _common.announce(prepared[0].notes)
        try:
            out = result(args, prepared, limit)
            code = 0
        except TimeLimitReached as exc:
            robot, desc = prepared[0].robot, prepared[2]
            if (
                getattr(exc, "summary", None) is not None
            ):  # the workspace done, what follows it not
                out = exc.summary
                done = f"the volume is done ({out['volume']:.8g} m³), what follows it is not"
            else:
                out = (
                    exc.partial.summary()
                    if exc.partial is not None
                    else {
                        "robot": robot.name,
                        "complete": False,
                        "volume": None,
                        "heights": [],
                        "volume_estimate": None,
                    }
                )
                done = f"the volume is incomplete ({len(out['heights'])} heights traced)"
            out["reason"] = _common.limit_reason(exc, seconds)
            out["suspended"] = robot.suspended
            if args.orientations is None:
                out.update(euler=desc["euler"], angles=desc["angles"])
            out["notes"] = list(prepared[0].notes)
            code = 3
    if code and not args.json and out.get("volume") is None and out.get("volume_estimate") is None:
        print(f"{out['robot']}: incomplete: {out['reason']}")
    else:
        print(json.dumps(out) if args.json else text(out, args))
    if code:
        print(f"cdpr-design: {out['reason']}: {done}; no file written", file=sys.stderr)
    return code
