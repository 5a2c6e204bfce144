"""Limited areas on the exact arcs (:mod:`cdpr_design.limits.arcs`).

References share no code with the arcs' lenses and their refinement: the WCW boundary
densified by bisection with the null-space point test (``wrench_closure``), the WFW
boundary densified by the WFW's own densifier; each then cut on the polygon path (a
record without arcs), whose error is at most the removed chords' lenses, so it falls
with the reference's resolution.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr_design import library, rpy, trace_slice, wrench_closure
from cdpr_design.limits import limit_section, limited_area
from cdpr_design.wfw import WrenchSet, trace_wfw_slice
from cdpr_design.wfw.trace import dense_geometry
from cdpr_design.workspace.records import SliceRecord, geometry, geometry_record, record

from ..common import EXAMPLES

KEYS = ("interference_free_area", "collision_free_area", "length_limited_area", "limited_area")
CROSS = "Example spatial cross_8_cables"


def _areas(ls) -> np.ndarray:
    return np.array([getattr(ls, k) for k in KEYS], dtype=float)


def _bisected(robot, sl, R, n_sub: int) -> SliceRecord:
    """The loops with n_sub - 1 points per chord put on the boundary by 44 bisections of the
    point test along the chord's normal (the WCW on the left), all chords at once."""
    loops = []
    for pts, hole, labels in record(0, sl).loops:
        q = np.roll(pts, -1, axis=0)
        d = q - pts
        h = np.hypot(d[:, 0], d[:, 1])
        e = np.column_stack([-d[:, 1], d[:, 0]]) / h[:, None]
        t = np.arange(1, n_sub) / n_sub
        base = pts[:, None] + t[None, :, None] * d[:, None]  # (k, n_sub - 1, 2)
        lo = np.broadcast_to(-0.3 * h[:, None], base.shape[:2]).copy()
        hi = -lo
        for _ in range(44):
            mid = 0.5 * (lo + hi)
            p = (base + mid[..., None] * e[:, None]).reshape(-1, 2)
            ins = wrench_closure(robot, np.column_stack([p, np.full(len(p), sl.z)]), R)
            ins = ins.reshape(mid.shape)
            hi, lo = np.where(ins, mid, hi), np.where(ins, lo, mid)
        on = base + (0.5 * (lo + hi))[..., None] * e[:, None]
        straight = np.asarray(labels) == "bound"
        out = [
            np.concatenate([pts[j : j + 1]] + ([] if straight[j] else [on[j]]))
            for j in range(len(pts))
        ]
        P = np.concatenate(out)
        loops.append((P, hole, np.array(["set"] * len(P), dtype=object)))
    return SliceRecord(0, float(sl.z), float(sl.area), tuple(loops))


@pytest.mark.parametrize(
    "name,z,R,lengths",
    [("IPAnema 2", 3.0, rpy(5, -3, 10), [1.5, 6.5]), (CROSS, 0.5, rpy(10, 10, 0), [0.35, 0.95])],
    ids=["ipanema2", "cross8"],
)
def test_wcw_limited_areas_against_a_bisected_boundary(name, z, R, lengths):
    robot = library.load(name)
    sl = trace_slice(robot, z, R)
    mine = limit_section(robot, sl, lengths=lengths)
    ref_rec = _bisected(robot, sl, R, 16)
    ref = limit_section(robot, ref_rec, R, lengths=lengths)
    # the reference's own error: at most its polygon's lenses, |exact - polygon|
    ref_err = abs(sl.area - geometry(ref_rec).area)
    old = limit_section(robot, geometry_record(z, geometry(record(0, sl))), R, lengths=lengths)
    assert mine.area_error < 1e-12 * sl.area
    assert np.all(np.abs(_areas(mine) - _areas(ref)) <= 2 * ref_err + 1e-13 * sl.area)
    # the polygon path on the tracer's own points is much farther off than that
    assert np.max(np.abs(_areas(old) - _areas(ref))) > 20 * np.max(
        np.abs(_areas(mine) - _areas(ref))
    )


def test_wfw_limited_areas_converge_to_the_arcs():
    """IPAnema 2's WFW at z = 1.5 with lengths [2, 6]: the polygon path at chords within 1e-8
    and 1e-10 of the arcs; its error falls with the chords, towards the arcs' answer."""
    robot = library.load("IPAnema 2")
    ws = WrenchSet.from_toml(EXAMPLES / "wrench_set.toml")
    sl = trace_wfw_slice(robot, 1.5, None, ws)
    mine = limit_section(robot, sl, np.eye(3), lengths=[2.0, 6.0])
    assert 0 < mine.length_limited_area < sl.area
    assert mine.area_error < 1e-12 * sl.area

    def polygon_path(tol):
        g = dense_geometry(sl, tol * sl.context.size)
        ls = limit_section(robot, geometry_record(1.5, g), np.eye(3), lengths=[2.0, 6.0])
        return sl.area - (g.area - _areas(ls))

    coarse, fine = polygon_path(1e-8), polygon_path(1e-10)
    gap = np.abs(coarse - fine)
    assert np.max(gap) > 0
    # chords 100x closer: the polygon path's error 100x smaller; the arcs within that
    assert np.all(np.abs(_areas(mine) - fine) <= 0.05 * gap + 1e-13 * sl.area)


def test_limited_area_against_shapely_circles_on_random_polygons():
    """Green's theorem on split edges and circles against shapely with 2^14-segment circles,
    on random star polygons with a hole, disks and hole disks that cross them."""
    import shapely

    rng = np.random.default_rng(5)
    for _ in range(6):
        t = np.sort(rng.uniform(0, 2 * np.pi, 40))
        outer = np.column_stack([np.cos(t), np.sin(t)]) * rng.uniform(0.6, 1.0, (40, 1))
        hole = 0.2 * np.column_stack([np.cos(t[::4]), np.sin(t[::4])])[::-1] + 0.05
        disks = [(rng.uniform(-0.5, 0.5, 2), rng.uniform(0.6, 1.2)) for _ in range(2)]
        holes = [(rng.uniform(-0.6, 0.6, 2), rng.uniform(0.05, 0.3)) for _ in range(2)]
        ref = shapely.Polygon(outer, [hole])
        for c, r in disks:
            ref = ref.intersection(shapely.Point(*c).buffer(r, quad_segs=2**14))
        for c, r in holes:
            ref = ref.difference(shapely.Point(*c).buffer(r, quad_segs=2**14))
        # shapely's circles lose about 2 pi^3 r^2 / (3 n^2) each (n = 4 * 2^14 sides)
        assert limited_area([outer, hole], disks, holes) == pytest.approx(ref.area, abs=1e-8)


def test_runs_of_chords_on_one_curve_around_a_closed_ring():
    from cdpr_design.limits.arcs import _runs

    keys = np.array(["a", "a", "b", "b", "a"], dtype=object)
    assert _runs(np.ones(5, dtype=bool), keys) == [(2, 2), (4, 3)]  # the a-run goes past 0
    assert _runs(np.array([1, 0, 1, 1, 1], dtype=bool), keys) == [(2, 2), (4, 2)]
    assert _runs(np.array([1, 1, 0, 1, 0], dtype=bool), keys) == [(0, 2), (3, 1)]
    assert _runs(np.ones(3, dtype=bool), np.array(["a"] * 3, dtype=object)) == [(0, 3)]
    assert _runs(np.zeros(5, dtype=bool), keys) == []


def _wcw_and_wfw_rings():
    from cdpr_design.limits.arcs import wcw_rings, wfw_rings

    robot = library.load("IPAnema 2")
    R = rpy(5, -3, 10)
    wcw = trace_slice(robot, 3.0, R)
    wfw = trace_wfw_slice(robot, 1.5, None, WrenchSet.from_toml(EXAMPLES / "wrench_set.toml"))
    return [
        (wcw_rings(robot, wcw, R.reshape(1, 3, 3)), wcw.z),
        (wfw_rings(wfw), wfw.z),
    ]


def test_every_chords_lens_sums_to_the_exact_minus_the_polygon_area():
    """All chords removed: their lenses, summed by runs, are what the tracer's own area
    (its quadrature, WCW; its pieces about the bounds' centre, WFW) exceeds the polygon by."""
    import shapely

    from cdpr_design.limits.arcs import removed_lens

    for ar, z in _wcw_and_wfw_rings():
        gap = ar.exact - geometry(ar.record(z)).area
        assert abs(gap) > 1e-6 * ar.exact  # the tracer's polygon is coarse: a real check
        assert removed_lens(ar, shapely.Polygon()) == pytest.approx(gap, abs=1e-13 * ar.exact)


def test_run_sums_are_the_chords_lenses_one_by_one():
    """Runs that go past a ring's first point and stop at gaps: the same sum as each chord's
    lens on its own."""
    from cdpr_design.limits.arcs import _lenses

    for ar, _ in _wcw_and_wfw_rings():
        p = ar.rings[0]
        n = len(p)
        chosen = np.arange(n) % 7 != 3
        assert chosen[0] and chosen[-1]
        q = np.roll(p, -1, axis=0)
        one_by_one = _lenses(ar.curve, list(ar.keys[0]), p, q)[chosen].sum()
        assert ar.lens_sum(0, chosen) == pytest.approx(one_by_one, abs=1e-14 * ar.exact)
        assert ar.runs  # computed by runs, kept
