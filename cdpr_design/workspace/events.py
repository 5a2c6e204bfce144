"""Changes of cross-section type along z: where A(z) stops being analytic.

A(z) is analytic only while the cross-section keeps its combinatorial type (which
6-sets, of which orientation, carry its arcs, loop by loop: :func:`signature`); where
the type changes it has kinks, square-root points or jumps, which fool a quadrature's
error estimate.  These functions bracket every change between known heights (by
bisection), turn the brackets into non-empty z-ranges and gaps, and join the gaps
the quadrature takes by the trapezoid.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError

__all__ = ["signature", "topological_type", "loop_type", "resolve", "ranges", "merge", "join", "checked_z_range", "SPLITS"]

#: Where a bracket is split (fractions of it), in turn while the tracer fails there.
SPLITS = (0.5, 0.381966, 0.618034, 0.25, 0.75)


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
    are intersections of the same curves).
    """
    return tuple(sorted(loop_type(hole, combos) for _, hole, combos in rec.loops))


def topological_type(rec: SliceRecord) -> tuple:
    """Topological type of a cross-section: per loop, whether it is a hole; ``()`` when empty.

    Where it changes (loops appear, vanish, merge or split, a hole opens), A(z) has
    square-root points or jumps of slope: the quadrature does not integrate across.
    A change of arcs alone (a curve cuts a corner, an arc shrinks away) cuts or adds a
    region of area O(dz²): A keeps its slope and only A'' jumps, which the quadrature
    integrates across with an error estimate that does not assume smoothness
    (:func:`~.quadrature.simpson`'s ``kind``).
    """
    return tuple(sorted(hole for _, hole, _ in rec.loops))


def loop_type(hole: bool, combos) -> tuple:
    """(hole, sorted 6-sets of the loop's arcs) from its points' arc labels."""
    runs = [c for k, c in enumerate(combos) if k == 0 or c != combos[k - 1]]
    if len(runs) > 1 and runs[0] == runs[-1]:
        runs.pop()
    return bool(hole), tuple(sorted(runs))


def resolve(known: dict, brackets: list, probe, dz: float, jump: float) -> bool:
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


