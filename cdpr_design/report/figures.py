"""Figures: the seed paper's Fig. 2 arrangement of a slice, workspace plots.

The only module that imports matplotlib (lazily, with the non-interactive Agg backend).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._files import atomic_path
from ..design.config import MAXIMISED_OBJECTIVES
from ..section.draw import curve_polylines

__all__ = [
    "plot_slice",
    "draw_slice",
    "draw_wfw",
    "plot_workspace",
    "draw_workspace",
    "png_bytes",
    "draw_robot",
    "robots_figure",
    "workspaces_figure",
    "slice_figure",
    "history_figure",
    "importance_figure",
    "per_m_figure",
    "comparison_figure",
    "trials_figure",
    "plane_axes",
    "pyplot",
    "save_figure",
]


def pyplot():
    """matplotlib's pyplot, on the non-interactive Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plane_axes(ax, bounds) -> None:
    """A cross-section's axes: its bounds (xmin, xmax, ymin, ymax) [m], equal scales, labels."""
    xmin, xmax, ymin, ymax = bounds
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def draw_slice(ax, slice_, title: str | None = None) -> None:
    """Draw Fig. 2 on ``ax``: every curve (thin),
    intersections (dots), boundary (thick), inside shaded."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    colours = {"line": "#4c72b0", "conic": "#55a868", "cubic": "#c44e52"}
    seen = set()
    for kind, lines in curve_polylines(slice_):
        for pl in lines:
            label = f"curve f_S = 0 ({kind})" if kind not in seen else None
            seen.add(kind)
            ax.plot(
                pl[:, 0], pl[:, 1], lw=0.6, color=colours.get(kind, "grey"), alpha=0.7, label=label
            )
    if slice_.loops:
        verts, codes = [], []
        for lp in slice_.loops:
            pts = np.vstack([lp.points, lp.points[:1]])
            verts.append(pts)
            codes.append(
                [MplPath.MOVETO] + [MplPath.LINETO] * (len(pts) - 2) + [MplPath.CLOSEPOLY]
            )
        path = MplPath(np.vstack(verts), np.concatenate(codes))
        ax.add_patch(
            PathPatch(
                path,
                facecolor="#f2c14e",
                alpha=0.35,
                edgecolor="none",
                label="wrench-closure workspace",
            )
        )
        for k, lp in enumerate(slice_.loops):
            pts = np.vstack([lp.points, lp.points[:1]])
            ax.plot(
                pts[:, 0], pts[:, 1], lw=2.2, color="black", label="boundary" if k == 0 else None
            )
    pts = slice_.arrangement.intersections
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], ".", ms=2.5, color="#333333", label="intersection points")
    plane_axes(ax, slice_.bounds)
    if title is None:
        title = f"z = {slice_.z:g} m: area {slice_.area:.6g} m²" + (
            " (empty)" if slice_.empty else ""
        )
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)


def save_figure(fig, path) -> None:
    """Save and close ``fig`` at ``path`` (format by suffix), atomically."""
    try:
        fig.tight_layout()
        path = Path(path)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix.lstrip(".") or "png")
    finally:
        pyplot().close(fig)


def draw_wfw(ax, wfw) -> None:
    """Draw a WFW cross-section's boundary (:class:`~cdpr_design.wfw.section.WfwSlice`) on ``ax``:
    its contact arcs (one colour per term, drawn on their exact curves; exact cross-sections),
    or the rows' polygon."""
    if getattr(wfw, "method", "rows") == "arcs":
        colours = {}
        import matplotlib

        from ..wfw.trace import densified

        palette = matplotlib.colormaps["tab10"]
        first = True
        size = max(wfw.bounds[1] - wfw.bounds[0], wfw.bounds[3] - wfw.bounds[2])
        for lp in wfw.loops:
            for a in lp.arcs:
                colour = (
                    "#8e44ad"
                    if a.kind == "bound"
                    else colours.setdefault(a.label, palette(len(colours) % 10))
                )
                # the arc's exact curve, its chords within 1e-4 of the bounds' size (a line width)
                xy = a.points if wfw.context is None else densified(wfw.context, a, 1e-4 * size)
                ax.plot(
                    xy[:, 0],
                    xy[:, 1],
                    lw=2.0,
                    color=colour,
                    solid_capstyle="butt",
                    label="wrench-feasible workspace (arcs by term)" if first else None,
                )
                ax.plot(a.points[[0, -1], 0], a.points[[0, -1], 1], "o", ms=2.2, color="#222222")
                first = False
        return
    geoms = getattr(wfw.geometry, "geoms", [wfw.geometry])
    first = True
    for g in geoms:
        if g.is_empty or g.geom_type != "Polygon":
            continue
        for ring in [g.exterior, *g.interiors]:
            xy = np.asarray(ring.coords)
            ax.plot(
                xy[:, 0],
                xy[:, 1],
                lw=1.8,
                color="#8e44ad",
                ls="--",
                label="wrench-feasible workspace" if first else None,
            )
            first = False


def plot_slice(slice_, path, title: str | None = None, wfw=None) -> None:
    """Write the Fig. 2 drawing of a slice to ``path`` (PNG/SVG/PDF by suffix), atomically;
    with ``wfw`` (a WFW cross-section at the same height), its boundary drawn over it."""
    fig, ax = pyplot().subplots(figsize=(9, 6), dpi=130)
    draw_slice(ax, slice_, title)
    if wfw is not None:
        draw_wfw(ax, wfw)
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    save_figure(fig, path)


def draw_workspace(fig, ws, title: str | None = None, max_slices: int = 40) -> None:
    """Stacked cross-section outlines in 3-D (left) beside the area profile A(z) (right)."""
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    which = -1 if len(ws.orientations) > 1 else 0  # the set workspace, or the single orientation
    nodes = set(np.asarray(ws.profile["z"]).tolist())
    set_slices = sorted(
        [s for s in ws.slices if s.orientation_id == which and s.loops and s.z in nodes],
        key=lambda s: s.z,
    )
    if len(set_slices) > max_slices:
        idx = np.linspace(0, len(set_slices) - 1, max_slices).round().astype(int)
        set_slices = [set_slices[i] for i in idx]
    for rec in set_slices:
        for pts, hole, _ in rec.loops:
            p = np.vstack([pts, pts[:1]])
            ax3.plot(
                p[:, 0],
                p[:, 1],
                np.full(len(p), rec.z),
                lw=0.7,
                color="#c44e52" if hole else "#4c72b0",
            )
    ax3.set_xlabel("x [m]")
    ax3.set_ylabel("y [m]")
    ax3.set_zlabel("z [m]")
    if ws.bbox is not None:
        lo, hi = ws.bbox
        c, r = (lo + hi) / 2, max(hi - lo) / 2
        ax3.set_xlim(c[0] - r, c[0] + r)
        ax3.set_ylim(c[1] - r, c[1] + r)
        ax3.set_zlim(c[2] - r, c[2] + r)
    z = ws.profile["z"]
    if len(z):
        ax2.plot(
            ws.profile["area"],
            z,
            "-",
            color="black",
            lw=1.6,
            label="orientation set" if len(ws.orientations) > 1 else "A(z)",
        )
        if (
            len(ws.orientations) > 1 and np.isfinite(ws.profile["orientation_area"]).any()
        ):  # orientation_volumes=True
            for j in range(len(ws.orientations)):
                ax2.plot(
                    ws.profile["orientation_area"][:, j],
                    z,
                    lw=0.7,
                    alpha=0.7,
                    label=f"orientation {j}",
                )
    ax2.set_xlabel("cross-section area A(z) [m²]")
    ax2.set_ylabel("z [m]")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7, frameon=False)
    fig.suptitle(title or "wrench-closure workspace", fontsize=11)
    ax2.set_title(f"volume {ws.volume:.6g} m³", fontsize=10)


def plot_workspace(ws, path, title: str | None = None) -> None:
    """Write the workspace figure to ``path`` (PNG/SVG/PDF by suffix), atomically."""
    fig = pyplot().figure(figsize=(11, 5), dpi=120)
    draw_workspace(fig, ws, title)
    save_figure(fig, path)


# -- report figures -------------------------------------------------------------------
_COLOURS = ["#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860"]


def png_bytes(fig, dpi: int = 100) -> bytes:
    """The figure as PNG bytes (then closed)."""
    import io

    try:
        fig.tight_layout()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=dpi)
        return buf.getvalue()
    finally:
        pyplot().close(fig)


def _box_edges(box: np.ndarray) -> list:
    """The 12 edges of an axis-aligned box (2, 3) as pairs of points."""
    lo, hi = box
    corners = np.array(
        [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    )
    return [
        (corners[i], corners[j])
        for i in range(8)
        for j in range(i + 1, 8)
        if np.count_nonzero(corners[i] != corners[j]) == 1
    ]


def _equal_3d(ax, box: np.ndarray) -> None:
    c, r = box.mean(axis=0), max(box[1] - box[0]) / 2
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")


def draw_robot(ax, robot, frame_box, position, rotation=None, title: str = "") -> None:
    """Frame box (grey), base anchors A_i (dots, numbered),
    cables and the platform at ``position`` [m]."""
    R = np.eye(3) if rotation is None else np.asarray(rotation)
    frame_box = np.asarray(frame_box, dtype=float)
    for a, b in _box_edges(frame_box):
        ax.plot(*np.c_[a, b], color="#999999", lw=0.8)
    attach = np.asarray(position) + robot.platform @ R.T
    for i, (A, B) in enumerate(zip(robot.base, attach)):
        ax.plot(*np.c_[A, B], color="#4c72b0", lw=0.9)
        ax.text(*A, f" {i + 1}", fontsize=7, color="#333333")
    ax.scatter(*robot.base.T, s=14, color="black", depthshade=False)
    pbox = np.array([robot.platform.min(axis=0), robot.platform.max(axis=0)])
    for a, b in _box_edges(pbox):
        seg = np.asarray(position) + np.array([a, b]) @ R.T
        ax.plot(*seg.T, color="#c44e52", lw=1.0)
    ax.scatter(*attach.T, s=8, color="#c44e52", depthshade=False)
    _equal_3d(
        ax,
        np.array(
            [
                np.minimum(frame_box[0], robot.base.min(0)),
                np.maximum(frame_box[1], robot.base.max(0)),
            ]
        ),
    )
    ax.set_title(title, fontsize=10)


def robots_figure(designs, frame_box, rotation=None):
    """One 3-D panel per design: frame, anchors, cables, platform at its workspace centre
    (at ``rotation``, default the first orientation of each design's set)."""
    plt = pyplot()
    fig = plt.figure(figsize=(5.2 * len(designs), 5.0))
    for k, d in enumerate(designs):
        ax = fig.add_subplot(1, len(designs), k + 1, projection="3d")
        if d.robot is None:
            ax.set_title(f"{d.label}: no robot (degenerate trial)", fontsize=10)
            continue
        R = rotation if rotation is not None or d.rotations is None else d.rotations[0]
        draw_robot(
            ax,
            d.robot,
            frame_box,
            d.centre,
            R,
            title=f"{d.label} (trial {d.trial_id}): {d.robot.m} cables",
        )
    return fig


def _stacked(ax, outlines, colour, max_slices: int = 40) -> None:
    zs = sorted({z for z, _, _ in outlines})
    if len(zs) > max_slices:
        zs = [zs[i] for i in np.linspace(0, len(zs) - 1, max_slices).round().astype(int)]
    keep = set(zs)
    for z, pts, hole in outlines:
        if z in keep:
            p = np.vstack([pts, pts[:1]])
            ax.plot(
                p[:, 0], p[:, 1], np.full(len(p), z), lw=0.7, color="#c44e52" if hole else colour
            )


def workspaces_figure(designs, frame_box, orientation_labels):
    """Stacked cross-section outlines in 3-D per design,
    and the area profiles A(z) of all of them."""
    plt = pyplot()
    n = len(designs)
    fig = plt.figure(figsize=(4.6 * n + 5.0, 4.8))
    frame_box = np.asarray(frame_box, dtype=float)
    for k, d in enumerate(designs):
        ax = fig.add_subplot(1, n + 1, k + 1, projection="3d")
        _stacked(ax, d.outlines, _COLOURS[k % len(_COLOURS)])
        for a, b in _box_edges(frame_box):
            ax.plot(*np.c_[a, b], color="#bbbbbb", lw=0.6)
        _equal_3d(ax, frame_box)
        what = "orientation set" if d.shown_orientation == -1 else orientation_labels[0]
        ax.set_title(
            f"{d.label} (trial {d.trial_id})\n{d.row['volume']:.4g} m³, {what}", fontsize=9
        )
    ax = fig.add_subplot(1, n + 1, n + 1)
    for k, d in enumerate(designs):
        a = d.areas[d.areas["orientation_id"] == d.shown_orientation].sort_values("z")
        if len(a):  # empty below z_min and above z_max: the flat faces close the profile
            z_lo, z_hi = d.row["z_min"], d.row["z_max"]
            ends = z_lo is not None and np.isfinite(z_lo)
            ax.plot(
                np.r_[0, a["area"], 0] if ends else a["area"],
                np.r_[z_lo, a["z"], z_hi] if ends else a["z"],
                "-",
                lw=1.6,
                color=_COLOURS[k % len(_COLOURS)],
                label=d.label,
            )
        if d.shown_orientation == -1:
            for j, label in enumerate(orientation_labels):
                o = d.areas[d.areas["orientation_id"] == j].sort_values("z")
                if len(o):
                    ax.plot(
                        o["area"],
                        o["z"],
                        ":",
                        lw=0.7,
                        color=_COLOURS[k % len(_COLOURS)],
                        label=f"{d.label}: each orientation" if j == 0 else None,
                    )
    ax.set_xlabel("cross-section area A(z) [m²]")
    ax.set_ylabel("z [m]")
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, frameon=False)
    ax.set_title("area profile from the logged slices", fontsize=10)
    return fig


def slice_figure(slice_, title: str):
    """The seed paper's Fig. 2 arrangement of one slice."""
    fig, ax = pyplot().subplots(figsize=(8.5, 5.5))
    draw_slice(ax, slice_, title)
    return fig


def history_figure(history):
    """Every trial's volume and the best so far against the trial number and against time."""
    fig, axes = pyplot().subplots(1, 2, figsize=(11, 4))
    for ax, x, xlabel in (
        (axes[0], "trial_id", "trial number"),
        (axes[1], "minutes", "time since the study started [min]"),
    ):
        ok, bad = history[history["feasible"]], history[~history["feasible"]]
        ax.plot(ok[x], ok["score"], ".", color="#4c72b0", ms=5, alpha=0.6, label="feasible trial")
        ax.plot(
            bad[x],
            bad["score"],
            "x",
            color="#c44e52",
            ms=5,
            alpha=0.7,
            label="infeasible trial (scores 0)",
        )
        order = history.sort_values(x)
        ax.step(
            order[x],
            np.maximum.accumulate(order["score"].to_numpy()),
            where="post",
            color="black",
            lw=1.6,
            label="best so far",
        )
        ax.set_xlabel(xlabel)
        ax.set_ylabel("workspace volume [m³]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, frameon=False)
    return fig


def importance_figure(importances: dict, method: str = "PED-ANOVA"):
    """Horizontal bars of parameter importances, one
    panel per cable count (``method`` labels the axis)."""
    n = len(importances)
    rows = max(len(v) for v in importances.values())
    fig, axes = pyplot().subplots(1, n, figsize=(5.5 * n, 0.28 * rows + 1.4), squeeze=False)
    for ax, (m, imp) in zip(axes[0], importances.items()):
        names = list(imp)[::-1]
        ax.barh(names, [imp[k] for k in names], color="#4c72b0")
        ax.set_xlabel(f"importance ({method})")
        ax.set_title(f"m = {m}", fontsize=10)
        ax.tick_params(axis="y", labelsize=7)
        ax.grid(alpha=0.3, axis="x")
    return fig


def per_m_figure(per_m, trials, spread=None, runs=()):
    """Best volume per cable count (bars) over every feasible trial's volume (dots).
    With ``spread`` (:func:`.data.spread_per_m` over the folders ``runs``): the bars are
    the median of the runs' best, the error bars their range, a marker each run's best."""
    fig, ax = pyplot().subplots(figsize=(6, 4))
    if spread is None:
        ax.bar(per_m["m"], per_m["best_volume"], color="#4c72b0", alpha=0.7, label="best volume")
    else:
        err = np.array([spread["median"] - spread["low"], spread["high"] - spread["median"]])
        ax.bar(
            spread["m"],
            spread["median"],
            yerr=err,
            capsize=4,
            color="#4c72b0",
            alpha=0.7,
            label=f"best volume: median and range of {len(runs)} seeds",
        )
        best = np.array(spread["best"].tolist())  # (m, run)
        for k, run in enumerate(runs):
            ax.plot(
                spread["m"] + 0.25,
                best[:, k],
                "^v<>sD"[k % 6],
                color=_COLOURS[(k + 1) % len(_COLOURS)],
                ms=5,
                label=f"best, {run}",
            )
    ok = trials[trials["feasible"]]
    jitter = np.random.default_rng(0).uniform(-0.15, 0.15, len(ok))
    ax.plot(
        ok["m"] + jitter,
        ok["volume"],
        ".",
        color="black",
        ms=4,
        alpha=0.6,
        label="feasible trials",
    )
    ax.set_xticks(per_m["m"])
    ax.set_xlabel("cable count m")
    ax.set_ylabel("workspace volume [m³]")
    ax.legend(fontsize=8, frameon=False)
    ax.grid(alpha=0.3, axis="y")
    return fig


def comparison_figure(designs, orientation_labels, frame_z, task_box: bool):
    """Baselines against the best: volume per orientation,
    z-range, closure margin, task-box scale."""
    panels = 4 if task_box else 3
    fig, axes = pyplot().subplots(1, panels, figsize=(3.9 * panels, 3.8))
    labels = [d.label for d in designs]
    x = np.arange(len(designs))
    colours = [_COLOURS[k % len(_COLOURS)] for k in range(len(designs))]
    ax = axes[0]
    n_or = len(orientation_labels)
    width = 0.8 / (n_or + (n_or > 1))
    for j in range(n_or):
        vals = [
            d.row["orientation_volumes"][j] if d.row["orientation_volumes"] is not None else 0
            for d in designs
        ]
        ax.bar(
            x + (j - (n_or - 1) / 2) * width,
            vals,
            width,
            color=colours,
            alpha=0.35 + 0.65 / n_or,
            edgecolor="black",
            lw=0.3,
        )
    if n_or > 1:
        ax.plot(x, [d.row["volume"] for d in designs], "k_", ms=20, mew=2, label="orientation set")
        ax.legend(fontsize=7, frameon=False)
    ax.set_title("volume [m³]" + (" per orientation" if n_or > 1 else ""), fontsize=10)
    ax = axes[1]
    for k, d in enumerate(designs):
        if d.row["z_min"] is not None and np.isfinite(d.row["z_min"]):
            ax.bar(
                k,
                d.row["z_max"] - d.row["z_min"],
                bottom=d.row["z_min"],
                color=colours[k],
                width=0.6,
            )
    ax.axhline(frame_z[0], color="grey", lw=0.8, ls="--")
    ax.axhline(frame_z[1], color="grey", lw=0.8, ls="--", label="frame box")
    ax.legend(fontsize=7, frameon=False)
    ax.set_title("z-range of the workspace [m]", fontsize=10)
    ax = axes[2]
    margins = [
        d.row["mean_margin"] if d.row["mean_margin"] is not None else np.nan for d in designs
    ]
    ax.bar(x, np.nan_to_num(margins), color=colours)
    if np.all(np.isnan(margins)):
        ax.text(
            0.5,
            0.5,
            "not computed\n(evaluation.margin_samples = 0)",
            ha="center",
            va="center",
            transform=ax.transAxes,
            fontsize=8,
            color="#555555",
        )
    ax.set_title("mean closure margin", fontsize=10)
    if task_box:
        ax = axes[3]
        scales = [
            d.row["task_box_scale"] if d.row["task_box_scale"] is not None else np.nan
            for d in designs
        ]
        ax.bar(x, np.nan_to_num(scales), color=colours)
        ax.axhline(1.0, color="black", lw=0.8, ls="--", label="task box fits above 1")
        ax.legend(fontsize=7, frameon=False)
        ax.set_title("task-box scale (largest that fits)", fontsize=10)
    for ax in axes:
        ax.set_xticks(x, labels, rotation=15, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    return fig


#: Axis labels of the second objectives.
_OBJECTIVE_LABELS = {
    "frame_volume": "frame volume [m³] (minimised)",
    "cables": "cable count m (minimised)",
    "tilt": "tilt half-range of the orientation set [deg] (maximised)",
    "tilt_capability": "largest tilt with the task box inside [deg] (maximised)",
}


def front_figure(front):
    """Volume against each second objective: every feasible trial, the Pareto front
    (a step line through the non-dominated trials) and the baselines."""
    seconds = [c for c in front.columns if c not in ("trial_id", "volume", "baseline", "on_front")]
    fig, axes = pyplot().subplots(
        1, len(seconds), figsize=(6.4 * len(seconds), 4.4), squeeze=False
    )
    on = front[front["on_front"]]
    base = front[front["baseline"].notna()]
    for ax, col in zip(axes[0], seconds):
        ax.plot(
            front[col], front["volume"], ".", color="#4c72b0", alpha=0.5, label="feasible trials"
        )
        if len(seconds) == 1:
            line = on.sort_values(col)
            # the boundary of what the front dominates: a maximised objective's point holds
            # for every smaller value, a minimised one's for every larger value
            ax.step(
                line[col],
                line["volume"],
                "-",
                where="pre" if col in MAXIMISED_OBJECTIVES else "post",
                color="black",
                lw=1.2,
            )
        ax.plot(on[col], on["volume"], "o", mfc="none", mec="black", label="Pareto front")
        ax.plot(base[col], base["volume"], "s", color="#dd8452", label="baselines")
        ax.set_xlabel(_OBJECTIVE_LABELS.get(col, col))
        ax.set_ylabel("orientation-set workspace volume [m³]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, frameon=False)
    return fig


def trials_figure(trials):
    """Every feasible trial: volume against mean closure margin, and against z-extent."""
    fig, axes = pyplot().subplots(1, 2, figsize=(10, 3.8))
    ok = trials[trials["feasible"]]
    base = ok[ok["baseline"].notna()]
    for ax, col, xlabel in (
        (axes[0], "mean_margin", "mean closure margin"),
        (axes[1], None, "z-extent of the workspace [m]"),
    ):
        xs = ok[col] if col else ok["z_max"] - ok["z_min"]
        bx = base[col] if col else base["z_max"] - base["z_min"]
        ax.plot(xs, ok["volume"], ".", color="#4c72b0", alpha=0.6, label="feasible trials")
        ax.plot(bx, base["volume"], "s", color="#dd8452", label="baseline")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("volume [m³]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, frameon=False)
    return fig


def sensitivity_figure(robot, base_gradient: np.ndarray, frame_box):
    """Top (x-y) and side (x-z) views of the frame with an arrow at every base anchor along
    dV/dA_i, its length scaled by |dV/dA_i| (the longest a fifth of the frame), numbered."""
    plt = pyplot()
    frame_box = np.asarray(frame_box, dtype=float)
    g = np.asarray(base_gradient, dtype=float)
    norm = np.linalg.norm(g, axis=1)
    size = float(np.max(frame_box[1] - frame_box[0]))
    scale = 0.2 * size / norm.max() if norm.max() > 0 else 0.0
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.6))
    for ax, (i, j), names in zip(axes, ((0, 1), (0, 2)), (("x", "y"), ("x", "z"))):
        lo, hi = frame_box[0], frame_box[1]
        ax.add_patch(
            plt.Rectangle(
                (lo[i], lo[j]), hi[i] - lo[i], hi[j] - lo[j], fill=False, color="#999999", lw=0.8
            )
        )
        ax.scatter(robot.base[:, i], robot.base[:, j], s=14, color="black", zorder=3)
        ax.quiver(
            robot.base[:, i],
            robot.base[:, j],
            scale * g[:, i],
            scale * g[:, j],
            angles="xy",
            scale_units="xy",
            scale=1,
            color="#c44e52",
            width=0.004,
            zorder=4,
        )
        for k, A in enumerate(robot.base):
            ax.annotate(
                f"{k + 1}", (A[i], A[j]), textcoords="offset points", xytext=(4, 4), fontsize=7
            )
        ax.set_aspect("equal")
        ax.margins(0.15)
        ax.set_xlabel(f"{names[0]} [m]")
        ax.set_ylabel(f"{names[1]} [m]")
        ax.set_title(f"{'top' if j == 1 else 'side'} view: dV/dA_i", fontsize=10)
    fig.tight_layout()
    return fig
