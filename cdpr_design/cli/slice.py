"""``cdpr-design slice``: the exact boundary of one cross-section of the WCW."""

from __future__ import annotations

import json

from ..errors import InputError
from . import _common

__all__ = ["add_arguments", "run", "result", "text"]


def add_arguments(p) -> None:
    p.add_argument("robot", metavar="ROBOT", help=_common.ROBOT_HELP)
    p.add_argument("--z", type=float, required=True, help="height of the plane [m]")
    p.add_argument("--rpy", nargs=3, type=float, metavar=("R", "P", "Y"), help="platform roll pitch yaw [deg]")
    p.add_argument("--bounds", nargs=4, type=float, metavar=("XMIN", "XMAX", "YMIN", "YMAX"), help="region traced [m]")
    p.add_argument("--prune", action="store_true", help="prune curves first (faster for m >= 8, see docs)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="FILE.png", help="draw the arrangement (the seed paper's Fig. 2)")
    _common.add_limits_flags(p)
    p.add_argument("--wrench-set", metavar="FILE.toml", help="also the wrench-feasible area for this required wrench set")
    p.add_argument("--wfw-tol", type=float, default=1e-6, help="relative tolerance of the wrench-feasible area (default 1e-6)")


def slice_summary(robot, sl) -> dict:
    """The ``--json`` object of a traced cross-section ``sl`` of ``robot``."""
    from ..rotation import matrix_to_rpy

    return {
        "robot": robot.name,
        "z": sl.z,
        "rpy": [float(a) for a in matrix_to_rpy(sl.rotation)],
        "bounds": list(sl.bounds),
        "area": sl.area,
        "empty": sl.empty,
        "touches_bounds": sl.touches_bounds,
        "components": sl.n_components,
        "holes": sl.n_holes,
        "loops": [
            {"hole": lp.hole, "area": lp.area, "points": lp.points.tolist(),
             "arcs": [{"combination": list(a.combination), "kind": a.kind, "points": len(a.points)} for a in lp.arcs]}
            for lp in sl.loops
        ],
        "curves": len([c for c in sl.arrangement.curves if c["kind"] != "bound"]),
        "curves_total": sl.arrangement.n_components,
        "zero_curves": sl.arrangement.zero_curves,
        "intersections": len(sl.arrangement.intersections),
        "suspended": robot.suspended,
        "seconds": sl.seconds,
    }


def result(args) -> dict:
    """Trace the cross-section the flags ask for (writing ``--plot``); its ``--json`` object."""
    from ..section import trace_slice

    robot = _common.robot(args.robot)
    _common.finite([args.z], "--z")
    _common.finite(args.rpy, "--rpy")
    _common.finite(args.bounds, "--bounds")
    if args.bounds is not None and (args.bounds[0] >= args.bounds[1] or args.bounds[2] >= args.bounds[3]):
        raise InputError(f"--bounds: expected XMIN < XMAX and YMIN < YMAX, got {args.bounds}")
    _common.check_suffix("--plot", args.plot, _common.FIGURES)
    _common.limits_args(args)
    wset = _common.wrench_set(args.wrench_set)
    sl = trace_slice(robot, args.z, _common.rotation(args.rpy), bounds=args.bounds, prune=args.prune)
    limited = None
    if args.interference:
        from ..limits import limit_section

        limited = limit_section(robot, sl, radius=args.cable_radius, lengths=args.lengths, home=args.home)
    wfw = None
    if wset is not None:
        from ..wfw.section import trace_wfw_slice

        wfw = trace_wfw_slice(robot, args.z, _common.rotation(args.rpy), wset, bounds=args.bounds, wcw=sl,
                              tol=args.wfw_tol)
    if args.plot:
        title = f"{robot.name}, z = {args.z:g} m, rpy = {tuple(args.rpy or (0, 0, 0))}°"
        if limited is not None:
            from ..report.limits_figure import plot_limited_section

            plot_limited_section(sl, limited, args.plot, title=title, wfw=wfw)
        else:
            from ..report.figures import plot_slice

            plot_slice(sl, args.plot, title=title, wfw=wfw)
    out = slice_summary(robot, sl)
    if limited is not None:
        out.update(limited.summary())
    if wfw is not None:
        out.update(wrench_feasible_area=wfw.area, wrench_feasible_area_error=wfw.area_error,
                   wrench_feasible_seed=wfw.seed, wrench_feasible_touches_bounds=wfw.touches_bounds,
                   wrench_feasible_seconds=wfw.seconds, wrench_feasible_rows=len(wfw.rows))
    return out


def text(out: dict, args) -> str:
    """The lines of :func:`result`."""
    from ..limits.section import summary_lines

    lines = [f"{out['robot']}: cross-section at z = {args.z:g} m, rpy {tuple(args.rpy or (0.0, 0.0, 0.0))} deg"]
    if out["empty"]:
        lines.append("  empty: no wrench-closure position in this plane" + (" (suspended design)" if out["suspended"] else ""))
    else:
        lines.append(f"  area {out['area']:.10g} m² in {out['components']} component(s), {out['holes']} hole(s)")
        for k, lp in enumerate(out["loops"]):
            combos = ", ".join("".join(str(i) if i < 10 else f"({i})" for i in a["combination"]) for a in lp["arcs"])
            lines.append(f"  loop {k}: {'hole' if lp['hole'] else 'outer'}, {len(lp['arcs'])} arcs on 6-sets {combos}")
    if out["touches_bounds"]:
        lines.append("  the cross-section reaches the bounds: the area is that of its part inside them")
    if "limited_area" in out:
        lines += ["  " + line for line in summary_lines(out)]
    lines.append(f"  {out['curves_total']} distinct curves, {out['intersections']} special points, {out['seconds']:.3f} s")
    if "wrench_feasible_area" in out:
        lines.append(f"  wrench-feasible area {out['wrench_feasible_area']:.10g} m² (estimated error "
                     f"{out['wrench_feasible_area_error']:.2g} m², {out['wrench_feasible_rows']} rows, "
                     f"{out['wrench_feasible_seconds']:.2f} s)"
                     + (" inside the bounds" if out["wrench_feasible_touches_bounds"] else ""))
        if out["wrench_feasible_seed"] == "bounds":
            lines.append("  (the required wrenches do not contain zero: the WFW may leave the WCW; rows span the bounds)")
    if args.plot:
        lines.append(f"  figure written to {args.plot}")
    return "\n".join(lines)


def run(args) -> int:
    out = result(args)
    print(json.dumps(out) if args.json else text(out, args))
    return 0
