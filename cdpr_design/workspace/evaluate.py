"""The workspace evaluator: volume and shape of the WCW over an orientation set.

The orientation-set workspace (positions in the WCW at every R_j; a finite set
approximates the total-orientation workspace of a continuous range, see
:mod:`cdpr_design.orientations`) is cut into
exact cross-sections (:func:`~cdpr_design.section.trace_slice` of the whole stack: arcs
of the union of the orientations' curves, classified by the AND of their point tests).
Each orientation's own workspace is traced only when its volume is asked for.

* The z-extent is found, not assumed: a scan of the exact bound on z (the WCW lies in
  the convex hull of the points ``A_i - R b_i``), then bisection on emptiness at every
  empty/non-empty transition, to ``tol`` times that height.
* A(z) is analytic only while the cross-section keeps its combinatorial type
  (:mod:`.events`).  Where its topology changes (loops appear, vanish, merge or split,
  a hole opens) A(z) has square-root points or slope jumps, which fool a quadrature's
  error estimate (it then reports a volume off by far more than it estimates): every
  such change between
  the scan levels, and later between quadrature nodes, is bracketed (to ``tol`` times
  the height, or until the change of area across it times its width is small): first
  about the heights where the loops traced at its ends shrink to a point or touch,
  found in space (:mod:`..section.critical`, which closes a bracket in fewer
  cross-sections than bisection), else by bisection.  The quadrature does
  not cross a bracket: it takes the trapezoid across (also across narrow pieces between
  brackets where the area barely changes).  A change
  of arcs alone (a curve cuts a corner) only makes A'' jump: the quadrature integrates
  across it, its segments there counted with an error estimate that assumes no
  smoothness.  With many cables the arcs change every few centimetres: bracketing
  each of those changes would cost several times the cross-sections of the volume.
* The volume is ``∫ A(z) dz`` by adaptive Simpson quadrature with Richardson
  correction (:mod:`.quadrature`) on the pieces between those brackets, refined where
  the error estimate is largest until the estimated error is below ``tol`` times the
  volume, for the set and every traced orientation at once; each trapezoid adds its
  change of area times its width to the estimate.

With a ``deadline``, the evaluator checks it before every cross-section it traces; past
it (or when :class:`~cdpr_design.errors.TimeLimitReached` is raised inside a
cross-section by someone else's alarm) it stops, and the exception carries a
:class:`PartialWorkspace`: the heights traced so far and a bound on the volume that
holds whatever lies between them.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from typing import NamedTuple

import numpy as np

from ..errors import InputError, TimeLimitReached, check_deadline
from ..orientations import orientation_set
from ..section import trace_slice
from ..section.critical import vanishing_point
from ..section.minors import face_heights
from ..section.trace import default_prune
from .descriptors import mean_margin, task_box_fit, topology
from .events import (
    checked_z_range,
    critical_points,
    join,
    merge,
    resolve,
    signature,
    topological_type,
)
from .events import ranges as z_ranges
from .quadrature import simpson
from .records import SliceRecord, Workspace, geometry, moments, record

__all__ = ["evaluate_workspace", "PartialWorkspace"]

log = logging.getLogger(__name__)

#: Levels of the first scan in z.
SCAN_LEVELS = 13
#: Flat faces (planes of >= 4 horizontal cables, where the area jumps) are scanned at
#: their height and this fraction of the z bound's height either side.
FACE_BRACKET = 1e-9
#: The z-extent is bisected to this fraction of tol times the height of the z bound: a
#: flat face of area A_f misplaced by dz changes the volume by A_f dz.
EXTENT_FRACTION = 0.25
#: Rounds of quadrature, each followed by a search for changes of type between its nodes.
MAX_ROUNDS = 8
#: Pieces narrower than this fraction of the height may join the gaps around them.
NARROW = 1e-3
#: A change of cross-section type between non-empty ones is bracketed until the change
#: of area across it times its width is below this fraction of tol times the volume.
JUMP_FRACTION = 0.02
#: The orientation id of the set's cross-sections (traced with the whole stack).
SET = -1


def _trace_task(args):
    robot, z, R, j, prune, hint, keep = args
    sl = trace_slice(robot, z, R, prune=prune, hint=hint)
    # a kept cross-section without its arrangement: its loops and arcs are what is read
    kept = dataclasses.replace(sl, arrangement=None) if keep else None
    return j, z, record(j, sl), sl.boundary_curves, kept


class _Slicer:
    """Traces and caches cross-sections of orientation ``j`` (``SET``: the whole stack);
    batches go to worker processes when asked.

    Traced from candidate curves, a cross-section starts from the curves that carry the
    boundary of the nearest height traced before its batch (``trace_slice``'s ``hint``):
    along z the boundary keeps its curves between changes of arcs, and what the hint
    lacks the candidate checks add.  Hints come from earlier batches only, so the result
    does not depend on the number of workers.  The traced cross-sections of orientation
    ``keep`` (None: none) are kept whole in ``sections`` (without their arrangements)."""

    def __init__(
        self,
        robot,
        rotations,
        workers: int,
        progress=None,
        prune=(False, False),
        deadline=None,
        auto=False,
        keep=None,
    ):
        self.robot, self.R, self.workers, self.progress = robot, rotations, workers, progress
        self.deadline = deadline  # time.monotonic() past which no cross-section is started
        self.prune = prune  # (each orientation's cross-sections, the set's)
        self.auto = auto  # prune left to trace_slice's default (which it equals for the set)
        self.cache: dict[tuple[int, float], SliceRecord] = {}
        self.curves: dict[
            tuple[int, float], frozenset
        ] = {}  # the boundary curves of each cached record
        self.critical: dict[
            tuple[int, float], list
        ] = {}  # the changes each record predicts (heights [m])
        self.keep = keep
        self.sections: dict[tuple[int, float], object] = {}  # (keep, z) -> Slice
        self.pool = ProcessPoolExecutor(max_workers=workers) if workers > 1 else None

    def _hint(self, j: int, z: float):
        """The boundary curves of orientation j's cached
        cross-section nearest to z (None if none)."""
        near = [(abs(zz - z), zz) for jj, zz in self.curves if jj == j]
        return self.curves[(j, min(near)[1])] if near and self.prune[j == SET] else None

    def get(self, tasks):
        """Records for (orientation_id, z) pairs, tracing those not cached."""
        todo = sorted({(j, float(z)) for j, z in tasks if (j, float(z)) not in self.cache})
        args = [
            (
                self.robot,
                z,
                self.R if j == SET else self.R[j],
                j,
                None if self.auto else self.prune[j == SET],
                self._hint(j, z),
                j == self.keep,
            )
            for j, z in todo
        ]
        if self.pool:
            results = self.pool.map(
                _trace_task, args, chunksize=max(1, len(args) // (4 * self.workers))
            )
        else:  # lazily, so that the deadline is checked before each cross-section
            results = (
                _trace_task(a)
                for a in args
                if check_deadline(self.deadline, "while tracing cross-sections") is None
            )
        for j, z, rec, curves, kept in results:
            self.cache[(j, z)] = rec
            self.curves[(j, z)] = curves
            if kept is not None:
                self.sections[(j, z)] = kept
            if self.progress:
                self.progress(len(self.cache))
            if self.pool:  # between the workers' results (the serial path checks before each)
                check_deadline(self.deadline, "while tracing cross-sections")
        return [self.cache[(j, float(z))] for j, z in tasks]

    def close(self, abort: bool = False):
        """Shut the workers down; ``abort``: at once, terminating the ones still tracing."""
        if self.pool:
            if abort:  # the pool's own processes (the executor keeps them in _processes; it
                # drops the dict on shutdown): a worker in a long cross-section is not waited for
                workers = list((getattr(self.pool, "_processes", None) or {}).values())
                self.pool.shutdown(wait=False, cancel_futures=True)
                for child in workers:
                    child.terminate()
                for child in workers:
                    child.join(timeout=5)
            else:
                self.pool.shutdown()


class PartialWorkspace(NamedTuple):
    """What an interrupted evaluation had: the set's cross-sections traced so far.

    ``volume_estimate`` integrates the traced areas by trapezoids (held constant beyond
    the first and the last height), and ``volume_error`` estimates its error the way the
    evaluator does for a trapezoid: the change of area across each gap times its width
    (the area times the width at the ends).  Between two traced heights the area may
    still do anything between 0 and the area of the box that holds every cross-section
    (the orientations' hulls of the points ``A_i - R b_i``): ``volume_bounds`` are the
    bounds that holds whatever lies between them.

    Attributes
    ----------
    robot : str
    orientations : np.ndarray
         : The exact bound on the heights [m] (from the anchors), (zmin, zmax).
    z_bound : tuple
         : The set's traced cross-sections: (z [m], area [m²]) by height.
    heights : tuple
         : The area [m²] of the box that holds every cross-section.
    area_bound : float
    volume_estimate : float
    volume_error : float
         : (lower, upper) [m³]: 0 and the box area times the untraced heights' extent.
    volume_bounds : tuple
         : Cross-sections traced (orientations' own ones included).
    evaluations : int
    seconds : float
    """

    robot: str
    orientations: np.ndarray
    #: The exact bound on the heights [m] (from the anchors), (zmin, zmax).
    z_bound: tuple
    #: The set's traced cross-sections: (z [m], area [m²]) by height.
    heights: tuple
    #: The area [m²] of the box that holds every cross-section.
    area_bound: float
    volume_estimate: float
    volume_error: float
    #: (lower, upper) [m³]: 0 and the box area times the untraced heights' extent.
    volume_bounds: tuple
    #: Cross-sections traced (orientations' own ones included).
    evaluations: int
    seconds: float

    def summary(self) -> dict:
        """JSON-ready, with ``"complete": false`` (the CLI adds the ``"reason"``)."""
        from ..orientations import describe

        return {
            "robot": self.robot,
            "complete": False,
            "volume": None,
            "volume_estimate": self.volume_estimate,
            "volume_error": self.volume_error,
            "volume_bounds": list(self.volume_bounds),
            "z_bound": list(self.z_bound),
            "heights": [list(h) for h in self.heights],
            "area_bound": self.area_bound,
            "orientations_rpy": describe(self.orientations),
            "evaluations": self.evaluations,
            "seconds": self.seconds,
        }


def _partial(
    robot, Rs, slicer: _Slicer, set_id: int, lo: float, hi: float, t0: float
) -> PartialWorkspace:
    """The :class:`PartialWorkspace` of the cross-sections the slicer has traced."""
    heights = tuple(
        sorted((z, r.area) for (j, z), r in slicer.cache.items() if j == set_id and lo <= z <= hi)
    )
    a = np.stack([robot.base - robot.platform @ R.T for R in Rs])[..., :2]
    sides = np.clip(a.max(axis=1).min(axis=0) - a.min(axis=1).max(axis=0), 0.0, None)
    box = float(sides[0] * sides[1])
    if hi <= lo:
        gaps = []
    elif not heights:
        gaps = [(lo, hi, 0.0, box * (hi - lo))]
    else:  # (a, b, trapezoid, its error estimate)
        z, area = np.array(heights).T
        gaps = [(lo, z[0], area[0] * (z[0] - lo), area[0] * (z[0] - lo))]
        gaps += [
            (
                z[k],
                z[k + 1],
                0.5 * (area[k] + area[k + 1]) * (z[k + 1] - z[k]),
                abs(area[k + 1] - area[k]) * (z[k + 1] - z[k]),
            )
            for k in range(len(z) - 1)
        ]
        gaps.append((z[-1], hi, area[-1] * (hi - z[-1]), area[-1] * (hi - z[-1])))
    estimate = float(sum(g[2] for g in gaps))
    error = float(sum(g[3] for g in gaps))
    upper = float(sum(box * (b - a_) for a_, b, _, _ in gaps))
    return PartialWorkspace(
        robot.name,
        Rs,
        (lo, hi),
        heights,
        box,
        estimate,
        error,
        (0.0, upper),
        len(slicer.cache),
        time.perf_counter() - t0,
    )


def _predicted(slicer: _Slicer, j: int, a: float, b: float) -> list:
    """Heights in (a, b) [m] where orientation j's (``SET``: the set's) cross-sections
    traced at a and b predict a change of topology (:func:`.events.critical_points`,
    once per cross-section)."""
    Rs = slicer.R if j == SET else slicer.R[j : j + 1]
    out = []
    for z in (a, b):
        if (j, z) not in slicer.critical:
            slicer.critical[(j, z)] = [
                float(p[2])
                for p in critical_points(
                    slicer.cache[(j, z)], partial(vanishing_point, slicer.robot, Rs)
                )
            ]
        out += [c for c in slicer.critical[(j, z)] if a < c < b]
    return sorted(out)


def _z_bounds(robot, R) -> tuple[float, float]:
    a = robot.base - robot.platform @ R.T
    return float(a[:, 2].min()), float(a[:, 2].max())


def _clipped(a: float, b: float, ranges, q: int, width: int) -> list:
    """(component, (lo, hi)) for the parts of the gap [a, b] inside each integrand's
    non-empty z-ranges: a gap found by one cross-section can cross where another's area
    jumps to zero (an orientation's face).  Components 0..q-1 follow their own probe's
    ranges; the set's moments and section terms (q..width-1) follow the set's (the last
    probe)."""
    out = []
    for k in range(width):
        for lo, hi in ranges[min(k, q - 1)]:
            lo, hi = max(a, lo), min(b, hi)
            if hi > lo:
                out.append((k, (lo, hi)))
    return out


def evaluate_workspace(
    robot,
    orientations=None,
    *,
    tol: float = 1e-4,
    z_range=None,
    task_box=None,
    workers: int = 1,
    margin_samples: int = 64,
    seed: int = 0,
    progress=None,
    prune: bool | None = None,
    orientation_volumes: bool = False,
    deadline: float | None = None,
    section_terms=None,
) -> Workspace:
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
        Passed to :func:`~cdpr_design.section.trace_slice`; by default (None) its
        default: candidates from ``PRUNE_FROM_M`` cables (but every curve on a plane whose
        curves factor into few components), and always for the set's cross-sections (the
        union of the orientations' curves: hundreds, of which the boundary uses ~10).
    orientation_volumes : bool
        Also trace each orientation's own workspace and integrate its volume (to the
        same tolerance, on the same nodes).  Otherwise ``Workspace.orientation_volumes``
        is NaN for a set of several orientations: the set's volume needs only its own
        cross-sections.
    deadline : float, optional
        A ``time.monotonic()`` value: no cross-section is started after it.
    section_terms : callable, optional
        ``section_terms(section) -> (k,)`` array of a traced cross-section of the set
        (a :class:`~cdpr_design.section.Slice` without its arrangement), e.g. the volume
        gradient's integrand (:class:`~cdpr_design.gradient.SectionTerms`): integrated
        over z beside the area, on the volume's own nodes and with the same rules
        (trapezoids across the brackets included), without driving the refinement;
        ``Workspace.section_integrals`` and ``section_errors`` hold the integrals and
        their error estimates.  It is called once per height integrated at (and at the
        lowest scan level, for its length), in this process.

    Returns
    -------
    Workspace

    Raises
    ------
    TimeLimitReached
        Past ``deadline`` (or raised inside by the caller's alarm), with
        ``partial``: a :class:`PartialWorkspace` of the cross-sections traced.

    Examples
    --------
    >>> from cdpr_design import evaluate_workspace, library
    >>> ws = evaluate_workspace(library.load("IPAnema 2"), tol=1e-3, margin_samples=0)
    >>> print(f"{ws.volume:.2f} m³ ± {ws.volume_error:.2f}")
    160.57 m³ ± 0.02
    >>> print(f"z from {ws.z_range[0]:.2f} to {ws.z_range[1]:.2f} m")
    z from 0.25 to 4.75 m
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
        zr = checked_z_range(z_range)
        lo, hi = max(lo, zr[0]), min(hi, zr[1])
    box = None
    if task_box is not None:
        box = np.asarray(task_box, dtype=float)
        if box.shape != (6,) or not np.all(np.isfinite(box)) or np.any(box[0::2] > box[1::2]):
            raise InputError(
                "task_box must be (xmin, xmax, ymin, ymax, zmin, zmax) with min <= max, "
                f"got {task_box}"
            )
    # candidate curves for many cables, and for the set (the union of the orientations' curves)
    auto = prune is None  # trace_slice's default: its rule for planes of few components
    prune = (default_prune(robot), True) if auto else (bool(prune), bool(prune))
    # what is traced: the set (one orientation: itself) and, when asked, each orientation
    set_id = SET if n > 1 else 0
    own = list(range(n)) if orientation_volumes or n == 1 else []
    ids = [j for j in own if j != set_id] + [
        set_id
    ]  # the integrand's order: orientations, then the set
    slicer = _Slicer(
        robot,
        Rs,
        int(workers),
        progress,
        prune,
        deadline,
        auto,
        keep=set_id if section_terms is not None else None,
    )
    aborted = False
    try:

        def set_geometry(z):
            return geometry(slicer.get([(set_id, z)])[0])

        dz = EXTENT_FRACTION * tol * (hi - lo)
        levels = list(np.linspace(lo, hi, SCAN_LEVELS)) if hi > lo else []
        if (
            levels
        ):  # flat faces are known events: bracket them at once, FACE_BRACKET either side (a
            # face at an end of the z bound, where the WCW of a frame often stops, too: the
            # z-extent's end is then bracketed without bisection)
            eps = FACE_BRACKET * (hi - lo)
            faces = {c for R in Rs for c, _ in face_heights(robot, R) if lo <= c <= hi}
            levels = sorted(
                set(levels) | {c + d for c in faces for d in (-eps, 0.0, eps) if lo <= c + d <= hi}
            )
        slicer.get([(j, z) for j in ids for z in levels])  # one batch

        terms: dict[float, np.ndarray] = {}  # z -> section_terms of the set's cross-section

        def terms_at(z):
            if z not in terms:
                terms[z] = np.atleast_1d(
                    np.asarray(section_terms(slicer.sections[(set_id, z)]), dtype=float)
                )
            return terms[z]

        n_terms = len(terms_at(levels[0])) if section_terms is not None and levels else 0
        width = len(ids) + 3 + n_terms  # the integrand's components

        # the type and area of each traced cross-section (the set has changes of its
        # own: it can be empty where no orientation is, and its arcs change owner)
        probes = [
            lambda zs, j=j: [
                None if r.dangling else (topological_type(r), r.area)
                for r in slicer.get([(j, z) for z in zs])
            ]
            for j in ids
        ]

        kinds: dict[float, tuple] = {}

        def kind(z):  # the arcs of every driving cross-section: where they change, A'' jumps
            if z not in kinds:
                kinds[z] = tuple(signature(r) for r in slicer.get([(j, z) for j in ids]))
            return kinds[z]

        known = [
            {z: got for z, got in zip(levels, probe(levels)) if got is not None}
            for probe in probes
        ]
        predictions = [partial(_predicted, slicer, j) for j in ids]
        brackets = [[] for _ in probes]
        # what a gap may cost: a fraction of tol times the volume the scan sees
        jumps = [
            JUMP_FRACTION
            * tol
            * (hi - lo)
            / max(len(levels) - 1, 1)
            * sum(a for _, a in k.values())
            for k in known
        ]
        jump_of = np.array(jumps)  # of each driving integrand: orientations, set
        q = len(ids)  # driving components; the set's moments follow

        values: dict[float, np.ndarray] = {}  # the flat-piece test, joins and gaps ask again

        def integrand(z):
            if z not in values:
                recs = slicer.get([(j, z) for j in ids])
                values[z] = np.concatenate(
                    [
                        [r.area for r in recs] + list(moments(recs[-1])) + [recs[-1].area * z],
                        terms_at(z) if n_terms else [],
                    ]
                )
            return values[z].copy()

        # integrate between the changes of type found so far; the nodes may reveal
        # more (a type that the scan stepped over): bracket them and integrate again
        total, err, nodes, ranges = np.zeros(width), np.zeros(width), [], [[] for _ in probes]
        segments: list = []  # the quadrature's, carried into the next round (its nodes reused)
        for rounds in range(MAX_ROUNDS + 1):
            changed = [
                resolve(k, b, probe, dz, jump, events)
                for k, b, probe, jump, events in zip(known, brackets, probes, jumps, predictions)
            ]
            if rounds and not any(changed):
                break
            if rounds == MAX_ROUNDS:
                log.warning(
                    "volume quadrature: changes of cross-section type still found after %d rounds",
                    rounds,
                )
                break
            ranges, gaps = (
                zip(*[z_ranges(k, b) for k, b in zip(known, brackets)]) if levels else (ranges, [])
            )
            gaps = merge(sorted(g for gs in gaps for g in gs))
            breaks = sorted(
                {z for rs in ranges for r in rs for z in r} | {z for g in gaps for z in g}
            )
            pieces = [
                (a, b)
                for a, b in zip(breaks[:-1], breaks[1:])
                if b > a
                and not any(g[0] <= 0.5 * (a + b) <= g[1] for g in gaps)
                and any(any(r[0] <= 0.5 * (a + b) <= r[1] for r in rs) for rs in ranges)
            ]
            # narrow pieces across which the areas barely change join the gaps (clusters of
            # changes next to degenerate heights): the trapezoid across the whole cluster
            flat = [
                (a, b)
                for a, b in pieces
                if b - a <= NARROW * (hi - lo)
                and np.all(np.abs(integrand(b) - integrand(a))[:q] * (b - a) <= jump_of)
            ]
            pieces = [p for p in pieces if p not in flat]
            gaps = join(gaps, flat, lambda z: integrand(z)[:q], jump_of)
            total, err, nodes = (
                simpson(slicer, ids, pieces, tol, integrand, drive=q, kind=kind, carry=segments)
                if pieces
                else (np.zeros(width), np.zeros(width), [])
            )
            for a, b in gaps:  # the trapezoid, for each integrand over its own non-empty part
                for k, (lo_k, hi_k) in _clipped(a, b, ranges, q, width):
                    ends = integrand(lo_k), integrand(hi_k)
                    total[k] += 0.5 * (hi_k - lo_k) * (ends[0][k] + ends[1][k])
                    err[k] += abs(ends[1][k] - ends[0][k]) * (hi_k - lo_k)
            nodes = sorted(set(nodes) | {z for g in gaps for z in g})
            for z in nodes:
                for k in range(len(probes)):
                    got = (
                        probes[k]([z])[0] if z not in known[k] else None
                    )  # traced by the quadrature
                    if got is not None:
                        known[k][z] = got
        volume = float(total[q - 1])
        # what the z-extent's brackets leave: the area on the non-empty side times the width
        for k, brs in enumerate(brackets):
            for a, b in brs:
                if not (known[k][a][0] and known[k][b][0]):
                    err[[k, q - 1]] += abs(known[k][b][1] - known[k][a][1]) * (b - a)
                    if n_terms and k == q - 1:  # the set's terms, likewise
                        err[q + 3 :] += np.abs(terms_at(a if known[k][a][0] else b)) * (b - a)
        records = sorted(slicer.cache.values(), key=lambda r: (r.orientation_id, r.z))
        at_nodes = set(nodes)
        set_records = [
            r
            if r.orientation_id == SET
            else SliceRecord(SET, r.z, r.area, r.loops, moments=r.moments)
            for r in records
            if r.orientation_id == set_id and r.z in at_nodes
        ]
        areas = np.full((len(nodes), n), np.nan)
        for j in own:
            areas[:, j] = [slicer.cache[(j, z)].area for z in nodes]
        vols, z_own = np.full(n, np.nan), [None] * n
        for k, j in enumerate(ids[: q - 1] if n > 1 else ids):
            vols[j] = max(float(total[k]), 0.0)
            z_own[j] = (
                (min(r[0] for r in ranges[k]), max(r[1] for r in ranges[k])) if ranges[k] else None
            )
        set_area = np.array([r.area for r in set_records])
        nonempty = [r for r in set_records if r.area > 0]
        z_set = (min(r.z for r in nonempty), max(r.z for r in nonempty)) if nonempty else None
        centroid = (total[q : q + 3] / volume) if volume > 0 else None
        bbox = None
        if nonempty:
            pts = np.concatenate([p for r in nonempty for p, _, _ in r.loops])
            bbox = np.array(
                [
                    [pts[:, 0].min(), pts[:, 1].min(), z_set[0]],
                    [pts[:, 0].max(), pts[:, 1].max(), z_set[1]],
                ]
            )
        components, holes = topology(set_records, ranges[-1])
        margin = (
            mean_margin(robot, Rs, set_records, margin_samples, seed)
            if margin_samples and nonempty
            else None
        )
        fits = scale = None
        if box is not None:
            fits, scale = task_box_fit(box, set_geometry, nodes, ranges[-1])
        return Workspace(
            robot=robot.name,
            orientations=Rs,
            tol=tol,
            volume=max(volume, 0.0),
            volume_error=float(err[q - 1]),
            orientation_volumes=vols,
            z_range=z_set,
            orientation_z_ranges=z_own,
            profile={"z": np.array(nodes), "area": set_area, "orientation_area": areas},
            centroid=centroid,
            bbox=bbox,
            components=components,
            holes=holes,
            mean_margin=margin,
            task_box=box,
            task_box_fits=fits,
            task_box_scale=scale,
            slices=set_records + [r for r in records if r.orientation_id != SET]
            if n > 1
            else records,
            evaluations=len(slicer.cache),
            seconds=time.perf_counter() - t0,
            section_terms=section_terms,
            section_integrals=total[q + 3 :].copy() if section_terms is not None else None,
            section_errors=err[q + 3 :].copy() if section_terms is not None else None,
        )
    except TimeLimitReached as exc:
        aborted = True
        if exc.partial is None:
            exc.partial = _partial(robot, Rs, slicer, set_id, lo, hi, t0)
        raise
    finally:
        slicer.close(abort=aborted)
