"""Volume of the wrench-feasible workspace on its exact cross-sections (the arcs of
:mod:`~cdpr_design.wfw.trace`).

The WCW evaluator's quadrature (:mod:`cdpr_design.workspace.evaluate`) on the WFW's own
cross-sections, for one orientation or an orientation set (the exact AND of the
orientations' WFW cross-sections: the least term over all of them):

* the z-extent: a scan of the exact z bound (the anchors' heights; with a required set
  that does not contain zero the WFW can leave it: give ``z_range``), bisection on
  emptiness to ``tol / 4`` times that height (an estimate of the end from the areas
  next to it first, :func:`~cdpr_design.workspace.events.resolve`);
* every change of the cross-section's **topology** (loops appearing, vanishing,
  merging, a hole opening), where A(z) has square-root points or jumps of slope, is
  bracketed the same way, and so are the flat faces of >= 4 horizontal cables, where
  the area can jump; the quadrature takes the trapezoid across each bracket;
* between them ``V = ∫ A(z) dz`` by adaptive Simpson and Boole with Richardson
  correction (:func:`~cdpr_design.workspace.quadrature.simpson`) to ``tol``
  relative, told the cross-sections' **type** (the cyclic sequence of every loop's
  pieces: term, box vertex, signs): where it changes A'' can jump, and the segments
  there are counted with an error estimate that does not assume smoothness.  The first
  moments are integrated on the same nodes (the centroid).

The cross-sections are exact (their area to ~1e-12), so the error estimate is the
quadrature's and the brackets'.
"""

from __future__ import annotations

import logging
import time

import numpy as np

from ..section.minors import face_heights
from ..workspace.events import checked_z_range, join, merge, resolve
from ..workspace.events import ranges as z_ranges
from ..workspace.quadrature import simpson
from .section import trace_wfw_slice
from .trace import CoverMemo
from .types import WfwVolume

__all__ = ["arcs_volume", "topology", "arc_type"]

log = logging.getLogger(__name__)

#: Levels of the first scan in z.
SCAN_LEVELS = 13
#: Flat faces are scanned at their height and this fraction of the z bound either side.
FACE_BRACKET = 1e-9
#: The z-extent is bisected to this fraction of tol times the height of the z bound.
EXTENT_FRACTION = 0.25
#: A change of topology between non-empty cross-sections is bracketed until the change of
#: area across it times its width is below this fraction of tol times the volume.
JUMP_FRACTION = 0.02
#: Rounds of quadrature, each followed by a search for changes between its nodes.
MAX_ROUNDS = 8
#: Pieces narrower than this fraction of the height may join the gaps around them.
NARROW = 1e-3


def topology(sl) -> tuple:
    """Per loop whether it is a hole, sorted; () when empty."""
    return tuple(sorted(bool(lp.hole) for lp in sl.loops))


def _cycle(keys: list) -> tuple:
    runs = [k for i, k in enumerate(keys) if i == 0 or k != keys[i - 1]]
    if len(runs) > 1 and runs[0] == runs[-1]:
        runs.pop()
    return min((tuple(runs[i:] + runs[:i]) for i in range(len(runs))), default=())


def arc_type(sl) -> tuple:
    """The cross-section's type: per loop (hole, its pieces' keys in travel order from the
    least rotation), sorted."""
    return tuple(sorted((bool(lp.hole), _cycle([a.key for a in lp.arcs])) for lp in sl.loops))


def arcs_volume(
    robot, Rs, ws, *, tol: float, z_range, seed: str, progress=None, slice_options=None
):
    """The WFW volume on exact cross-sections (module docstring): a :class:`~.volume.WfwVolume`."""
    t0 = time.perf_counter()
    opts = dict(slice_options or {})
    opts.pop("samples", None)
    opts["method"] = "arcs"
    R = Rs[0] if len(Rs) == 1 else Rs
    a = np.stack([robot.base - robot.platform @ Rj.T for Rj in Rs])
    lo, hi = float(a[..., 2].min(axis=1).max()), float(a[..., 2].max(axis=1).min())
    if z_range is not None:
        zr = checked_z_range(z_range)
        lo, hi = (max(lo, zr[0]), min(hi, zr[1])) if seed == "wcw" else zr
    slices: dict = {}
    memo = CoverMemo()  # the cover's evaluations, reused between nearby heights

    def get(zs):
        for z in sorted({float(z) for z in zs} - set(slices)):
            slices[z] = trace_wfw_slice(robot, z, R, ws, memo=memo, **opts)
            if progress:
                progress(len(slices))
        return [slices[float(z)] for z in zs]

    class _Slicer:
        @staticmethod
        def get(tasks):
            return get([z for _, z in tasks])

    empty_profile = {"z": np.zeros(0), "area": np.zeros(0), "wcw_area": np.zeros(0)}
    if not hi > lo:
        return WfwVolume(
            0.0,
            0.0,
            None,
            empty_profile,
            {},
            seed,
            tol,
            0,
            time.perf_counter() - t0,
            method="arcs",
        )

    def probe(zs):
        return [None if s.unclosed else (topology(s), s.area) for s in get(zs)]

    kinds: dict = {}

    def kind(z):
        if z not in kinds:
            kinds[z] = arc_type(get([z])[0])
        return kinds[z]

    values: dict = {}

    def integrand(z):
        if z not in values:
            s = get([z])[0]
            m = s.moments if s.moments is not None else np.zeros(2)
            values[z] = np.array([s.area, m[0], m[1], s.area * z])
        return values[z].copy()

    eps = FACE_BRACKET * (hi - lo)
    faces = {c for Rj in Rs for c, _ in face_heights(robot, Rj) if lo <= c <= hi}
    levels = sorted(
        set(np.linspace(lo, hi, SCAN_LEVELS))
        | {c + d for c in faces for d in (-eps, 0.0, eps) if lo <= c + d <= hi}
    )
    known = {z: g for z, g in zip(levels, probe(levels)) if g is not None}
    brackets: list = []
    dz = EXTENT_FRACTION * tol * (hi - lo)
    scan_volume = (hi - lo) / (len(levels) - 1) * sum(v[1] for v in known.values())
    jump = JUMP_FRACTION * tol * scan_volume
    total, err, nodes = np.zeros(4), np.zeros(4), []
    segments: list = []
    rng: list = []
    for rounds in range(MAX_ROUNDS + 1):
        changed = resolve(known, brackets, probe, dz, jump)
        if rounds and not changed:
            break
        if rounds == MAX_ROUNDS:
            log.warning(
                "WFW volume: changes of cross-section topology still found after %d rounds", rounds
            )
            break
        rng, gaps = z_ranges(known, brackets)
        gaps = merge(sorted(gaps))
        breaks = sorted({z for r in rng for z in r} | {z for g in gaps for z in g})
        pieces = [
            (u, v)
            for u, v in zip(breaks[:-1], breaks[1:])
            if v > u
            and not any(g[0] <= 0.5 * (u + v) <= g[1] for g in gaps)
            and any(r[0] <= 0.5 * (u + v) <= r[1] for r in rng)
        ]
        flat = [
            (u, v)
            for u, v in pieces
            if v - u <= NARROW * (hi - lo)
            and abs(integrand(v)[0] - integrand(u)[0]) * (v - u) <= jump
        ]
        pieces = [p for p in pieces if p not in flat]
        gaps = join(gaps, flat, lambda z: integrand(z)[:1], np.array([jump]))
        if pieces:
            total, err, nodes = simpson(
                _Slicer, [0], pieces, tol, integrand, drive=1, kind=kind, carry=segments
            )
        else:
            total, err, nodes = np.zeros(4), np.zeros(4), []
        for u, v in gaps:  # the trapezoid across each gap, inside the non-empty ranges
            for r0, r1 in rng:
                u1, v1 = max(u, r0), min(v, r1)
                if v1 > u1:
                    fu, fv = integrand(u1), integrand(v1)
                    total = total + 0.5 * (v1 - u1) * (fu + fv)
                    err = err + np.abs(fv - fu) * (v1 - u1)
        nodes = sorted(set(nodes) | {z for g in gaps for z in g})
        for z in nodes:
            if z not in known:
                got = probe([z])[0]
                if got is not None:
                    known[z] = got
    for u, v in brackets:  # the z-extent's brackets: the non-empty side's area times the width
        if not (known[u][0] and known[v][0]):
            err[0] += abs(known[v][1] - known[u][1]) * (v - u)
    err[0] += sum(slices[z].area_error for z in nodes) * (hi - lo) / max(len(nodes), 1)
    unclosed = sum(s.unclosed for s in slices.values())
    if unclosed:
        log.warning(
            "WFW volume: %d boundary loops did not close in %d cross-sections",
            unclosed,
            len(slices),
        )
    nonempty = [z for z, s in slices.items() if s.area > 0]
    volume = max(float(total[0]), 0.0)
    zs = np.array(nodes)
    profile = {
        "z": zs,
        "area": np.array([slices[z].area for z in nodes]),
        "wcw_area": np.full(len(nodes), np.nan),
    }
    centroid = np.array([total[1], total[2], total[3]]) / volume if volume > 0 else None
    return WfwVolume(
        volume=volume,
        volume_error=float(err[0]),
        z_range=(min(nonempty), max(nonempty)) if nonempty else None,
        profile=profile,
        slices=slices,
        seed=seed,
        tol=tol,
        evaluations=len(slices),
        seconds=time.perf_counter() - t0,
        method="arcs",
        centroid=centroid,
        unclosed=int(unclosed),
    )
