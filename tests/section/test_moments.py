"""A cross-section's first moments and centroid, integrated on the exact arcs, against the
numeric point test along lines (which shares no code with the tracer).

The reference crosses the cross-section with many lines y = y_k, finds where the point
test changes along each (sampled, then bisected to rounding) and integrates the chords'
lengths and moments by the midpoint rule in y (converged to ~1e-6 of the size: slowly,
where the boundary is nearly parallel to the lines).  The loops' polylines are chords
of the arcs: their centroid is off by up to ~4e-4 of the size on a sampled 8-cable
design, beyond this agreement.
"""

import numpy as np
import pytest

from cdpr_design import library, rpy, trace_slice, wrench_closure
from cdpr_design.testing.robots import HOLE_CASE, hole_robot, sampled_designs
from cdpr_design.workspace.records import geometry, record


def _line_moments(robot, z, R, box, lines=4000, samples=600):
    """(area [m^2], (∬ x dA, ∬ y dA) [m^3]) of the point test's region in ``box`` (xmin,
    xmax, ymin, ymax; its edges outside the region) by chords along ``lines`` lines."""
    xmin, xmax, ymin, ymax = box
    hy = (ymax - ymin) / lines
    ys = ymin + hy * (np.arange(lines) + 0.5)
    xs = np.linspace(xmin, xmax, samples)

    def inside(x, y):
        return wrench_closure(robot, np.column_stack([x, y, np.full(len(x), z)]), R, tol=1e-13)

    ins = inside(np.tile(xs, lines), np.repeat(ys, samples)).reshape(lines, samples)
    assert not ins[:, [0, -1]].any(), "the box must hold the region"
    k, j = np.nonzero(ins[:, 1:] != ins[:, :-1])  # a change between samples j and j + 1 of line k
    lo, hi, y = xs[j], xs[j + 1], ys[k]
    entering = ins[k, j + 1]
    for _ in range(60):  # bisect every change at once
        mid = 0.5 * (lo + hi)
        same = inside(mid, y) == entering  # mid on the inner side: the change lies before it
        lo, hi = np.where(same, lo, mid), np.where(same, mid, hi)
    x = 0.5 * (lo + hi)
    sign = np.where(entering, -1.0, 1.0)  # a chord is [entry, exit]: + exit - entry
    area = hy * np.sum(sign * x)
    return area, (hy * np.sum(sign * x * x / 2), hy * np.sum(sign * x * y))


CASES = [
    # a sampled compare_cable_counts design, where the polylines' centroid is ~0.35 mm off
    pytest.param(lambda: sampled_designs(8, 2)[1], 1.16, np.eye(3), id="sampled-8-cable-2"),
    pytest.param(
        lambda: library.load("IPAnema 2"), 2.0, rpy(3.0, -2.0, 5.0), id="IPAnema-2-tilted"
    ),
    # a loop with a hole: the hole's moments count negative
    pytest.param(hole_robot, HOLE_CASE[1], rpy(*HOLE_CASE[0]), id="a-hole"),
]


@pytest.mark.parametrize("make, z, R", CASES)
def test_the_centroid_is_the_point_test_s(make, z, R):
    robot = make()
    s = trace_slice(robot, z, R, prune=robot.m >= 8)
    assert s.area > 0 and (s.n_holes > 0) == ("hole" in robot.name)
    pts = np.concatenate([lp.points for lp in s.loops])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    size = float(np.max(hi - lo))
    pad = 0.02 * (hi - lo) + 1e-3
    area, moments = _line_moments(
        robot, z, R, (lo[0] - pad[0], hi[0] + pad[0], lo[1] - pad[1], hi[1] + pad[1])
    )
    centroid = np.array(moments) / area
    assert s.area == pytest.approx(
        area, rel=2e-5
    )  # the reference's own limit: narrow tips between samples
    assert np.max(np.abs(s.centroid - centroid)) <= 5e-6 * size, (s.centroid, centroid)
    # what the evaluator integrates: the record carries the exact moments
    rec = record(0, s)
    assert rec.moments == tuple(s.moments)
    poly = geometry(rec).centroid
    assert np.hypot(poly.x - centroid[0], poly.y - centroid[1]) > np.max(
        np.abs(s.centroid - centroid)
    )
