"""The limits: interference, collisions, cable lengths.

Every set is checked against a computation that shares no code with it: a brute-force
segment-segment distance (endpoint-to-segment distances and the lines' interior closest
points, :func:`cdpr_design.testing.reference.segment_distance`), an LP for segment-body
intersection (scipy's HiGHS), direct distance checks for the annuli, and Monte Carlo or grid flood
fills with the null-space point test for the areas.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
import pytest
import shapely

from cdpr_design import Robot, library, rpy, trace_slice, wrench_closure
from cdpr_design.errors import InputError, RobotFileError
from cdpr_design.limits import (
    collides,
    collision_polyhedra,
    forbidden_polygons,
    interference_segments,
    interference_sets,
    interference_strips,
    limit_section,
    limited_area,
)
from cdpr_design.limits.lengths import annuli
from cdpr_design.testing.reference import cable_gap
from cdpr_design.workspace.records import geometry, record

CROSS = "Example spatial cross_8_cables"
TILT = rpy(10, 10, 0)


def _random_robot(seed):
    rng = np.random.default_rng(seed)
    base = rng.uniform(-2, 2, (8, 3))
    platform = rng.uniform(-0.3, 0.3, (8, 3))
    return Robot(base=base, platform=platform, name=f"random {seed}")


CASES = [
    (library.load("IPAnema 2"), rpy(5, -3, 10)),
    (library.load(CROSS), TILT),
    (_random_robot(3), rpy(0, 20, -15)),
]


# -- the coplanarity plane and the wedges ------------------------------------------------------
@pytest.mark.parametrize("robot,R", CASES, ids=["ipanema2", "cross8", "random"])
def test_coplanarity_is_the_linear_plane(robot, R):
    """det[A_j - A_i, p + R b_i - A_i, p + R b_j - A_i] (numpy's det) equals n . p + c."""
    rng = np.random.default_rng(0)
    Rb, A = robot.platform @ R.T, robot.base
    p = rng.uniform(-3, 3, (50, 3))
    for s in interference_sets(robot, R):
        if s.kind != "wedges":
            continue
        i, j = s.cables
        M = np.stack(
            [np.broadcast_to(A[j] - A[i], p.shape), p + Rb[i] - A[i], p + Rb[j] - A[i]], axis=-1
        )
        np.testing.assert_allclose(
            np.linalg.det(M), p @ s.normal + s.offset, atol=1e-10 * np.abs(s.normal).sum() * 10
        )


@pytest.mark.parametrize("robot,R", CASES, ids=["ipanema2", "cross8", "random"])
def test_wedges_against_brute_force(robot, R):
    """On a wedge the cables meet (to 1e-9 L); just
    off it, in and out of its plane, they do not."""
    rng = np.random.default_rng(1)
    L = robot.length_scale
    for s in interference_sets(robot, R):
        if s.kind != "wedges":
            continue
        i, j = s.cables
        n = s.normal / np.linalg.norm(s.normal)
        for apex, (e1, e2) in zip(s.apexes, s.edges):
            ab = rng.uniform(0, 1, (40, 2)) * (L / np.linalg.norm([e1, e2], axis=1))
            on = apex + ab[:, :1] * e1 + ab[:, 1:] * e2
            assert cable_gap(robot, R, i, j, on).max() <= 1e-9 * L
            for delta in (1e-6, 1e-3, 1e-1):  # off the plane, either side
                for sign in (1, -1):
                    assert cable_gap(robot, R, i, j, on + sign * delta * L * n).min() > 0
            # in the plane, just across an edge of the wedge (and not on the other wedge)
            for k, e in enumerate((e1, e2)):
                coef = ab.copy()
                coef[:, k] = -1e-4 * L / np.linalg.norm(e)
                out = apex + coef[:, :1] * e1 + coef[:, 1:] * e2
                assert cable_gap(robot, R, i, j, out).min() > 0


@pytest.mark.parametrize("robot,R", CASES, ids=["ipanema2", "cross8", "random"])
def test_segments_against_a_scan_of_the_line(robot, R):
    """Along the plane's trace at height z, the brute-force zero set is the segments."""
    from cdpr_design.section.trace import default_bounds

    bounds = default_bounds(robot, R)
    z0, z1 = robot.base[:, 2].min(), robot.base[:, 2].max()
    checked = 0
    for z in np.linspace(z0, z1, 5)[1:-1]:
        segs = interference_segments(robot, z, R, bounds)
        for s in interference_sets(robot, R):
            if s.kind != "wedges" or np.hypot(*s.normal[:2]) < 1e-9 * np.linalg.norm(s.normal):
                continue
            i, j = s.cables
            n = s.normal
            along = np.array([-n[1], n[0]]) / np.hypot(n[0], n[1])
            foot = -(n[2] * z + s.offset) / (n[0] ** 2 + n[1] ** 2) * n[:2]
            t = np.linspace(-30, 30, 60001) * robot.length_scale
            xy = foot + t[:, None] * along
            keep = (
                (xy[:, 0] >= bounds[0])
                & (xy[:, 0] <= bounds[1])
                & (xy[:, 1] >= bounds[2])
                & (xy[:, 1] <= bounds[3])
            )
            xy = xy[keep]
            if not len(xy):
                continue
            p = np.column_stack([xy, np.full(len(xy), z)])
            meet = cable_gap(robot, R, i, j, p) <= 1e-9 * robot.length_scale
            mine = [g for g in segs if g.cables == (i, j)]
            covered = np.zeros(len(xy), dtype=bool)
            step = t[1] - t[0]
            for g in mine:
                a, b = g.points
                ln = shapely.LineString([a, b]) if g.kind == "segment" else shapely.Point(a)
                covered |= shapely.distance(ln, shapely.points(xy)) <= 1e-9 * robot.length_scale
            # the scan's points that meet are on a segment,
            # and vice versa (except within a step of an end)
            ends = np.array([pt for g in mine for pt in g.points]).reshape(-1, 2)
            near_end = (
                np.zeros(len(xy), dtype=bool)
                if not len(ends)
                else np.min(np.linalg.norm(xy[:, None] - ends[None], axis=-1), axis=1) <= 2 * step
            )
            assert np.all((meet == covered) | near_end), (i, j, z)
            checked += int(covered.sum())
    assert checked > 0


def test_segments_clipped_ends_meet_exactly():
    """Every returned segment's end points and midpoint have the cables meeting."""
    for robot, R in CASES:
        for z in (0.3, 0.8, 2.0, 3.1):
            for g in interference_segments(robot, z, R):
                if g.kind != "segment":
                    continue
                i, j = g.cables
                pts = np.vstack([g.points, g.points.mean(axis=0)])
                p = np.column_stack([pts, np.full(3, z)])
                assert cable_gap(robot, R, i, j, p).max() <= 1e-9 * robot.length_scale


# -- degenerate pairs ---------------------------------------------------------------------------
def _robot(base, platform):
    return Robot(base=np.array(base, dtype=float), platform=np.array(platform, dtype=float))


IP2 = library.load("IPAnema 2")


def test_ipanema2_pairs_and_the_horizontal_plane_at_its_top_face():
    """IPAnema 2 at identity: the cables of one horizontal layer are parallel legs (rays) or
    span horizontal planes (the top face z = 4.75): there the touching set is 2-D, and lies
    outside the tracer's bounds (the diagonal cables would cross only with the platform
    beyond the frame)."""
    kinds = {s.cables: s.kind for s in interference_sets(IP2)}
    assert kinds[(0, 1)] == "rays"  # A_2 - A_1 = (8, 0, 0), b_2 - b_1 = (1.3, 0, 0): same sense
    assert kinds[(0, 2)] == "wedges"
    assert not [g for g in interference_segments(IP2, 4.75) if g.kind == "polygon"]
    flat = [
        g
        for g in interference_segments(IP2, 4.75, bounds=(-10, 10, -10, 10))
        if g.kind == "polygon"
    ]
    assert {g.cables for g in flat} == {(0, 2), (1, 3)}
    for g in flat:
        i, j = g.cables
        poly = shapely.Polygon(g.points)
        rng = np.random.default_rng(2)
        b = poly.bounds
        xy = rng.uniform(b[:2], b[2:], (400, 2))
        inside = shapely.contains_xy(poly, xy[:, 0], xy[:, 1])
        gap = cable_gap(IP2, np.eye(3), i, j, np.column_stack([xy, np.full(len(xy), 4.75)]))
        assert np.all(gap[inside] <= 1e-9 * IP2.length_scale)
        far = shapely.distance(poly.boundary, shapely.points(xy)) > 1e-6
        assert np.all(gap[~inside & far] > 0)
    assert not [
        g
        for g in interference_segments(IP2, 4.75 + 1e-6, bounds=(-10, 10, -10, 10))
        if g.kind == "polygon"
    ]


def test_shared_anchor_parallel_and_antiparallel_pairs():
    base = [[0, 0, 2], [0, 0, 2], [2, 0, 2], [0, 2, 0], [2, 2, 0], [2, 0, 0], [0, 0, 0], [1, 1, 3]]
    plat = [
        [-0.1, 0, 0],
        [0.1, 0, 0],
        [0.3, 0, 0],
        [0, 0.1, 0],
        [0, -0.1, 0.1],
        [0.1, 0.1, -0.1],
        [-0.1, -0.1, -0.1],
        [0, 0, 0.2],
    ]
    robot = _robot(base, plat)
    sets = {s.cables: s for s in interference_sets(robot)}
    assert sets[(0, 1)].kind == "rays" and sets[(0, 1)].shared == "anchor"
    # cables 1 and 3: A_3 - A_1 = (2, 0, 0), b_3 - b_1 = (0.4, 0, 0): trapezoid legs
    assert sets[(0, 2)].kind == "rays" and not sets[(0, 2)].shared
    # cables 4 and 5: A_5 - A_4 = (2, 0, 0), b_5 - b_4 = (0, -0.2, 0.1): generic
    assert sets[(3, 4)].kind == "wedges"
    rng = np.random.default_rng(3)
    p = rng.uniform(0.2, 1.8, (200, 3))
    # a shared anchor: the cables meet at A (not counted); away from collinear, apart
    from cdpr_design.limits import pair_distance

    order = list(combinations(range(robot.m), 2))
    d = pair_distance(robot, p)
    assert np.all(d[:, order.index((0, 1))] > 0)
    # on the rays (collinear, one cable inside the other) they overlap
    s = sets[(0, 1)]
    on = s.apexes[0] + rng.uniform(0.1, 5, (20, 1)) * s.edges[0][1]
    assert np.all(pair_distance(robot, on)[:, order.index((0, 1))] <= 1e-12)
    # antiparallel offsets: diagonals of a trapezoid, crossed everywhere
    base2 = [[0, 0, 2], [2, 0, 2]] + base[2:]
    plat2 = [[0.1, 0, 0], [-0.1, 0, 0]] + plat[2:]
    r2 = _robot(base2, plat2)
    s2 = {s.cables: s for s in interference_sets(r2)}[(0, 1)]
    assert s2.kind == "everywhere"
    assert cable_gap(r2, np.eye(3), 0, 1, p).max() <= 1e-12
    segs = [g for g in interference_segments(r2, 1.0) if g.cables == (0, 1)]
    assert [g.kind for g in segs] == ["everywhere"]


def test_coinciding_attachments_are_rays():
    base = [[0, 0, 2], [2, 0, 2], [2, 2, 2], [0, 2, 2], [0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]]
    plat = [[0, 0, 0.1]] * 2 + [
        [0.1, 0.1, 0.1],
        [-0.1, 0.1, 0.1],
        [-0.1, -0.1, -0.1],
        [0.1, -0.1, -0.1],
        [0.1, 0.1, -0.1],
        [-0.1, 0.1, -0.1],
    ]
    robot = _robot(base, plat)
    s = {s.cables: s for s in interference_sets(robot)}[(0, 1)]
    assert s.kind == "rays" and s.shared == "attachment"


# -- crossing cables in real robots ------------------------------------------------------------
def test_crossed_robot_interferes_and_ipanema2_does_not_inside_its_wcw():
    """The tilted crossed 8-cable robot: cables 4 and 6 cross inside every cross-section of
    its WCW from z = 0 to 1; at z = 0.8 they and cables 2 and 8 split it into 3 regions.
    IPAnema 2 at identity: its crossings (cables sharing a post) lie outside the WCW."""
    robot = library.load(CROSS)
    sl = trace_slice(robot, 0.8, TILT, exhaustive=True)
    ls = limit_section(robot, sl)
    assert ls.interfering_pairs() == [(2, 8), (4, 6)]
    assert ls.interference_region.regions == 3
    assert 0 < sl.area - ls.interference_free_area < 1e-3
    for z in (1.5, 3.0, 4.5):
        s2 = trace_slice(IP2, z, exhaustive=True)
        l2 = limit_section(IP2, s2)
        assert l2.interfering_pairs() == []
        assert l2.interference_free_area == pytest.approx(s2.area, rel=1e-12)
        outside = [g for g, t in zip(l2.segments, l2.touching) if not t and g.kind == "segment"]
        assert {tuple(c + 1 for c in g.cables) for g in outside} >= {
            (1, 5),
            (2, 6),
            (3, 7),
            (4, 8),
        }
    # rolled, pitched and yawed by 10 degrees, cables 3-7 and 4-8 cross inside and cut it in 3
    s3 = trace_slice(IP2, 3.0, rpy(10, -10, 10), exhaustive=True)
    l3 = limit_section(IP2, s3)
    assert l3.interfering_pairs() == [(3, 7), (4, 8)]
    assert l3.interference_region.regions == 3 and l3.interference_region.how == "home"
    assert 0.7 * s3.area < l3.interference_free_area < 0.9 * s3.area


def _flood_reference(robot, R, z, xs, ys, tol):
    """Grid reference of the regions on a rectilinear grid: WCW points by the null-space test;
    two neighbours are connected unless the cables of some pair meet (brute force) where the
    coplanarity det (numpy's, linear along the edge) vanishes between them."""
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
    inside = wrench_closure(robot, P, R).reshape(X.shape)
    Rb, A = robot.platform @ R.T, robot.base
    blocked = {
        0: np.zeros((len(xs) - 1, len(ys)), bool),
        1: np.zeros((len(xs), len(ys) - 1), bool),
    }
    for i, j in combinations(range(robot.m), 2):

        def det(p):  # the triple product of the four end points, expanded here
            return np.einsum("k,nk->n", A[j] - A[i], np.cross(p + Rb[i] - A[i], p + Rb[j] - A[i]))

        D = det(P).reshape(X.shape)
        for axis in (0, 1):
            a = D[:-1] if axis == 0 else D[:, :-1]
            b = D[1:] if axis == 0 else D[:, 1:]
            cross = np.flatnonzero((np.sign(a) != np.sign(b)).ravel())
            if not len(cross):
                continue
            lam = (a.ravel()[cross] / (a.ravel()[cross] - b.ravel()[cross]))[:, None]
            Pa = (
                P.reshape(X.shape + (3,))[:-1] if axis == 0 else P.reshape(X.shape + (3,))[:, :-1]
            ).reshape(-1, 3)[cross]
            Pb = (
                P.reshape(X.shape + (3,))[1:] if axis == 0 else P.reshape(X.shape + (3,))[:, 1:]
            ).reshape(-1, 3)[cross]
            gap = cable_gap(robot, R, i, j, Pa + lam * (Pb - Pa))
            flat = blocked[axis].ravel()
            flat[cross[gap <= tol]] = True
            blocked[axis] = flat.reshape(blocked[axis].shape)
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    idx = np.arange(X.size).reshape(X.shape)
    rows, cols = [], []
    for axis in (0, 1):
        a = idx[:-1] if axis == 0 else idx[:, :-1]
        b = idx[1:] if axis == 0 else idx[:, 1:]
        ia = inside[:-1] if axis == 0 else inside[:, :-1]
        ib = inside[1:] if axis == 0 else inside[:, 1:]
        ok = ia & ib & ~blocked[axis]
        rows.append(a[ok])
        cols.append(b[ok])
    g = coo_matrix(
        (np.ones(sum(len(r) for r in rows)), (np.concatenate(rows), np.concatenate(cols))),
        shape=(X.size, X.size),
    )
    _, labels = connected_components(g, directed=False)
    return X, Y, inside, labels.reshape(X.shape)


def test_interference_free_area_against_a_grid_flood_fill():
    """z = 0.8: cables 2-8 and 4-6 cut two slivers (~1 mm wide in x) off the top-right corner;
    their area against a 4-connected flood fill (20 µm columns there, 0.2 mm rows)."""
    robot = library.load(CROSS)
    z = 0.8
    sl = trace_slice(robot, z, TILT, exhaustive=True)
    ls = limit_section(robot, sl)
    hx, hy = 2e-5, 2e-4
    xs = np.concatenate([np.arange(0.2, 0.955, 2e-3), np.arange(0.955, 0.975, hx)])
    ys = np.arange(0.86, 0.96, hy)
    X, Y, inside, labels = _flood_reference(robot, TILT, z, xs, ys, 1e-9 * robot.length_scale)
    wx = np.gradient(xs)
    cell = wx[:, None] * hy * np.ones_like(X)
    k = np.unravel_index(
        np.argmin((X - 0.5) ** 2 + (Y - 0.87) ** 2), X.shape
    )  # in the main region
    assert inside[k]
    fine = X > 0.956
    lost_ref = (cell * (inside & (labels != labels[k]) & fine)).sum()
    lost = ls.wcw_area - ls.interference_free_area
    slivers = ls.polygon.difference(ls.interference_region.geometry)
    assert slivers.bounds[0] > 0.956 and slivers.bounds[2] < 0.975 and slivers.bounds[1] > 0.86
    # the grid errs by about half a cell across the slivers' boundary: long sides in x, ends in y
    bar = sum(
        max(hx * abs(b[3] - b[1]), 0) + hy * abs(b[2] - b[0])
        for b in (p.bounds for p in getattr(slivers, "geoms", [slivers]))
    )
    assert lost_ref > 0 and abs(lost - lost_ref) < bar, (lost, lost_ref, bar)


def test_strips_against_brute_force_and_monte_carlo():
    """Radius 1 mm: inside a strip polygon the cables are within 2 r, outside they are not
    (except next to the polygon's boundary); the strip's area against Monte Carlo."""
    robot = library.load(CROSS)
    r, z = 1e-3, 0.8
    sets = interference_sets(robot, TILT)
    chosen = [
        s for s in sets if s.cables in {(1, 7), (2, 4), (3, 5), (0, 1), (0, 4), (5, 6)}
    ]  # 3 touch, 3 do not
    strips = interference_strips(robot, z, r, TILT, sets=chosen)
    assert {c for c, _ in strips} == {(1, 7), (2, 4), (3, 5)}
    from cdpr_design.section.trace import default_bounds

    xmin, xmax, ymin, ymax = default_bounds(robot, TILT)  # where the strips are clipped
    rng = np.random.default_rng(5)
    for (i, j), g in strips:
        b = g.bounds
        pad = 10 * r
        n = 20000
        lo = [max(b[0] - pad, xmin), max(b[1] - pad, ymin)]
        hi = [min(b[2] + pad, xmax), min(b[3] + pad, ymax)]
        xy = rng.uniform(lo, hi, (n, 2))
        inside = shapely.contains_xy(g, xy[:, 0], xy[:, 1])
        near = cable_gap(robot, TILT, i, j, np.column_stack([xy, np.full(n, z)])) <= 2 * r
        # vertices on the exact level set h = r / 2 apart; chords within h^2 kappa / 8 = r / 32 at
        # caps of radius r, within a step h where the distance grazes 2 r (cables 3 and 5 run
        # about 2 r apart over a wide area)
        edge = shapely.distance(g.boundary, shapely.points(xy)) <= r / 2
        assert np.all((inside == near) | edge)
        frac = near.mean()
        box = (hi[0] - lo[0]) * (hi[1] - lo[1])
        sigma = box * np.sqrt(frac * (1 - frac) / n)
        assert abs(g.area - frac * box) <= 4 * sigma + 1e-12, ((i, j), g.area, frac * box, sigma)
    xy = rng.uniform([xmin, ymin], [xmax, ymax], (20000, 2))
    p = np.column_stack([xy, np.full(len(xy), z)])
    for i, j in ((0, 1), (0, 4), (5, 6)):  # the pairs without a strip stay apart
        assert cable_gap(robot, TILT, i, j, p).min() > 2 * r


# -- collisions ------------------------------------------------------------------------------
def _lp_cuts(o, e, N, c):
    """Does the segment (o, e] meet the interior of {N
    x <= c}? max slack s over t in (0, 1] (HiGHS)."""
    from scipy.optimize import linprog

    d = e - o
    res = linprog(
        [0, -1],
        A_ub=np.column_stack([N @ d, np.ones(len(N))]),
        b_ub=c - N @ o,
        bounds=[(1e-9, 1), (None, 1)],
        method="highs",
    )
    return res.status == 0 and -res.fun > 1e-9


def _box_halfspaces(box):
    return np.vstack([np.eye(3), -np.eye(3)]), np.concatenate([box[1], -box[0]])


def _hull_halfspaces(points):
    from scipy.spatial import ConvexHull

    eq = ConvexHull(points).equations
    return eq[:, :3], -eq[:, 3]


COLLISION_CASES = [
    (IP2, rpy(0, 0, 0)),
    (IP2, rpy(10, -5, 20)),
    (library.load(CROSS), TILT),
    # a box platform body inside the attachments (they are outside it) and a frame body
    (
        IP2.replace(
            platform_body=np.array([[-0.5, -0.08, 0.3], [0.5, 0.08, 0.7]]),
            frame_bodies=np.array(
                [[[-1.0, -1.0, 0.0], [1.0, 1.0, 1.5]], [[3.5, -3.0, 0.0], [4.0, 3.0, 5.0]]]
            ),
        ),
        rpy(0, 5, 0),
    ),
]


@pytest.mark.parametrize(
    "robot,R", COLLISION_CASES, ids=["ipanema2", "ipanema2-tilted", "cross8", "boxes"]
)
def test_collision_polyhedra_against_an_lp(robot, R):
    rng = np.random.default_rng(7)
    box = robot.frame_box
    P = rng.uniform(box[0], box[1], (40, 3))
    polys = collision_polyhedra(robot, R)
    # also positions inside and next to the forbidden polygons of a few cross-sections
    for z in np.linspace(box[0][2], box[1][2], 4)[1:-1]:
        found = forbidden_polygons(robot, z, R, polyhedra=polys)
        for ph, poly in [
            found[k] for k in rng.choice(len(found), min(4, len(found)), replace=False)
        ]:
            c = poly.mean(axis=0)
            for f in (0.5, 0.99, 1.01, 1.5):
                v = poly[rng.integers(len(poly))]
                P = np.vstack([P, [*(c + f * (v - c)), z]])
    hit = collides(robot, P, R, polys)
    Rb, A = robot.platform @ R.T, robot.base
    if robot.platform_body is not None:
        N, c = _box_halfspaces(robot.platform_body)
    else:
        N, c = _hull_halfspaces(robot.platform)
    N = N @ R.T
    ref = np.array([[_lp_cuts(Rb[i], A[i] - p, N, c) for i in range(robot.m)] for p in P])
    for fb in robot.frame_bodies if robot.frame_bodies is not None else []:
        Nf, cf = _box_halfspaces(fb)
        ref |= np.array([[_lp_cuts(A[i], p + Rb[i], Nf, cf) for i in range(robot.m)] for p in P])
    assert ref.sum() > 5
    assert np.array_equal(hit, ref)


def test_cable_leaving_along_a_face_is_not_a_collision():
    """IPAnema 2's attachments are hull vertices; a cable running along a face only grazes it."""
    from cdpr_design.limits.collisions import cutting_ends, platform_body

    body = platform_body(IP2)
    b = IP2.platform[0]
    G, g = cutting_ends(b, body)
    other = IP2.platform[1]  # an edge of the hull: direction along the surface
    assert not np.all(G @ (b + 5 * (other - b)) < g)
    centre = IP2.platform.mean(axis=0)
    assert np.all(G @ (b + 5 * (centre - b)) < g)  # into the body


def test_flat_platform_has_no_collisions():
    robot = library.load("IPAnema 2").replace(platform=np.array(IP2.platform) * [1, 1, 0])
    assert collision_polyhedra(robot) == []


# -- cable lengths ---------------------------------------------------------------------------
def test_annuli_against_direct_distances():
    rng = np.random.default_rng(8)
    lengths = np.column_stack([rng.uniform(1.0, 3.0, 8), rng.uniform(4.0, 7.0, 8)])
    R = rpy(5, 0, 10)
    z = 2.7
    rings = annuli(IP2, z, R, lengths)
    xy = rng.uniform(-5, 5, (5000, 2))
    p = np.column_stack([xy, np.full(len(xy), z)])
    ell = np.linalg.norm((IP2.base - IP2.platform @ R.T)[None] - p[:, None], axis=-1)
    for a in rings:
        rad = np.linalg.norm(xy - a.centre, axis=1)
        inside = (rad >= a.inner) & (rad <= a.outer)
        assert np.array_equal(
            inside,
            (ell[:, a.cable] >= lengths[a.cable, 0]) & (ell[:, a.cable] <= lengths[a.cable, 1]),
        )


def test_limited_area_closed_forms():
    sq = np.array([[0, 0], [2, 0], [2, 2], [0, 2.0]])
    assert limited_area([sq], [((0, 0), 1.0)]) == pytest.approx(np.pi / 4, abs=1e-14)
    assert limited_area([sq], [], [((1, 1), 0.5)]) == pytest.approx(4 - np.pi / 4, abs=1e-14)
    lens = 2 * np.arccos(0.5) - 0.5 * np.sqrt(3)  # two unit disks 1 apart
    assert limited_area([sq * 3 - 3], [((0, 0), 1.0), ((1, 0), 1.0)]) == pytest.approx(
        lens, abs=1e-14
    )
    ring = [((1, 1), 0.9)], [((1, 1), 0.4)]
    assert limited_area([sq], *ring) == pytest.approx(np.pi * (0.81 - 0.16), abs=1e-14)


def test_length_limited_area_against_monte_carlo():
    """IPAnema 2 at z = 3 with lengths [1.5, 6.5] m: exact circles against Monte Carlo of the
    null-space test and the lengths."""
    from cdpr_design.limits import length_ok

    lengths = [1.5, 6.5]
    sl = trace_slice(IP2, 3.0, exhaustive=True)
    ls = limit_section(IP2, sl, lengths=lengths)
    assert 0 < ls.length_limited_area < sl.area
    rng = np.random.default_rng(9)
    xmin, xmax, ymin, ymax = sl.bounds
    n = 400_000
    p = np.column_stack([rng.uniform(xmin, xmax, n), rng.uniform(ymin, ymax, n), np.full(n, 3.0)])
    ok = wrench_closure(IP2, p) & np.all(length_ok(IP2, p, lengths=lengths), axis=1)
    box = (xmax - xmin) * (ymax - ymin)
    frac = ok.mean()
    sigma = box * np.sqrt(frac * (1 - frac) / n)
    assert abs(ls.length_limited_area - frac * box) < 4 * sigma


def test_limited_area_of_a_curved_cross_section_against_high_resolution_circles():
    """The tilted crossed robot (cubic arcs) with lengths: the exact-circle area against shapely
    with 2^16-gon circles (their own error ~1e-9 of the area) on the same polygon."""
    robot = library.load(CROSS)
    sl = trace_slice(robot, 0.5, TILT, exhaustive=True)
    g = geometry(record(0, sl))
    rings = annuli(robot, 0.5, TILT, [0.35, 0.95])
    ref = g
    for a in rings:
        ref = ref.intersection(shapely.Point(*a.centre).buffer(a.outer, quad_segs=2**14))
        if a.inner > 0:
            ref = ref.difference(shapely.Point(*a.centre).buffer(a.inner, quad_segs=2**14))
    rings_xy = [np.asarray(g.exterior.coords)] + [np.asarray(h.coords) for h in g.interiors]
    mine = limited_area(
        rings_xy,
        [(a.centre, a.outer) for a in rings],
        [(a.centre, a.inner) for a in rings if a.inner],
    )
    assert 0 < mine < g.area
    assert mine == pytest.approx(ref.area, rel=1e-7)


# -- bad input -------------------------------------------------------------------------------
def _toml(tmp_path, extra_cable="", extra_top="", count=8):
    robot = library.load(CROSS)
    lines = ['name = "t"', extra_top]
    for i in range(robot.m):
        lines += [
            "[[cable]]",
            f"base = {robot.base[i].tolist()}",
            f"platform = {robot.platform[i].tolist()}",
        ]
        if i < count and extra_cable:
            lines.append(extra_cable)
    path = tmp_path / "robot.toml"
    path.write_text("\n".join(lines))
    return path


def test_robot_file_lengths_and_bodies(tmp_path):
    r = Robot.from_toml(_toml(tmp_path, "length = [0.1, 1.5]"))
    assert r.cable_lengths.shape == (8, 2)
    assert Robot.from_dict(r.to_dict()) == r
    with pytest.raises(
        RobotFileError, match=r"robot.toml: cable 1: field 'length': expected 0 <= L_min <= L_max"
    ):
        Robot.from_toml(_toml(tmp_path, "length = [2.0, 1.5]"))
    with pytest.raises(
        RobotFileError,
        match=r"field 'length': give \[L_min, L_max\] for every cable or for none \(7 of 8",
    ):
        Robot.from_toml(_toml(tmp_path, "length = [0.1, 1.5]", count=7))
    with pytest.raises(
        RobotFileError, match=r"cable 1: field 'length': expected a list of 2 numbers"
    ):
        Robot.from_toml(_toml(tmp_path, "length = [0.1]"))
    top = "[platform_body]\nmin = [0.1, 0, 0]\nmax = [0, 1, 1]"
    with pytest.raises(RobotFileError, match=r"field 'platform_body': expected min < max"):
        Robot.from_toml(_toml(tmp_path, extra_top=top))
    top = "[[frame_body]]\nmin = [0, 0, 0]\nmax = [1, 1]"
    with pytest.raises(RobotFileError, match=r"frame_body 1.max: expected a list of 3 numbers"):
        Robot.from_toml(_toml(tmp_path, extra_top=top))
    top = "[[frame_body]]\nmin = [0, 0, 0]\nmax = [1, 1, 0.2]"
    r = Robot.from_toml(_toml(tmp_path, extra_top=top))
    assert r.frame_bodies.shape == (1, 2, 3) and Robot.from_dict(r.to_dict()) == r


def test_api_bad_values():
    robot = library.load(CROSS)
    with pytest.raises(InputError, match="cable radius"):
        interference_strips(robot, 0.5, -1e-3)
    with pytest.raises(InputError, match="expected one \\[L_min, L_max\\] or 8 of them"):
        annuli(robot, 0.5, None, [[0, 1]] * 7)
    with pytest.raises(InputError, match="cable 2: expected finite 0 <= L_min <= L_max"):
        annuli(robot, 0.5, None, [[0, 1], [2, 1]] + [[0, 1]] * 6)


# -- task boxes ------------------------------------------------------------------------------
def test_task_box_limits_against_sampling():
    """A task box meets a pair's touching set iff sampled points of the wedges fall in it
    (the brute-force distance confirms they touch there); collisions and lengths against
    dense samples of the box."""
    from cdpr_design.limits import length_ok
    from cdpr_design.limits.taskbox import task_box_limits

    R = rpy(10, -10, 10)
    rng = np.random.default_rng(13)
    for box in (
        [-0.5, 0.5, -0.5, 0.5, 2.5, 3.5],
        [1.5, 3.0, -1.0, 0.5, 2.0, 3.0],
        [-3.0, -2.0, 1.5, 2.5, 1.0, 2.0],
        [-3.6, -2.8, -3.2, -2.4, 2.8, 3.2],
    ):
        lo, hi = np.array(box[0::2]), np.array(box[1::2])
        got = task_box_limits(IP2, box, R, lengths=[1.5, 6.5])
        # the cross-section method at 41 heights through the box, each hit confirmed by the
        # brute-force distance at a point of the segment inside the box
        want = set()
        rect = shapely.box(lo[0], lo[1], hi[0], hi[1])
        for z in np.linspace(lo[2], hi[2], 41):
            for g in interference_segments(IP2, z, R):
                if g.kind != "segment":
                    continue
                piece = shapely.LineString(g.points).intersection(rect)
                if piece.is_empty or piece.length == 0:
                    continue
                c = np.array(piece.interpolate(0.5, normalized=True).coords[0])
                assert (
                    cable_gap(IP2, R, *g.cables, np.array([[*c, z]]))[0] < 1e-9 * IP2.length_scale
                )
                want.add((g.cables[0] + 1, g.cables[1] + 1))
        assert set(got.interference) == want, (box, got.interference, want)
        p = rng.uniform(lo, hi, (20000, 3))
        p = np.vstack(
            [
                p,
                [
                    [x, y, z]
                    for x in lo[:1].tolist() + hi[:1].tolist()
                    for y in (lo[1], hi[1])
                    for z in (lo[2], hi[2])
                ],
            ]
        )
        bad_len = sorted(
            set(np.flatnonzero(~np.all(length_ok(IP2, p, R, [1.5, 6.5]), axis=0)) + 1)
        )
        assert got.lengths == bad_len
        cut = sorted(set(np.flatnonzero(collides(IP2, p, R).any(axis=0)) + 1))
        assert sorted({c for c, _ in got.collisions}) == cut
