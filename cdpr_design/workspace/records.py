"""What the evaluator returns: cross-section records and the :class:`Workspace` (parquet I/O)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from .._files import atomic_path
from ..errors import InputError
from ..orientations import describe

__all__ = ["SliceRecord", "Workspace", "record", "geometry"]


@dataclass(frozen=True)
class SliceRecord:
    """A cross-section kept by the workspace: loops in world coordinates.

    ``orientation_id`` is -1 for the orientation-set workspace (the intersection).
    ``loops`` is a tuple of (points (k, 2) [m], hole, labels (k,) str): each point's
    arc, by its six cables ("1-2-3-4-5-7", "bound"); on an orientation-set
    cross-section followed by the orientation whose curve it is ("1-2-3-4-5-7@3").

    Attributes
    ----------
    orientation_id : int
    z : float
    area : float
    loops : tuple
    dangling : int
        Boundary pieces the tracer could not close (0 when consistent)
    moments : tuple | None
        (∬ x dA, ∬ y dA) [m^3] on the exact arcs; None: from the loops' polygons
    """

    orientation_id: int
    z: float
    area: float
    loops: tuple
    dangling: int = 0  # boundary pieces the tracer could not close (0 when consistent)
    moments: tuple | None = (
        None  # (∬ x dA, ∬ y dA) [m^3] on the exact arcs; None: from the loops' polygons
    )


def record(j: int, sl) -> SliceRecord:
    """The record of a traced :class:`~cdpr_design.section.Slice` as orientation ``j``."""
    loops = []
    for lp in sl.loops:
        pts, combos = [], []
        for arc in lp.arcs:
            pts.append(arc.points[:-1])
            label = "-".join(str(c) for c in arc.combination) if arc.kind != "bound" else "bound"
            if j < 0 and arc.kind != "bound":
                label += f"@{arc.orientations[0]}"
            combos.extend([label] * (len(arc.points) - 1))
        loops.append((np.concatenate(pts), bool(lp.hole), np.array(combos, dtype=object)))
    return SliceRecord(
        j,
        float(sl.z),
        float(sl.area),
        tuple(loops),
        int(sl.dangling),
        tuple(float(x) for x in sl.moments),
    )


def geometry(rec: SliceRecord):
    """Shapely geometry of a slice (outer loops minus holes)."""
    import shapely

    outers = [shapely.Polygon(p) for p, hole, _ in rec.loops if not hole and len(p) >= 3]
    holes = [shapely.Polygon(p) for p, hole, _ in rec.loops if hole and len(p) >= 3]
    g = shapely.union_all([shapely.make_valid(o) for o in outers]) if outers else shapely.Polygon()
    if holes:
        g = g.difference(shapely.union_all([shapely.make_valid(h) for h in holes]))
    return g


def moments(rec: SliceRecord) -> tuple:
    """(∬ x dA, ∬ y dA) [m^3] of a slice: the exact ones it carries, else its polygons'."""
    if rec.moments is not None:
        return rec.moments
    if rec.area <= 0:
        return 0.0, 0.0
    c = geometry(rec).centroid
    return rec.area * c.x, rec.area * c.y


def geometry_record(z: float, geom) -> SliceRecord:
    import shapely

    loops = []
    for poly in getattr(geom, "geoms", [geom]):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        ext = shapely.geometry.polygon.orient(poly, 1.0)
        loops.append(
            (
                np.asarray(ext.exterior.coords)[:-1],
                False,
                np.array(["set"] * (len(ext.exterior.coords) - 1), dtype=object),
            )
        )
        for ring in ext.interiors:
            loops.append(
                (
                    np.asarray(ring.coords)[:-1],
                    True,
                    np.array(["set"] * (len(ring.coords) - 1), dtype=object),
                )
            )
    return SliceRecord(-1, float(z), float(geom.area), tuple(loops))


@dataclass
class Workspace:
    """Result of :func:`evaluate_workspace` (volumes [m³], lengths [m], areas [m²]).

    Attributes
    ----------
    robot : str
    orientations : np.ndarray
        (n, 3, 3)
    tol : float
    volume : float
        Of the orientation-set workspace
    volume_error : float
        Estimate
    orientation_volumes : np.ndarray
        (n,); NaN where not computed (``orientation_volumes=False``)
    z_range : tuple | None
        Of the set workspace; None when empty
    orientation_z_ranges : list
        Per orientation, (zlo, zhi) or None
    profile : dict
        "z": (k,), "area": (k,) of the set, "orientation_area": (k, n)
    centroid : np.ndarray | None
    bbox : np.ndarray | None
        (2, 3)
    components : int
    holes : int
    mean_margin : float | None
    task_box : np.ndarray | None
    task_box_fits : bool | None
    task_box_scale : float | None
    slices : list
        SliceRecord, sorted by (orientation_id, z)
    evaluations : int
    seconds : float
    section_terms : object
        The ``section_terms`` asked of the evaluator (not written to files)
    section_integrals, section_errors : np.ndarray | None
        (k,): their integrals over z and error estimates; None when not asked
    """

    robot: str
    orientations: np.ndarray  # (n, 3, 3)
    tol: float
    volume: float  # of the orientation-set workspace
    volume_error: float  # estimate
    orientation_volumes: np.ndarray  # (n,); NaN where not computed (``orientation_volumes=False``)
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
    section_terms: object = None  # the evaluator's section_terms (not written to files)
    section_integrals: np.ndarray | None = None  # (k,) their integrals over z
    section_errors: np.ndarray | None = None  # (k,) their error estimates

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
            "orientation_volumes": [
                v if np.isfinite(v) else None for v in self.orientation_volumes.tolist()
            ],
            "orientation_z_ranges": [list(r) if r else None for r in self.orientation_z_ranges],
            "tol": self.tol,
            "seconds": self.seconds,
        }
        if self.task_box is not None:
            out.update(
                task_box=self.task_box.tolist(),
                task_box_fits=self.task_box_fits,
                task_box_scale=self.task_box_scale,
            )
        return out

    def slices_frame(self):
        """One row per boundary point: orientation_id, z, loop_id, hole, point_index, x, y,
        combination.

        ``orientation_id`` -1 is the orientation-set workspace; ``combination`` is the
        arc's six cables, e.g. "1-2-3-4-5-7", or "bound", on the set's cross-sections
        followed by the orientation whose curve carries the arc ("1-2-3-4-5-7@3").
        """
        import pandas as pd

        cols = {
            k: []
            for k in (
                "orientation_id",
                "z",
                "loop_id",
                "hole",
                "point_index",
                "x",
                "y",
                "combination",
            )
        }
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
        dtypes = {
            "orientation_id": np.int32,
            "z": float,
            "loop_id": np.int32,
            "hole": bool,
            "point_index": np.int32,
            "x": float,
            "y": float,
            "combination": object,
        }
        data = {
            k: (np.concatenate(v) if v else np.zeros(0, dtype=dtypes[k])) for k, v in cols.items()
        }
        frame = pd.DataFrame(data)
        frame["combination"] = frame["combination"].astype("string")
        return frame

    def to_parquet(self, path) -> None:
        """Write the slices frame with the summary in the file's metadata, atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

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
            raise InputError(
                f"{path}: not a cdpr_design workspace file (no 'cdpr_design.workspace' metadata)"
            )
        s = json.loads(raw)
        frame = table.to_pandas()
        areas = {(int(j), float(z)): a for j, z, a in s["slice_areas"]}
        slices = []
        for (j, z), group in frame.groupby(["orientation_id", "z"], sort=True):
            loops = tuple(
                (
                    g[["x", "y"]].to_numpy(),
                    bool(g["hole"].iloc[0]),
                    g["combination"].to_numpy(dtype=object),
                )
                for _, g in group.sort_values(["loop_id", "point_index"]).groupby(
                    "loop_id", sort=True
                )
            )
            slices.append(
                SliceRecord(int(j), float(z), areas.get((int(j), float(z)), float("nan")), loops)
            )
        for (j, z), a in areas.items():  # empty slices have no rows
            if a == 0 and not any(r.orientation_id == j and r.z == z for r in slices):
                slices.append(SliceRecord(j, z, 0.0, ()))
        slices.sort(key=lambda r: (r.orientation_id, r.z))
        return cls(
            robot=s["robot"],
            orientations=np.array(s["orientations"]),
            tol=s["tol"],
            volume=s["volume"],
            volume_error=s["volume_error"],
            orientation_volumes=np.array(
                [np.nan if v is None else v for v in s["orientation_volumes"]], dtype=float
            ),
            z_range=tuple(s["z_range"]) if s["z_range"] else None,
            orientation_z_ranges=[tuple(r) if r else None for r in s["orientation_z_ranges"]],
            profile={k: np.array(v) for k, v in s["profile"].items()},
            centroid=None if s["centroid"] is None else np.array(s["centroid"]),
            bbox=None if s["bbox"] is None else np.array(s["bbox"]),
            components=s["components"],
            holes=s["holes"],
            mean_margin=s["mean_margin"],
            task_box=None if s.get("task_box") is None else np.array(s["task_box"]),
            task_box_fits=s.get("task_box_fits"),
            task_box_scale=s.get("task_box_scale"),
            slices=slices,
            evaluations=s["evaluations"],
            seconds=s["seconds"],
        )
