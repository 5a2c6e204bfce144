"""Data for drawing an arrangement: every curve of a slice as polylines in the plane."""

from __future__ import annotations

import numpy as np

from . import poly

__all__ = ["curve_polylines"]


def curve_polylines(slice_, samples: int = 800) -> list[tuple[str, list[np.ndarray]]]:
    """Polylines (world coordinates [m]) of every curve of ``slice_.arrangement``.

    Each curve is sampled along the sweep direction: its real roots in v at ``samples``
    abscissae, joined where consecutive roots are close (a branch), clipped to the bounds.

    Returns
    -------
    list of (kind, [polyline (k, 2), ...])
    """
    arr = slice_.arrangement
    frame = arr.frame
    xmin, xmax, ymin, ymax = slice_.bounds
    corners = frame.to_local(np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]]))
    u = np.linspace(corners[:, 0].min(), corners[:, 0].max(), samples)
    out = []
    for curve in arr.curves:
        if curve["kind"] == "bound":
            continue
        C = curve["coefficients"]
        d = poly.degree_in_v(C, 1e-12)
        if d < 1:
            continue
        roots = poly.roots_in_v(C, u, d)
        real = np.where(np.isfinite(roots) & (np.abs(roots.imag) < 1e-7), roots.real, np.nan)
        real = np.sort(real, axis=1)
        lines = []
        for r in range(d):
            v = real[:, r]
            xy = frame.to_world(np.column_stack([u, v]))
            ok = (
                np.isfinite(v)
                & (xy[:, 0] >= xmin)
                & (xy[:, 0] <= xmax)
                & (xy[:, 1] >= ymin)
                & (xy[:, 1] <= ymax)
            )
            # split where the branch leaves the box or jumps
            breaks = np.flatnonzero(~ok)
            for seg in np.split(np.arange(len(u)), breaks):
                seg = seg[ok[seg]]
                if len(seg) >= 2:
                    lines.append(xy[seg])
        out.append((curve["kind"], lines))
    return out
