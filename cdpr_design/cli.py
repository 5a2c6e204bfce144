"""Command-line interface: ``cdpr-design COMMAND ...``.

Thin layer: parse arguments, call the library, print.  Bad input (a
:class:`~cdpr_design.errors.CdprError`) prints one line on stderr and exits with
code 2, without a traceback and without writing a partial output file.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import sys
import time
from pathlib import Path

import numpy as np

from .errors import CdprError, InputError

__all__ = ["main"]


def _robot(spec: str):
    from .robot import Robot

    return Robot.load(spec)


def _rotation(rpy_deg):
    from .rotation import rpy

    if rpy_deg is None:
        return np.eye(3)
    return rpy(*rpy_deg)


def _finite(values, flag: str):
    if values is not None and not all(np.isfinite(values)):
        raise InputError(f"{flag}: expected finite numbers, got {values}")
    return values


_FIGURES = {".png", ".svg", ".pdf"}


def _wrench_set(path):
    """The --wrench-set file, or None."""
    if path is None:
        return None
    from .wfw import WrenchSet

    return WrenchSet.from_toml(path)


def _check_suffix(flag: str, value, suffixes) -> None:
    """Reject an output file name with the wrong suffix before any work is done."""
    if value and Path(value).suffix.lower() not in suffixes:
        raise InputError(f"{flag}: expected a {' or '.join(sorted(suffixes))} file name, got {value!r}")


def _empty_note(robot) -> str:
    if not robot.suspended:
        return ""
    return (f"{robot.name} is marked as a suspended design: it has no wrench-closure pose below its anchors "
            "(a thin layer next to the anchor plane can still be in the WCW)")


# -- robots ---------------------------------------------------------------------------
def cmd_robots(args) -> int:
    from .library import entries

    rows = entries()
    if args.json:
        print(json.dumps([{"name": n, "m": m, "frame_size": [float(s) for s in size], "suspended": sus}
                          for n, m, size, sus in rows], indent=1))
        return 0
    width = max(len(r[0]) for r in rows)
    print(f"{'name':<{width}}  {'m':>2}  {'frame x × y × z [m]':<22} note")
    for name, m, size, suspended in rows:
        dims = " × ".join(f"{s:.3g}" for s in size)
        print(f"{name:<{width}}  {m:>2}  {dims:<22} {'suspended: empty WCW' if suspended else ''}")
    return 0


# -- check ----------------------------------------------------------------------------
_POSE_COLUMNS = ("x", "y", "z", "roll", "pitch", "yaw")


def _read_poses(path: Path) -> tuple[list[str], list[list[str]], np.ndarray]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{path}: cannot read poses file ({exc.strerror or exc})") from None
    reader = csv.reader(io.StringIO(text))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError(f"{path}: empty file; expected a header with columns x,y,z[,roll,pitch,yaw]") from None
    missing = [c for c in ("x", "y", "z") if c not in header]
    if missing:
        raise InputError(f"{path}: missing column {missing[0]!r}; expected columns x,y,z,roll,pitch,yaw (angles in degrees, optional)")
    cols = {c: header.index(c) for c in _POSE_COLUMNS if c in header}
    rows, values = [], []
    for lineno, row in enumerate(reader, start=2):
        if not row or all(not v.strip() for v in row):
            continue
        if len(row) != len(header):
            raise InputError(f"{path}: line {lineno}: expected {len(header)} fields, got {len(row)}")
        pose = []
        for c in _POSE_COLUMNS:
            if c not in cols:
                pose.append(0.0)
                continue
            raw = row[cols[c]].strip()
            try:
                v = float(raw)
            except ValueError:
                raise InputError(f"{path}: line {lineno}: column {c!r}: expected a number, got {raw!r}") from None
            if not np.isfinite(v):
                raise InputError(f"{path}: line {lineno}: column {c!r}: expected a finite number, got {raw!r}")
            pose.append(v)
        rows.append(row)
        values.append(pose)
    return header, rows, np.array(values, dtype=float).reshape(-1, 6)


def _check_poses(robot, poses: np.ndarray, wrench_set=None) -> tuple:
    """Closure and margin for poses (n, 6) = x, y, z [m], roll, pitch, yaw [deg]; with a
    wrench set also wrench feasibility and the capacity margin [N] (else None, None)."""
    from .closure import closure_margin, wrench_closure
    from .rotation import rpy

    inside = np.zeros(len(poses), dtype=bool)
    margin = np.zeros(len(poses))
    feasible = np.zeros(len(poses), dtype=bool) if wrench_set is not None else None
    capacity = np.zeros(len(poses)) if wrench_set is not None else None
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        R = rpy(*a)
        inside[sel] = wrench_closure(robot, poses[sel, :3], R)
        margin[sel] = closure_margin(robot, poses[sel, :3], R)
        if wrench_set is not None:
            from .wfw import feasibility

            f = feasibility(robot, poses[sel, :3], R, wrench_set)
            feasible[sel], capacity[sel] = f.feasible, f.margin
    return inside, margin, feasible, capacity


def cmd_check(args) -> int:
    robot = _robot(args.robot)
    wset = _wrench_set(args.wrench_set)
    _limits_args(args)
    if (args.pose is None) == (args.poses is None):
        raise InputError("check: give exactly one of --pose X Y Z or --poses FILE.csv")
    if args.pose is not None:
        _finite(args.pose, "--pose")
        _finite(args.rpy, "--rpy")
        rpy_deg = args.rpy if args.rpy is not None else [0.0, 0.0, 0.0]
        inside, margin, feasible, capacity = _check_poses(robot, np.array([list(args.pose) + list(rpy_deg)]), wset)
        pairs = _check_interference(robot, np.array([list(args.pose) + list(rpy_deg)]), args)
        if args.json:
            out = {"robot": robot.name, "pose": list(args.pose), "rpy": list(rpy_deg),
                   "wrench_closure": bool(inside[0]), "margin": float(margin[0]), "suspended": robot.suspended}
            if wset is not None:
                out.update(wrench_feasible=bool(feasible[0]), capacity_margin=float(capacity[0]))
            if pairs is not None:
                out["interference"] = [list(p) for p in pairs[0]]
            print(json.dumps(out))
        else:
            state = "inside" if inside[0] else "outside"
            print(f"{robot.name}: pose {tuple(args.pose)} m, rpy {tuple(rpy_deg)} deg: {state} "
                  f"the wrench-closure workspace (closure margin {margin[0]:.6g})")
            if wset is not None:
                print(f"  {'inside' if feasible[0] else 'outside'} the wrench-feasible workspace of {args.wrench_set} "
                      f"(capacity margin {capacity[0]:.6g} N)")
            if pairs is not None:
                touching = ", ".join(f"{i}-{j}" for i, j in pairs[0])
                print(f"  cables touching (radius {args.cable_radius:g} m): {touching or 'none'}")
            if robot.suspended:
                print(_empty_note(robot))
        return 0
    if args.rpy is not None:
        raise InputError("check: --rpy goes with --pose; with --poses the angles are the file's roll,pitch,yaw columns")
    path = Path(args.poses)
    header, rows, poses = _read_poses(path)
    empty = (np.zeros(0, bool), np.zeros(0)) + ((np.zeros(0, bool), np.zeros(0)) if wset is not None else (None, None))
    inside, margin, feasible, capacity = _check_poses(robot, poses, wset) if len(poses) else empty
    pairs = _check_interference(robot, poses, args)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    columns = ("wrench_closure", "margin") + (("wrench_feasible", "capacity_margin") if wset is not None else ()) \
        + (("interference",) if pairs is not None else ())
    extra = [c for c in columns if c not in header]
    writer.writerow(header + extra)
    for k, (row, ins, mar) in enumerate(zip(rows, inside, margin)):
        row = list(row)
        values = [("wrench_closure", str(bool(ins)).lower()), ("margin", repr(float(mar)))]
        if wset is not None:
            values += [("wrench_feasible", str(bool(feasible[k])).lower()), ("capacity_margin", repr(float(capacity[k])))]
        if pairs is not None:  # the touching pairs, e.g. "4-6;2-8" (empty: none)
            values.append(("interference", ";".join(f"{i}-{j}" for i, j in pairs[k])))
        for name, value in values:
            if name in header:
                row[header.index(name)] = value
            else:
                row.append(value)
        writer.writerow(row)
    if args.out:
        from ._files import write_text_atomic

        write_text_atomic(Path(args.out), out.getvalue())
        print(f"{len(rows)} poses, {int(inside.sum())} inside; written to {args.out}", file=sys.stderr)
    else:
        sys.stdout.write(out.getvalue())
    if robot.suspended:
        print(_empty_note(robot), file=sys.stderr)
    return 0


# -- demo -----------------------------------------------------------------------------
def cmd_demo(args) -> int:
    """The main job until the optimiser lands: closure, one exact slice, the volume."""
    from .closure import closure_margin, wrench_closure
    from .report.figures import plot_slice, plot_workspace
    from .section import trace_slice
    from .workspace import evaluate_workspace

    robot = _robot(args.robot)
    out = Path(args.out)
    box = robot.frame_box
    centre = box.mean(axis=0)
    half = (box[1] - box[0]) / 2
    print(f"{robot.name}: {robot.m} cables, frame {' × '.join(f'{s:g}' for s in robot.frame_size)} m")
    print(f"source: {robot.source}")
    poses = [centre, centre + 0.5 * half * [1, 0, 0], centre + 0.9 * half * [1, 1, 1], centre + [0, 0, 1.5 * half[2]]]
    inside = wrench_closure(robot, poses)
    margin = closure_margin(robot, poses)
    print("\nwrench closure at identity orientation:")
    for p, ins, mar in zip(poses, inside, margin):
        print(f"  p = ({p[0]:7.3f}, {p[1]:7.3f}, {p[2]:7.3f}) m   {'inside ' if ins else 'outside'}   margin {mar:+.4f}")
    sl = trace_slice(robot, float(centre[2]))
    print(f"\nexact cross-section at z = {centre[2]:g} m: area {sl.area:.10g} m², {len(sl.loops)} loop(s), "
          f"{sl.arrangement.n_components} curves, {sl.seconds * 1e3:.0f} ms")
    for k, lp in enumerate(sl.loops):
        print(f"  loop {k}: {'hole' if lp.hole else 'outer'}, arcs on 6-sets "
              + ", ".join("".join(str(i) for i in a.combination) for a in lp.arcs))
    ws = evaluate_workspace(robot, None, tol=args.tol, margin_samples=32)
    if ws.empty:
        print("\nworkspace: empty" + (" (suspended design)" if robot.suspended else ""))
    else:
        print(f"\nworkspace at identity orientation (tol {args.tol:g}): volume {ws.volume:.6g} m³ "
              f"± {ws.volume_error:.1g}, z {ws.z_range[0]:.4g} .. {ws.z_range[1]:.4g} m, "
              f"bounding box x {ws.bbox[0, 0]:.3f} .. {ws.bbox[1, 0]:.3f}, y {ws.bbox[0, 1]:.3f} .. {ws.bbox[1, 1]:.3f} m, "
              f"mean closure margin {ws.mean_margin:.3f}; {ws.evaluations} cross-sections in {ws.seconds:.1f} s")
    plot_slice(sl, out / "slice.png", title=f"{robot.name}, z = {centre[2]:g} m (identity orientation)")
    plot_workspace(ws, out / "workspace.png", title=f"{robot.name}: wrench-closure workspace")
    ws.to_parquet(out / "slices.parquet")
    print(f"\nwritten: {out / 'slice.png'}, {out / 'workspace.png'}, {out / 'slices.parquet'}")
    return 0


# -- slice ----------------------------------------------------------------------------
def _slice_json(robot, sl) -> dict:
    return {
        "robot": robot.name,
        "z": sl.z,
        "rpy": [float(a) for a in _rpy_of(sl.rotation)],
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


def _wfw_json(wfw) -> dict:
    """The WFW cross-section's figures for ``slice --json``."""
    out = {"wrench_feasible_area": wfw.area, "wrench_feasible_area_error": wfw.area_error,
           "wrench_feasible_empty": wfw.empty, "wrench_feasible_seed": wfw.seed,
           "wrench_feasible_touches_bounds": wfw.touches_bounds, "wrench_feasible_seconds": wfw.seconds,
           "wrench_feasible_method": wfw.method}
    if wfw.method == "arcs":
        c = wfw.centroid
        out.update(wrench_feasible_components=wfw.n_components, wrench_feasible_holes=wfw.n_holes,
                   wrench_feasible_centroid=None if c is None else [float(v) for v in c],
                   wrench_feasible_unclosed=wfw.unclosed, wrench_feasible_cover=wfw.cover,
                   wrench_feasible_loops=[
                       {"hole": lp.hole, "area": lp.area, "points": lp.points.tolist(),
                        "arcs": [{"label": a.label, "kind": a.kind, "orientation": a.orientation, "cables": list(a.cables),
                                  "side": a.side, "vertex": list(a.vertex), "signs": list(a.signs),
                                  "points": len(a.points)} for a in lp.arcs]}
                       for lp in wfw.loops])
    return out


def _rpy_of(R):
    from .rotation import matrix_to_rpy

    return matrix_to_rpy(R)


def cmd_slice(args) -> int:
    from .section import trace_slice

    robot = _robot(args.robot)
    _finite([args.z], "--z")
    _finite(args.rpy, "--rpy")
    _finite(args.bounds, "--bounds")
    if args.bounds is not None and (args.bounds[0] >= args.bounds[1] or args.bounds[2] >= args.bounds[3]):
        raise InputError(f"--bounds: expected XMIN < XMAX and YMIN < YMAX, got {args.bounds}")
    _check_suffix("--plot", args.plot, _FIGURES)
    _limits_args(args)
    wset = _wrench_set(args.wrench_set)
    sl = trace_slice(robot, args.z, _rotation(args.rpy), bounds=args.bounds, prune=args.prune)
    limited = None
    if args.interference:
        from .limits import limit_section

        limited = limit_section(robot, sl, radius=args.cable_radius, lengths=args.lengths, home=args.home)
    wfw = None
    if wset is not None:
        from .wfw.section import trace_wfw_slice

        wfw = trace_wfw_slice(robot, args.z, _rotation(args.rpy), wset, bounds=args.bounds, wcw=sl, tol=args.wfw_tol,
                              method=args.method)
    if args.plot:
        title = f"{robot.name}, z = {args.z:g} m, rpy = {tuple(args.rpy or (0, 0, 0))}°"
        if limited is not None:
            from .report.limits_figure import plot_limited_section

            plot_limited_section(sl, limited, args.plot, title=title, wfw=wfw)
        else:
            from .report.figures import plot_slice

            plot_slice(sl, args.plot, title=title, wfw=wfw)
    if args.json:
        out = _slice_json(robot, sl)
        if limited is not None:
            out.update(limited.summary())
        if wfw is not None:
            out.update(_wfw_json(wfw))
        print(json.dumps(out))
        return 0
    print(f"{robot.name}: cross-section at z = {args.z:g} m, rpy {tuple(args.rpy or (0.0, 0.0, 0.0))} deg")
    if sl.empty:
        print("  empty: no wrench-closure position in this plane" + (" (suspended design)" if robot.suspended else ""))
    else:
        print(f"  area {sl.area:.10g} m² in {sl.n_components} component(s), {sl.n_holes} hole(s)")
        for k, lp in enumerate(sl.loops):
            combos = ", ".join("".join(str(i) if i < 10 else f"({i})" for i in a.combination) for a in lp.arcs)
            print(f"  loop {k}: {'hole' if lp.hole else 'outer'}, {len(lp.arcs)} arcs on 6-sets {combos}")
    if sl.touches_bounds:
        print("  the cross-section reaches the bounds: the area is that of its part inside them")
    if limited is not None:
        for line in limited.lines():
            print("  " + line)
    print(f"  {sl.arrangement.n_components} distinct curves, {len(sl.arrangement.intersections)} special points, {sl.seconds:.3f} s")
    if wfw is not None and wfw.method == "arcs":
        if wfw.empty:
            print(f"  wrench-feasible: empty (no position in this plane holds the required wrenches; {wfw.seconds:.3f} s)")
        else:
            print(f"  wrench-feasible area {wfw.area:.12g} m² in {wfw.n_components} component(s), {wfw.n_holes} hole(s), "
                  f"{len(wfw.arcs)} arcs ({wfw.seconds:.3f} s)" + (" inside the bounds" if wfw.touches_bounds else ""))
        if wfw.cover is not None:
            c = wfw.cover
            print(f"  cover: {c['cells']} cells, {c['certified_fraction']:.0%} of the bounds certified by the margin's "
                  f"Lipschitz bound, {c['unresolved']} unresolved" + (f", {c['found']} missed piece(s) traced" if c["found"] else ""))
        if wfw.unclosed:
            print(f"  warning: {wfw.unclosed} boundary loop(s) did not close")
    elif wfw is not None:
        print(f"  wrench-feasible area {wfw.area:.10g} m² (estimated error {wfw.area_error:.2g} m², "
              f"{len(wfw.rows)} rows, {wfw.seconds:.2f} s)" + (" inside the bounds" if wfw.touches_bounds else ""))
        if wfw.seed == "bounds":
            print("  (the required wrenches do not contain zero: the WFW may leave the WCW; rows span the bounds)")
    if args.plot:
        print(f"  figure written to {args.plot}")
    return 0


# -- volume ---------------------------------------------------------------------------
def cmd_volume(args) -> int:
    from .workspace import evaluate_workspace

    robot = _robot(args.robot)
    if args.rpy is not None and args.orientations is not None:
        raise InputError("volume: give --rpy or --orientations, not both")
    _finite(args.rpy, "--rpy")
    _finite(args.task_box, "--task-box")
    _finite(args.z_range, "--z-range")
    if not (0 < args.tol < 1):
        raise InputError(f"--tol: expected 0 < T < 1, got {args.tol}")
    _check_suffix("--slices-out", args.slices_out, {".parquet"})
    _check_suffix("--plot", args.plot, _FIGURES)
    _limits_args(args)
    if args.interference and args.orientations is not None:
        raise InputError("volume: --interference takes one orientation (--rpy), not --orientations")
    wset = _wrench_set(args.wrench_set)
    if args.mesh:
        from .workspace.mesh import MESH_SUFFIXES

        _check_suffix("--mesh", args.mesh, set(MESH_SUFFIXES))
    if args.orientations is not None:
        from .orientations import orientation_file

        orientations = orientation_file(args.orientations)
    else:
        orientations = _rotation(args.rpy)
    bar = _progress_bar(args.json)
    try:
        ws = evaluate_workspace(robot, orientations, tol=args.tol, z_range=args.z_range, task_box=args.task_box,
                                workers=args.workers, orientation_volumes=args.orientation_volumes,
                                margin_samples=args.margin_samples, progress=bar.update if bar else None)
    finally:
        if bar:
            bar.close()
    mesh = None
    if args.mesh:  # before any file is written: an empty workspace has no surface
        from .workspace.mesh import surface_mesh

        if ws.empty:
            raise InputError(f"--mesh {args.mesh}: the workspace is empty, there is no surface to write")
        mesh = surface_mesh(ws, robot)
    if args.slices_out:
        ws.to_parquet(args.slices_out)
    if args.plot:
        from .report.figures import plot_workspace

        plot_workspace(ws, args.plot, title=f"{robot.name}: wrench-closure workspace")
    if mesh is not None:
        from .workspace.mesh import write_mesh

        write_mesh(mesh, args.mesh)
    summary = ws.summary()
    summary["suspended"] = robot.suspended
    limited = None
    if args.interference:
        from .limits.volume import limited_volumes

        limited = limited_volumes(robot, orientations, tol=args.tol, radius=args.cable_radius, lengths=args.lengths,
                                  home=args.home, workspace=ws)
        summary.update(limited.summary())
    wfw = None
    if wset is not None:
        from .wfw.volume import wfw_volume

        wfw = wfw_volume(robot, orientations, wset, tol=args.tol, z_range=args.z_range, method=args.method)
        summary.update(wfw.summary())
    if mesh is not None:
        summary["mesh"] = {"file": str(args.mesh), "vertices": int(len(mesh.vertices)), "triangles": int(len(mesh.faces)),
                           "volume": mesh.volume, "levels": int(len(mesh.levels)), "refined": mesh.refined,
                           "capped": [list(c) for c in mesh.capped]}
    if args.json:
        print(json.dumps(summary))
        return 0
    print(f"{robot.name}: {len(ws.orientations)} orientation(s), tol {args.tol:g}")
    if ws.empty:
        print("  empty: no wrench-closure position" + (" (suspended design)" if robot.suspended else ""))
    else:
        print(f"  volume {ws.volume:.8g} m³ (estimated error {ws.volume_error:.2g} m³)")
        print(f"  z from {ws.z_range[0]:.6g} to {ws.z_range[1]:.6g} m; {ws.components} component(s), {ws.holes} hole(s)")
        print(f"  centroid {np.round(ws.centroid, 6).tolist()} m; bounding box {np.round(ws.bbox, 6).tolist()} m")
        if ws.mean_margin is not None:
            print(f"  mean closure margin {ws.mean_margin:.4g}")
    if len(ws.orientations) > 1 and args.orientation_volumes:
        for rpy_deg, v in zip(summary["orientations_rpy"], ws.orientation_volumes):
            print(f"    rpy {tuple(round(a, 6) for a in rpy_deg)} deg: {v:.8g} m³")
    if ws.task_box is not None:
        print(f"  task box {'fits' if ws.task_box_fits else 'does not fit'}; largest scale about its centre {ws.task_box_scale:.4g}")
    print(f"  {ws.evaluations} cross-sections traced in {ws.seconds:.2f} s")
    if limited is not None:
        names = {"interference_free": "interference-free", "collision_free": "collision-free",
                 "length_limited": "length-limited", "limited": "all limits"}
        for key, name in names.items():
            v = limited.volumes[key]
            if v is not None:
                print(f"  {name} volume {v:.8g} m³ (estimated error {limited.errors[key]:.2g} m³)")
        print(f"  limits integrated on {limited.heights} cross-sections in {limited.seconds:.2f} s")
    if wfw is not None:
        if wfw.empty:
            print(f"  wrench-feasible: empty (no position holds the required wrenches; {wfw.evaluations} cross-sections "
                  f"in {wfw.seconds:.2f} s)")
        else:
            print(f"  wrench-feasible volume {wfw.volume:.8g} m³ (estimated error {wfw.volume_error:.2g} m³; "
                  f"{wfw.evaluations} {'exact' if wfw.method == 'arcs' else 'row-wise'} cross-sections in {wfw.seconds:.2f} s)")
        if wfw.method == "arcs" and wfw.unclosed:
            print(f"  warning: {wfw.unclosed} boundary loop(s) did not close")
        if wfw.seed == "bounds":
            print("  (the required wrenches do not contain zero: the WFW may leave the WCW; counted within the "
                  "cross-sections' bounds and the anchors' z bound or --z-range only)")
    for flag, value in (("slices", args.slices_out), ("figure", args.plot)):
        if value:
            print(f"  {flag} written to {value}")
    if mesh is not None:
        print(f"  mesh written to {args.mesh}: {len(mesh.faces)} triangles, {len(mesh.levels)} cross-sections "
              f"({mesh.refined} added), volume {mesh.volume:.8g} m³ "
              f"({(mesh.volume / ws.volume - 1):+.2g} relative to the evaluator's)"
              + (f"; {len(mesh.capped)} change(s) of topology capped" if mesh.capped else ""))
    return 0


def _progress_bar(quiet: bool):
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


def cmd_optimise(args) -> int:
    from .design.config import StudyConfig
    from .design.study import format_status, run_study

    config = StudyConfig.from_toml(args.study)
    out = Path(args.out) if args.out else Path("results") / config.name
    tty = sys.stderr.isatty()
    last = [0.0]

    def progress(status):
        now = time.time()
        if tty:
            print("\r" + format_status(status).ljust(100), end="", file=sys.stderr, flush=True)
        elif now - last[0] >= 30 or status["done"] == status["target"]:
            print(format_status(status), file=sys.stderr, flush=True)
            last[0] = now

    summary = run_study(config, out, trials=args.trials, hours=args.hours, storage=args.storage, workers=args.workers,
                        seed=args.seed, progress=progress)
    if tty:
        print(file=sys.stderr)
    print(f"{config.name}: {summary.completed} complete trials ({summary.ran} in this run), storage {summary.storage}")
    if summary.best_trial is not None:
        print(f"  best volume {summary.best_volume:.6g} m³ (trial {summary.best_trial})")
    if summary.baseline_volume is not None:
        gain = f"; gain x{summary.gain:.3f}" if summary.gain else ""
        print(f"  best baseline volume {summary.baseline_volume:.6g} m³{gain}")
    print(f"  trial log: {out / 'trials'}, slices: {out / 'slices'}; best design: cdpr-design best {out}")
    if summary.interrupted:
        print("interrupted: run the same command to resume", file=sys.stderr)
        return 130
    return 0


def cmd_best(args) -> int:
    from .design.best import best_design

    _check_suffix("--out", args.out, {".toml"})
    target = Path(args.out) if args.out else Path(args.results) / "best.toml"
    best = best_design(args.results, target)
    from ._files import write_text_atomic

    write_text_atomic(target, best["robot_toml"])
    if best["orientations_toml"] is not None:
        write_text_atomic(Path(best["orientations_file"]), best["orientations_toml"])
    info = {k: v for k, v in best.items() if k not in ("robot_toml", "orientations_toml")}
    info["robot_file"] = str(target)
    if args.json:
        print(json.dumps(info))
        return 0
    print(f"trial {info['trial_id']}: volume {info['volume']:.8g} m³ ({info['m']} cables)"
          + (f", baseline {info['baseline']}" if info["baseline"] else ""))
    if info["pareto_size"] > 1:
        print(f"  one of {info['pareto_size']} designs on the Pareto front (the one of largest volume)")
    print(f"  written to {target}" + (f" and {best['orientations_file']}" if best["orientations_toml"] else ""))
    print(f"  reproduce: {info['reproduce']}")
    return 0


def cmd_report(args) -> int:
    from .report.html import write_report

    written = write_report(args.results, args.out, pdf=args.pdf, storage=args.storage, seeds=args.seeds)
    for path in written:
        print(f"report written to {path}")
    return 0


def cmd_refine(args) -> int:
    from .design.refine import refine_study

    if args.iterations < 1:
        raise InputError(f"--iterations: expected an integer >= 1, got {args.iterations}")
    done = refine_study(args.results, args.trials, storage=args.storage, iterations=args.iterations,
                        progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    for r in done:
        status = f"gain x{r.gain:.4f}" if not r.reason else f"infeasible: {r.reason}"
        print(f"trial {r.from_trial} -> trial {r.trial_id}: volume {r.volume_before:.6g} -> {r.volume_after:.6g} m³ "
              f"({status}; {r.iterations} iterations, {r.evaluations} evaluations, {r.seconds:.0f} s)")
    return 0


# -- limits (interference, collisions, lengths) ----------------------------------------
def _limits_flags(p, lengths: bool = True) -> None:
    p.add_argument("--interference", action="store_true",
                   help="cable-cable interference" + (", cable-body collisions and cable lengths" if lengths else ""))
    p.add_argument("--cable-radius", type=float, default=0.0, metavar="R",
                   help="cable radius [m]: cables interfere closer than 2 R (default 0)")
    if lengths:
        p.add_argument("--lengths", nargs=2, type=float, metavar=("LMIN", "LMAX"),
                       help="cable length range [m] for every cable (default: the robot file's 'length')")
        p.add_argument("--home", nargs=2, type=float, metavar=("X", "Y"),
                       help="home position of the interference-free region (default: the cross-section's centroid)")


def _limits_args(args) -> None:
    """Validate the limits flags before any work; they need --interference."""
    from .limits.interference import check_radius

    _finite([args.cable_radius], "--cable-radius")
    if args.cable_radius < 0:
        raise InputError(f"--cable-radius: expected a radius >= 0 [m], got {args.cable_radius:g}")
    check_radius(args.cable_radius)
    lengths, home = getattr(args, "lengths", None), getattr(args, "home", None)
    _finite(lengths, "--lengths")
    _finite(home, "--home")
    if lengths is not None and not (0 <= lengths[0] <= lengths[1]):
        raise InputError(f"--lengths: expected 0 <= LMIN <= LMAX [m], got {lengths}")
    if not args.interference and (args.cable_radius or lengths is not None or home is not None):
        raise InputError("--cable-radius, --lengths and --home go with --interference")


def _check_interference(robot, poses: np.ndarray, args):
    """Per pose, the 1-based cable pairs that touch; None without --interference."""
    if not args.interference:
        return None
    from itertools import combinations

    from .limits import interfering_pairs
    from .rotation import rpy

    pairs = list(combinations(range(1, robot.m + 1), 2))
    out = [[] for _ in range(len(poses))]
    if not len(poses):
        return out
    angles, group = np.unique(poses[:, 3:], axis=0, return_inverse=True)
    for g, a in enumerate(angles):
        sel = np.flatnonzero(group.ravel() == g)
        hit = interfering_pairs(robot, poses[sel, :3], rpy(*a), radius=args.cable_radius)
        for row, k in zip(hit, sel):
            out[k] = [pairs[n] for n in np.flatnonzero(row)]
    return out


# -- parser ---------------------------------------------------------------------------
def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cdpr-design", description="Design cable robots around their exact wrench-closure workspace.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("robots", help="list the bundled robot library")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_robots)

    p = sub.add_parser("check", help="wrench closure and margin at poses")
    p.add_argument("robot", metavar="ROBOT", help="robot file (.toml, CASPR .xml, WireX .wcrfx) or library name")
    p.add_argument("--pose", nargs=3, type=float, metavar=("X", "Y", "Z"), help="position [m]")
    p.add_argument("--rpy", nargs=3, type=float, metavar=("R", "P", "Y"), help="roll pitch yaw [deg]")
    p.add_argument("--poses", metavar="FILE.csv", help="CSV with columns x,y,z[,roll,pitch,yaw]")
    p.add_argument("--out", metavar="OUT.csv", help="write the poses with wrench_closure and margin columns")
    p.add_argument("--wrench-set", metavar="FILE.toml", help="required wrench set: adds wrench_feasible, capacity_margin")
    p.add_argument("--json", action="store_true")
    _limits_flags(p, lengths=False)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("slice", help="trace the exact boundary of a cross-section of the WCW")
    p.add_argument("robot", metavar="ROBOT", help="robot file (.toml, CASPR .xml, WireX .wcrfx) or library name")
    p.add_argument("--z", type=float, required=True, help="height of the plane [m]")
    p.add_argument("--rpy", nargs=3, type=float, metavar=("R", "P", "Y"), help="platform roll pitch yaw [deg]")
    p.add_argument("--bounds", nargs=4, type=float, metavar=("XMIN", "XMAX", "YMIN", "YMAX"), help="region traced [m]")
    p.add_argument("--prune", action="store_true", help="prune curves first (faster for m >= 8, see docs)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="FILE.png", help="draw the arrangement (the seed paper's Fig. 2)")
    _limits_flags(p)
    p.add_argument("--wrench-set", metavar="FILE.toml", help="also the wrench-feasible area for this required wrench set")
    p.add_argument("--wfw-tol", type=float, default=1e-6,
                   help="relative tolerance of the row-wise wrench-feasible area (--method rows; default 1e-6)")
    p.add_argument("--method", choices=("arcs", "rows"), default="arcs",
                   help="wrench-feasible cross-section: its exact arcs (default) or the row-wise reference")
    p.set_defaults(func=cmd_slice)

    p = sub.add_parser("volume", help="volume and shape of the WCW over an orientation set")
    p.add_argument("robot", metavar="ROBOT", help="robot file (.toml, CASPR .xml, WireX .wcrfx) or library name")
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
    _limits_flags(p)
    p.add_argument("--wrench-set", metavar="FILE.toml", help="also the wrench-feasible volume for this required wrench set")
    p.add_argument("--method", choices=("arcs", "rows"), default="arcs",
                   help="wrench-feasible volume on exact cross-sections (default) or row-wise ones")
    p.add_argument("--mesh", metavar="FILE.stl", help="closed triangulated surface of the workspace (.stl, .ply or .obj) for CAD")
    p.set_defaults(func=cmd_volume)

    p = sub.add_parser("demo", help="closure, an exact cross-section and the workspace of a bundled robot")
    p.add_argument("robot", nargs="?", default="IPAnema 2", metavar="ROBOT")
    p.add_argument("--tol", type=float, default=1e-4, help="relative tolerance of the volume")
    p.add_argument("--out", default="results/demo", help="folder for the figures and the slices")
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("optimise", help="run or resume an anchor-layout study (optuna)")
    p.add_argument("study", metavar="STUDY.toml", help="study file (see studies/README.md)")
    budget = p.add_mutually_exclusive_group()
    budget.add_argument("--trials", type=int, help="complete trials in the study, earlier runs included")
    budget.add_argument("--hours", type=float, help="time budget of this run [h], e.g. 10 for overnight")
    p.add_argument("--storage", metavar="URL", help="optuna RDB storage, e.g. postgresql://user@host/db "
                   "(default: a journal file in the results folder)")
    p.add_argument("--workers", type=int, default=1, help="local worker processes")
    p.add_argument("--seed", type=int, help="sampler seed (default: the study file's)")
    p.add_argument("--out", metavar="DIR", help="results folder (default: results/NAME)")
    p.set_defaults(func=cmd_optimise)

    p = sub.add_parser("best", help="the best design of a study as a robot file")
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument("--out", metavar="FILE.toml", help="robot file to write (default: DIR/best.toml)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=cmd_best)

    p = sub.add_parser("report", help="a self-contained HTML (or PDF) report of a study's results folder")
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument("--out", metavar="FILE.html", help="report file to write (default: DIR/report.html)")
    p.add_argument("--pdf", action="store_true", help="also print the report to FILE.pdf with headless Chromium")
    p.add_argument("--storage", metavar="URL", help="the study's RDB storage (optimise --storage), if not the folder's journal")
    p.add_argument("--seeds", nargs="+", metavar="DIR", default=[],
                   help="results folders of the same study under other seeds (optimise --seed): the best volume "
                        "per cable count is shown per run, with its median and range")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("refine", help="polish a study's best trials with the exact volume gradient (L-BFGS-B)")
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument("--trials", type=int, default=1, help="how many of the best trials to refine (default 1)")
    p.add_argument("--iterations", type=int, default=8, help="L-BFGS-B iterations per trial (default 8)")
    p.add_argument("--storage", metavar="URL", help="the study's RDB storage, if not the folder's journal")
    p.set_defaults(func=cmd_refine)

    return parser


def main(argv=None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except CdprError as exc:
        print(f"cdpr-design: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cdpr-design: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
