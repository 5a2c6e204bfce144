"""Changes of cross-section type along z: where A(z) stops being analytic.

A(z) is analytic only while the cross-section keeps its combinatorial type (which
6-sets, of which orientation, carry its arcs, loop by loop: :func:`signature`); where
the type changes it has kinks, square-root points or jumps, which fool a quadrature's
error estimate.  These functions bracket every change between known heights (by
bisection), turn the brackets into non-empty z-ranges and gaps, and join the gaps
the quadrature takes by the trapezoid.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from ..section.poly import spread

if TYPE_CHECKING:
    from .records import SliceRecord

__all__ = [
    "signature",
    "topological_type",
    "loop_type",
    "loop_cycle",
    "resolve",
    "critical_points",
    "ranges",
    "merge",
    "join",
    "checked_z_range",
    "SPLITS",
]

log = logging.getLogger(__name__)

#: Where a bracket is split (fractions of it), in turn while the tracer fails there.
SPLITS = (0.5, 0.381966, 0.618034, 0.25, 0.75)
#: Batches of heights one search probes at most (bisection to 1e-9 of the height takes
#: ~30); the brackets still open then are kept as they are, logged.
MAX_BATCHES = 200


def checked_z_range(z_range) -> tuple[float, float]:
    """``z_range`` (zmin, zmax) [m] as floats; InputError unless finite with zmin < zmax."""
    try:
        lo, hi = (float(z) for z in z_range)
    except (TypeError, ValueError):
        lo = hi = float("nan")
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise InputError(f"z_range must be finite (zmin, zmax) with zmin < zmax, got {z_range}")
    return lo, hi


def signature(rec: SliceRecord) -> tuple:
    """Combinatorial type of a cross-section: per loop, whether a hole and its arcs' 6-sets.

    ``()`` when empty.  Between two heights of one type, A(z) is analytic (its corners
    are intersections of the same curves, in the same order: a loop that shrinks to a
    point and grows again with its arcs in reverse order has the same arcs, and A a
    jump of slope there).
    """
    return tuple(sorted(loop_cycle(hole, combos) for _, hole, combos in rec.loops))


def topological_type(rec: SliceRecord) -> tuple:
    """Topological type of a cross-section: per loop, whether it is a hole; ``()`` when empty.

    Where it changes (loops appear, vanish, merge or split, a hole opens), A(z) has
    square-root points or jumps of slope: the quadrature does not integrate across.
    A change of arcs alone (a curve cuts a corner, an arc shrinks away) cuts or adds a
    region of area O(dz²): A keeps its slope and only A'' jumps; where a loop pinches
    (shrinks almost to a point and grows again, its arcs in reverse order) A' jumps.
    The quadrature integrates across both with an error estimate that does not assume
    smoothness (:func:`~.quadrature.simpson`'s ``kind``, from :func:`signature`).
    """
    return tuple(sorted(hole for _, hole, _ in rec.loops))


def _runs(combos) -> list:
    """The loop's arcs' 6-sets in travel order, from its points' arc labels."""
    runs = [c for k, c in enumerate(combos) if k == 0 or c != combos[k - 1]]
    if len(runs) > 1 and runs[0] == runs[-1]:
        runs.pop()
    return runs


def loop_type(hole: bool, combos) -> tuple:
    """(hole, sorted 6-sets of the loop's arcs) from its points' arc labels."""
    return bool(hole), tuple(sorted(_runs(combos)))


def loop_cycle(hole: bool, combos) -> tuple:
    """(hole, the loop's arcs' 6-sets in travel order from the least rotation): what
    :func:`loop_type` tells, and the order of the arcs around the loop."""
    runs = _runs(combos)
    return bool(hole), min((tuple(runs[k:] + runs[:k]) for k in range(len(runs))), default=())


def resolve(known: dict, brackets: list, probe, dz: float, jump: float, events=None) -> bool:
    """Bracket every change of type between consecutive known heights.

    ``known`` maps z [m] to (signature, area [m²]) and gains the search's heights;
    ``probe(zs)`` gives those of a batch, None where the tracer could not close a
    cross-section (near degenerate heights, erratically): the bracket is then split
    at the next of ``SPLITS``, and kept as it is when none works.  A bracket (z_a, z_b) is resolved
    when narrower than ``dz`` [m] or, between two non-empty types, when the change of area
    across it times its width is below ``jump`` [m³] (what the trapezoid across it can
    cost); resolved brackets are appended to ``brackets``, and heights later
    found inside one make no new bracket.  A bracket between an empty and a non-empty
    height (an end of the z-extent, where the area vanishes) is closed about an estimate
    of the end from the areas on its non-empty side once that is near enough
    (:func:`_end_probes`); otherwise bisected.  ``events(a, b)``, when given, names
    heights in (a, b) where the cross-sections at a and b predict a change of topology
    (:func:`critical_points`): probed 0.4 dz either side first (with the bisection's
    height, unless a prediction is near it), which closes the bracket at once when the
    prediction holds.  Returns whether a new change was found.
    """
    zs = sorted(known)
    todo = [
        (a, b, 0, True)
        for a, b in zip(zs[:-1], zs[1:])
        if known[a][0] != known[b][0] and not any(p <= a and b <= q for p, q in brackets)
    ]
    found = bool(todo)
    batches = 0
    while todo:
        batches += 1
        if batches > MAX_BATCHES:
            log.warning(
                "%d changes of cross-section type still bracketed wider than %.3g m after %d "
                "batches of heights; kept as brackets",
                len(todo),
                dz,
                MAX_BATCHES,
            )
            brackets += [t[:2] for t in todo]
            break
        done = [
            b - a <= dz
            or try_ == len(SPLITS)
            or (known[a][0] and known[b][0] and abs(known[b][1] - known[a][1]) * (b - a) <= jump)
            for a, b, try_, _ in todo
        ]
        brackets += [t[:2] for t, d in zip(todo, done) if d]
        wide = [t for t, d in zip(todo, done) if not d]
        splits = [
            (
                secant
                and (_event_probes(events, known, a, b, dz, jump) or _end_probes(known, a, b, dz))
            )
            or [a + SPLITS[try_] * (b - a)]
            for a, b, try_, secant in wide
        ]
        got = iter(probe([m for ms in splits for m in ms]))  # one batch
        todo = []
        for (a, b, try_, _), ms in zip(wide, splits):
            new = [(m, g) for m, g in zip(ms, got) if g is not None]
            if not new:  # try another height
                todo.append((a, b, try_ + 1, False))
                continue
            known.update(new)
            # after a bisection, the estimate again; after an estimate, again while it found
            # a height of the non-empty side and more than halved the bracket
            again = len(ms) == 1 or any(g[0] for _, g in new)
            at = [a] + [m for m, _ in new] + [b]
            todo += [
                (u, v, 0, again and (len(ms) == 1 or v - u <= 0.5 * (b - a)))
                for u, v in zip(at[:-1], at[1:])
                if known[u][0] != known[v][0]
            ]
    return found


#: Predicted changes probed at once in one bracket, at most.
EVENT_PROBES = 2


def _event_probes(events, known: dict, a: float, b: float, dz: float, jump: float) -> list | None:
    """Two heights 0.4 dz either side of each of the (at most ``EVENT_PROBES``) predicted
    changes in (a, b) nearest its middle; None when nothing is predicted there, or when
    two bisections would close the bracket too (it is narrower than 4 dz, or, between
    non-empty types, its change of area times its width is below 16 ``jump``: each
    bisection divides that by about 4): then a wrong prediction would cost more than
    it can save, and a right one finds changes the bracket may leave inside it."""
    if events is None or b - a <= 4 * dz:
        return None
    if known[a][0] and known[b][0] and abs(known[b][1] - known[a][1]) * (b - a) <= 16 * jump:
        return None
    zs = sorted(
        (z for z in events(a, b) if a + 0.4 * dz < z < b - 0.4 * dz),
        key=lambda z: abs(z - 0.5 * (a + b)),
    )
    at = []
    for z in zs:  # one pair of probes per change (symmetric loops predict it several times)
        if len(at) < EVENT_PROBES and all(abs(z - y) > dz for y in at):
            at.append(z)
    if not at:
        return None
    mid = 0.5 * (a + b)  # and the bisection's height, unless a prediction is near it
    return sorted(
        [m for z in at for m in (z - 0.4 * dz, z + 0.4 * dz)]
        + ([mid] if all(abs(z - mid) > 0.25 * (b - a) for z in at) else [])
    )


def critical_points(rec, solve) -> list:
    """Points (x, y, z) [m] where a change of topology is predicted from the cross-section
    ``rec`` (a :class:`~.records.SliceRecord`): where one of its loops shrinks to a point
    (on the curves of its arcs), or two of its loops touch (on the curves at their nearest
    points).  ``solve(curves, start)`` is
    :func:`~cdpr_design.section.critical.vanishing_point` for the robot and orientations
    (curves: (orientation index, 0-based 6-set) pairs; start (x, y, z) [m])."""
    if not rec.loops:
        return []
    names = {label: _curve(label) for _, _, labels in rec.loops for label in set(labels)}
    loops = [(pts, [names[label] for label in labels]) for pts, _, labels in rec.loops]
    starts = [(set(curves), pts.mean(axis=0)) for pts, curves in loops]
    for (p, c), (q, d) in (
        (loops[i], loops[k]) for i in range(len(loops)) for k in range(i + 1, len(loops))
    ):
        u, v = (
            _spread(len(p)),
            _spread(len(q)),
        )  # the nearest points, of at most NEAREST_POINTS per loop
        dist = np.hypot(*(p[u][:, None, :] - q[v][None, :, :]).transpose(2, 0, 1))
        i, k = (
            int(w[x]) for w, x in zip((u, v), np.unravel_index(int(np.argmin(dist)), dist.shape))
        )
        starts.append(({c[i], d[k]}, (p[i] + q[k]) / 2))
    out = []
    for curves, xy in starts:
        if None not in curves:  # not an arc of the bounds, nor an unlabelled loop
            point = solve(sorted(curves), (xy[0], xy[1], rec.z))
            if point is not None:
                out.append(point)
    return out


#: Points of a loop compared when looking for the nearest points of two loops.
NEAREST_POINTS = 400


def _spread(n: int) -> np.ndarray:
    """At most ``NEAREST_POINTS`` indices spread evenly over range(n)."""
    return spread(n, NEAREST_POINTS)


def _curve(label: str):
    """(orientation index, 0-based 6-set) of a record's point label ("1-2-3-4-5-7" or
    "1-2-3-4-5-7@3"); None for "bound" and unlabelled points."""
    head, _, orientation = label.partition("@")
    try:
        return int(orientation or 0), tuple(int(c) - 1 for c in head.split("-"))
    except ValueError:
        return None


#: The estimate of an end is tried when it would close its bracket: within this many dz
#: of the nearest known height either side, and of the secant's estimate.
SECANT_REACH = 8.0


def _end_probes(known: dict, a: float, b: float, dz: float) -> list | None:
    """Two heights 0.4 dz either side of an estimate of where the area vanishes in the
    bracket (a, b), one side empty: the bracket closes when the estimate is that good.
    None (bisect) unless the nearest known heights on the other side have its type,
    areas falling towards the bracket and a spacing within its width, and the estimate
    lies inside the bracket, within ``SECANT_REACH`` dz of the nearest height and of the
    secant's estimate, and one bisection would not close it.  Near a smooth end
    A(z) ~ c d^p, d the distance to the end: p = 1 where a lens or a sliver closes, 2 at a
    vertex, 3/2 along an edge.  The estimate is where A^(1/p) through the two nearest
    heights meets zero, p fitted to the three nearest (A^(1/p) collinear in z; p = 1, the
    secant, with two): exact for a power law, and so fewer heights than bisection where an
    end is near one (``tests/test_workspace.py`` counts both on power-law ends).  The
    conditions keep it to such ends: where an end is far from a power law at the scan's
    spacing, an estimate that misses costs more heights than it saves."""
    if bool(known[a][0]) == bool(known[b][0]):
        return None  # not an end: both sides empty or both not
    end_is_b = bool(known[a][0])  # the non-empty side is a: the end lies towards b
    side = sorted(z for z in known if (z <= a if end_is_b else z >= b))
    near = side[::-1][:3] if end_is_b else side[:3]
    kind = known[near[0]][0] if near else None
    near = [z for k, z in enumerate(near) if all(known[y][0] == kind for y in near[: k + 1])]
    zs, areas = np.array(near), np.array([known[z][1] for z in near])
    if len(zs) < 2 or not (0 < areas[0] < areas[1]) or (len(zs) == 3 and not areas[1] < areas[2]):
        return None
    if abs(zs[1] - zs[0]) > (b - a) * (1 + 1e-9) or b - a <= 2 * dz:
        # heights far apart for the bracket (the law does not hold that far), or one bisection
        # closes it
        return None
    powers = [1.0] + ([_power(zs, areas)] if len(zs) == 3 else [])
    ests = [
        zs[0] - g[0] * (zs[0] - zs[1]) / (g[0] - g[1])
        for g in (areas[:2] ** (1 / p) for p in powers)
    ]
    est = ests[-1]
    if not (
        a < est < b
        and abs(est - zs[0]) <= SECANT_REACH * dz
        and abs(ests[0] - est) <= SECANT_REACH * dz
    ):
        return None
    lo, hi = max(est - 0.4 * dz, a + 1e-3 * (b - a)), min(est + 0.4 * dz, b - 1e-3 * (b - a))
    return [lo, hi] if lo < hi else None


def _power(zs: np.ndarray, areas: np.ndarray) -> float:
    """p in [1/2, 4] for which A^(1/p) is collinear in z at three heights (by bisection;
    1 when none is)."""

    def bend(p):  # difference of the two slopes of A^(1/p)
        g = areas ** (1 / p)
        return (g[0] - g[1]) / (zs[0] - zs[1]) - (g[1] - g[2]) / (zs[1] - zs[2])

    lo, hi = 0.5, 4.0
    if not np.sign(bend(lo)) * np.sign(bend(hi)) < 0:
        return 1.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if np.sign(bend(mid)) == np.sign(bend(lo)) else (lo, mid)
    return 0.5 * (lo + hi)


def ranges(known: dict, brackets: list) -> tuple[list, list]:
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


def merge(intervals: list) -> list:
    """Union of sorted (a, b) intervals that overlap or touch, as disjoint intervals."""
    out = []
    for a, b in intervals:
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def join(gaps: list, flat: list, value, jump: np.ndarray) -> list:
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
            cost = [
                np.abs(value(q) - fa - (fb - fa) * (q - a) / (b - a)) * (b - a)
                for _, q in run[:-1]
            ]
            miss = [np.max(np.where(c > jump, c / np.maximum(jump, 1e-300), 0.0)) for c in cost]
            k = int(np.argmax(miss))
            if miss[k] > 0:
                take(run[: k + 1])
                take(run[k + 1 :])
                return
        out.append((a, b))

    for run in runs:
        take(run)
    return sorted(out)
