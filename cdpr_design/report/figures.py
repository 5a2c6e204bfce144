"""Figures: the seed paper's Fig. 2 arrangement of a slice, workspace plots.

The only module that imports matplotlib (lazily, with the non-interactive Agg backend).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["plot_slice", "draw_slice", "plot_workspace", "draw_workspace"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def draw_slice(ax, slice_, title: str | None = None) -> None:
    """Draw Fig. 2 on ``ax``: every curve (thin), intersections (dots), boundary (thick), inside shaded."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    from ..section.draw import curve_polylines

    colours = {"line": "#4c72b0", "conic": "#55a868", "cubic": "#c44e52"}
    seen = set()
    for kind, lines in curve_polylines(slice_):
        for pl in lines:
            label = f"curve f_S = 0 ({kind})" if kind not in seen else None
            seen.add(kind)
            ax.plot(pl[:, 0], pl[:, 1], lw=0.6, color=colours.get(kind, "grey"), alpha=0.7, label=label)
    if slice_.loops:
        verts, codes = [], []
        for lp in slice_.loops:
            pts = np.vstack([lp.points, lp.points[:1]])
            verts.append(pts)
            codes.append([MplPath.MOVETO] + [MplPath.LINETO] * (len(pts) - 2) + [MplPath.CLOSEPOLY])
        path = MplPath(np.vstack(verts), np.concatenate(codes))
        ax.add_patch(PathPatch(path, facecolor="#f2c14e", alpha=0.35, edgecolor="none", label="wrench-closure workspace"))
        for k, lp in enumerate(slice_.loops):
            pts = np.vstack([lp.points, lp.points[:1]])
            ax.plot(pts[:, 0], pts[:, 1], lw=2.2, color="black", label="boundary" if k == 0 else None)
    pts = slice_.arrangement.intersections
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], ".", ms=2.5, color="#333333", label="intersection points")
    xmin, xmax, ymin, ymax = slice_.bounds
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title is None:
        title = f"z = {slice_.z:g} m: area {slice_.area:.6g} m²" + (" (empty)" if slice_.empty else "")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)


def _save(fig, path) -> None:
    """Save and close ``fig`` at ``path`` (format by suffix), atomically."""
    from .._files import atomic_path

    try:
        fig.tight_layout()
        path = Path(path)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix.lstrip(".") or "png")
    finally:
        _plt().close(fig)


def plot_slice(slice_, path, title: str | None = None) -> None:
    """Write the Fig. 2 drawing of a slice to ``path`` (PNG/SVG/PDF by suffix), atomically."""
    fig, ax = _plt().subplots(figsize=(9, 6), dpi=130)
    draw_slice(ax, slice_, title)
    _save(fig, path)


def draw_workspace(fig, ws, title: str | None = None, max_slices: int = 40) -> None:
    """Stacked cross-section outlines in 3-D (left) beside the area profile A(z) (right)."""
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    which = -1 if len(ws.orientations) > 1 else 0  # the set workspace, or the single orientation
    nodes = set(np.asarray(ws.profile["z"]).tolist())
    set_slices = sorted([s for s in ws.slices if s.orientation_id == which and s.loops and s.z in nodes], key=lambda s: s.z)
    if len(set_slices) > max_slices:
        idx = np.linspace(0, len(set_slices) - 1, max_slices).round().astype(int)
        set_slices = [set_slices[i] for i in idx]
    for rec in set_slices:
        for pts, hole, _ in rec.loops:
            p = np.vstack([pts, pts[:1]])
            ax3.plot(p[:, 0], p[:, 1], np.full(len(p), rec.z), lw=0.7, color="#c44e52" if hole else "#4c72b0")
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
        ax2.plot(ws.profile["area"], z, "-", color="black", lw=1.6, label="orientation set" if len(ws.orientations) > 1 else "A(z)")
        if len(ws.orientations) > 1:
            for j in range(len(ws.orientations)):
                ax2.plot(ws.profile["orientation_area"][:, j], z, lw=0.7, alpha=0.7, label=f"orientation {j}")
    ax2.set_xlabel("cross-section area A(z) [m²]")
    ax2.set_ylabel("z [m]")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7, frameon=False)
    fig.suptitle(title or "wrench-closure workspace", fontsize=11)
    ax2.set_title(f"volume {ws.volume:.6g} m³", fontsize=10)


def plot_workspace(ws, path, title: str | None = None) -> None:
    """Write the workspace figure to ``path`` (PNG/SVG/PDF by suffix), atomically."""
    fig = _plt().figure(figsize=(11, 5), dpi=120)
    draw_workspace(fig, ws, title)
    _save(fig, path)
