"""The values of the WFW: what its tracers and volumes return.

- :class:`WfwArc`: a piece of an exact cross-section's boundary, labelled with its term.
- :class:`WfwLoop`: a closed loop of arcs.
- :class:`WfwSlice`: a cross-section, exact (loops of arcs) or row-wise.
- :class:`WfwVolume`: a volume and its profile.

All of them are importable from :mod:`cdpr_design.wfw`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["WfwArc", "WfwLoop", "WfwSlice", "WfwVolume"]


@dataclass(frozen=True)
class WfwArc:
    """A piece of a WFW cross-section's boundary: one term, one sign pattern."""

    points: (
        np.ndarray
    )  # (k, 2) world [m], travel order (inside on the left); ends are corners or kinks
    kind: str  # "facet" or "bound"
    orientation: int = 0  # index of the orientation in the traced set
    cables: tuple = ()  # the 5-subset, 1-based cable numbers
    side: int = 0  # +1 or -1: which of the facet's two planes
    vertex: tuple = ()  # (6,) signs of the required box's vertex on the facet (0: the box is flat
    # there) (m,) signs of n · w_j (0 for the cables of the subset and those of fixed tension)
    signs: tuple = ()
    term: int = -1  # term id (:mod:`.terms`)

    @property
    def label(self) -> str:
        """The term as text: "1-2-3-4-5+" (and "@o" for orientation o > 0), or "bound"."""
        if self.kind == "bound":
            return "bound"
        head = "-".join(str(c) for c in self.cables) + ("+" if self.side > 0 else "-")
        return head + (f"@{self.orientation}" if self.orientation else "")

    @property
    def key(self) -> tuple:
        """(label, vertex, signs): what makes the piece's function."""
        return (self.label, self.vertex, self.signs)

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "label": self.label,
            "orientation": self.orientation,
            "cables": list(self.cables),
            "side": self.side,
            "vertex": list(self.vertex),
            "signs": list(self.signs),
            "points": np.round(self.points, 12).tolist(),
        }


@dataclass(frozen=True)
class WfwLoop:
    """A closed boundary loop of a WFW cross-section:
    counter-clockwise outer boundary, or clockwise hole."""

    points: np.ndarray  # (k, 2) world [m], the arcs' points in travel order (first != last)
    hole: bool
    area: float  # signed [m^2] (negative for holes)
    moments: np.ndarray  # (∬ x dA, ∬ y dA) [m^3], signed as area
    arcs: tuple
    area_error: float = 0.0
    closed: bool = True

    def to_dict(self) -> dict:
        return {
            "hole": self.hole,
            "area": self.area,
            "points": np.round(self.points, 12).tolist(),
            "arcs": [a.to_dict() for a in self.arcs],
        }


@dataclass(frozen=True)
class WfwSlice:
    """A WFW cross-section at height z (one orientation)."""

    z: float  # [m]
    rotation: np.ndarray  # (3, 3), or (n, 3, 3) for an orientation set
    area: float  # [m^2]
    area_error: float  # estimated absolute error [m^2]
    geometry: object  # shapely (Multi)Polygon through the computed rows, for drawing [m]
    seed: str  # "wcw" (inside the exact WCW cross-section) or "bounds"
    wcw: object  # the WCW Slice (seed "wcw"), else None
    bounds: tuple  # (xmin, xmax, ymin, ymax) [m]
    y_range: tuple | None  # (ymin, ymax) of the WFW [m], None when empty
    events: tuple  # heights y [m] where the number of intervals per row changes
    rows: dict = field(repr=False)  # y -> (k, 2) intervals [m]
    pieces: tuple = ()  # (ylo, yhi, intervals per row) between events [m]
    touches_bounds: bool = False
    evaluations: int = 0  # margin evaluations
    seconds: float = 0.0
    # "rows" (this module) or "arcs" (the exact boundary, :mod:`~cdpr_design.wfw.trace`)
    method: str = "rows"
    loops: tuple = ()  # arcs: WfwLoop (counter-clockwise outer boundaries, clockwise holes)
    unclosed: int = 0  # arcs: boundary loops that did not close (0 when consistent)
    cover: dict | None = (
        None  # arcs: the certified cover's figures (cells, certified, unresolved, ...)
    )
    context: object = field(
        default=None, repr=False, compare=False
    )  # arcs: the terms (:class:`.trace.Plane`)

    def dense_geometry(self, tol: float | None = None):
        """The polygon of an exact cross-section with its chords within ``tol`` [m] of the
        arcs (default 1e-9 of the bounds' size); for rows, :attr:`geometry`."""
        if self.method != "arcs" or self.context is None:
            return self.geometry
        return self.context.dense_geometry(self, tol)

    @property
    def empty(self) -> bool:
        return self.area <= 0

    @property
    def arcs(self) -> tuple:
        """Every loop's arcs (arcs method)."""
        return tuple(a for lp in self.loops for a in lp.arcs)

    @property
    def moments(self) -> np.ndarray | None:
        """First moments (∬ x dA, ∬ y dA) [m^3] on the exact arcs (arcs method), else None."""
        if self.method != "arcs":
            return None
        return np.sum([lp.moments for lp in self.loops], axis=0) if self.loops else np.zeros(2)

    @property
    def centroid(self) -> np.ndarray | None:
        """(x, y) [m] of the centroid (arcs method, non-empty), else None."""
        m = self.moments
        return None if m is None or self.area <= 0 else m / self.area

    @property
    def n_components(self) -> int:
        return sum(not lp.hole for lp in self.loops)

    @property
    def n_holes(self) -> int:
        return sum(lp.hole for lp in self.loops)

    @property
    def wcw_area(self) -> float | None:
        return None if self.wcw is None else float(self.wcw.area)


@dataclass(frozen=True)
class WfwVolume:
    """Volume and profile of the WFW at one orientation or over an orientation set."""

    volume: float  # [m^3]
    volume_error: float  # estimated absolute error [m^3]
    z_range: tuple | None  # (zmin, zmax) of the non-empty cross-sections [m]
    profile: dict = field(
        repr=False
    )  # "z" (k,), "area" (k,), "wcw_area" (k,) at the quadrature's nodes
    slices: dict = field(repr=False)  # z -> WfwSlice
    seed: str = "wcw"
    tol: float = 1e-6
    evaluations: int = 0  # cross-sections computed
    seconds: float = 0.0
    method: str = "rows"  # "arcs" (exact cross-sections, :mod:`.evaluate`) or "rows"
    centroid: np.ndarray | None = None  # (x, y, z) [m] (arcs), None when empty or rows
    unclosed: int = 0  # arcs: boundary loops that did not close, over every cross-section

    @property
    def empty(self) -> bool:
        return self.volume <= 0

    def summary(self) -> dict:
        """JSON-ready figures."""
        return {
            "wrench_feasible_volume": self.volume,
            "wrench_feasible_volume_error": self.volume_error,
            "wrench_feasible_z_range": list(self.z_range) if self.z_range else None,
            "wrench_feasible_seed": self.seed,
            "wrench_feasible_cross_sections": self.evaluations,
            "wrench_feasible_seconds": self.seconds,
            "wrench_feasible_method": self.method,
            "wrench_feasible_centroid": None
            if self.centroid is None
            else [float(c) for c in self.centroid],
            "wrench_feasible_unclosed": self.unclosed,
        }
