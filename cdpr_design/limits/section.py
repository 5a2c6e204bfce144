"""A traced cross-section cut by the limits: interference, collisions, cable lengths.

:func:`limit_section` takes an exact WCW cross-section (a :class:`~cdpr_design.section.Slice`
or the evaluator's :class:`~cdpr_design.workspace.records.SliceRecord`), turns its loops
into a shapely polygon (as the evaluator does) and cuts it:

* **interference**: without a cable radius the segments cut the cross-section without
  removing area; the interference-free cross-section is the connected region of
  ``WCW minus segments`` that holds the home position (:mod:`.regions`).  With a radius
  the strips are removed, then the same region is chosen.
* **collisions**: the forbidden polygons are removed, then the region is chosen.
* **lengths**: the annuli intersected exactly (:func:`.lengths.limited_area`); the
  whole length-limited set is reported (not a region).
* **all limits**: the home region of the WCW minus strips and forbidden polygons, split
  by the segments, then intersected with the annuli exactly.

Areas are exact to rounding: the traced (exact) area minus what the limit removes from the
polygon of the loops, minus the lenses between the removed chords and their exact arcs
(:mod:`.arcs`: chords near a limit's boundary are first halved on their arcs until their
lenses are below rounding).  ``area_error`` bounds what that attribution can leave: the
summed lenses of the chords still near a limit (~0).  A WFW cross-section
(:class:`~cdpr_design.wfw.WfwSlice`, arcs) is cut the same way, on its own terms.  Without
the arcs (a record of a polygon) the removed part is measured on the polygon and
``area_error`` is the difference between the exact and the polygon area, an estimate.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..section.trace import default_bounds
from ..workspace.records import SliceRecord, geometry, record
from .arcs import refine, removed_lens, wcw_rings, wfw_rings
from .collisions import collision_polyhedra, forbidden_polygons
from .interference import check_radius, interference_segments, interference_sets
from .lengths import annuli, length_limits, limited_area
from .regions import pick, split
from .strips import interference_strips

__all__ = ["LimitedSection", "limit_section", "summary_lines"]


@dataclass(frozen=True)
class LimitedSection:
    """One cross-section and its limits (areas [m²], points [m], cables 0-based).

    Attributes
    ----------
    z : float
    wcw_area : float
    area_error : float
    segments : list
        InterferenceSegment, every orientation, clipped to the bounds
    touching : tuple
        Per segment: whether it meets the WCW cross-section
    strips : list
        (cables, shapely geometry)
    forbidden : list
        (Polyhedron, (k, 2) polygon)
    annuli : list
        Annulus, every orientation
    interference_free_area : float
    interference_region : object
        Regions.Region
    collision_free_area : float | None
        None: no collision bodies (a flat platform, no frame body)
    length_limited_area : float | None
        None: no length limits
    limited_area : float
        Every limit together
    limited_region : object
        Regions.Region before the length cut
    notes : list
    polygon : object
        The shapely polygon the limits cut (the loops' chords, halved on their arcs near a
        limit); the regions are parts of it
    """

    z: float
    wcw_area: float
    area_error: float
    segments: list  # InterferenceSegment, every orientation, clipped to the bounds
    touching: tuple  # per segment: whether it meets the WCW cross-section
    strips: list  # (cables, shapely geometry)
    forbidden: list  # (Polyhedron, (k, 2) polygon)
    annuli: list  # Annulus, every orientation
    interference_free_area: float
    interference_region: object  # regions.Region
    collision_free_area: float | None  # None: no collision bodies (a flat platform, no frame body)
    length_limited_area: float | None  # None: no length limits
    limited_area: float  # every limit together
    limited_region: object  # regions.Region before the length cut
    notes: list = field(default_factory=list)
    polygon: object = None

    @property
    def inside_segments(self) -> list:
        """The interference segments that meet the WCW
        cross-section (the others lie outside it)."""
        return [s for s, t in zip(self.segments, self.touching) if t]

    def interfering_pairs(self) -> list:
        """Cable pairs (1-based) whose segments meet the WCW cross-section."""
        return sorted({tuple(c + 1 for c in s.cables) for s in self.inside_segments})

    def summary(self) -> dict:
        """JSON-ready keys (``slice --interference --json``; cables numbered from 1)."""

        def seg(s):
            d = {
                "cables": [s.cables[0] + 1, s.cables[1] + 1],
                "points": np.round(s.points, 12).tolist(),
            }
            if s.kind != "segment":
                d["kind"] = s.kind
            return d

        region = self.interference_region
        out = {
            "interference": [seg(s) for s in self.inside_segments],
            "interference_free_area": self.interference_free_area,
            "interference_regions": region.regions,
            "interference_region": region.how,
            "interference_home": list(region.home) if region.home else None,
            "collisions": [
                {"cable": ph.cable + 1, "body": ph.body, "points": np.round(poly, 12).tolist()}
                for ph, poly in self.forbidden
            ],
            "collision_free_area": self.collision_free_area,
            "length_limited_area": self.length_limited_area,
            "limited_area": self.limited_area,
            "limits_area_error": self.area_error,
        }
        if self.strips:
            out["interference_strips"] = [
                {"cables": [i + 1, j + 1], "area": g.area} for (i, j), g in self.strips
            ]
        if self.notes:
            out["limits_notes"] = list(self.notes)
        return out

    def lines(self) -> list:
        """Human-readable lines (``slice --interference``):
        :func:`summary_lines` of :meth:`summary`."""
        return summary_lines(self.summary())


def summary_lines(summary: dict) -> list:
    """Human-readable lines of a :meth:`LimitedSection.summary` (or of a dict holding its keys)."""
    pairs = ", ".join(
        f"{i}-{j}" for i, j in sorted({tuple(s["cables"]) for s in summary["interference"]})
    )
    out = [
        f"interference: cables {pairs or 'none'} meet inside; interference-free area "
        f"{summary['interference_free_area']:.10g} m² ({summary['interference_regions']} "
        f"region(s), {summary['interference_region']})"
    ]
    if summary["collision_free_area"] is not None:
        cables = sorted({c["cable"] for c in summary["collisions"]})
        out.append(
            f"collisions: cables {', '.join(map(str, cables)) or 'none'} can cut a body here; "
            f"collision-free area {summary['collision_free_area']:.10g} m²"
        )
    if summary["length_limited_area"] is not None:
        out.append(f"length-limited area {summary['length_limited_area']:.10g} m²")
    out.append(f"all limits: {summary['limited_area']:.10g} m²")
    return out + list(summary.get("limits_notes", []))


def _geometry(robot, section, rotation):
    """(shapely geometry, exact area, z, rotations (n, 3, 3) or None, ArcRings or None) of a
    Slice, a SliceRecord or a WfwSlice."""
    if getattr(section, "method", None) in ("arcs", "rows"):  # a WFW cross-section
        R = np.asarray(section.rotation, dtype=float).reshape(-1, 3, 3)
        if section.method == "arcs" and section.context is not None and section.loops:
            ar = wfw_rings(section)
            return geometry(ar.record(section.z)), float(section.area), float(section.z), R, ar
        return section.geometry, float(section.area), float(section.z), R, None
    if isinstance(section, SliceRecord):
        R = np.eye(3) if rotation is None else rotation
        Rs = np.asarray(R, dtype=float).reshape(-1, 3, 3)
        arcs = any(str(lb) not in ("set", "bound") for _, _, lbs in section.loops for lb in lbs)
        ar = wcw_rings(robot, section, Rs) if arcs else None
        return geometry(section), float(section.area), float(section.z), Rs, ar
    rec = record(0, section)
    R = np.asarray(section.rotation, dtype=float).reshape(-1, 3, 3)
    if len(R) > 1:
        rec = record(-1, section)
    return geometry(rec), float(section.area), float(section.z), R, wcw_rings(robot, rec, R)


def limit_section(
    robot,
    section,
    rotation=None,
    *,
    interference: bool = True,
    radius: float = 0.0,
    collisions: bool = True,
    lengths=None,
    home=None,
    bounds=None,
) -> LimitedSection:
    """Cut a traced cross-section by the limits.

    Parameters
    ----------
    robot : Robot
    section : Slice, SliceRecord or WfwSlice
        The exact WCW cross-section (one orientation, or an orientation set: the limits
        of every orientation apply), or a WFW cross-section.
    rotation : array_like, shape (3, 3) or (n, 3, 3), optional
        Needed with a SliceRecord (a Slice knows its own).
    interference : bool
        Cut by the cable-cable interference segments (strips with ``radius`` > 0).
    radius : float [m]
        Cable radius; cables interfere closer than ``2 radius``.
    collisions : bool
        Remove the cable-platform and cable-frame forbidden polygons.
    lengths : [L_min, L_max] or (m, 2) [m], optional
        Length ranges (default: the robot file's ``length`` fields, or none).
    home : (x, y) [m], optional
        Home position of the region (default: the WCW cross-section's centroid).
    bounds : (xmin, xmax, ymin, ymax) [m], optional
        Where the unbounded pieces are clipped (default: the cross-section's bounds).

    Returns
    -------
    LimitedSection
    """
    import shapely

    r = check_radius(radius)
    geom, exact, z, Rs, arcs = _geometry(robot, section, rotation)
    if Rs is None:
        Rs = np.asarray(np.eye(3) if rotation is None else rotation, dtype=float).reshape(-1, 3, 3)
    if bounds is None:
        bounds = getattr(section, "bounds", None)
    if bounds is None:
        bounds = default_bounds(robot, Rs if len(Rs) > 1 else Rs[0])
    L = length_limits(robot, lengths)

    segments, strips, forbidden, rings = [], [], [], []
    has_bodies = False
    for R in Rs:
        if interference:
            sets = interference_sets(robot, R)
            segments += interference_segments(robot, z, R, bounds, sets)
            if (
                r > 0 and not geom.is_empty
            ):  # only where the WCW is: its bounding box, grown by 4 r
                gx0, gy0, gx1, gy1 = geom.bounds
                box = (
                    max(bounds[0], gx0 - 4 * r),
                    min(bounds[1], gx1 + 4 * r),
                    max(bounds[2], gy0 - 4 * r),
                    min(bounds[3], gy1 + 4 * r),
                )
                strips += interference_strips(robot, z, r, R, box, sets, within=geom)
        if collisions:
            polyhedra = collision_polyhedra(robot, R)
            has_bodies = has_bodies or bool(polyhedra)
            forbidden += forbidden_polygons(robot, z, R, bounds, polyhedra)
        if L is not None:
            rings += annuli(robot, z, R, L)
    touching = tuple(
        bool(s.kind == "everywhere" or (not geom.is_empty and _shape(s).intersects(geom)))
        for s in segments
    )
    everywhere = [s for s in segments if s.kind == "everywhere"]
    cuts = [s.points for s in segments if s.kind in ("segment",)]
    flat = [shapely.Polygon(s.points) for s in segments if s.kind == "polygon"]
    removed_interference = (
        shapely.union_all([g for _, g in strips] + flat) if (strips or flat) else None
    )
    if everywhere:
        removed_interference = shapely.box(bounds[0], bounds[2], bounds[1], bounds[3])
    home_xy = None if home is None else tuple(float(v) for v in home)
    if home_xy is None and not geom.is_empty:
        c = geom.centroid
        home_xy = (c.x, c.y)
    removed_bodies = (
        shapely.union_all([shapely.Polygon(p) for _, p in forbidden]) if forbidden else None
    )
    disks = [(a.centre, a.outer) for a in rings]
    holes = [(a.centre, a.inner) for a in rings if a.inner > 0]
    if arcs is not None and not geom.is_empty:  # the chords near a limit halved on their arcs
        edges = [g.boundary for g in (removed_interference, removed_bodies) if g is not None]
        edges += [shapely.LineString(c) for c in cuts if len(c) >= 2]
        arcs, left = refine(
            arcs, _near(disks + holes, shapely.union_all(edges) if edges else None)
        )
        geom = geometry(arcs.record(z))
        poly_area = float(geom.area)
        err = left
    else:
        poly_area = float(geom.area)
        err = abs(exact - poly_area)

    def corrected(kept, extra=None):
        """The exact area of the part ``kept`` (shapely, or (rings' area, their region)) of
        the polygon: what the limits remove from the polygon, and the removed lenses."""
        area, where = (float(kept.area), kept) if not isinstance(kept, tuple) else kept
        lens = removed_lens(arcs, where, extra) if arcs is not None else 0.0
        return max(0.0, exact - (poly_area - area) - lens)

    def in_annuli(pts):
        ok = np.ones(len(pts), dtype=bool)
        for c, rad in disks:
            ok &= np.hypot(*(pts - c).T) < rad
        for c, rad in holes:
            ok &= np.hypot(*(pts - c).T) > rad
        return ok

    region = pick(geom, split(geom, cuts, removed_interference), home_xy)
    free_area = corrected(region.geometry) if not region.geometry.is_empty else 0.0
    coll_area = None
    if has_bodies:
        creg = pick(geom, split(geom, (), removed_bodies), home_xy)
        coll_area = corrected(creg.geometry) if not creg.geometry.is_empty else 0.0

    def rings_of(g):
        out = []
        for part in getattr(g, "geoms", [g]):
            if part.geom_type == "Polygon" and not part.is_empty:
                out.append(np.asarray(part.exterior.coords))
                out += [np.asarray(h.coords) for h in part.interiors]
        return out

    length_area = None
    if L is not None:
        length_area = (
            corrected((limited_area(rings_of(geom), disks, holes), geom), in_annuli)
            if not geom.is_empty
            else 0.0
        )
    removed_all = [g for g in (removed_interference, removed_bodies) if g is not None]
    all_region = pick(
        geom, split(geom, cuts, shapely.union_all(removed_all) if removed_all else None), home_xy
    )
    if all_region.geometry.is_empty:
        all_area = 0.0
    elif L is not None:
        kept = limited_area(rings_of(all_region.geometry), disks, holes)
        all_area = corrected((kept, all_region.geometry), in_annuli)
    else:
        all_area = corrected(all_region.geometry)
    notes = []
    if everywhere:
        pairs = ", ".join(f"{i + 1}-{j + 1}" for i, j in sorted({s.cables for s in everywhere}))
        notes.append(
            f"cables {pairs} cross at every position (antiparallel attachment and anchor offsets)"
        )
    if region.how == "largest" and not region.geometry.is_empty:
        notes.append(
            "the home position is outside the cut cross-section or on a cut: the largest "
            "region is reported"
        )
    return LimitedSection(
        z=z,
        wcw_area=exact,
        area_error=err,
        segments=segments,
        touching=touching,
        strips=strips,
        forbidden=forbidden,
        annuli=rings,
        interference_free_area=free_area,
        interference_region=region,
        collision_free_area=coll_area,
        length_limited_area=length_area,
        limited_area=all_area,
        limited_region=all_region,
        notes=notes,
        polygon=geom,
    )


def _near(circles, edges):
    """``near(middles (n, 2), lengths (n,))``: whether a chord's lens can meet a limit's
    boundary (circles (centre, radius), shapely lines): within twice its length."""
    import shapely

    C = np.array([c for c, r in circles if np.isfinite(r)]).reshape(-1, 2)
    rad = np.array([r for _, r in circles if np.isfinite(r)])

    def near(mid, h):
        out = np.zeros(len(mid), dtype=bool)
        if len(C):
            d = np.abs(np.hypot(mid[:, None, 0] - C[:, 0], mid[:, None, 1] - C[:, 1]) - rad)
            out |= d.min(axis=1) <= 2 * h
        if edges is not None and not edges.is_empty:
            out |= shapely.distance(edges, shapely.points(mid)) <= 2 * h
        return out

    return near


def _shape(segment):
    import shapely

    pts = segment.points
    if segment.kind == "polygon":
        return shapely.Polygon(pts)
    if segment.kind == "point" or np.all(pts[0] == pts[-1]):
        return shapely.Point(pts[0])
    return shapely.LineString(pts)
