"""Cases and checks of the WFW harness: exact cross-sections against the row-wise reference.

A case is a design, an orientation, a height and a required set.  :func:`cases` draws
designs from every library robot up to :data:`MAX_M` cables (identity and a 5° tilt), the
studies' design spaces (uniform parameters, each study's orientation set), perturbed
IPAnema-2-like robots (m = 7..9) and WireX's IPAnema 1 design
(:func:`~cdpr_design.testing.robots.wirex_ipanema1`).  Required sets, in turn:

* ``zero``: no wrench, the robot's tensions (t_min = 0: the margin vanishes on the
  whole outside of the WCW, a flat edge of the margin along the WCW's boundary);
* ``box``: a box of forces ±5 % and moments ±0.5 % (times the platform scale) of the
  largest tension;
* ``weight``: only the weight of a mass holding half the largest tension (the required
  set misses the origin: the WFW can leave the WCW; traced within the bounds);
* ``limit``: the weight of 0.98 times the largest mass the hull's best grid point at that
  height holds, with the box's moments (a small cross-section near the capacity limit).

Heights: the middle of the anchors' z bound, flat faces (>= 4 horizontal cables) and
1e-9, 1e-6, 1e-3 m either side, the bound's ends moved inwards by 1e-9 .. 1e-2 of its
height, and uniform ones.

:func:`check` traces a case as arcs (given the WCW cross-section when it holds the WFW, as
``slice --wrench-set`` does) and reports a problem when the arcs raise, warn
(logging or Python), return a non-finite area or point, leave a loop unclosed, or when
its area and the rows' (``method="rows"`` at :data:`ROW_TOL`) differ by more than
:data:`SLACK` times the rows' error estimate plus 1e-9 of the area.  The row-wise path can
miss a pair of roots closer than its sampling (a shallow notch, a small component between
its rows); a disagreement is then decided by an LP at random points of the two regions'
differences (:func:`second_opinion`).
"""

from __future__ import annotations

import logging
import time
import warnings
from dataclasses import dataclass

import numpy as np

from cdpr_design import library
from cdpr_design.robot import Robot
from cdpr_design.rotation import rpy
from cdpr_design.section import trace_slice
from cdpr_design.section.minors import face_heights
from cdpr_design.wfw import WrenchSet
from cdpr_design.wfw.capacity import DEFAULT_TOL, margin_inputs, zonotope_margin
from cdpr_design.wfw.section import seed_contains_wfw, trace_wfw_slice
from cdpr_design.wrench import wrench_matrix

from .robots import wirex_ipanema1
from .studies import load_study

__all__ = [
    "Case",
    "cases",
    "check",
    "second_opinion",
    "lp_margin",
    "lp_slack",
    "summarise",
    "SETS",
    "ROW_TOL",
    "SLACK",
    "MAX_M",
]

#: Studies whose design spaces :func:`cases` draws from.
STUDIES = (
    "quickstart",
    "overnight_anchor_layout",
    "compare_cable_counts",
    "interference_free_wfw",
)
#: Cables above which a design is skipped.
MAX_M = 9
#: The required sets (module docstring), assigned in turn.
SETS = ("zero", "box", "weight", "limit")
#: Offsets [m] from a flat face at which a case is probed.
FACE_OFFSETS = (0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3)
#: Inward offsets from the ends of the z bound, as fractions of its height.
END_OFFSETS = (1e-9, 1e-6, 1e-3, 1e-2)
#: Tolerance of the row-wise reference, and the agreement's slack on its error estimate.
ROW_TOL = 1e-7
SLACK = 20.0


@dataclass(frozen=True)
class Case:
    source: str
    robot: Robot
    rpy: tuple
    z: float
    kind: str  # height kind: "middle", "face", "end", "uniform"
    required: str  # one of SETS
    tension: tuple | None = None
    mass: float | None = None
    wrench: tuple = ((0.0, 0.0),) * 6  # (lo, hi) of fx, fy, fz, mx, my, mz

    @property
    def wrench_set(self) -> WrenchSet:
        return WrenchSet(
            force=[list(r) for r in self.wrench[:3]], moment=[list(r) for r in self.wrench[3:]]
        )

    def options(self) -> dict:
        out = {}
        if self.tension is not None:
            out["tension"] = self.tension
        if self.mass is not None:
            out["mass"] = self.mass
        return out

    def label(self) -> str:
        return (
            f"{self.source}: {self.robot.name} rpy {self.rpy} z={self.z!r} ({self.kind}) "
            f"{self.required}"
        )


def _perturbed(m: int, rng) -> Robot:
    ip = library.load("IPAnema 2")
    base, plat = ip.base.copy(), ip.platform.copy()
    if m == 7:
        base, plat = base[:7], plat[:7]
    elif m == 9:
        base = np.vstack([base, [[0.0, 3.0, 5.0]]])
        plat = np.vstack([plat, [[0.0, 0.125, 0.25]]])
    return Robot(
        base=base + rng.normal(0, 0.05, base.shape),
        platform=plat + rng.normal(0, 0.01, plat.shape),
        name=f"perturbed IPAnema 2 (m={m})",
        tension_limits=np.tile([0.0, 1500.0], (len(base), 1)),
    )


def _study_robots(rng, per_study: int):
    from cdpr_design.rotation import matrix_to_rpy

    for name in STUDIES:
        config = load_study(name)
        for k in range(per_study):
            space = config.design_for_trial(k)
            if space.m > MAX_M:
                continue
            params = {
                p.name: (
                    int(rng.choice(p.choices)) if p.choices else float(rng.uniform(p.low, p.high))
                )
                for p in space.parameters
            }
            robot = space.robot(params, name=f"{name} design {k}")
            R = config.orientations[k % len(config.orientations)]
            yield f"study {name}", robot, tuple(float(x) for x in matrix_to_rpy(R))


def _z_bound(robot, R) -> tuple[float, float]:
    a = robot.base - robot.platform @ R.T
    return float(a[:, 2].min()), float(a[:, 2].max())


def _heights(robot, R, rng, n_uniform: int) -> list:
    lo, hi = _z_bound(robot, R)
    out = [(0.5 * (lo + hi), "middle")]
    for c, _ in face_heights(robot, R):
        out += [(c + d, "face") for d in FACE_OFFSETS[:: 2 if rng.random() < 0.5 else 1]]
    for f in END_OFFSETS:
        out += [(lo + f * (hi - lo), "end"), (hi - f * (hi - lo), "end")]
    out += [(float(z), "uniform") for z in rng.uniform(lo, hi, n_uniform)]
    return out


def _limit_mass(robot, R, z, tension, moment) -> float | None:
    """0.98 times the largest mass the best point of a 7 x 7 grid over the hull at height z
    holds with the box of moments (bisection on the numpy point test), None when it holds none."""
    a = robot.base - robot.platform @ R.T
    lo, hi = a[:, :2].min(axis=0), a[:, :2].max(axis=0)
    gx, gy = np.meshgrid(np.linspace(lo[0], hi[0], 9)[1:-1], np.linspace(lo[1], hi[1], 9)[1:-1])
    grid = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)])
    ws = WrenchSet(moment=[[-moment, moment]] * 3)

    def margin(mass, pts):
        t_min, t_max, c, h, L = margin_inputs(robot, ws, tension, mass, 9.81, None)
        W = wrench_matrix(robot, pts, R, moment_scale=L)
        return (
            zonotope_margin(W, t_min, t_max, c, h, compiled=False)[0] - DEFAULT_TOL * t_max.max()
        )

    p = grid[[int(np.argmax(margin(0.0, grid)))]]

    def holds(mass):
        return margin(mass, p)[0] > 0

    if not holds(0.0):
        return None
    lo, hi = 0.0, 1.0
    while holds(hi) and hi < 1e7:
        lo, hi = hi, 2 * hi
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if holds(mid) else (lo, mid)
    return 0.98 * lo


def cases(n_target: int, seed: int = 0) -> list[Case]:
    """About ``n_target`` cases, deterministic for a seed (module docstring)."""
    rng = np.random.default_rng(seed)
    designs = []
    for name in library.names():
        robot = library.load(name)
        if robot.m <= MAX_M:
            designs += [("library", robot, (0.0, 0.0, 0.0)), ("library", robot, (5.0, -5.0, 5.0))]
    for k in range(9):
        designs.append(
            (
                "perturbed",
                _perturbed(7 + k % 3, rng),
                tuple(float(x) for x in rng.uniform(-6, 6, 3)),
            )
        )
    designs.append(("wirex", wirex_ipanema1(), (0.0, 0.0, 0.0)))
    designs += list(_study_robots(rng, max(2, n_target // 150)))
    n_uniform = max(1, n_target // max(1, len(designs)) - 4)
    out = []
    for k, (source, robot, angles) in enumerate(designs):
        R = rpy(*angles)
        tension = None if robot.tension_limits is not None else (0.0, 1000.0)
        t_max = (
            float(robot.tension_limits[:, 1].max()) if robot.tension_limits is not None else 1000.0
        )
        L = robot.platform_scale
        for j, (z, kind) in enumerate(_heights(robot, R, rng, n_uniform)):
            required = SETS[(k + j) % len(SETS)]
            if source == "wirex":
                required = "zero"
            mass, wrench = None, ((0.0, 0.0),) * 6
            if required == "box":
                f, m = 0.05 * t_max, 0.005 * t_max * L
                wrench = ((-f, f),) * 3 + ((-m, m),) * 3
            elif required == "weight":
                mass = 0.5 * t_max / 9.81
            elif required == "limit":
                m = 0.005 * t_max * L
                mass = _limit_mass(robot, R, z, tension, m)
                if mass is None:
                    required, mass = "weight", 0.5 * t_max / 9.81
                else:
                    wrench = ((0.0, 0.0),) * 3 + ((-m, m),) * 3
            out.append(
                Case(source, robot, angles, float(z), kind, required, tension, mass, wrench)
            )
    order = rng.permutation(len(out))
    return [out[i] for i in order[:n_target]] if len(out) > n_target else out


class _Count(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages = []

    def emit(self, record):
        self.messages.append(record.getMessage())


def lp_slack(robot, wrench_set, z: float, R, pts, *, tension=None, mass=None) -> np.ndarray:
    """The LP's tension slack [N] (:func:`~cdpr_design.closure.lp.lp_tension_margin`, cvxpy)
    at points (k, 2) [m] of the plane at height z for the vertices of the required box plus
    the weight: > 0 where wrench-feasible.  Shares no code with the margin's terms."""
    from cdpr_design.closure.lp import lp_tension_margin

    t_min, t_max, c, h, L = margin_inputs(robot, wrench_set, tension, mass, None, None)
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    W = wrench_matrix(robot, np.column_stack([pts, np.full(len(pts), z)]), R, moment_scale=L)
    signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
    return lp_tension_margin(W, t_min, t_max, np.unique(c + h * signs, axis=0))


def lp_margin(case: Case, pts) -> np.ndarray:
    """:func:`lp_slack` at points (k, 2) of the case's plane."""
    return lp_slack(
        case.robot,
        case.wrench_set,
        case.z,
        rpy(*case.rpy),
        pts,
        tension=case.tension,
        mass=case.mass,
    )


#: Points of each difference between the arcs' and the rows' regions tested by the LP.
OPINION_POINTS = 24


def _points_in(geom, n: int, clear: float, rng) -> np.ndarray:
    """Up to n random points of geom at least ``clear`` [m] from its boundary: a few in each of
    its largest parts (a difference of two regions is many slivers and a few real pieces)."""
    import shapely

    if geom.is_empty or geom.area <= 0:
        return np.zeros((0, 2))
    parts = sorted(getattr(geom, "geoms", [geom]), key=lambda g: -g.area)[: max(1, n // 4)]
    out = []
    for part in parts:
        if part.area <= 0:
            continue
        x0, y0, x1, y1 = part.bounds
        got = []
        for _ in range(10):
            p = rng.uniform([x0, y0], [x1, y1], (2000, 2))
            p = p[shapely.contains_xy(part, p[:, 0], p[:, 1])]
            if len(p):
                p = p[shapely.distance(part.boundary, shapely.points(p)) > clear]
            got += list(p[: 4 - len(got)])
            if len(got) >= 4:
                break
        out += got
    return np.array(out[:n]).reshape(-1, 2)


def second_opinion(case: Case, arcs, rows) -> str | None:
    """Decide a disagreement with the LP (:func:`lp_margin`): random points of the arcs'
    region (densified on the curves) outside the rows' polygon, and of the rows' outside
    the arcs', at least 1e-9 of the bounds' size from the difference's boundary.  Returns
    "arcs" when every decided point agrees with the arcs, "rows" when one agrees with the
    rows only, None when no point is decided (|slack| > 1e-6 of the tension range)."""
    size = max(arcs.bounds[1] - arcs.bounds[0], arcs.bounds[3] - arcs.bounds[2])
    rng = np.random.default_rng(0)
    dense = arcs.dense_geometry()
    t_min, t_max, *_ = margin_inputs(
        case.robot, case.wrench_set, case.tension, case.mass, None, None
    )
    decided = 1e-6 * float(np.max(t_max - t_min))
    votes = {"arcs": 0, "rows": 0}
    for region, feasible_means in (
        (dense.difference(rows.geometry), "arcs"),
        (rows.geometry.difference(dense), "rows"),
    ):
        pts = _points_in(region, OPINION_POINTS, 1e-9 * size, rng)
        if not len(pts):
            continue
        s = lp_margin(case, pts)
        other = "rows" if feasible_means == "arcs" else "arcs"
        votes[feasible_means] += int(np.sum(s > decided))
        votes[other] += int(np.sum(s < -decided))
    if votes["rows"]:
        return "rows"
    return "arcs" if votes["arcs"] else None


def check(case: Case, reference: bool = True) -> dict:
    """Problems and figures of one case."""
    R = rpy(*case.rpy)
    handler = _Count()
    logger = logging.getLogger("cdpr_design")
    logger.addHandler(handler)
    out = {"case": case.label(), "problems": []}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            t = time.perf_counter()
            # as ``slice --wrench-set`` runs it: the WCW cross-section first when it holds the WFW
            wcw = (
                trace_slice(case.robot, case.z, R)
                if seed_contains_wfw(case.robot, case.wrench_set, mass=case.mass)
                else None
            )
            s = trace_wfw_slice(case.robot, case.z, R, case.wrench_set, wcw=wcw, **case.options())
            out["seconds"] = time.perf_counter() - t
    except Exception as exc:  # noqa: BLE001 - every failure is a finding
        out["problems"].append(f"exception: {type(exc).__name__}: {exc}")
        return out
    finally:
        logger.removeHandler(handler)
    if handler.messages or caught:
        out["problems"].append(
            "warning: " + "; ".join(handler.messages + [str(w.message) for w in caught])[:200]
        )
    if not np.isfinite(s.area) or any(not np.all(np.isfinite(lp.points)) for lp in s.loops):
        out["problems"].append("nan")
    if s.unclosed:
        out["problems"].append(f"unclosed: {s.unclosed} loops")
    out.update(
        area=s.area,
        components=s.n_components,
        holes=s.n_holes,
        arcs=len(s.arcs),
        unresolved=s.cover["unresolved"] if s.cover else 0,
    )
    if not reference:
        return out
    t = time.perf_counter()
    r = trace_wfw_slice(
        case.robot, case.z, R, case.wrench_set, method="rows", tol=ROW_TOL, **case.options()
    )
    out.update(rows_area=r.area, rows_error=r.area_error, rows_seconds=time.perf_counter() - t)
    if (
        np.isfinite(s.area)
        and abs(s.area - r.area) > SLACK * r.area_error + 1e-9 * max(s.area, r.area) + 1e-14
    ):
        verdict = second_opinion(case, s, r)
        out["verdict"] = verdict
        if verdict != "arcs":
            out["problems"].append(
                f"area: arcs {s.area:.12g} vs rows {r.area:.12g} ± {r.area_error:.3g}"
                f" (LP: {verdict or 'undecided'})"
            )
    return out


def summarise(results: list, seconds: float) -> dict:
    """Counts over the results of :func:`check`: cases, problems by kind, the rows found wrong
    by the LP, and the largest relative area difference from the rows."""
    kinds: dict = {}
    for r in results:
        for p in r["problems"]:
            kinds[p.split(":")[0]] = kinds.get(p.split(":")[0], 0) + 1
    rel = [
        abs(r["area"] - r["rows_area"]) / r["rows_area"]
        for r in results
        if "rows_area" in r and r.get("rows_area", 0) > 0 and r.get("verdict") != "arcs"
    ]
    return {
        "cases": len(results),
        "problems": sum(bool(r["problems"]) for r in results),
        "by_kind": kinds,
        "rows_wrong_by_lp": sum(r.get("verdict") == "arcs" for r in results),
        "nonempty": sum(r.get("area", 0) > 0 for r in results),
        "max_rel_area_difference": max(rel) if rel else None,
        "median_rel_area_difference": float(np.median(rel)) if rel else None,
        "median_seconds": float(np.median([r.get("seconds", np.nan) for r in results]))
        if results
        else None,
        "median_rows_seconds": float(
            np.median([r["rows_seconds"] for r in results if "rows_seconds" in r])
        )
        if any("rows_seconds" in r for r in results)
        else None,
        "seconds": seconds,
    }
