"""The workspace evaluator: volume and shape of the WCW over an orientation set.

For each orientation R_j the constant-orientation workspace is cut into exact
cross-sections (:func:`~cdpr_design.section.trace_slice`); the orientation-set
workspace (positions in the WCW for every R_j; GUIDE §5 — a finite set approximates the
total-orientation workspace of a continuous range) is their intersection, slice by
slice, with polygon booleans (shapely) on the densified exact loops.

* The z-extent is found, not assumed: a scan of the exact bound on z (the WCW lies in
  the convex hull of the points ``A_i - R b_i``), then bisection on emptiness at every
  empty/non-empty transition, to ``tol`` times that height.
* A(z) is analytic only while the cross-section keeps its combinatorial type (which
  6-sets carry its arcs, loop by loop; see :func:`_signature`): where the type changes
  it has kinks, square-root points or jumps, which fool a quadrature's error estimate
  (IPAnema 2 rolled 5° came out 3 % too large).  Every change of type between the scan
  levels, and later between quadrature nodes, is bracketed by bisection (to ``tol``
  times the height, or until the change of area across it times its width is small),
  and the quadrature does not cross a bracket: it takes the trapezoid across (also
  across narrow pieces between brackets where the area barely changes).
* The volume is ``∫ A(z) dz`` by adaptive Simpson quadrature with Richardson
  correction on the pieces between those brackets, refined where the error estimate
  is largest until the estimated error is below ``tol`` times the volume, for every
  orientation and for the set at once; each trapezoid adds its change of area times
  its width to the estimate.
"""

from __future__ import annotations

import json
import logging
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from .errors import InputError
from .orientations import describe, orientation_set
from .section import trace_slice
from .section.minors import face_heights

__all__ = ["evaluate_workspace", "Workspace", "SliceRecord"]

log = logging.getLogger(__name__)

#: Levels of the first scan in z, per orientation.
SCAN_LEVELS = 13
#: Flat faces (planes of >= 4 horizontal cables, where the area jumps) are scanned at
#: their height and this fraction of the z bound's height either side.
FACE_BRACKET = 1e-9
#: Deepest bisection of a quadrature piece (2**-MAX_LEVEL of its height).
MAX_LEVEL = 30
#: The z-extent is bisected to this fraction of tol times the height of the z bound: a
#: flat face of area A_f misplaced by dz changes the volume by A_f dz.
EXTENT_FRACTION = 0.25
#: The quadrature stops (with a warning) beyond this many nodes per piece set.
MAX_EVALUATIONS = 4000
#: Rounds of quadrature, each followed by a search for changes of type between its nodes.
MAX_ROUNDS = 8
#: Pieces narrower than this fraction of the height may join the gaps around them.
NARROW = 1e-3
#: Where a bracket is split (fractions of it), in turn while the tracer fails there.
SPLITS = (0.5, 0.381966, 0.618034, 0.25, 0.75)
#: A change of cross-section type between non-empty ones is bracketed until the change
#: of area across it times its width is below this fraction of tol times the volume.
JUMP_FRACTION = 0.02


@dataclass(frozen=True)
class SliceRecord:
    """A cross-section kept by the workspace: loops in world coordinates.

    ``orientation_id`` is -1 for the orientation-set workspace (the intersection).
    ``loops`` is a tuple of (points (k, 2) [m], hole, combinations (k,) str).
    """

    orientation_id: int
    z: float
    area: float
    loops: tuple
    dangling: int = 0  # boundary pieces the tracer could not close (0 when consistent)


def _record(j: int, sl) -> SliceRecord:
    loops = []
    for lp in sl.loops:
        pts, combos = [], []
        for arc in lp.arcs:
            pts.append(arc.points[:-1])
            label = "-".join(str(c) for c in arc.combination) if arc.kind != "bound" else "bound"
            combos.extend([label] * (len(arc.points) - 1))
        loops.append((np.concatenate(pts), bool(lp.hole), np.array(combos, dtype=object)))
    return SliceRecord(j, float(sl.z), float(sl.area), tuple(loops), int(sl.dangling))


def _geometry(rec: SliceRecord):
    """Shapely geometry of a slice (outer loops minus holes)."""
    import shapely

    outers = [shapely.Polygon(p) for p, hole, _ in rec.loops if not hole and len(p) >= 3]
    holes = [shapely.Polygon(p) for p, hole, _ in rec.loops if hole and len(p) >= 3]
    g = shapely.union_all([shapely.make_valid(o) for o in outers]) if outers else shapely.Polygon()
    if holes:
        g = g.difference(shapely.union_all([shapely.make_valid(h) for h in holes]))
    return g


def _geometry_record(z: float, geom) -> SliceRecord:
    import shapely

    loops = []
    for poly in getattr(geom, "geoms", [geom]):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        ext = shapely.geometry.polygon.orient(poly, 1.0)
        loops.append((np.asarray(ext.exterior.coords)[:-1], False, np.array(["set"] * (len(ext.exterior.coords) - 1), dtype=object)))
        for ring in ext.interiors:
            loops.append((np.asarray(ring.coords)[:-1], True, np.array(["set"] * (len(ring.coords) - 1), dtype=object)))
    return SliceRecord(-1, float(z), float(geom.area), tuple(loops))


def _trace_task(args):
    robot, z, R, j, prune = args
    return j, z, _record(j, trace_slice(robot, z, R, prune=prune))


@dataclass
class Workspace:
    """Result of :func:`evaluate_workspace` (volumes [m³], lengths [m], areas [m²])."""

    robot: str
    orientations: np.ndarray  # (n, 3, 3)
    tol: float
    volume: float  # of the orientation-set workspace
    volume_error: float  # estimate
    orientation_volumes: np.ndarray  # (n,)
    z_range: tuple | None  # of the set workspace; None when empty
    orientation_z_ranges: list  # per orientation, (zlo, zhi) or None
    profile: dict  # "z": (k,), "area": (k,) of the set, "orientation_area": (k, n)
    centroid: np.ndarray | None
    bbox: np.ndarray | None  # (2, 3)
    components: int
    holes: int
    mean_margin: float | None
    task_box: np.ndarray | None = None
    task_box_fits: bool | None = None
    task_box_scale: float | None = None
    slices: list = field(default_factory=list)  # SliceRecord, sorted by (orientation_id, z)
    evaluations: int = 0
    seconds: float = 0.0

    @property
    def empty(self) -> bool:
        return self.volume <= 0

    def summary(self) -> dict:
        """JSON-ready summary (the CLI's ``--json``)."""
        out = {
            "robot": self.robot,
            "volume": self.volume,
            "volume_error": self.volume_error,
            "z_range": list(self.z_range) if self.z_range else None,
            "slices": len(self.profile["z"]),  # cross-section heights of the quadrature
            "evaluations": self.evaluations,
            "components": self.components,
            "holes": self.holes,
            "centroid": None if self.centroid is None else self.centroid.tolist(),
            "bbox": None if self.bbox is None else self.bbox.tolist(),
            "mean_margin": self.mean_margin,
            "orientations_rpy": describe(self.orientations),
            "orientation_volumes": self.orientation_volumes.tolist(),
            "orientation_z_ranges": [list(r) if r else None for r in self.orientation_z_ranges],
            "tol": self.tol,
            "seconds": self.seconds,
        }
        if self.task_box is not None:
            out.update(task_box=self.task_box.tolist(), task_box_fits=self.task_box_fits, task_box_scale=self.task_box_scale)
        return out

    def slices_frame(self):
        """One row per boundary point: orientation_id, z, loop_id, hole, point_index, x, y, combination.

        ``orientation_id`` -1 is the orientation-set workspace (``combination`` "set");
        ``combination`` is the arc's six cables, e.g. "1-2-3-4-5-7", or "bound".
        """
        import pandas as pd

        cols = {k: [] for k in ("orientation_id", "z", "loop_id", "hole", "point_index", "x", "y", "combination")}
        for rec in self.slices:
            for lid, (pts, hole, combos) in enumerate(rec.loops):
                k = len(pts)
                cols["orientation_id"].append(np.full(k, rec.orientation_id, dtype=np.int32))
                cols["z"].append(np.full(k, rec.z))
                cols["loop_id"].append(np.full(k, lid, dtype=np.int32))
                cols["hole"].append(np.full(k, hole))
                cols["point_index"].append(np.arange(k, dtype=np.int32))
                cols["x"].append(pts[:, 0])
                cols["y"].append(pts[:, 1])
                cols["combination"].append(np.asarray(combos, dtype=object))
        dtypes = {"orientation_id": np.int32, "z": float, "loop_id": np.int32, "hole": bool, "point_index": np.int32,
                  "x": float, "y": float, "combination": object}
        data = {k: (np.concatenate(v) if v else np.zeros(0, dtype=dtypes[k])) for k, v in cols.items()}
        frame = pd.DataFrame(data)
        frame["combination"] = frame["combination"].astype("string")
        return frame

    def to_parquet(self, path) -> None:
        """Write the slices frame with the summary in the file's metadata, atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        from ._files import atomic_path

        table = pa.Table.from_pandas(self.slices_frame(), preserve_index=False)
        meta = dict(table.schema.metadata or {})
        summary = self.summary()
        summary["orientations"] = self.orientations.tolist()
        summary["profile"] = {k: np.asarray(v).tolist() for k, v in self.profile.items()}
        summary["slice_areas"] = [[s.orientation_id, s.z, s.area] for s in self.slices]
        meta[b"cdpr_design.workspace"] = json.dumps(summary).encode()
        with atomic_path(path) as tmp:
            pq.write_table(table.replace_schema_metadata(meta), tmp)

    @classmethod
    def from_parquet(cls, path) -> "Workspace":
        """Read a workspace written by :meth:`to_parquet` (slices and summary)."""
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        raw = (table.schema.metadata or {}).get(b"cdpr_design.workspace")
        if raw is None:
            raise InputError(f"{path}: not a cdpr_design workspace file (no 'cdpr_design.workspace' metadata)")
        s = json.loads(raw)
        frame = table.to_pandas()
        areas = {(int(j), float(z)): a for j, z, a in s["slice_areas"]}
        slices = []
        for (j, z), group in frame.groupby(["orientation_id", "z"], sort=True):
            loops = tuple(
                (g[["x", "y"]].to_numpy(), bool(g["hole"].iloc[0]), g["combination"].to_numpy(dtype=object))
                for _, g in group.sort_values(["loop_id", "point_index"]).groupby("loop_id", sort=True)
            )
            slices.append(SliceRecord(int(j), float(z), areas.get((int(j), float(z)), float("nan")), loops))
        for (j, z), a in areas.items():  # empty slices have no rows
            if a == 0 and not any(r.orientation_id == j and r.z == z for r in slices):
                slices.append(SliceRecord(j, z, 0.0, ()))
        slices.sort(key=lambda r: (r.orientation_id, r.z))
        return cls(
            robot=s["robot"], orientations=np.array(s["orientations"]), tol=s["tol"], volume=s["volume"],
            volume_error=s["volume_error"], orientation_volumes=np.array(s["orientation_volumes"]),
            z_range=tuple(s["z_range"]) if s["z_range"] else None,
            orientation_z_ranges=[tuple(r) if r else None for r in s["orientation_z_ranges"]],
            profile={k: np.array(v) for k, v in s["profile"].items()},
            centroid=None if s["centroid"] is None else np.array(s["centroid"]),
            bbox=None if s["bbox"] is None else np.array(s["bbox"]),
            components=s["components"], holes=s["holes"], mean_margin=s["mean_margin"],
            task_box=None if s.get("task_box") is None else np.array(s["task_box"]),
            task_box_fits=s.get("task_box_fits"), task_box_scale=s.get("task_box_scale"),
            slices=slices, evaluations=s["evaluations"], seconds=s["seconds"],
        )


class _Slicer:
    """Traces and caches cross-sections; batches go to worker processes when asked."""

    def __init__(self, robot, rotations, workers: int, progress=None, prune: bool = False):
        self.robot, self.R, self.workers, self.progress, self.prune = robot, rotations, workers, progress, prune
        self.cache: dict[tuple[int, float], SliceRecord] = {}
        self.pool = ProcessPoolExecutor(max_workers=workers) if workers > 1 else None

    def get(self, tasks):
        """Records for (orientation_id, z) pairs, tracing those not cached."""
        todo = sorted({(j, float(z)) for j, z in tasks if (j, float(z)) not in self.cache})
        args = [(self.robot, z, self.R[j], j, self.prune) for j, z in todo]
        results = self.pool.map(_trace_task, args, chunksize=max(1, len(args) // (4 * self.workers))) if self.pool else map(_trace_task, args)
        for j, z, rec in results:
            self.cache[(j, z)] = rec
            if self.progress:
                self.progress(len(self.cache))
        return [self.cache[(j, float(z))] for j, z in tasks]

    def close(self):
        if self.pool:
            self.pool.shutdown()


def _z_bounds(robot, R) -> tuple[float, float]:
    a = robot.base - robot.platform @ R.T
    return float(a[:, 2].min()), float(a[:, 2].max())


def _signature(rec: SliceRecord) -> tuple:
    """Combinatorial type of a cross-section: per loop, whether a hole and its arcs' 6-sets.

    ``()`` when empty.  Between two heights of one type, A(z) is analytic (its corners
    are intersections of the same curves); the quadrature does not integrate across a
    change of type.
    """
    return tuple(sorted(_loop_type(hole, combos) for _, hole, combos in rec.loops))


def _loop_type(hole: bool, combos) -> tuple:
    """(hole, sorted 6-sets of the loop's arcs) from its points' arc labels."""
    runs = [c for k, c in enumerate(combos) if k == 0 or c != combos[k - 1]]
    if len(runs) > 1 and runs[0] == runs[-1]:
        runs.pop()
    return bool(hole), tuple(sorted(runs))


def _set_signature(geom) -> tuple:
    """Type of an orientation-set cross-section: (polygons, holes), ``()`` when empty."""
    if geom.is_empty or geom.area <= 0:
        return ()
    polys = [g for g in getattr(geom, "geoms", [geom]) if g.geom_type == "Polygon" and not g.is_empty]
    return (len(polys), sum(len(g.interiors) for g in polys))


def _resolve(known: dict, brackets: list, probe, dz: float, jump: float) -> bool:
    """Bracket every change of type between consecutive known heights.

    ``known`` maps z [m] to (signature, area [m²]) and gains the bisection's heights;
    ``probe(zs)`` gives those of a batch, None where the tracer could not close a
    cross-section (near degenerate heights, erratically): the bracket is then split
    at the next of ``SPLITS``, and kept as it is when none works.  A bracket (z_a, z_b) is resolved when
    narrower than ``dz`` [m] or, between two non-empty types, when the change of area
    across it times its width is below ``jump`` [m³] (what the trapezoid across it can
    cost); resolved brackets are appended to ``brackets``, and heights later
    found inside one make no new bracket.  Returns whether a new change was found.
    """
    zs = sorted(known)
    todo = [(a, b, 0) for a, b in zip(zs[:-1], zs[1:])
            if known[a][0] != known[b][0] and not any(p <= a and b <= q for p, q in brackets)]
    found = bool(todo)
    while todo:
        done = [b - a <= dz or try_ == len(SPLITS) or
                (known[a][0] and known[b][0] and abs(known[b][1] - known[a][1]) * (b - a) <= jump)
                for a, b, try_ in todo]
        brackets += [t[:2] for t, d in zip(todo, done) if d]
        wide = [t for t, d in zip(todo, done) if not d]
        mids = [a + SPLITS[try_] * (b - a) for a, b, try_ in wide]
        todo = []
        for (a, b, try_), m, got in zip(wide, mids, probe(mids)):
            if got is None:  # try another height
                todo.append((a, b, try_ + 1))
                continue
            known[m] = got
            todo += [(a, m, 0)] * (got[0] != known[a][0]) + [(m, b, 0)] * (got[0] != known[b][0])
    return found


def _ranges(known: dict, brackets: list) -> tuple[list, list]:
    """Non-empty z-intervals and the gaps inside them, from resolved brackets.

    An interval ends on the non-empty side of an empty/non-empty bracket (or at the
    scan's edge); a bracket between two non-empty types is a gap, which the quadrature
    does not enter (it takes the trapezoid across).
    """
    zs = sorted(known)
    if not zs:
        return [], []
    ranges, gaps = [], []
    start = zs[0] if known[zs[0]][0] else None
    for a, b in sorted(brackets):
        if not known[a][0]:
            start = b
        elif not known[b][0]:
            ranges.append((start, a))
            start = None
        else:
            gaps.append((a, b))
    if start is not None:
        ranges.append((start, zs[-1]))
    return ranges, gaps


def _merge(intervals: list) -> list:
    """Union of sorted (a, b) intervals that overlap or touch, as disjoint intervals."""
    out = []
    for a, b in intervals:
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _join(gaps: list, flat: list, value, jump: np.ndarray) -> list:
    """Intervals the trapezoid takes: the brackets' gaps and the flat narrow pieces,
    touching ones joined while the chord across the joined interval passes within
    ``jump / width`` of the values at its inner ends (so joining adds at most ``jump``
    [m³] to each integral).  A run of touching intervals that fails is split at its
    worst inner end: the chord never spans a face or the end of an orientation's
    z-extent, where an area jumps.  ``value(z) -> (q,)``; ``gaps`` disjoint and sorted.
    """
    parts = sorted(gaps + flat)
    runs: list[list] = []
    for a, b in parts:
        if runs and a <= runs[-1][-1][1]:
            runs[-1].append((a, b))
        else:
            runs.append([(a, b)])
    out = []

    def take(run):
        a, b = run[0][0], run[-1][1]
        if len(run) > 1:
            fa, fb = value(a), value(b)
            cost = [np.abs(value(q) - fa - (fb - fa) * (q - a) / (b - a)) * (b - a) for _, q in run[:-1]]
            miss = [np.max(np.where(c > jump, c / np.maximum(jump, 1e-300), 0.0)) for c in cost]
            k = int(np.argmax(miss))
            if miss[k] > 0:
                take(run[:k + 1])
                take(run[k + 1:])
                return
        out.append((a, b))

    for run in runs:
        take(run)
    return sorted(out)


def _simpson(slicer: _Slicer, n: int, pieces: list, tol: float, integrand, drive: int | None = None) -> tuple:
    """Adaptive Simpson with Richardson correction of a vector integrand over z pieces.

    Each piece [a, b] is mapped by ``z = a + (b - a)(1 - cos(π t))/2``, t in [0, 1],
    which smooths the square-root behaviour of A(z) at the ends of a piece (where a
    face appears or the workspace closes).  ``integrand(z) -> (q,)`` reads cached
    slices; its first ``drive`` components (default all) drive the refinement, the
    others (moments) are integrated on the same nodes.  Returns (integral (q,), error
    estimate (q,), z nodes).
    """
    def zt(piece, t):
        a, b = piece
        return a + (b - a) * (1 - np.cos(np.pi * t)) / 2

    def jac(piece, t):
        a, b = piece
        return (b - a) * np.pi / 2 * np.sin(np.pi * t)

    cache: dict[tuple, np.ndarray] = {}

    def need(keys):
        keys = [k for k in keys if k not in cache]
        zs = sorted({zt(pieces[p], t) for p, t in keys})
        slicer.get([(j, z) for z in zs for j in range(n)])
        for p, t in keys:
            cache[(p, t)] = integrand(zt(pieces[p], t)) * jac(pieces[p], t)

    segs = [(p, 0.0, 1.0) for p in range(len(pieces))]
    level = {s: 0 for s in segs}

    def points(seg):
        p, a, b = seg
        return [(p, a + (b - a) * f) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]

    need([k for s in segs for k in points(s)])

    def estimate(seg):
        f0, f1, f2, f3, f4 = (cache[k] for k in points(seg))
        h = seg[2] - seg[1]
        s1 = h / 6 * (f0 + 4 * f2 + f4)
        s2 = h / 12 * (f0 + 4 * f1 + 2 * f2 + 4 * f3 + f4)
        return s2 + (s2 - s1) / 15, np.abs(s2 - s1) / 15

    while True:
        est = {s: estimate(s) for s in segs}
        total = sum(e[0] for e in est.values())
        err = sum(e[1] for e in est.values())
        q = drive if drive is not None else len(total)
        goal = tol * np.maximum(np.abs(total[:q]), 1e-300)
        if np.all(err[:q] <= goal):
            break
        if len(cache) > MAX_EVALUATIONS:
            log.warning("volume quadrature stopped at %d nodes (estimated relative error %.2g > tol %.2g)",
                        len(cache), float(np.max(err[:q] / np.maximum(np.abs(total[:q]), 1e-300))), tol)
            break
        # refine the segments carrying the largest errors, until the rest fits the goal
        order = sorted(segs, key=lambda s: -float(np.max(est[s][1][:q] / goal)))
        refine, rest = [], err[:q].copy()
        for s in order:
            if np.all(rest <= 0.5 * goal):
                break
            if level[s] < MAX_LEVEL:
                refine.append(s)
            rest = rest - est[s][1][:q]
        if not refine:
            break
        new = []
        for p, a, b in refine:
            m = 0.5 * (a + b)
            new += points((p, a, m)) + points((p, m, b))
        need(new)
        for s in refine:
            p, a, b = s
            m = 0.5 * (a + b)
            segs.remove(s)
            for t in ((p, a, m), (p, m, b)):
                segs.append(t)
                level[t] = level[s] + 1
    nodes = sorted({zt(pieces[p], t) for p, t in cache})
    return total, err, nodes


#: Cable counts from which cross-sections are pruned by default (hundreds of curves).
PRUNE_FROM_M = 10


def evaluate_workspace(robot, orientations=None, *, tol: float = 1e-4, z_range=None, task_box=None, workers: int = 1,
                       margin_samples: int = 64, seed: int = 0, progress=None, prune: bool | None = None) -> Workspace:
    """Volume and shape of the wrench-closure workspace over an orientation set.

    Parameters
    ----------
    robot : Robot
    orientations : rotation (3, 3), stack (n, 3, 3), or a named set (see
        :mod:`cdpr_design.orientations`, e.g. ``"tilt:10"``); identity by default.
    tol : float
        Relative tolerance of the volumes (the quadrature's error estimate) and of the
        z-extent (times the height of the exact z bound).
    z_range : (zmin, zmax) [m], optional
        Restrict to these heights (default: the exact bound, from the anchors).
    task_box : (xmin, xmax, ymin, ymax, zmin, zmax) [m], optional
        Report whether it lies inside the set workspace and the largest scale factor
        about its centre for which it does (minimised over heights: the traced ones,
        then a golden-section search around the binding one).
    workers : int
        Cross-sections traced in this many processes (results identical to 1).
    margin_samples : int
        Positions sampled (seeded) for the mean closure margin; 0 skips it.
    progress : callable(n_traced), optional
    prune : bool, optional
        Passed to :func:`~cdpr_design.section.trace_slice`; default True from
        ``PRUNE_FROM_M`` cables (exhaustive arrangements of hundreds of curves take
        seconds to minutes per cross-section; pruned ones agreed with them to ~1e-9
        relative on SEGESTA and a perturbed 10-cable robot).

    Returns
    -------
    Workspace
    """
    t0 = time.perf_counter()
    if not (np.isfinite(tol) and 0 < tol < 1):
        raise InputError(f"tol must satisfy 0 < tol < 1, got {tol}")
    if int(workers) != workers or workers < 1:
        raise InputError(f"workers must be an integer >= 1, got {workers}")
    Rs = orientation_set(orientations)
    n = len(Rs)
    zb = np.array([_z_bounds(robot, R) for R in Rs])
    lo, hi = float(zb[:, 0].min()), float(zb[:, 1].max())
    if z_range is not None:
        if len(z_range) != 2 or not np.all(np.isfinite(z_range)) or z_range[0] >= z_range[1]:
            raise InputError(f"z_range must be finite (zmin, zmax) with zmin < zmax, got {z_range}")
        lo, hi = max(lo, float(z_range[0])), min(hi, float(z_range[1]))
    box = None
    if task_box is not None:
        box = np.asarray(task_box, dtype=float)
        if box.shape != (6,) or not np.all(np.isfinite(box)) or np.any(box[0::2] > box[1::2]):
            raise InputError(f"task_box must be (xmin, xmax, ymin, ymax, zmin, zmax) with min <= max, got {task_box}")
    slicer = _Slicer(robot, Rs, int(workers), progress, robot.m >= PRUNE_FROM_M if prune is None else bool(prune))
    try:
        geoms: dict[float, object] = {}

        def set_geometry(z):
            if z not in geoms:
                recs = slicer.get([(j, z) for j in range(n)])
                g = _geometry(recs[0])
                for r in recs[1:]:
                    g = g.intersection(_geometry(r)) if not g.is_empty else g
                geoms[z] = g
            return geoms[z]

        dz = EXTENT_FRACTION * tol * (hi - lo)
        levels = list(np.linspace(lo, hi, SCAN_LEVELS)) if hi > lo else []
        if levels:  # flat faces are known events: bracket them at once, FACE_BRACKET either side
            eps = FACE_BRACKET * (hi - lo)
            faces = {c for R in Rs for c, _ in face_heights(robot, R) if lo + eps < c < hi - eps}
            levels = sorted(set(levels) | {c + d for c in faces for d in (-eps, 0.0, eps)})
        slicer.get([(j, z) for j in range(n) for z in levels])  # one batch

        def set_probe(zs):
            recs = slicer.get([(j, z) for z in zs for j in range(n)])  # one batch
            bad = {r.z for r in recs if r.dangling}
            return [None if z in bad else (_set_signature(set_geometry(z)), set_geometry(z).area) for z in zs]

        # the type and area of each orientation's cross-section, and of the set's
        # (which has changes of its own: it can be empty where no orientation is)
        probes = [lambda zs, j=j: [None if r.dangling else (_signature(r), r.area) for r in slicer.get([(j, z) for z in zs])]
                  for j in range(n)]
        probes += [set_probe] if n > 1 else []
        known = [{z: got for z, got in zip(levels, probe(levels)) if got is not None} for probe in probes]
        brackets = [[] for _ in probes]
        # what a gap may cost: a fraction of tol times the volume the scan sees
        jumps = [JUMP_FRACTION * tol * (hi - lo) / max(len(levels) - 1, 1) * sum(a for _, a in k.values()) for k in known]
        jump_of = np.array(jumps[:n] + jumps[-1:])  # of each integrand: orientations, set

        def integrand(z):
            recs = slicer.get([(j, z) for j in range(n)])
            g = set_geometry(z) if n > 1 else None
            area = g.area if n > 1 else recs[0].area
            if area > 0:
                c = (g if g is not None else _geometry(recs[0])).centroid
                cx, cy = c.x, c.y
            else:
                cx = cy = 0.0
            return np.array([r.area for r in recs] + [area, area * cx, area * cy, area * z])

        # integrate between the changes of type found so far; the nodes may reveal
        # more (a type that the scan stepped over): bracket them and integrate again
        total, err, nodes, ranges = np.zeros(n + 4), np.zeros(n + 4), [], [[] for _ in probes]
        for rounds in range(MAX_ROUNDS + 1):
            changed = [_resolve(k, b, probe, dz, jump) for k, b, probe, jump in zip(known, brackets, probes, jumps)]
            if rounds and not any(changed):
                break
            if rounds == MAX_ROUNDS:
                log.warning("volume quadrature: changes of cross-section type still found after %d rounds", rounds)
                break
            ranges, gaps = zip(*[_ranges(k, b) for k, b in zip(known, brackets)]) if levels else (ranges, [])
            gaps = _merge(sorted(g for gs in gaps for g in gs))
            breaks = sorted({z for rs in ranges for r in rs for z in r} | {z for g in gaps for z in g})
            pieces = [(a, b) for a, b in zip(breaks[:-1], breaks[1:]) if b > a and (a, b) not in gaps and
                      any(any(r[0] <= 0.5 * (a + b) <= r[1] for r in rs) for rs in ranges)]
            # narrow pieces across which the areas barely change join the gaps (clusters of
            # changes next to degenerate heights): the trapezoid across the whole cluster
            flat = [(a, b) for a, b in pieces if b - a <= NARROW * (hi - lo) and
                    np.all(np.abs(integrand(b) - integrand(a))[:n + 1] * (b - a) <= jump_of)]
            pieces = [p for p in pieces if p not in flat]
            gaps = _join(gaps, flat, lambda z: integrand(z)[:n + 1], jump_of)
            if pieces:
                total, err, nodes = _simpson(slicer, n, pieces, tol, integrand, drive=n + 1)
            for a, b in gaps:
                ends = integrand(a), integrand(b)
                total = total + 0.5 * (b - a) * (ends[0] + ends[1])
                err = err + np.abs(ends[1] - ends[0]) * (b - a)
            nodes = sorted(set(nodes) | {z for g in gaps for z in g})
            for z in nodes:
                for k in range(len(probes)):
                    got = probes[k]([z])[0] if z not in known[k] else None  # traced by the quadrature
                    if got is not None:
                        known[k][z] = got
        volume = float(total[n])
        # what the z-extent's brackets leave: the area on the non-empty side times the width
        for k, brs in enumerate(brackets):
            for a, b in brs:
                if not (known[k][a][0] and known[k][b][0]):
                    err[[min(k, n), n]] += abs(known[k][b][1] - known[k][a][1]) * (b - a)
        # set workspace slices (intersections) at every node
        records = sorted(slicer.cache.values(), key=lambda r: (r.orientation_id, r.z))
        set_records = []
        if n > 1:
            for z in nodes:
                set_records.append(_geometry_record(z, set_geometry(z)))
        else:
            set_records = [SliceRecord(-1, r.z, r.area, r.loops) for r in records if r.z in set(nodes)]
        areas = np.array([[slicer.cache[(j, z)].area for j in range(n)] for z in nodes]).reshape(len(nodes), n)
        set_area = np.array([r.area for r in set_records])
        nonempty = [r for r in set_records if r.area > 0]
        z_set = (min(r.z for r in nonempty), max(r.z for r in nonempty)) if nonempty else None
        centroid = (total[n + 1:n + 4] / volume) if volume > 0 else None
        bbox = None
        if nonempty:
            pts = np.concatenate([p for r in nonempty for p, _, _ in r.loops])
            bbox = np.array([[pts[:, 0].min(), pts[:, 1].min(), z_set[0]], [pts[:, 0].max(), pts[:, 1].max(), z_set[1]]])
        components, holes = _topology(set_records, ranges[-1])
        margin = _mean_margin(robot, Rs, set_records, margin_samples, seed) if margin_samples and nonempty else None
        fits = scale = None
        if box is not None:
            fits, scale = _task_box(box, set_geometry, nodes, ranges[-1])
        return Workspace(
            robot=robot.name, orientations=Rs, tol=tol, volume=max(volume, 0.0), volume_error=float(err[n]),
            orientation_volumes=np.maximum(total[:n], 0.0),
            z_range=z_set, orientation_z_ranges=[(min(r[0] for r in rs), max(r[1] for r in rs)) if rs else None for rs in ranges[:n]],
            profile={"z": np.array(nodes), "area": set_area, "orientation_area": areas},
            centroid=centroid, bbox=bbox, components=components, holes=holes, mean_margin=margin,
            task_box=box, task_box_fits=fits, task_box_scale=scale,
            slices=sorted(records + set_records, key=lambda r: (r.orientation_id, r.z)) if n > 1 else records,
            evaluations=len(slicer.cache), seconds=time.perf_counter() - t0,
        )
    finally:
        slicer.close()


def _topology(records, ranges) -> tuple[int, int]:
    """3-D components and holes from slice connectivity.

    Loops of consecutive slices are connected when they overlap, or, inside one
    non-empty z-interval of ``ranges``, when they are of one type that no other loop of
    either slice has: between heights where the type does not change the loops deform
    continuously (a thin tip can move sideways by more than its width between them).
    """
    import shapely

    parent: dict = {}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    counts = []
    for want_hole in (False, True):
        parent.clear()
        prev, z_prev = [], None
        for k, rec in enumerate(sorted(records, key=lambda r: r.z)):
            polys = [(k, i, shapely.Polygon(p), _loop_type(hole, c)) for i, (p, hole, c) in enumerate(rec.loops)
                     if hole == want_hole and len(p) >= 3]
            for key in polys:
                parent[key[:2]] = key[:2]
            kinds = [a[3] for a in polys + prev]
            along = z_prev is not None and any(lo <= z_prev and rec.z <= hi for lo, hi in ranges)
            for a in polys:
                for b in prev:
                    if a[2].intersects(b[2]) or (along and a[3] == b[3] and kinds.count(a[3]) == 2):
                        ra, rb = find(a[:2]), find(b[:2])
                        if ra != rb:
                            parent[ra] = rb
            prev, z_prev = polys, rec.z
        counts.append(len({find(k) for k in parent}))
    return counts[0], counts[1]


def _mean_margin(robot, Rs, set_records, samples: int, seed: int) -> float | None:
    """Mean over positions sampled uniformly in the set workspace of min_j margin_j."""
    import shapely

    from .closure import closure_margin

    recs = [r for r in set_records if r.area > 0]
    if not recs:
        return None
    rng = np.random.default_rng(seed)
    w = np.array([r.area for r in recs])
    picks = rng.choice(len(recs), size=samples, p=w / w.sum())
    pts = []
    for k in picks:
        g = _geometry(recs[k]) if recs[k].orientation_id == -1 else None
        g = g if g is not None and not g.is_empty else shapely.MultiPolygon([shapely.Polygon(p) for p, h, _ in recs[k].loops if not h])
        x0, y0, x1, y1 = g.bounds
        for _ in range(1000):
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            if g.contains(shapely.Point(x, y)):
                pts.append((x, y, recs[k].z))
                break
    if not pts:
        return None
    pts = np.array(pts)
    margins = np.min([closure_margin(robot, pts, R) for R in Rs], axis=0)
    return float(np.mean(margins))


def _rect_scale(geom, c: np.ndarray, h: np.ndarray) -> float:
    """Largest t with the rectangle ``c ± t h`` [m] inside ``geom`` (0 if c is not inside).

    The smallest distance, in the norm ``max(|dx| / h_x, |dy| / h_y)``, from c to the
    segments of the boundary (a convex piecewise-linear function on each segment:
    its minimum is at an end or where the two terms are equal).
    """
    import shapely

    if geom.is_empty or not geom.contains(shapely.Point(*c)):
        return 0.0
    rings = [r for poly in getattr(geom, "geoms", [geom]) if poly.geom_type == "Polygon"
             for r in (poly.exterior, *poly.interiors)]
    q = [(np.asarray(r.coords) - c) / h for r in rings]
    p0 = np.concatenate([x[:-1] for x in q])
    d = np.concatenate([np.diff(x, axis=0) for x in q])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.column_stack([np.zeros(len(d)), np.ones(len(d)),
                             (p0[:, 1] - p0[:, 0]) / (d[:, 0] - d[:, 1]), (-p0[:, 1] - p0[:, 0]) / (d[:, 0] + d[:, 1])])
    t = np.clip(np.nan_to_num(t, nan=0.0, posinf=0.0, neginf=0.0), 0.0, 1.0)
    pts = p0[:, None, :] + t[..., None] * d[:, None, :]
    return float(np.abs(pts).max(axis=-1).min())


#: Golden-section steps refining the task box's binding height (the bracket shrinks
#: by 0.618 per step).
GOLDEN_STEPS = 20


def _task_box(box: np.ndarray, geometry, heights, ranges) -> tuple[bool, float]:
    """Whether the task box fits, and the largest scale about its centre that does.

    With f(z) the largest scale of the box's rectangle inside the set cross-section at
    z (0 outside the workspace), the largest scale is ``inf_z max(f(z), |z - c_z| / h_z)``
    (c the box's centre, h its half-sizes [m]).  Outside the non-empty ``ranges`` it is
    the distance term; inside, it is minimised over the traced ``heights``, then by a
    golden-section search between the neighbours of the best one (``geometry(z)``
    traces what it needs).
    """
    c = (box[0::2] + box[1::2]) / 2
    h = np.maximum((box[1::2] - box[0::2]) / 2, 1e-12 * max(float(np.abs(box).max()), 1.0))
    inside = [r for r in ranges if r[0] <= c[2] <= r[1]]
    if not inside:
        return False, 0.0
    lo, hi = inside[0]
    best = min(c[2] - lo, hi - c[2]) / h[2]  # just outside the workspace

    def psi(z):
        return max(_rect_scale(geometry(z), c[:2], h[:2]), abs(z - c[2]) / h[2])

    zs = sorted({lo, hi, *(z for z in heights if lo <= z <= hi)})
    vals = [psi(z) for z in zs]
    k = int(np.argmin(vals))
    a, b = zs[max(k - 1, 0)], zs[min(k + 1, len(zs) - 1)]
    g = (np.sqrt(5) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = psi(x1), psi(x2)
    for _ in range(GOLDEN_STEPS):
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - g * (b - a)
            f1 = psi(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (b - a)
            f2 = psi(x2)
    scale = min(best, vals[k], f1, f2)
    return bool(scale > 1), float(scale)
