"""Split a cross-section by cuts and pick the connected region a designer works in.

A cut of measure zero (an interference segment) changes no area, but it can split the
cross-section: the platform cannot move from one side to the other without two cables
crossing.  :func:`split` gives the connected regions of ``geometry minus cuts``;
:func:`pick` the one containing a home position, or the largest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["split", "pick", "Region", "HOME_TOL"]

#: A home position closer than this fraction of the cross-section's size to a cut is
#: "on the cut": the largest region is taken instead.
HOME_TOL = 1e-9


@dataclass(frozen=True)
class Region:
    """The chosen connected region of a cut cross-section.

    ``how`` says how it was chosen: "home" (it contains the home position), "largest"
    (the home position is outside the cut cross-section or on a cut: the largest
    region), or "empty".

    Attributes
    ----------
    geometry : object
        Shapely Polygon (empty when nothing is left)
    regions : int
        Connected regions of the cut cross-section
    how : str
    home : tuple | None
        (x, y) [m] that was looked for
    """

    geometry: object  # shapely Polygon (empty when nothing is left)
    regions: int  # connected regions of the cut cross-section
    how: str
    home: tuple | None  # (x, y) [m] that was looked for


def split(geometry, cuts=(), removed=None) -> list:
    """Connected regions (shapely Polygons) of ``geometry`` minus ``removed`` minus the cut lines.

    ``cuts`` are (k, 2) arrays of points (segments or polylines) [m]; ``removed`` a
    shapely geometry (strips, forbidden polygons).  The cuts are noded with the
    boundary and the faces of the arrangement that lie inside are the regions
    (a cut that ends inside a region does not split it).
    """
    import shapely

    g = geometry
    if removed is not None and not removed.is_empty:
        g = g.difference(removed)
    if g.is_empty:
        return []
    parts = [p for p in getattr(g, "geoms", [g]) if p.geom_type == "Polygon" and not p.is_empty]
    lines = [
        shapely.LineString(c)
        for c in cuts
        if len(c) >= 2 and np.ptp(np.asarray(c), axis=0).max() > 0
    ]
    if not lines:
        return parts
    out = []
    for part in parts:
        near = [ln for ln in lines if ln.intersects(part)]
        if not near:
            out.append(part)
            continue
        noded = shapely.union_all([part.boundary] + near)
        faces = shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
        out += [f for f in faces if part.contains(f.point_on_surface())]
    return out


def pick(geometry, regions: list, home=None) -> Region:
    """The region containing ``home`` (x, y) [m] (default: the centroid of ``geometry``).

    When home is outside every region or within ``HOME_TOL`` of a region's boundary
    (on a cut), the largest region is taken and ``how`` says so.
    """
    import shapely

    if not regions:
        return Region(shapely.Polygon(), 0, "empty", None if home is None else tuple(home))
    if home is None:
        c = geometry.centroid
        home = (c.x, c.y)
    pt = shapely.Point(*home)
    bounds = geometry.bounds
    tol = HOME_TOL * max(bounds[2] - bounds[0], bounds[3] - bounds[1], 1e-300)
    for r in regions:
        if (
            r.contains(pt)
            and r.exterior.distance(pt) > tol
            and all(shapely.LinearRing(h).distance(pt) > tol for h in r.interiors)
        ):
            return Region(r, len(regions), "home", tuple(home))
    return Region(max(regions, key=lambda r: r.area), len(regions), "largest", tuple(home))
