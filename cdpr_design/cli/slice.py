"""``cdpr-design slice``: the exact boundary of one cross-section of the WCW."""

from __future__ import annotations

import json
import sys

from ..errors import InputError, TimeLimitReached, check_deadline
from . import _common
from ._time import time_limit

__all__ = ["add_arguments", "run", "result", "text"]


def add_arguments(p) -> None:
    _common.add_robot_arguments(p)
    p.add_argument("--z", type=float, required=True, help="height of the plane [m]")
    _common.add_rotation_flags(p)
    p.add_argument(
        "--bounds",
        nargs=4,
        type=float,
        metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
        help="region traced [m]",
    )
    p.add_argument(
        "--exhaustive",
        action="store_true",
        help="arrange every curve (the C(m, 6) of them) instead of the candidate curves: the same "
        "cross-section, much slower from 8 cables",
    )
    p.add_argument(
        "--prune",
        action="store_true",
        help="arrange the candidate curves at any cable count (by default from 8 cables, as the "
        "evaluators trace)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    _common.add_time_limit(p)
    p.add_argument(
        "--plot", metavar="FILE.png", help="draw the arrangement (the seed paper's Fig. 2)"
    )
    _common.add_limits_flags(p)
    p.add_argument(
        "--wrench-set",
        metavar="FILE.toml",
        help="also the wrench-feasible area for this required wrench set",
    )
    p.add_argument(
        "--wfw-tol",
        type=float,
        default=1e-6,
        help="relative tolerance of the row-wise wrench-feasible area (--method rows; default "
        "1e-6)",
    )
    p.add_argument(
        "--method",
        choices=("arcs", "rows"),
        default="arcs",
        help="wrench-feasible cross-section: its exact arcs (default) or the row-wise reference",
    )


def slice_summary(robot, sl) -> dict:
    """The ``--json`` object of a traced cross-section ``sl`` of ``robot``."""
    from ..rotation import matrix_to_rpy

    return {
        "robot": robot.name,
        "complete": True,
        "z": sl.z,
        "rpy": [float(a) for a in matrix_to_rpy(sl.rotation)],
        "bounds": list(sl.bounds),
        "area": sl.area,
        "empty": sl.empty,
        "touches_bounds": sl.touches_bounds,
        "components": sl.n_components,
        "holes": sl.n_holes,
        "loops": [
            {
                "hole": lp.hole,
                "area": lp.area,
                "points": lp.points.tolist(),
                "arcs": [
                    {"combination": list(a.combination), "kind": a.kind, "points": len(a.points)}
                    for a in lp.arcs
                ],
            }
            for lp in sl.loops
        ],
        "curves": len([c for c in sl.arrangement.curves if c["kind"] != "bound"]),
        "curves_total": sl.arrangement.n_components,
        "zero_curves": sl.arrangement.zero_curves,
        "intersections": len(sl.arrangement.intersections),
        "suspended": robot.suspended,
        "seconds": sl.seconds,
    }


def wfw_summary(wfw) -> dict:
    """The ``wrench_feasible_*`` keys of ``--json`` for a WFW cross-section ``wfw``."""
    out = {
        "wrench_feasible_area": wfw.area,
        "wrench_feasible_area_error": wfw.area_error,
        "wrench_feasible_empty": wfw.empty,
        "wrench_feasible_seed": wfw.seed,
        "wrench_feasible_touches_bounds": wfw.touches_bounds,
        "wrench_feasible_seconds": wfw.seconds,
        "wrench_feasible_method": wfw.method,
        "wrench_feasible_rows": len(wfw.rows),
    }
    if wfw.method == "arcs":
        c = wfw.centroid
        out.update(
            wrench_feasible_components=wfw.n_components,
            wrench_feasible_holes=wfw.n_holes,
            wrench_feasible_centroid=None if c is None else [float(v) for v in c],
            wrench_feasible_unclosed=wfw.unclosed,
            wrench_feasible_cover=wfw.cover,
            wrench_feasible_arcs=len(wfw.arcs),
            wrench_feasible_loops=[
                {
                    "hole": lp.hole,
                    "area": lp.area,
                    "points": lp.points.tolist(),
                    "arcs": [
                        {
                            "label": a.label,
                            "kind": a.kind,
                            "orientation": a.orientation,
                            "cables": list(a.cables),
                            "side": a.side,
                            "vertex": list(a.vertex),
                            "signs": list(a.signs),
                            "points": len(a.points),
                        }
                        for a in lp.arcs
                    ],
                }
                for lp in wfw.loops
            ],
        )
    return out


def wfw_lines(out: dict) -> list:
    """The text lines of the ``wrench_feasible_*`` keys of :func:`wfw_summary`."""
    if out["wrench_feasible_method"] == "arcs":
        if out["wrench_feasible_empty"]:
            lines = [
                "  wrench-feasible: empty (no position in this plane holds the required "
                f"wrenches; {out['wrench_feasible_seconds']:.3f} s)"
            ]
        else:
            lines = [
                f"  wrench-feasible area {out['wrench_feasible_area']:.12g} m² in "
                f"{out['wrench_feasible_components']} component(s), "
                f"{out['wrench_feasible_holes']} hole(s), {out['wrench_feasible_arcs']} "
                f"arcs ({out['wrench_feasible_seconds']:.3f} s)"
                + (" inside the bounds" if out["wrench_feasible_touches_bounds"] else "")
            ]
        c = out["wrench_feasible_cover"]
        if c is not None:
            lines.append(
                f"  cover: {c['cells']} cells, {c['certified_fraction']:.0%} of the bounds "
                f"certified by the margin's Lipschitz bound, {c['unresolved']} unresolved"
                + (f", {c['found']} missed piece(s) traced" if c["found"] else "")
            )
        if out["wrench_feasible_unclosed"]:
            lines.append(
                f"  warning: {out['wrench_feasible_unclosed']} boundary loop(s) did not close"
            )
    else:
        lines = [
            f"  wrench-feasible area {out['wrench_feasible_area']:.10g} m² (estimated error "
            f"{out['wrench_feasible_area_error']:.2g} m², {out['wrench_feasible_rows']} rows, "
            f"{out['wrench_feasible_seconds']:.2f} s)"
            + (" inside the bounds" if out["wrench_feasible_touches_bounds"] else "")
        ]
    if out["wrench_feasible_seed"] == "bounds":
        lines.append(
            "  (the required wrenches do not contain zero: the WFW may leave the WCW; "
            + (
                "traced within the bounds)"
                if out["wrench_feasible_method"] == "arcs"
                else "rows span the bounds)"
            )
        )
    return lines


def prepare(args):
    """The robot (with its notes), the rotation and its description, and the wrench set,
    every flag checked before any work."""
    loaded = _common.load(args)
    _common.finite([args.z], "--z")
    R, desc = _common.orientation(args)
    _common.finite(args.bounds, "--bounds")
    if args.bounds is not None and (
        args.bounds[0] >= args.bounds[1] or args.bounds[2] >= args.bounds[3]
    ):
        raise InputError(f"--bounds: expected XMIN < XMAX and YMIN < YMAX, got {args.bounds}")
    if args.exhaustive and args.prune:
        raise InputError(
            "slice: --exhaustive arranges every curve, --prune the candidate curves only; got both"
        )
    _common.check_suffix("--plot", args.plot, _common.FIGURES)
    _common.limits_args(args)
    wset = _common.wrench_set(args.wrench_set)
    return loaded, R, desc, wset


def result(args, prepared=None, limit=None) -> dict:
    """Trace the cross-section the flags ask for (writing ``--plot``); its ``--json`` object.

    The tracer itself is stopped by the alarm of ``--time-limit`` (one cross-section has
    no safe point to stop at); the deadline is looked at between the tracer, the limits
    and the wrench-feasible area."""
    from ..section import trace_slice

    loaded, R, desc, wset = prepared or prepare(args)
    robot = loaded.robot
    deadline = limit.at if limit is not None else None
    sl = trace_slice(
        robot,
        args.z,
        R,
        bounds=args.bounds,
        prune=True if args.prune else None,
        exhaustive=args.exhaustive,
    )
    limited = None
    if args.interference:
        from ..limits import limit_section

        check_deadline(deadline, "after the cross-section, before the limits")
        limited = limit_section(
            robot, sl, radius=args.cable_radius, lengths=args.lengths, home=args.home
        )
    wfw = None
    if wset is not None:
        from ..wfw.section import trace_wfw_slice

        check_deadline(deadline, "after the cross-section, before the wrench-feasible area")
        wfw = trace_wfw_slice(
            robot,
            args.z,
            R,
            wset,
            bounds=args.bounds,
            wcw=sl,
            tol=args.wfw_tol,
            method=args.method,
        )
    check_deadline(deadline, "after the computation, before the figure")
    if limit is not None:
        limit.commit()
    if args.plot:
        title = f"{robot.name}, z = {args.z:g} m, {_common.orientation_words(desc)}"
        if limited is not None:
            from ..report.limits_figure import plot_limited_section

            plot_limited_section(sl, limited, args.plot, title=title, wfw=wfw)
        else:
            from ..report.figures import plot_slice

            plot_slice(sl, args.plot, title=title, wfw=wfw)
    out = slice_summary(robot, sl)
    out.update(
        euler=desc["euler"],
        angles=desc["angles"],
        candidates=sl.arrangement.pruned,
        reason=_common.reason(robot, R, empty=sl.empty) if sl.empty or robot.suspended else None,
        notes=list(loaded.notes),
    )
    if limited is not None:
        out.update(limited.summary())
    if wfw is not None:
        out.update(wfw_summary(wfw))
    return out


def text(out: dict, args) -> str:
    """The lines of :func:`result`."""
    from ..limits.section import summary_lines

    words = _common.orientation_words({"euler": out["euler"], "angles": out["angles"]})
    lines = [f"{out['robot']}: cross-section at z = {args.z:g} m, {words}"]
    if not out.get("complete", True):
        lines.append(f"  incomplete: {out['reason']}")
        return "\n".join(lines)
    if out["empty"]:
        lines.append(
            "  empty: no wrench-closure position in this plane"
            + (" (suspended design)" if out["suspended"] else "")
        )
    else:
        lines.append(
            f"  area {out['area']:.10g} m² in {out['components']} component(s), "
            f"{out['holes']} hole(s)"
        )
        for k, lp in enumerate(out["loops"]):
            combos = ", ".join(
                "".join(str(i) if i < 10 else f"({i})" for i in a["combination"])
                for a in lp["arcs"]
            )
            lines.append(
                f"  loop {k}: {'hole' if lp['hole'] else 'outer'}, {len(lp['arcs'])} arcs "
                f"on 6-sets {combos}"
            )
    if out.get("reason"):
        lines.append(f"  why: {out['reason']}")
    if out["touches_bounds"]:
        lines.append(
            "  the cross-section reaches the bounds: the area is that of its part inside them"
        )
    if "limited_area" in out:
        lines += ["  " + line for line in summary_lines(out)]
    lines.append(
        f"  {out['curves_total']} distinct curves, {out['intersections']} special points, "
        f"{out['seconds']:.3f} s"
    )
    if "wrench_feasible_area" in out:
        lines += wfw_lines(out)
    if args.plot:
        lines.append(f"  figure written to {args.plot}")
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
            out = {
                "robot": robot.name,
                "complete": False,
                "z": args.z,
                "euler": desc["euler"],
                "angles": desc["angles"],
                "reason": _common.limit_reason(exc, seconds),
                "suspended": robot.suspended,
                "notes": list(prepared[0].notes),
            }
            code = 3
    print(json.dumps(out) if args.json else text(out, args))
    if code:
        print(
            f"cdpr-design: {out['reason']}; cross-section at z = {args.z:g} m not finished, "
            "no figure written",
            file=sys.stderr,
        )
    return code
