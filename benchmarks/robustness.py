"""Robustness harness for the exact tracer (issue 11): many (design, orientation, height)
cases, each traced and checked against a reference that shares no code with the tracer.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/robustness.py [--cases 5000] [--seed 0]``

Cases are drawn from the three studies' design spaces (uniform parameters, each study's
own orientation set), every library robot (identity and a 10° tilt) and perturbed
IPAnema-2-like robots (m = 7..9), at the heights the evaluator probes on purpose: flat
faces (planes of >= 4 horizontal cables) at 0 and ±1e-9, 1e-6, 1e-3 m, the ends of the
z bound (the convex hull of ``A_i - R b_i``) moved inwards by 1e-9 .. 1e-2 of its height,
the ends of the WCW's z-extent (bisected with a grid of the point test) and 1e-9 .. 1e-3
of the height inside them, the two ends of brackets around changes of the cross-section's
type (which 6-sets carry its loops' arcs; bisected with the tracer to ~1e-8 of the scan
step, as the evaluator brackets them) on a spread subset of the designs, and uniform
heights in between.  Each case is traced as the evaluators trace it: from candidate
curves from ``PRUNE_FROM_M`` cables, with every curve below.

Each case counts as a problem when the tracer raises, emits a warning (logging or
Python), returns a non-finite area or point, leaves boundary pieces unclosed, or when
its area lies outside the reference's error: an n x n grid of the null-space point test
(tolerance 1e-13, so that margins ~1e-9 next to a face still decide) over the traced
bounds, whose error is bounded by the cells next to a change of class (their area,
plus 2 cells of slack for features the grid cannot see).  Prints the counts per
category and the first failing cases; exit status 1 when any problem is found.
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cdpr_design import Robot, library, rpy, trace_slice, wrench_closure  # noqa: E402
from cdpr_design.library import names as library_names  # noqa: E402
from cdpr_design.section.minors import face_heights  # noqa: E402
from cdpr_design.section.trace import PRUNE_FROM_M  # noqa: E402

STUDIES = ("quickstart", "overnight_anchor_layout", "compare_cable_counts")
#: Offsets [m] from a flat face at which the tracer is probed.
FACE_OFFSETS = (0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3)
#: Inward offsets from the ends of the z bound, as fractions of its height.
END_OFFSETS = (1e-9, 1e-6, 1e-3, 1e-2)
#: Reference grid size and point-test tolerance.
GRID = 120
REF_TOL = 1e-13
#: Changes of type: scan levels, bisection steps, changes kept per design, and designs
#: scanned per 100 cases asked for (none in the 200-case test subset: ~80 traces each).
CHANGE_SCAN, CHANGE_STEPS, MAX_CHANGES, CHANGE_DESIGNS = 12, 24, 3, 0.4
#: Cables above which a case is skipped (exhaustive tracing for m >= 10 takes seconds).
MAX_M = 9


@dataclass(frozen=True)
class Case:
    source: str
    robot: Robot
    rpy: tuple
    z: float
    kind: str  # "face", "end" (of the z bound), "extent" (ends of the WCW's z-extent), "change", "uniform"


def _perturbed(m: int, rng) -> Robot:
    ip = library.load("IPAnema 2")
    base, plat = ip.base.copy(), ip.platform.copy()
    if m == 7:
        base, plat = base[:7], plat[:7]
    elif m == 9:
        base = np.vstack([base, [[0.0, 3.0, 5.0]]])
        plat = np.vstack([plat, [[0.0, 0.125, 0.25]]])
    return Robot(base=base + rng.normal(0, 0.05, base.shape), platform=plat + rng.normal(0, 0.01, plat.shape),
                 name=f"perturbed IPAnema 2 (m={m})")


def _z_bound(robot: Robot, R: np.ndarray) -> tuple[float, float]:
    a = robot.base - robot.platform @ R.T
    return float(a[:, 2].min()), float(a[:, 2].max())


def _heights(robot: Robot, R: np.ndarray, changes: bool) -> list[tuple[float, str]]:
    """The probed heights of one design (all but the uniform ones)."""
    lo, hi = _z_bound(robot, R)
    out = [(c + d, "face") for c, _ in face_heights(robot, R) for d in FACE_OFFSETS if lo < c + d < hi]
    out += [(lo + f * (hi - lo), "end") for f in END_OFFSETS] + [(hi - f * (hi - lo), "end") for f in END_OFFSETS]
    extent = _z_extent(robot, R, lo, hi)
    if extent is not None:
        for end, inward in zip(extent, (1.0, -1.0)):
            out += [(end + inward * f * (hi - lo), "extent") for f in (0.0, 1e-9, 1e-6, 1e-3)]
    if changes:
        out += [(z, "change") for bracket in _type_changes(robot, R, lo, hi) for z in bracket]
    return out


def _type(robot, R, z):
    """The cross-section's type: per loop, hole or not and the 6-sets of its arcs."""
    try:
        s = trace_slice(robot, z, R, prune=robot.m >= PRUNE_FROM_M)
    except Exception:  # noqa: BLE001 - the cases at these heights will report it
        return ("error",)
    return tuple(sorted((lp.hole, tuple(sorted({a.combinations for a in lp.arcs}))) for lp in s.loops))


def _type_changes(robot, R, lo, hi) -> list[tuple[float, float]]:
    """Brackets (z_a, z_b) around the first MAX_CHANGES changes of type on a scan."""
    zs = np.linspace(lo, hi, CHANGE_SCAN + 2)[1:-1]
    types = [_type(robot, R, z) for z in zs]
    out = []
    for a, b, ta, tb in zip(zs[:-1], zs[1:], types[:-1], types[1:]):
        if ta == tb or len(out) == MAX_CHANGES:
            continue
        for _ in range(CHANGE_STEPS):
            mid = 0.5 * (a + b)
            if _type(robot, R, mid) == ta:
                a = mid
            else:
                b = mid
        out.append((float(a), float(b)))
    return out


def _z_extent(robot, R, lo, hi, n=24, steps=32):
    """Lowest and highest heights where an n x n grid of the point test finds the WCW, by
    bisection from the z bound (the heights the evaluator's own z-extent bisection ends at)."""
    a = robot.base - robot.platform @ R.T
    t = (np.arange(n) + 0.5) / n  # cell centres: never on an anchor's vertical
    x = a[:, 0].min() + t * np.ptp(a[:, 0])
    y = a[:, 1].min() + t * np.ptp(a[:, 1])
    X, Y = np.meshgrid(x, y)

    def occupied(z):
        return bool(wrench_closure(robot, np.c_[X.ravel(), Y.ravel(), np.full(X.size, z)], R).any())

    zs = np.linspace(lo, hi, 26)[1:-1]
    full = [z for z in zs if occupied(z)]
    if not full:
        return None
    ends = []
    for inside, outside in ((full[0], lo), (full[-1], hi)):
        for _ in range(steps):
            mid = 0.5 * (inside + outside)
            inside, outside = (mid, outside) if occupied(mid) else (inside, mid)
        ends.append(inside)
    return tuple(ends)


def _study_robots(rng, per_study: int):
    from cdpr_design.design import StudyConfig
    from cdpr_design.rotation import matrix_to_rpy

    for name in STUDIES:
        config = StudyConfig.from_toml(ROOT / "studies" / f"{name}.toml")
        for k in range(per_study):
            space = config.design_for_trial(k)
            if space.m > MAX_M:
                continue
            params = {p.name: (int(rng.choice(p.choices)) if p.choices else float(rng.uniform(p.low, p.high)))
                      for p in space.parameters}
            robot = space.robot(params, name=f"{name} design {k}")
            R = config.orientations[k % len(config.orientations)]
            yield f"study {name}", robot, tuple(float(x) for x in matrix_to_rpy(R))


def cases(n_target: int, seed: int = 0) -> list[Case]:
    """About ``n_target`` cases, deterministic for a seed (see the module docstring)."""
    rng = np.random.default_rng(seed)
    designs = []
    for name in library_names():
        robot = library.load(name)
        if robot.m <= MAX_M:
            designs += [("library", robot, (0.0, 0.0, 0.0)), ("library", robot, (10.0, -10.0, 10.0))]
    for k in range(12):
        designs.append(("perturbed", _perturbed(7 + k % 3, rng), tuple(float(x) for x in rng.uniform(-8, 8, 3))))
    per_study = max(4, n_target // 60)
    designs += list(_study_robots(rng, per_study))
    n_scanned = int(CHANGE_DESIGNS * n_target / 100) if n_target >= 1000 else 0
    scanned = set(np.linspace(0, len(designs) - 1, n_scanned).round().astype(int))
    fixed = [_heights(r, rpy(*a), k in scanned) for k, (_, r, a) in enumerate(designs)]
    n_uniform = max(1, (n_target - sum(map(len, fixed))) // max(1, len(designs)) + 1)
    out = []
    for (source, robot, angles), heights in zip(designs, fixed):
        lo, hi = _z_bound(robot, rpy(*angles))
        heights = heights + [(float(z), "uniform") for z in rng.uniform(lo, hi, n_uniform)]
        out += [Case(source, robot, angles, float(z), kind) for z, kind in heights]
    order = rng.permutation(len(out))
    return [out[i] for i in order[:n_target]] if len(out) > n_target else out


class _Count(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages = []

    def emit(self, record):
        self.messages.append(record.getMessage())


def reference_area(robot, z, R, bounds, n=GRID, mask=None) -> tuple[float, float]:
    """Grid area [m²] of the point test over ``bounds`` and its error bound [m²]; with
    ``mask`` (a box), only the cells whose centres lie inside it count."""
    xmin, xmax, ymin, ymax = bounds
    hx, hy = (xmax - xmin) / n, (ymax - ymin) / n
    x = xmin + hx * (np.arange(n) + 0.5)
    y = ymin + hy * (np.arange(n) + 0.5)
    X, Y = np.meshgrid(x, y, indexing="ij")
    ins = wrench_closure(robot, np.c_[X.ravel(), Y.ravel(), np.full(X.size, z)], R, tol=REF_TOL).reshape(n, n)
    if mask is not None:
        ins &= (X >= mask[0]) & (X <= mask[1]) & (Y >= mask[2]) & (Y <= mask[3])
    edge = np.zeros_like(ins)
    dx, dy = ins[1:] != ins[:-1], ins[:, 1:] != ins[:, :-1]
    edge[1:] |= dx
    edge[:-1] |= dx
    edge[:, 1:] |= dy
    edge[:, :-1] |= dy
    return float(ins.sum() * hx * hy), float((edge.sum() + 2) * hx * hy)


def check(case: Case) -> list[str]:
    """Problems of one case (empty when it passes)."""
    R = rpy(*case.rpy)
    handler = _Count()
    logger = logging.getLogger("cdpr_design")
    logger.addHandler(handler)
    problems = []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = trace_slice(case.robot, case.z, R, prune=case.robot.m >= PRUNE_FROM_M)  # as the evaluators trace
    except Exception as exc:  # noqa: BLE001 - every failure is a finding
        return [f"exception: {type(exc).__name__}: {exc}"]
    finally:
        logger.removeHandler(handler)
    if handler.messages or caught:
        problems.append("warning: " + "; ".join(handler.messages + [str(w.message) for w in caught])[:200])
    if not np.isfinite(s.area) or any(not np.all(np.isfinite(lp.points)) for lp in s.loops):
        problems.append("nan")
    if s.dangling:
        problems.append(f"unclosed: {s.dangling} pieces")
    ref, err = reference_area(case.robot, case.z, R, s.bounds)
    if np.isfinite(s.area) and abs(s.area - ref) > err and s.loops:
        # a thin cross-section the grid steps over: look again, zoomed on the traced loops
        # (the tracer only says where to look; every sample is the point test's)
        pts = np.concatenate([lp.points for lp in s.loops])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        pad = 0.05 * (hi - lo) + 1e-9 * case.robot.length_scale
        zoom = (lo[0] - pad[0], hi[0] + pad[0], lo[1] - pad[1], hi[1] + pad[1])
        inside_zoom, err_zoom = reference_area(case.robot, case.z, R, zoom)
        outside = ref - reference_area(case.robot, case.z, R, s.bounds, mask=zoom)[0]
        ref, err = inside_zoom + max(outside, 0.0), err_zoom + err * (outside > 0)
    if np.isfinite(s.area) and abs(s.area - ref) > err:
        problems.append(f"area: traced {s.area:.9g} vs grid {ref:.9g} ± {err:.3g}")
    return problems


def run(all_cases, verbose: bool = True) -> dict:
    counts = {"cases": 0, "exception": 0, "warning": 0, "nan": 0, "unclosed": 0, "area": 0}
    failures = []
    for case in all_cases:
        counts["cases"] += 1
        problems = check(case)
        for p in problems:
            counts[p.split(":")[0]] += 1
        if problems:
            failures.append((case, problems))
    if verbose:
        for case, problems in failures[:20]:
            print(f"  {case.source} {case.robot.name!r} rpy={case.rpy} z={case.z!r} ({case.kind}): {problems}")
    counts["failing cases"] = len(failures)
    return counts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    all_cases = cases(args.cases, args.seed)
    kinds = {k: sum(c.kind == k for c in all_cases) for k in ("face", "end", "extent", "change", "uniform")}
    sources = {}
    for c in all_cases:
        sources[c.source] = sources.get(c.source, 0) + 1
    print(f"{len(all_cases)} cases: heights {kinds}; sources {sources}")
    counts = run(all_cases)
    print("| " + " | ".join(counts) + " | seconds |")
    print("|" + "---:|" * (len(counts) + 1))
    print("| " + " | ".join(str(v) for v in counts.values()) + f" | {time.perf_counter() - t0:.0f} |")
    return 1 if counts["failing cases"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
