"""The values of a cross-section: what the tracer builds and what it returns.

- :class:`SliceFrame`: the local coordinates a cross-section is traced in.
- :class:`Component`: an irreducible component of the curves, with the 6-sets on it.
- :class:`Slice`: a traced cross-section, its :class:`SliceLoop` loops of :class:`Arc`
  arcs, and the :class:`Arrangement` they were found in.

:func:`.trace.trace_slice` returns a :class:`Slice`; all of them are importable from
:mod:`cdpr_design.section`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import poly

__all__ = ["SliceFrame", "Component", "Arc", "SliceLoop", "Arrangement", "Slice"]


@dataclass(frozen=True)
class SliceFrame:
    """Local coordinates of a slice: world ``(x, y) = centre + scale * Q (u, v)``.

    Attributes
    ----------
    centre : np.ndarray
        (2,) [m]
    scale : float
        [m]
    angle : float
        [rad]
    z : float
        [m]
    """

    centre: np.ndarray  # (2,) [m]
    scale: float  # [m]
    angle: float  # [rad]
    z: float  # [m]

    @property
    def Q(self) -> np.ndarray:
        c, s = np.cos(self.angle), np.sin(self.angle)
        return np.array([[c, -s], [s, c]])

    def to_world(self, uv) -> np.ndarray:
        """(..., 2) local -> (..., 2) world [m]."""
        return self.centre + self.scale * poly.matvec(uv, self.Q)

    def to_local(self, xy) -> np.ndarray:
        """(..., 2) world [m] -> (..., 2) local."""
        return poly.matvec(np.asarray(xy) - self.centre, self.Q.T) / self.scale

    def to_world3(self, uv) -> np.ndarray:
        """(n, 2) local -> (n, 3) world positions on the plane z [m]."""
        xy = self.to_world(uv).reshape(-1, 2)
        return np.column_stack([xy, np.full(len(xy), self.z)])


@dataclass
class Component:
    """An irreducible real component (line, conic or cubic) in local coordinates.

    Attributes
    ----------
    C : np.ndarray
        (4, 4), normalised
    degree : int
    sets : list
        6-sets (tuples of 0-based cable indices) whose curve contains it
    bound : bool
        A side of the bounding box, not a curve
    orientations : list
        Per 6-set: its orientation's index in the set
    near : int
        How many of the last 6-sets only nearly coincide with it (:data:`.curves.EXACT_TOL`)
    """

    C: np.ndarray  # (4, 4), normalised
    degree: int
    sets: list  # 6-sets (tuples of 0-based cable indices) whose curve contains it
    bound: bool = False  # a side of the bounding box, not a curve
    orientations: list = field(
        default_factory=list
    )  # per 6-set: its orientation's index in the set
    near: int = (
        0  # how many of the last 6-sets only nearly coincide with it (:data:`.curves.EXACT_TOL`)
    )

    @property
    def kind(self) -> str:
        if self.bound:
            return "bound"
        return {1: "line", 2: "conic", 3: "cubic"}.get(self.degree, "point")


@dataclass(frozen=True)
class Arc:
    """A boundary arc: consecutive pieces of one component.

    Attributes
    ----------
    points : np.ndarray
        (k, 2) world [m], travel order (WCW on the left)
    combinations : tuple
        Every 6-set (1-based cable numbers) whose curve contains the arc: those carrying it to
        rounding first (the first is the label), then those nearly coinciding with it
        (:data:`.curves.EXACT_TOL`)
    kind : str
        "line", "conic", "cubic" or "bound"
    orientations : tuple
        Per 6-set: the index of its orientation in the traced set (0 for one rotation)
    near : int
        How many of the last combinations only nearly coincide with the arc
    """

    points: np.ndarray  # (k, 2) world [m], travel order (WCW on the left)
    combinations: tuple  # every 6-set (1-based cable numbers) whose curve contains the arc: those
    # carrying it to rounding first (the first is the label), then those nearly coinciding with it
    # (:data:`.curves.EXACT_TOL`)
    kind: str  # "line", "conic", "cubic" or "bound"
    # per 6-set: the index of its orientation in the traced set (0 for one rotation)
    orientations: tuple = ()
    near: int = 0  # how many of the last combinations only nearly coincide with the arc

    @property
    def curves(self) -> tuple:
        """(orientation index, 6-set) of each of :attr:`combinations`."""
        return tuple(zip(self.orientations or (0,) * len(self.combinations), self.combinations))

    @property
    def combination(self) -> tuple:
        """The first generating 6-set (1-based cable numbers)."""
        return self.combinations[0] if self.combinations else ()


@dataclass(frozen=True)
class SliceLoop:
    """A closed boundary loop: counter-clockwise outer boundary, or clockwise hole.

    Attributes
    ----------
    points : np.ndarray
        (k, 2) world [m], densified on the exact curves, closed (first != last)
    hole : bool
    area : float
        Signed area [m^2] (negative for holes)
    arcs : tuple
    moments : np.ndarray | None
        (∬ x dA, ∬ y dA) [m^3] on the exact arcs, signed as area
    """

    points: np.ndarray  # (k, 2) world [m], densified on the exact curves, closed (first != last)
    hole: bool
    area: float  # signed area [m^2] (negative for holes)
    arcs: tuple
    moments: np.ndarray | None = None  # (∬ x dA, ∬ y dA) [m^3] on the exact arcs, signed as area


@dataclass(frozen=True)
class Arrangement:
    """Everything the tracer built: curves, special points, classified arc pieces.

    Attributes
    ----------
    curves : tuple
        Dicts: kind, combinations, coefficients (local)
    intersections : np.ndarray
        (n, 2) world [m]
    pieces : dict
        Arrays over arc pieces: curve, slab, classification ("boundary", "inside", "outside");
        the boundary pieces only in an arrangement of more than arrangement.CHUNK_PIECES
        pieces
    frame : SliceFrame
    zero_curves : int
        6-sets whose determinant vanishes identically on the plane
    n_components : int
        Curves considered: distinct components, or (pruned) the non-zero curves unfactored
    fit_residual : float
    pruned : bool
        Arranged from the candidate curves (with the completeness checks), not every curve
    """

    curves: tuple  # dicts: kind, combinations, coefficients (local)
    intersections: np.ndarray  # (n, 2) world [m]
    pieces: dict  # arrays over arc pieces: curve, slab, classification ("boundary", "inside",
    # "outside"); the boundary pieces only in an arrangement of more than arrangement.CHUNK_PIECES
    # pieces
    frame: SliceFrame
    zero_curves: int  # 6-sets whose determinant vanishes identically on the plane
    n_components: (
        int  # curves considered: distinct components, or (pruned) the non-zero curves unfactored
    )
    fit_residual: float
    pruned: bool = False  # arranged from the candidate curves, not every curve


@dataclass(frozen=True)
class Slice:
    """A traced cross-section at height z: of the constant-orientation WCW, or of the
    orientation-set workspace (positions in the WCW at every orientation of a stack).

    Attributes
    ----------
    z : float
    rotation : np.ndarray
        (3, 3), or (n, 3, 3) for an orientation-set cross-section
    bounds : tuple
        (xmin, xmax, ymin, ymax) [m]
    area : float
        [m^2]
    loops : tuple
    touches_bounds : bool
    arrangement : Arrangement
    seconds : float
    dangling : int
        Boundary pieces that did not close into a loop (0 when consistent)
    """

    z: float
    rotation: np.ndarray  # (3, 3), or (n, 3, 3) for an orientation-set cross-section
    bounds: tuple  # (xmin, xmax, ymin, ymax) [m]
    area: float  # [m^2]
    loops: tuple
    touches_bounds: bool
    arrangement: Arrangement
    seconds: float
    dangling: int = 0  # boundary pieces that did not close into a loop (0 when consistent)

    @property
    def empty(self) -> bool:
        return not self.loops

    @property
    def n_components(self) -> int:
        return sum(not lp.hole for lp in self.loops)

    @property
    def n_holes(self) -> int:
        return sum(lp.hole for lp in self.loops)

    @property
    def moments(self) -> np.ndarray:
        """First moments (∬ x dA, ∬ y dA) [m^3], integrated on the exact arcs as the area is
        (the loops' polylines are chords of them: their centroid is off by up to ~4e-4 of the
        size)."""
        return np.sum([lp.moments for lp in self.loops], axis=0) if self.loops else np.zeros(2)

    @property
    def centroid(self) -> np.ndarray | None:
        """(x, y) [m] of the cross-section's centroid, from :attr:`moments`; None when empty."""
        return self.moments / self.area if self.area > 0 else None

    @property
    def boundary_curves(self) -> frozenset:
        """(orientation index, 0-based 6-set) of every curve carrying a boundary arc (to
        rounding: not those that only nearly coincide with it): a :func:`trace_slice`
        ``hint`` for a nearby height."""
        return frozenset(
            (o, tuple(c - 1 for c in S))
            for lp in self.loops
            for arc in lp.arcs
            if arc.kind != "bound"
            for o, S in arc.curves[: len(arc.curves) - arc.near]
        )
