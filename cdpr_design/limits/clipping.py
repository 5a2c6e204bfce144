"""Clipping in the plane of a cross-section: a segment or a convex polygon to a box or a
half-plane.

The limits cut cross-sections by the touching sets of cable pairs and by the shadows of
bodies; both are clipped to the bounds box of the cross-section with these.
"""

from __future__ import annotations

import numpy as np

__all__ = ["clip_segment", "clip_polygon", "bounds_corners"]


def clip_segment(p0: np.ndarray, v: np.ndarray, t0: float, t1: float, bounds) -> tuple | None:
    """Liang-Barsky: the part t in [t0, t1] of p0 + t v (2-D) inside the bounds box, or None."""
    xmin, xmax, ymin, ymax = bounds
    for pk, vk, lo, hi in ((p0[0], v[0], xmin, xmax), (p0[1], v[1], ymin, ymax)):
        if vk == 0.0:
            if pk < lo or pk > hi:
                return None
            continue
        a, b = (lo - pk) / vk, (hi - pk) / vk
        if a > b:
            a, b = b, a
        t0, t1 = max(t0, a), min(t1, b)
        if t0 > t1:
            return None
    return t0, t1


def clip_polygon(poly: np.ndarray, a: np.ndarray, b: float) -> np.ndarray:
    """Sutherland-Hodgman: the part of a convex polygon (k, 2) where a . x <= b."""
    if len(poly) == 0:
        return poly
    s = poly @ a - b
    out = []
    k = len(poly)
    for n in range(k):
        p, q, sp, sq = poly[n], poly[(n + 1) % k], s[n], s[(n + 1) % k]
        if sp <= 0:
            out.append(p)
        if (sp < 0 < sq) or (sq < 0 < sp):
            out.append(p + (q - p) * (sp / (sp - sq)))
    return np.array(out).reshape(-1, 2)


def bounds_corners(bounds) -> np.ndarray:
    """The corners (4, 2) of the bounds box (xmin, xmax, ymin, ymax), counter-clockwise."""
    xmin, xmax, ymin, ymax = bounds
    return np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]], dtype=float)
