"""Figure of a cross-section cut by the limits (a renderer of
:class:`~cdpr_design.limits.LimitedSection`).

The WCW cross-section shaded, the home region outlined, interference segments (red where
they meet the WCW), strips, forbidden collision polygons and the length annuli's circles.
"""

from __future__ import annotations

import numpy as np

from .figures import draw_wfw, plane_axes, pyplot, save_figure

__all__ = ["draw_limited_section", "plot_limited_section"]


def draw_limited_section(ax, slice_, limited, title: str | None = None) -> None:
    """Draw the cut cross-section on ``ax`` (world axes [m])."""
    for k, lp in enumerate(slice_.loops):
        pts = np.vstack([lp.points, lp.points[:1]])
        ax.fill(
            pts[:, 0],
            pts[:, 1],
            color="#f2c14e" if not lp.hole else "white",
            alpha=0.35 if not lp.hole else 1,
            label="wrench-closure workspace" if k == 0 else None,
        )
        ax.plot(
            pts[:, 0], pts[:, 1], lw=1.8, color="black", label="WCW boundary" if k == 0 else None
        )
    region = limited.interference_region.geometry
    for k, part in enumerate(getattr(region, "geoms", [region])):
        if part.is_empty:
            continue
        x, y = part.exterior.xy
        ax.fill(
            x,
            y,
            color="#4c72b0",
            alpha=0.22,
            lw=0,
            label="interference-free region (home)" if k == 0 else None,
        )
    seen = set()
    for (i, j), g in limited.strips:
        for part in getattr(g, "geoms", [g]):
            x, y = part.exterior.xy
            ax.fill(
                x,
                y,
                color="#c44e52",
                alpha=0.25,
                label="strip (cable radius)" if "strip" not in seen else None,
            )
            seen.add("strip")
    for s, touching in zip(limited.segments, limited.touching):
        pts = s.points
        if s.kind == "everywhere":
            continue
        if s.kind == "polygon":
            closed = np.vstack([pts, pts[:1]])
            ax.fill(closed[:, 0], closed[:, 1], color="#c44e52", alpha=0.3)
            continue
        colour = "#c44e52" if touching else "#bbbbbb"
        label = "interference (meets the WCW)" if touching else "interference (outside)"
        ax.plot(
            pts[:, 0],
            pts[:, 1],
            "-" if s.kind == "segment" else "o",
            lw=1.6 if touching else 0.8,
            ms=3,
            color=colour,
            label=label if label not in seen else None,
        )
        seen.add(label)
        if touching:
            mid = pts.mean(axis=0)
            ax.annotate(
                f"{s.cables[0] + 1}-{s.cables[1] + 1}",
                mid,
                fontsize=7,
                color=colour,
                xytext=(3, 3),
                textcoords="offset points",
            )
    for ph, poly in limited.forbidden:
        closed = np.vstack([poly, poly[:1]])
        ax.fill(
            closed[:, 0],
            closed[:, 1],
            color="#8172b2",
            alpha=0.25,
            label=f"cable cuts the {'platform' if ph.body == 'platform' else 'frame'}"
            if ph.body not in seen
            else None,
        )
        seen.add(ph.body)
    t = np.linspace(0, 2 * np.pi, 721)
    for a in limited.annuli:
        for rad in (a.inner, a.outer):
            if rad > 0 and np.isfinite(rad):
                ax.plot(
                    a.centre[0] + rad * np.cos(t),
                    a.centre[1] + rad * np.sin(t),
                    lw=0.6,
                    color="#55a868",
                    label="cable length limit" if "length" not in seen else None,
                )
                seen.add("length")
    plane_axes(ax, slice_.bounds)
    ax.set_title(title or f"z = {slice_.z:g} m", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)


def plot_limited_section(slice_, limited, path, title: str | None = None, wfw=None) -> None:
    """Write :func:`draw_limited_section` to ``path`` (PNG/SVG/PDF by suffix), atomically;
    with ``wfw`` (a WFW cross-section at the same height), its boundary drawn over it."""
    fig, ax = pyplot().subplots(figsize=(9, 6), dpi=130)
    draw_limited_section(ax, slice_, limited, title)
    if wfw is not None:
        draw_wfw(ax, wfw)
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    save_figure(fig, path)
