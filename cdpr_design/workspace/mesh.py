"""The workspace as a closed triangulated surface (for CAD): stacked exact cross-sections.

The evaluator's cross-sections (:class:`~.records.SliceRecord`: the densified exact arcs
of each loop) are stacked in z and joined:

* **Bands.** Between two consecutive heights, a loop is joined to the loop it overlaps
  when that overlap is one-to-one (outer loops per connected face, then the holes inside
  a joined pair of faces).  Each loop keeps its own points (the traced polygon, exactly);
  the two loops are walked together by normalised arc length from aligned start points
  (the shift that brings them closest), which triangulates the band between them
  without resampling, whatever their point counts.
* **Caps.** A face (outer loop and its holes) that is not joined above or below gets a
  flat cap there (constrained Delaunay triangulation of its polygon, on its own points):
  the ends of the z-extent, a component appearing or vanishing, and every change of
  topology that is not one-to-one (a loop splitting or merging) — those are capped on
  both sides, which leaves out the slab between the two heights (the evaluator brackets
  such changes to ``tol`` times the height, so the slab is thin).  A hole that appears
  or vanishes is capped alone; a face or hole seen at one height only is left out (no
  volume; its two caps would be one doubled sheet), and so is a loop narrower than the
  resolution (a sliver at the very end of a z-extent): the cap goes on the next one.
* **Refinement** (with the robot): the mesh's section between two heights interpolates
  the two loops; where its area differs from the traced cross-section's there by more
  than the volume budget allows (screened first on the evaluator's own heights, each
  against the mesh between its neighbours), cross-sections are traced and added by
  bisection, until the mesh's volume is within ``tol`` of the evaluator's.

Outer loops run counter-clockwise and holes clockwise (seen from +z), so every triangle
is counter-clockwise seen from outside: the normals point out of the workspace.  Every
edge is shared by exactly two triangles, in opposite directions (closed, consistently
oriented: watertight).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._files import atomic_path
from ..errors import InputError, TracerError
from ..orientations import orientation_set
from ..section import trace_slice
from .records import geometry, record

__all__ = ["SurfaceMesh", "surface_mesh", "write_mesh", "mesh_volume", "MESH_SUFFIXES"]

#: File types :func:`write_mesh` writes (by suffix).
MESH_SUFFIXES = (".stl", ".ply", ".obj")
#: Heights closer than this fraction of the z-extent are one cross-section (the later is dropped).
SAME_HEIGHT = 1e-12
#: The mesh's resolution, relative to the largest coordinate [m] of the workspace: loop
#: points closer than this are one point, and stacked heights are at least this far apart
#: (closer ones, e.g. either side of a flat face, are moved up to it).  STL and PLY store
#: float32 (7 digits): 1e-6 keeps every vertex distinct in the file, so that CAD tools
#: that weld vertices by position get the same closed surface.
RESOLUTION = 1e-6
#: Start-point alignment of two loops: arc-length samples per loop (and shifts tried).
ALIGN_SAMPLES = 512
#: Refinement stops after this many added cross-sections.
MAX_REFINE = 400


@dataclass(frozen=True)
class SurfaceMesh:
    """A closed triangulated surface: ``vertices`` (n, 3) [m], ``faces`` (k, 3) indices,
    counter-clockwise seen from outside.  ``capped`` lists the pairs of heights [m]
    between which a change of topology was capped on both sides instead of joined;
    ``levels`` the heights of the stacked cross-sections [m].

    Attributes
    ----------
    vertices : np.ndarray
    faces : np.ndarray
    levels : np.ndarray
    capped : tuple
    refined : int
        Cross-sections added by the refinement
    workspace_volume : float
        The evaluator's volume [m³]
    """

    vertices: np.ndarray
    faces: np.ndarray
    levels: np.ndarray
    capped: tuple = ()
    refined: int = 0  # cross-sections added by the refinement
    workspace_volume: float = float("nan")  # the evaluator's volume [m³]

    @property
    def volume(self) -> float:
        """Enclosed volume [m³] (divergence theorem over the triangles)."""
        return mesh_volume(self.vertices, self.faces)


def mesh_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Volume [m³] enclosed by a closed, outward-oriented triangle mesh: Σ v0 · (v1 × v2) / 6,
    about the vertices' centroid (fewer digits lost far from the origin)."""
    v = np.asarray(vertices, dtype=float)
    v = v - v.mean(axis=0) if len(v) else v
    a, b, c = (v[faces[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


# -- loops and faces of one level -------------------------------------------------------
@dataclass
class _Ring:
    points: np.ndarray  # (k, 2) [m], outer counter-clockwise, hole clockwise
    hole: bool
    start: int = 0  # index of its first vertex in the mesh


@dataclass
class _Face:
    outer: _Ring
    holes: list = field(default_factory=list)
    polygon: object = None  # shapely Polygon of the outer ring
    keep_holes: list = field(default_factory=list)  # set by _prune


@dataclass
class _Level:
    z: float
    faces: list
    keep: list = field(default_factory=list)  # set by _prune
    fmap: dict = field(default_factory=dict)
    hmaps: list = field(default_factory=list)


def _signed_area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _clean(points: np.ndarray, eps: float) -> list:
    """The loop as simple rings: repeated points dropped (consecutive ones, and the
    closing one), and a point visited twice cut out as its own ring (a pinch) or, when
    the excursion between the two visits is shorter than ``100 eps``, dropped (the
    sub-millimetre spikes that loops keep at near-tangential corners)."""
    p = np.asarray(points, dtype=float)
    keep = np.ones(len(p), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(p, axis=0), axis=1) > eps
    p = p[keep]
    while len(p) > 1 and np.linalg.norm(p[-1] - p[0]) <= eps:
        p = p[:-1]
    grid = np.round(p / eps).astype(np.int64)
    if len(np.unique(grid, axis=0)) == len(grid):  # the common case: no point visited twice
        return [p] if len(p) >= 3 else []
    rings, out, seen = [], [], {}
    for q in p:
        key = tuple(np.round(q / eps).astype(np.int64))
        if key in seen:
            k = seen[key]
            loop = np.array(out[k:])
            length = np.linalg.norm(np.diff(loop, axis=0), axis=1).sum() if len(loop) > 1 else 0.0
            if length > 100 * eps and len(loop) >= 3:
                rings.append(loop)
            for r in out[k + 1 :]:
                seen.pop(tuple(np.round(r / eps).astype(np.int64)), None)
            del out[k + 1 :]
            continue
        seen[key] = len(out)
        out.append(q)
    rings.append(np.array(out))
    return [r for r in rings if len(r) >= 3]


def _level(rec, eps: float) -> _Level:
    """The faces of one cross-section: the polygons of its valid geometry (outer loops
    united, holes subtracted, as the report's areas), exterior counter-clockwise and holes
    clockwise, each ring cleaned by :func:`_clean`."""
    import shapely
    from shapely.geometry.polygon import orient

    faces = []
    for poly in getattr(geometry(rec), "geoms", [geometry(rec)]):
        if poly.geom_type != "Polygon" or poly.is_empty or poly.area <= 0:
            continue
        poly = orient(poly, 1.0)
        for p in _clean(np.asarray(poly.exterior.coords)[:-1], eps):
            if _signed_area(p) > 0:
                faces.append(_Face(_Ring(p, False), [], shapely.Polygon(p)))
        for ring in poly.interiors:
            for h in _clean(np.asarray(ring.coords)[:-1], eps):
                if _signed_area(h) >= 0:
                    continue
                probe = shapely.Point(*h[0])
                inside = [f for f in faces if f.polygon.covers(probe)]
                if inside:
                    min(inside, key=lambda f: f.polygon.area).holes.append(_Ring(h, True))
    return _Level(float(rec.z), faces)


# -- joining two levels -------------------------------------------------------------------
def _arc_params(p: np.ndarray) -> np.ndarray:
    """Normalised arc length at each point of a closed loop, from 0 at point 0."""
    seg = np.linalg.norm(np.diff(np.vstack([p, p[:1]]), axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    return s[:-1] / s[-1]


def _at(p: np.ndarray, t: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Points of the closed loop ``p`` (params ``t``) at params ``u`` (any real: taken mod 1)."""
    tt = np.concatenate([t, [1.0]])
    pp = np.vstack([p, p[:1]])
    u = np.mod(u, 1.0)
    return np.column_stack([np.interp(u, tt, pp[:, 0]), np.interp(u, tt, pp[:, 1])])


def _shift(a: np.ndarray, ta: np.ndarray, b: np.ndarray, tb: np.ndarray) -> float:
    """The arc-length shift s of ``b`` that brings b(u + s) closest to a(u) (least squares)."""
    k = ALIGN_SAMPLES
    u = np.arange(k) / k
    pa, pb = _at(a, ta, u), _at(b, tb, u)
    za, zb = pa[:, 0] + 1j * pa[:, 1], pb[:, 0] + 1j * pb[:, 1]
    # Σ_i |a_i - b_(i+s)|² = const - 2 Re Σ_i conj(a_i) b_(i+s): the circular correlation, by FFT
    corr = np.fft.ifft(np.conj(np.fft.fft(za)) * np.fft.fft(zb)).real
    return float(np.argmax(corr)) / k


def _band(lo: _Ring, hi: _Ring) -> np.ndarray:
    """Triangles (k, 3) of vertex indices joining ring ``lo`` to ring ``hi`` above it."""
    a, b = lo.points, hi.points
    n, m = len(a), len(b)
    ta, tb = _arc_params(a), _arc_params(b)
    s = _shift(a, ta, b, tb)
    tb = np.mod(tb - s, 1.0)
    j0 = int(np.argmin(tb))
    order_b = (j0 + np.arange(m)) % m  # b's vertices from the one nearest a's start
    tb = tb[order_b]
    # the walk: n steps along a (params ta[1..n], ta[n]
    # = 1) and m along b (tb[1..m], tb[m] = 1 + tb[0])
    keys = np.concatenate([np.append(ta[1:], 1.0), np.append(tb[1:], 1.0 + tb[0])])
    is_b = np.concatenate([np.zeros(n, dtype=bool), np.ones(m, dtype=bool)])
    steps = is_b[np.argsort(keys, kind="stable")]
    i = np.concatenate([[0], np.cumsum(~steps)[:-1]])  # a-steps before each step
    j = np.concatenate([[0], np.cumsum(steps)[:-1]])
    ai, ai1 = lo.start + i % n, lo.start + (i + 1) % n
    bj, bj1 = hi.start + order_b[j % m], hi.start + order_b[(j + 1) % m]
    # a-step: (a_i, a_i+1, b_j); b-step: (a_i, b_j+1, b_j): counter-clockwise seen from outside
    return np.where(steps[:, None], np.column_stack([ai, bj1, bj]), np.column_stack([ai, ai1, bj]))


def _cap(face: _Face, holes: list, up: bool, with_outer: bool = True) -> np.ndarray:
    """Triangles of a flat cap: the polygon of ``face`` (its outer ring and ``holes``), or,
    with ``with_outer`` False, of the single hole ``holes[0]``; ``up``: the normal is +z."""
    import shapely

    if with_outer:
        rings = [face.outer] + list(holes)
        polygon = shapely.Polygon(face.outer.points, [h.points for h in holes])
    else:
        rings = list(holes)
        polygon = shapely.Polygon(holes[0].points[::-1])
    index = {}
    for r in rings:
        for k, xy in enumerate(map(tuple, r.points)):
            index[xy] = r.start + k
    if not polygon.is_valid:
        polygon = shapely.make_valid(polygon)
    tris = shapely.constrained_delaunay_triangles(polygon)
    out = []
    for t in getattr(tris, "geoms", []):
        c = np.asarray(t.exterior.coords)[:3]
        try:
            ids = [index[tuple(xy)] for xy in c]
        except KeyError:
            raise TracerError(
                f"cap at a loop of {len(face.outer.points)} points: the triangulation added a "
                f"vertex {c.tolist()}"
            ) from None
        if len(set(ids)) < 3:
            continue
        out.append(ids)
    out = np.array(out, dtype=np.int64).reshape(-1, 3)
    # GEOS emits the triangles with one orientation (clockwise seen from +z): orient them all
    # at once by their total signed area, so that flat slivers of collinear points follow
    rings = sorted(rings, key=lambda r: r.start)
    starts = np.array([r.start for r in rings])
    offsets = np.concatenate([[0], np.cumsum([len(r.points) for r in rings])[:-1]])
    pts = np.concatenate([r.points for r in rings])

    def xy(ids):
        k = np.searchsorted(starts, ids, side="right") - 1
        return pts[offsets[k] + ids - starts[k]]

    a, b, c = (xy(out[:, k]) for k in range(3))
    total = np.sum(
        (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    )
    return out if (total > 0) == up else out[:, ::-1]


def _overlaps(lower: list, upper: list, key) -> list:
    """Pairs (i, j) of items whose polygons (``key(item)``) overlap with positive area."""
    pairs = []
    for i, a in enumerate(lower):
        pa = key(a)
        for j, b in enumerate(upper):
            pb = key(b)
            if pa.intersects(pb) and pa.intersection(pb).area > 0:
                pairs.append((i, j))
    return pairs


def _one_to_one(pairs: list, n_lo: int, n_hi: int) -> dict:
    """The pairs (i, j) in which i overlaps only j and j only i: {i: j}."""
    deg_lo = np.bincount([i for i, _ in pairs], minlength=n_lo)
    deg_hi = np.bincount([j for _, j in pairs], minlength=n_hi)
    return {i: j for i, j in pairs if deg_lo[i] == 1 and deg_hi[j] == 1}


def _matches(lo: _Level, hi: _Level) -> tuple[dict, dict, bool]:
    """How two consecutive levels join: ({lower face: upper face}, {lower face: {lower
    hole: upper hole}}, whether some overlap was not one-to-one, i.e. capped)."""
    import shapely

    pairs = _overlaps(lo.faces, hi.faces, lambda f: f.polygon)
    faces = _one_to_one(pairs, len(lo.faces), len(hi.faces))
    changed = len(faces) < len(pairs)
    holes = {}
    for i, j in faces.items():
        fa, fb = lo.faces[i], hi.faces[j]
        hp = _overlaps(fa.holes, fb.holes, lambda h: shapely.Polygon(h.points))
        holes[i] = _one_to_one(hp, len(fa.holes), len(fb.holes))
        changed |= len(holes[i]) < len(hp)
    return faces, holes, changed


def _prune(levels: list, joins: list) -> None:
    """Drop the faces and holes joined neither above nor below (seen at one level only:
    no volume, and their two caps would be one doubled sheet), renumbering ``joins``."""
    n = len(levels)
    for k, lv in enumerate(levels):
        up = joins[k] if k + 1 < n else ({}, {}, False)
        down = joins[k - 1] if k > 0 else ({}, {}, False)
        below = {j: i for i, j in down[0].items()}  # upper face -> lower face
        for i, f in enumerate(lv.faces):
            up_h = up[1].get(i, {})
            down_h = set(down[1].get(below[i], {}).values()) if i in below else set()
            f.keep_holes = [a for a in range(len(f.holes)) if a in up_h or a in down_h]
        lv.keep = [i for i in range(len(lv.faces)) if i in up[0] or i in below]
    # renumber: faces, and holes inside the joins
    for k, lv in enumerate(levels):
        fmap = {i: new for new, i in enumerate(lv.keep)}
        hmaps = [{a: new for new, a in enumerate(f.keep_holes)} for f in lv.faces]
        lv.fmap, lv.hmaps = fmap, hmaps
    for k in range(n - 1):
        lo, hi = levels[k], levels[k + 1]
        faces, holes, changed = joins[k]
        joins[k] = (
            {lo.fmap[i]: hi.fmap[j] for i, j in faces.items()},
            {
                lo.fmap[i]: {lo.hmaps[i][a]: hi.hmaps[faces[i]][b] for a, b in hs.items()}
                for i, hs in holes.items()
            },
            changed,
        )
    for lv in levels:
        lv.faces = [lv.faces[i] for i in lv.keep]
        for f in lv.faces:
            f.holes = [f.holes[a] for a in f.keep_holes]


def _triangles(levels: list, joins: list) -> list:
    """Bands and caps: every ring gets exactly one connection above and one below."""
    n = len(levels)
    tris = []
    for k, lv in enumerate(levels):
        up = joins[k] if k + 1 < n else ({}, {}, False)
        down = joins[k - 1] if k > 0 else ({}, {}, False)
        below = {j: i for i, j in down[0].items()}
        for i, f in enumerate(lv.faces):
            if i in up[0]:  # the band above, its holes' bands, caps of holes ending here
                g = levels[k + 1].faces[up[0][i]]
                tris.append(_band(f.outer, g.outer))
                for a, h in enumerate(f.holes):
                    if a in up[1][i]:
                        tris.append(_band(h, g.holes[up[1][i][a]]))
                    else:  # the hole ends here: solid above it
                        tris.append(_cap(f, [h], up=False, with_outer=False))
            else:  # the face ends here
                tris.append(_cap(f, f.holes, up=True))
            if i in below:  # holes that start here: solid below them
                from_below = set(down[1][below[i]].values())
                for a, h in enumerate(f.holes):
                    if a not in from_below:
                        tris.append(_cap(f, [h], up=True, with_outer=False))
            else:  # the face starts here
                tris.append(_cap(f, f.holes, up=False))
    return tris


def _check_closed(faces: np.ndarray, levels) -> None:
    """Every directed edge once and its reverse once (closed, consistently oriented)."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    n = int(e.max()) + 1
    keys = np.sort(e[:, 0] * n + e[:, 1])
    repeated = int(np.count_nonzero(keys[1:] == keys[:-1]))
    rev = e[:, 1] * n + e[:, 0]
    unpaired = keys[np.minimum(np.searchsorted(keys, rev), len(keys) - 1)] != rev
    if repeated or unpaired.any():
        raise TracerError(
            f"workspace mesh not closed ({repeated} repeated edges, {int(unpaired.sum())} "
            f"unpaired, e.g. {e[np.flatnonzero(unpaired)[:1]].tolist()}) between heights "
            f"{float(levels[0]):.6g} and {float(levels[-1]):.6g} m"
        )


# -- the mesh --------------------------------------------------------------------------
def _levels_of(workspace):
    """The cross-sections that make the workspace's surface: the set's (orientation -1) for
    several orientations, else orientation 0's; non-empty, sorted by z, one per height."""
    want = -1 if len(workspace.orientations) > 1 else 0
    recs = sorted(
        (
            r
            for r in workspace.slices
            if r.orientation_id == want and r.area > 0 and r.loops and not r.dangling
        ),
        key=lambda r: r.z,
    )  # a cross-section left open is not stacked
    if not recs:
        return []
    height = max(recs[-1].z - recs[0].z, 1e-300)
    out = [recs[0]]
    for r in recs[1:]:
        if r.z - out[-1].z > SAME_HEIGHT * height:
            out.append(r)
    return out


def _between_area(lo: _Ring, hi: _Ring, w: float = 0.5) -> float:
    """Area of the band's section at fraction ``w`` of its height: the loops interpolated
    at equal (aligned) arc length, as the band's triangles do."""
    a, b = lo.points, hi.points
    ta, tb = _arc_params(a), _arc_params(b)
    s = _shift(a, ta, b, tb)
    u = np.unique(np.concatenate([ta, np.mod(tb - s, 1.0)]))
    return abs(_signed_area((1 - w) * _at(a, ta, u) + w * _at(b, tb, u + s)))


def _loft_area(lo: _Level, hi: _Level, w: float = 0.5) -> float:
    """Area of the mesh's section at fraction ``w`` between two levels: the joined faces'
    bands (outer loops minus joined holes); capped faces contribute nothing there."""
    faces, holes, _ = _matches(lo, hi)
    area = 0.0
    for i, j in faces.items():
        fa, fb = lo.faces[i], hi.faces[j]
        area += _between_area(fa.outer, fb.outer, w)
        for a, b in holes[i].items():
            area -= _between_area(fa.holes[a], fb.holes[b], w)
    return area


def _level_area(lv: _Level) -> float:
    return sum(
        abs(_signed_area(f.outer.points)) - sum(abs(_signed_area(h.points)) for h in f.holes)
        for f in lv.faces
    )


def _refine(levels: list, robot, workspace, tol: float, eps: float) -> list:
    """The levels with traced cross-sections added where the mesh's section between two
    levels differs from the traced one by more than the volume budget.

    A slab's mesh volume differs from Simpson's rule on the traced sections by about
    2/3 dz (A_mesh - A_traced) at mid-height.  First a screen that traces nothing: each
    level against the mesh between its two neighbours (the error of the coarser mesh,
    about 4 times that of the finer one).  Then each flagged slab is bisected, the
    traced mid-height section kept, until its error is below half of ``tol`` times the
    volume per unit height, or below 1 % of ``tol`` times the volume outright (the thin
    slabs around changes of topology), or :data:`MAX_REFINE` sections were added."""
    Rs = orientation_set(workspace.orientations)
    j = -1 if len(Rs) > 1 else 0
    R = Rs if len(Rs) > 1 else Rs[0]
    volume = max(workspace.volume, 1e-300)
    height = max(levels[-1].z - levels[0].z, 1e-300)

    def bad(error: float, dz: float) -> bool:
        return error > 0.5 * tol * volume * dz / height and error > 0.01 * tol * volume

    flagged = set()
    for k in range(1, len(levels) - 1):
        lo, mid, hi = levels[k - 1], levels[k], levels[k + 1]
        w = (mid.z - lo.z) / (hi.z - lo.z)
        e = abs(_loft_area(lo, hi, w) - _level_area(mid)) / 4
        for slab in (k - 1, k):
            dz = levels[slab + 1].z - levels[slab].z
            if bad(e * dz * 2 / 3, dz):
                flagged.add(slab)
    if len(levels) == 2:
        flagged.add(0)
    added = [0]

    def bisect(lo: _Level, hi: _Level) -> list:
        dz = hi.z - lo.z
        if added[0] >= MAX_REFINE or dz <= 4 * eps:
            return []
        rec = record(j, trace_slice(robot, 0.5 * (lo.z + hi.z), R))
        mid = _level(rec, eps)
        added[0] += 1
        if not bad(abs(_loft_area(lo, hi) - _level_area(mid)) * dz * 2 / 3, dz):
            return [mid]
        return bisect(lo, mid) + [mid] + bisect(mid, hi)

    out = [levels[0]]
    for k in range(len(levels) - 1):
        if k in flagged:
            out += bisect(levels[k], levels[k + 1])
        out.append(levels[k + 1])
    return out


def surface_mesh(workspace, robot=None, *, tol: float | None = None) -> SurfaceMesh:
    """The closed surface of ``workspace`` (a :class:`~.records.Workspace`) as triangles.

    Parameters
    ----------
    workspace : Workspace
        From :func:`~cdpr_design.workspace.evaluate_workspace`: its cross-sections are stacked.
    robot : Robot, optional
        The workspace's robot: with it, cross-sections are added where the bands between
        the evaluator's deviate from the traced workspace (see the module docstring), so
        that the mesh's volume is within ``tol`` of the evaluator's.  Without it, the mesh
        stacks the evaluator's cross-sections only.
    tol : float, optional
        Relative volume budget of the refinement (default: the workspace's tolerance).

    Returns
    -------
    SurfaceMesh
        Empty (no vertices) for an empty workspace.
    """
    recs = _levels_of(workspace)
    if not recs:
        return SurfaceMesh(
            np.zeros((0, 3)),
            np.zeros((0, 3), dtype=np.int64),
            np.zeros(0),
            (),
            0,
            workspace.volume,
        )
    xy = np.concatenate([p for r in recs for p, _, _ in r.loops])
    scale = max(
        float(np.abs(xy).max()), abs(recs[0].z), abs(recs[-1].z), recs[-1].z - recs[0].z, 1e-300
    )
    eps = RESOLUTION * scale
    levels = [_level(r, eps) for r in recs]
    levels = [lv for lv in levels if lv.faces]
    refined = 0
    if robot is not None and len(levels) > 1:
        refined_levels = _refine(
            levels, robot, workspace, workspace.tol if tol is None else tol, eps
        )
        refined, levels = len(refined_levels) - len(levels), refined_levels
    levels = [lv for lv in levels if lv.faces]
    for lo, hi in zip(levels[:-1], levels[1:]):  # heights at least eps apart (float32 files)
        hi.z = max(hi.z, lo.z + eps)
    joins = [_matches(levels[k], levels[k + 1]) for k in range(len(levels) - 1)]
    capped = tuple(
        (levels[k].z, levels[k + 1].z) for k, (_, _, changed) in enumerate(joins) if changed
    )
    _prune(levels, joins)
    # vertices: every ring of every level
    verts, start = [], 0
    for lv in levels:
        for f in lv.faces:
            for r in [f.outer] + f.holes:
                r.start = start
                start += len(r.points)
                verts.append(np.column_stack([r.points, np.full(len(r.points), lv.z)]))
    tris = [t for t in _triangles(levels, joins) if len(t)]
    heights = np.array([lv.z for lv in levels if lv.faces])
    if not tris:
        return SurfaceMesh(
            np.zeros((0, 3)),
            np.zeros((0, 3), dtype=np.int64),
            heights,
            capped,
            refined,
            float(workspace.volume),
        )
    faces = np.concatenate(tris).astype(np.int64)
    _check_closed(faces, heights)
    return SurfaceMesh(
        np.concatenate(verts), faces, heights, capped, refined, float(workspace.volume)
    )


def write_mesh(mesh: SurfaceMesh, path) -> None:
    """Write ``mesh`` as STL (binary), PLY (binary) or OBJ, by the suffix of ``path``, atomically.

    Raises :class:`~cdpr_design.errors.InputError` for another suffix or an empty mesh.
    """
    import trimesh

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise InputError(
            f"--mesh: expected a {' or '.join(MESH_SUFFIXES)} file name, got {str(path)!r}"
        )
    if len(mesh.faces) == 0:
        raise InputError(f"--mesh {path}: the workspace is empty, there is no surface to write")
    tm = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=False, validate=False)
    data = tm.export(file_type=suffix[1:], **({"digits": 10} if suffix == ".obj" else {}))
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(data if isinstance(data, bytes) else data.encode("utf-8"))
