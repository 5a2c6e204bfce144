"""Cross-sections of the wrench-feasible workspace: exact arcs, or rows as the reference.

The WFW's boundary is made of pieces of the surfaces ``capacity margin = 0``, which
carry square roots (unit columns) and are not the cubic curves of the WCW.
:func:`trace_wfw_slice` traces them exactly by default (``method="arcs"``,
:mod:`~cdpr_design.wfw.trace`: loops of arcs labelled with their facet terms).  With
``method="rows"`` the cross-section at height z is computed row by row, the reference the
tests and the harness compare the arcs with:

1. **Seed.**  When the required box of cable wrenches contains the origin (the
   external box reaches the weight's opposite in every direction, e.g. no weight),
   every wrench-feasible pose is in the WCW (a positive margin puts a ball about 0 in
   Z, so W's columns positively span R^6): the rows are cut from the exact WCW cross-section
   (:func:`~cdpr_design.section.trace_slice`).  Otherwise (e.g. only the weight, a
   suspended robot) the WFW can leave the WCW and the rows span the bounds' rectangle
   (``seed = "bounds"``; ``touches_bounds`` says when the WFW reaches it).
2. **Rows.**  On a row y = const each chord of the seed is sampled at ``samples``
   points; sign changes of ``margin - threshold`` are bracketed, and so is every sampled
   local extremum of the margin close enough to the threshold to hide a pair of roots
   (a golden-section search decides it); every bracket is solved by Illinois regula
   falsi with bisection steps to ``1e-12`` of the bounds.  A chord end where the WFW
   still holds (the seed's polygon lies inside the exact boundary) is pushed outwards.
3. **Events.**  Heights where the number of intervals on a row changes (a component
   begins or ends, two merge, a hole opens) are bracketed by bisection to
   ``max(1e-11, 1e-3 tol)`` of the bounds' height (brackets within 1e-7 of it are one); there the
   width w(y) has square-root ends or jumps.
4. **Area.**  ``A = ∫ w(y) dy`` by adaptive Simpson with Richardson correction in a
   cos-substituted variable on each piece between events
   (:func:`cdpr_design.workspace.quadrature.simpson`, the WCW evaluator's quadrature),
   to ``tol`` relative; nodes that reveal a new event start another round.  The error
   estimate adds the trapezoids across the event brackets.

A piece of the WFW narrower than a chord's sampling step and far below the threshold at
every sample, or lying between two rows of the initial scan and the quadrature's nodes,
can be missed; the sampling is dense enough for the library robots (tests).
"""

from __future__ import annotations

import time

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation_stack
from ..section import trace_slice
from ..section.trace import default_bounds
from ..workspace.quadrature import simpson
from ..workspace.records import geometry, record
from ..wrench import wrench_matrix
from .capacity import DEFAULT_RANK_TOL, DEFAULT_TOL, margin_inputs, zonotope_margin
from .types import WfwSlice
from .wrench_set import WrenchSet

__all__ = ["WfwSlice", "trace_wfw_slice", "seed_contains_wfw", "DEFAULT_AREA_TOL"]

#: Relative tolerance of a WFW cross-section's area.
DEFAULT_AREA_TOL = 1e-6
#: Samples per chord of the seed.
SAMPLES = 32
#: Rows of the first scan in y.
SCAN_ROWS = 41
#: Row roots are solved to this fraction of the bounds' width.
X_TOL = 1e-12
#: Events are bracketed to this fraction of the bounds' height, or to 1e-3 tol of it if
#: wider (the trapezoid across a bracket costs at most its width times the row width).
Y_TOL = 1e-11
#: Golden-section steps deciding whether a sampled extremum
#: hides two roots (0.618^40 ~ 4e-9 of two samples' spacing).
GOLDEN_STEPS = 40
#: Intervals narrower than this fraction of the bounds' width are dropped (root pairs at
#: rounding level where the margin touches the threshold).
MIN_WIDTH = 1e-9
#: Event brackets closer than this fraction of the bounds' height are one bracket.
CLUSTER = 1e-7
#: Rounds of quadrature, each followed by a search for events between its nodes.
MAX_ROUNDS = 5


def seed_contains_wfw(robot, wrench_set=None, *, mass=None, gravity=None) -> bool:
    """Whether the WCW contains the WFW for this wrench set: the box of cable wrenches
    (:meth:`~.wrench_set.WrenchSet.cable_box`) contains the origin.

    A feasible pose has a positive margin: a ball about the box, so about the origin,
    lies in the available wrench set, and W's columns positively span R^6."""
    centre, half = (wrench_set or WrenchSet()).cable_box(robot, mass, gravity)
    return bool(np.all(np.abs(centre) <= half))


class _Rows:
    """Computes and caches the WFW intervals of rows
    y = const (the ``slicer`` of :func:`simpson`)."""

    def __init__(self, robot, z, R, region, bounds, params, samples):
        self.robot, self.z, self.R, self.region, self.bounds = robot, float(z), R, region, bounds
        self.t_min, self.t_max, self.centre, self.half, self.L, self.threshold, self.rank_tol = (
            params
        )
        self.samples = samples
        self.span = bounds[1] - bounds[0]
        self.cache: dict[float, np.ndarray] = {}
        self.evaluations = 0
        self.touches = False

    # -- the point test along rows ------------------------------------------------------
    def margin(self, x, y) -> np.ndarray:
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        shape = x.shape
        p = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, self.z)])
        if not len(p):
            return np.zeros(shape)
        m = None
        for R in self.R:  # an orientation set: feasible at every orientation
            W = wrench_matrix(self.robot, p, R, moment_scale=self.L)
            mj, _ = zonotope_margin(
                W, self.t_min, self.t_max, self.centre, self.half, self.rank_tol
            )
            m = mj if m is None else np.minimum(m, mj)
        self.evaluations += len(p) * len(self.R)
        return (m - self.threshold).reshape(shape)

    def chords(self, ys) -> list:
        """Chords (k, 2) of the seed region on each row."""
        import shapely

        xmin, xmax = self.bounds[0] - self.span, self.bounds[1] + self.span
        lines = shapely.linestrings([[[xmin, y], [xmax, y]] for y in ys])
        out = []
        for g in shapely.intersection(lines, self.region):
            segs = []
            for part in getattr(g, "geoms", [g]):
                if part.geom_type == "LineString" and not part.is_empty:
                    xs = np.asarray(part.coords)[:, 0]
                    if xs.max() > xs.min():
                        segs.append((xs.min(), xs.max()))
            segs.sort()
            merged = []
            for a, b in segs:  # chords meeting at a vertex of the region are one chord
                if merged and a <= merged[-1][1]:
                    merged[-1][1] = max(merged[-1][1], b)
                else:
                    merged.append([a, b])
            out.append(np.array(merged, dtype=float).reshape(-1, 2))
        return out

    def get(self, tasks):
        ys = sorted({float(y) for _, y in tasks} - set(self.cache))
        if ys:
            for y, iv in zip(ys, self._solve(ys)):
                self.cache[y] = iv
        return [self.cache[float(y)] for _, y in tasks]

    def intervals(self, y) -> np.ndarray:
        return self.get([(0, y)])[0]

    def width(self, y) -> float:
        iv = self.intervals(y)
        return float(np.sum(iv[:, 1] - iv[:, 0]))

    # -- one batch of rows ----------------------------------------------------------------
    def _solve(self, ys) -> list:
        K = self.samples
        chords = self.chords(ys)
        owner = [(r, a, b) for r, ch in enumerate(chords) for a, b in ch]
        if not owner:
            return [np.zeros((0, 2)) for _ in ys]
        rid = np.array([o[0] for o in owner])
        a = np.array([o[1] for o in owner])
        b = np.array([o[2] for o in owner])
        yv = np.asarray(ys)[rid]
        a, b = self._extend(a, b, yv)
        xs = self._samples(a, b, yv, K)
        f = self.margin(xs, yv[:, None])
        # brackets: sign changes between samples
        inside = f > 0
        ci, cj = np.nonzero(inside[:, 1:] != inside[:, :-1])
        lo, hi = xs[ci, cj], xs[ci, cj + 1]
        flo, fhi = f[ci, cj], f[ci, cj + 1]
        chord = ci
        # hidden pairs of roots next to sampled extrema close to the threshold
        extra = self._hidden(xs, f, yv)
        if extra is not None:
            e_chord, e_lo, e_hi, e_flo, e_fhi = extra
            chord = np.concatenate([chord, e_chord])
            lo, hi = np.concatenate([lo, e_lo]), np.concatenate([hi, e_hi])
            flo, fhi = np.concatenate([flo, e_flo]), np.concatenate([fhi, e_fhi])
        roots = self._illinois(lo, hi, flo, fhi, yv[chord])
        entering = flo <= 0  # infeasible on the left: the root starts an interval
        out = [[] for _ in ys]
        for c in range(len(a)):
            sel = np.flatnonzero(chord == c)
            if not sel.size:
                continue
            order = sel[np.argsort(roots[sel], kind="stable")]
            start = None
            for k in order:
                if entering[k]:
                    start = roots[k]
                elif start is not None:
                    if roots[k] - start > MIN_WIDTH * self.span:
                        out[rid[c]].append((start, roots[k]))
                    start = None
        return [np.array(sorted(o), dtype=float).reshape(-1, 2) for o in out]

    def _samples(self, a, b, y, K):
        """K uniform samples per chord plus, from the nearest computed rows above and below,
        the middles of their intervals and of the gaps between them (features seen on a
        neighbouring row are looked for again): (chords, K + extra), sorted."""
        known = np.array(sorted(self.cache))
        hints = []
        for c in range(len(a)):
            h = []
            if len(known):
                k = np.searchsorted(known, y[c])
                for j in (k - 1, k):
                    if 0 <= j < len(known):
                        iv = self.cache[float(known[j])]
                        if len(iv):
                            h.extend(0.5 * (iv[:, 0] + iv[:, 1]))
                            h.extend(0.5 * (iv[1:, 0] + iv[:-1, 1]))
            h = np.array(h, dtype=float)
            hints.append(h[(h > a[c]) & (h < b[c])])
        extra = max((len(h) for h in hints), default=0)
        xs = np.empty((len(a), K + extra))
        base = np.linspace(0.0, 1.0, K)
        for c in range(len(a)):
            pts = np.concatenate(
                [a[c] + (b[c] - a[c]) * base, hints[c], np.full(extra - len(hints[c]), b[c])]
            )
            xs[c] = np.sort(pts)
        return xs

    def _extend(self, a, b, y):
        """Push chord ends outwards while the margin there is still positive."""
        xmin, xmax = self.bounds[0], self.bounds[1]
        for end, sign, limit in ((a, -1.0, xmin), (b, 1.0, xmax)):
            f = self.margin(end, y)
            step = np.full(len(end), 1e-9 * self.span)
            todo = f > 0
            for _ in range(60):
                if not todo.any():
                    break
                new = np.clip(end[todo] + sign * step[todo], xmin, xmax)
                end[todo] = new
                at_limit = new == limit
                f_new = self.margin(new, y[todo])
                still = (f_new > 0) & ~at_limit
                if np.any((f_new > 0) & at_limit):
                    self.touches = True
                idx = np.flatnonzero(todo)
                step[idx] *= 4.0
                todo[idx[~still]] = False
        return a, b

    def _hidden(self, xs, f, y):
        """Brackets around sampled local extrema of the margin that may hide two roots."""
        left, mid, right = f[:, :-2], f[:, 1:-1], f[:, 2:]
        slope = np.maximum(np.abs(mid - left), np.abs(right - mid))
        peak = (mid >= left) & (mid >= right) & (mid <= 0) & (mid > -2.0 * slope)
        dip = (mid <= left) & (mid <= right) & (mid > 0) & (mid < 2.0 * slope)
        ci, cj = np.nonzero(peak | dip)
        if not ci.size:
            return None
        sign = np.where(peak[ci, cj], 1.0, -1.0)  # maximise at peaks, minimise at dips
        lo, hi = xs[ci, cj].copy(), xs[ci, cj + 2].copy()
        g = (np.sqrt(5.0) - 1) / 2  # golden-section search on sign * margin
        yc = y[ci]
        c, d = hi - g * (hi - lo), lo + g * (hi - lo)
        fc, fd = sign * self.margin(c, yc), sign * self.margin(d, yc)
        for _ in range(GOLDEN_STEPS):
            lower = fc > fd  # the extremum lies in [lo, d]
            hi, lo = np.where(lower, d, hi), np.where(lower, lo, c)
            new_c = np.where(lower, hi - g * (hi - lo), d)
            new_d = np.where(lower, c, lo + g * (hi - lo))
            x = np.where(lower, new_c, new_d)
            fx = sign * self.margin(x, yc)
            fc, fd = np.where(lower, fx, fd), np.where(lower, fc, fx)
            c, d = new_c, new_d
        x_best = 0.5 * (lo + hi)
        f_best = self.margin(x_best, y[ci])
        hit = np.where(sign > 0, f_best > 0, f_best <= 0)
        if not hit.any():
            return None
        ci, cj, x_best, f_best = ci[hit], cj[hit], x_best[hit], f_best[hit]
        x0, x2 = xs[ci, cj], xs[ci, cj + 2]
        f0, f2 = f[ci, cj], f[ci, cj + 2]
        return (
            np.concatenate([ci, ci]),
            np.concatenate([x0, x_best]),
            np.concatenate([x_best, x2]),
            np.concatenate([f0, f_best]),
            np.concatenate([f_best, f2]),
        )

    def _illinois(self, lo, hi, flo, fhi, y):
        """Roots of margin - threshold in the brackets (sign change), vectorised: regula
        falsi with the Anderson-Björck weights, a bisection step when a side stalls."""
        lo, hi, flo, fhi = lo.copy(), hi.copy(), flo.copy(), fhi.copy()
        tol = X_TOL * self.span
        stall = np.zeros(len(lo), dtype=np.int8)  # consecutive updates of the same side (sign)
        for _ in range(200):
            active = hi - lo > tol
            if not active.any():
                break
            idx = np.flatnonzero(active)
            a, b, fa, fb = lo[idx], hi[idx], flo[idx], fhi[idx]
            denom = fb - fa
            x = np.where(
                denom != 0, b - fb * (b - a) / np.where(denom != 0, denom, 1.0), 0.5 * (a + b)
            )
            x = np.where((np.abs(stall[idx]) >= 3) | ~((x > a) & (x < b)), 0.5 * (a + b), x)
            # keep each new point at least a tolerance inside the bracket, so that both sides move
            x = np.clip(x, a + 0.5 * tol, b - 0.5 * tol)
            fx = self.margin(x, y[idx])
            left = (fx > 0) == (fa > 0)  # the root lies in [x, b]
            # Anderson-Björck: the side that stays has its value scaled
            ratio = np.where(
                left, 1 - fx / np.where(fa != 0, fa, 1.0), 1 - fx / np.where(fb != 0, fb, 1.0)
            )
            ratio = np.where(ratio > 0, ratio, 0.5)
            new_fa = np.where(left, fx, fa * ratio)
            new_fb = np.where(left, fb * ratio, fx)
            lo[idx], hi[idx] = np.where(left, x, a), np.where(left, b, x)
            flo[idx], fhi[idx] = new_fa, new_fb
            s = stall[idx]
            stall[idx] = np.where(left, np.where(s > 0, s + 1, 1), np.where(s < 0, s - 1, -1))
        return 0.5 * (lo + hi)


def _region(robot, z, Rs, bounds, wcw, seed):
    """(WCW slice or None, seed region (shapely), bounds) for one rotation or a set (n, 3, 3)."""
    import shapely

    R = Rs[0] if len(Rs) == 1 else Rs
    if seed == "wcw":
        sl = wcw if wcw is not None else trace_slice(robot, z, R, bounds=bounds, prune=len(Rs) > 1)
        return sl, geometry(record(0, sl)), tuple(sl.bounds)
    b = tuple(default_bounds(robot, R) if bounds is None else bounds)
    if b[0] >= b[1] or b[2] >= b[3]:  # the orientations' hulls do not overlap
        return None, shapely.Polygon(), b
    return None, shapely.box(b[0], b[2], b[1], b[3]), b


def _count(rows, y) -> int:
    return len(rows.intervals(y))


def _events(rows, ys: list, y_tol: float, cluster: float) -> list:
    """Brackets (lo, hi) of the changes of interval count between consecutive rows ys,
    bisected to ``y_tol``; brackets closer than ``cluster`` are merged into one."""
    ys = sorted(ys)
    pending = [(a, b) for a, b in zip(ys[:-1], ys[1:]) if _count(rows, a) != _count(rows, b)]
    done: list = []
    while pending:
        mids = [0.5 * (a + b) for a, b in pending]
        rows.get([(0, m) for m in mids])
        nxt = []
        for (a, b), m in zip(pending, mids):
            halves = [
                (lo, hi) for lo, hi in ((a, m), (m, b)) if _count(rows, lo) != _count(rows, hi)
            ]
            if (
                len(halves) == 2 and b - a <= cluster
            ):  # a cluster of changes: keep the whole bracket
                done.append((a, b))
                continue
            for lo, hi in halves:
                (done if hi - lo <= y_tol else nxt).append((lo, hi))
        pending = nxt
    return _merge(sorted(done), cluster)


def _merge(brackets: list, gap: float) -> list:
    """Sorted brackets with those closer than ``gap`` joined."""
    out: list = []
    for a, b in sorted(brackets):
        if out and a - out[-1][1] <= gap:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _polygon(rows, pieces):
    """Shapely geometry through the computed rows: one polygon per interval index and piece."""
    import shapely

    ys = np.array(sorted(rows.cache))
    polys = []
    for lo, hi in pieces:
        sel = ys[(ys >= lo) & (ys <= hi)]
        if len(sel) < 2:
            continue
        ivs = [rows.cache[float(y)] for y in sel]
        count = len(ivs[0])
        if any(len(iv) != count for iv in ivs):
            continue
        for k in range(count):
            left = np.column_stack([[iv[k, 0] for iv in ivs], sel])
            right = np.column_stack([[iv[k, 1] for iv in ivs], sel])[::-1]
            ring = np.vstack([left, right])
            poly = shapely.Polygon(ring)
            polys.append(poly if poly.is_valid else shapely.make_valid(poly))
    return shapely.union_all(polys) if polys else shapely.Polygon()


def trace_wfw_slice(
    robot,
    z: float,
    rotation=None,
    wrench_set: WrenchSet | None = None,
    *,
    tol: float = DEFAULT_AREA_TOL,
    bounds=None,
    wcw=None,
    tension=None,
    mass: float | None = None,
    gravity: float | None = None,
    moment_scale: float | None = None,
    samples: int = SAMPLES,
    margin_tol: float = DEFAULT_TOL,
    rank_tol: float = DEFAULT_RANK_TOL,
    method: str = "arcs",
    cover: int | None = None,
    memo=None,
) -> WfwSlice:
    """The WFW cross-section at height ``z``: its exact boundary (``method="arcs"``,
    :mod:`~cdpr_design.wfw.trace`) or rows (``"rows"``: area to ``tol`` relative, and a polygon).

    Parameters
    ----------
    robot : Robot
    z : float [m]
    rotation : array_like, shape (3, 3) or (n, 3, 3), optional
        Platform orientation, or an orientation set (:mod:`cdpr_design.orientations`): positions
        feasible at every orientation, seeded by the set's exact WCW cross-section.
    wrench_set : WrenchSet, optional
        Required external wrenches (none by default; the weight counts when the robot
        or the set gives a mass).
    tol : float
        Relative tolerance of the area (quadrature error estimate).
    bounds : (xmin, xmax, ymin, ymax) [m], optional
        As for :func:`~cdpr_design.section.trace_slice`.
    wcw : Slice, optional
        The WCW cross-section at (z, rotation), when already traced.  Arcs: when it holds
        the WFW, its components are also probed for WFW components smaller than the
        seed grid's cells.
    tension, mass, gravity, moment_scale, margin_tol, rank_tol
        As for :func:`~.capacity.feasibility`.
    samples : int
        Samples per chord of the seed (module docstring; rows only).
    method : {"arcs", "rows"}
        The exact boundary traced as arcs of the margin's facet terms
        (:mod:`~cdpr_design.wfw.trace`; ``tol`` does not apply: the area is exact to ~1e-12), or
        the row-wise reference.
    cover : int, optional
        Arcs: cells the certified cover evaluates at most (default
        :data:`.trace.COVER_BUDGET`; 0 keeps only the seed grid).
    memo : :class:`~cdpr_design.wfw.trace.CoverMemo`, optional
        Arcs: the cover's evaluations at other heights of the same volume, reused where
        the margin's Lipschitz bound in z decides a cell from them (the volume passes one).

    Returns
    -------
    WfwSlice
    """
    t0 = time.perf_counter()
    if not np.isfinite(z):
        raise InputError(f"z must be finite, got {z}")
    if not (np.isfinite(tol) and 0 < tol < 1):
        raise InputError(f"tol must satisfy 0 < tol < 1, got {tol}")
    if int(samples) != samples or samples < 3:
        raise InputError(f"samples must be an integer >= 3, got {samples}")
    if method not in ("arcs", "rows"):
        raise InputError(f"method must be 'arcs' or 'rows', got {method!r}")
    Rs = as_rotation_stack(rotation)
    R = Rs[0] if len(Rs) == 1 else Rs
    ws = wrench_set if wrench_set is not None else WrenchSet()
    t_min, t_max, centre, half, L = margin_inputs(robot, ws, tension, mass, gravity, moment_scale)
    threshold = margin_tol * float(max(t_max.max(), 1e-300))
    seed = "wcw" if seed_contains_wfw(robot, ws, mass=mass, gravity=gravity) else "bounds"
    if method == "arcs":
        from .trace import COVER_BUDGET, trace_arcs

        if bounds is None:
            bounds = wcw.bounds if wcw is not None else default_bounds(robot, R)
        else:
            bounds = tuple(float(v) for v in bounds)
            if (
                len(bounds) != 4
                or not all(np.isfinite(bounds))
                or bounds[0] >= bounds[1]
                or bounds[2] >= bounds[3]
            ):
                raise InputError(
                    "bounds must be finite (xmin, xmax, ymin, ymax) with xmin < xmax and "
                    f"ymin < ymax, got {bounds}"
                )
        if cover is not None and (int(cover) != cover or cover < 0):
            raise InputError(f"cover must be an integer >= 0, got {cover}")
        return trace_arcs(
            robot,
            float(z),
            Rs,
            (t_min, t_max, centre, half, L, threshold, rank_tol),
            bounds,
            seed=seed,
            wcw=wcw,
            cover=COVER_BUDGET if cover is None else int(cover),
            t0=t0,
            memo=memo,
        )
    sl, region, bnds = _region(robot, float(z), Rs, bounds, wcw, seed)
    rows = _Rows(
        robot,
        z,
        Rs,
        region,
        bnds,
        (t_min, t_max, centre, half, L, threshold, rank_tol),
        int(samples),
    )

    def done(area, err, y_range, events, pieces):
        geom = _polygon(rows, pieces) if area > 0 else region.__class__()
        return WfwSlice(
            z=float(z),
            rotation=R,
            area=float(area),
            area_error=float(err),
            geometry=geom,
            seed=seed,
            wcw=sl,
            bounds=bnds,
            y_range=y_range,
            events=tuple(events),
            rows=dict(rows.cache),
            pieces=tuple((a, b, _count(rows, 0.5 * (a + b))) for a, b in pieces),
            touches_bounds=rows.touches or (seed == "wcw" and bool(sl.touches_bounds)),
            evaluations=rows.evaluations,
            seconds=time.perf_counter() - t0,
        )

    if region.is_empty or region.area <= 0:
        return done(0.0, 0.0, None, [], [])
    _, y0, _, y1 = region.bounds
    y_tol = max(Y_TOL, 1e-3 * tol) * (bnds[3] - bnds[2])
    cluster = CLUSTER * (bnds[3] - bnds[2])
    ys = list(np.linspace(y0, y1, SCAN_ROWS))
    rows.get([(0, y) for y in ys])
    brackets = _events(rows, ys, y_tol, cluster)
    total = err = 0.0
    pieces: list = []
    for _ in range(MAX_ROUNDS):
        cuts = [y0] + [v for br in brackets for v in br] + [y1]
        pieces = [
            (a, b)
            for a, b in zip(cuts[0::2], cuts[1::2])
            if b > a and _count(rows, 0.5 * (a + b)) > 0
        ]
        if not pieces:
            return done(0.0, 0.0, None, [], [])
        total, e, nodes = simpson(rows, [0], pieces, tol / 4, lambda y: np.array([rows.width(y)]))
        total, err = float(total[0]), float(e[0])
        for lo, hi in brackets:  # the trapezoid across each event's bracket
            wl, wh = rows.width(lo), rows.width(hi)
            total += 0.5 * (hi - lo) * (wl + wh)
            err += abs(wh - wl) * (hi - lo)
        new = _events(
            rows, sorted(set(nodes) | {v for br in brackets for v in br} | set(ys)), y_tol, cluster
        )
        new = [
            br for br in new if not any(lo <= 0.5 * (br[0] + br[1]) <= hi for lo, hi in brackets)
        ]
        if not new:
            break
        brackets = _merge(brackets + new, cluster)
    nonempty = [y for y, iv in rows.cache.items() if len(iv)]
    y_range = (min(nonempty), max(nonempty)) if nonempty else None
    events = [0.5 * (a + b) for a, b in brackets]
    return done(max(total, 0.0), err, y_range, events, pieces)
