"""Candidate curves against the exhaustive arrangement (issue 12): the same cross-sections.

Run: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/candidates.py [--cases 300] [--sets 40] [--large 12] [--ends 4]``

``trace_slice(..., prune=True)`` arranges only the curves that carry the boundary on test
lines, checked for completeness (:func:`cdpr_design.section.candidates.candidate_arrangement`); the
reference is the arrangement of every curve (``prune=False``).  A case passes when both
have the same area (to 1e-10 relative), the same loops (count, holes) and the same arcs
(kind, 6-sets, place) longer than ``SHORT`` of the bounds (see :func:`differences`).

Cases: the robustness harness's (designs of the three studies' spaces with m <= 9,
every library robot, perturbed robots m = 7..9, at flat faces, z-bound and z-extent
ends and uniform heights); ``--large`` cases with m = 10..12 (library and perturbed,
seconds to minutes each exhaustively) and the z-extent ends of ``--ends`` of them (small
cross-sections); ``--sets`` orientation-set cross-sections
(study designs under their study's set and IPAnema 2 under tilt 5 and 10, at uniform
heights and at the set's z-extent ends, each traced exhaustively over the union of
the orientations' curves: seconds each).  Exit status 1 when any case differs.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from cdpr_design import Robot, library, rpy, trace_slice  # noqa: E402
from cdpr_design.orientations import orientation_set  # noqa: E402

import robustness  # noqa: E402


#: Arcs shorter than this fraction of the bounds are compared through the area only: the
#: sub-millimetre corner arcs next to flat faces come and go with the arrangement's
#: rounding (README, known limits) and change no area above 1e-10.
SHORT = 1e-3


def summary(s, max_points: int | None = None) -> dict:
    """What :func:`differences` compares of a cross-section, JSON-ready: area [m^2],
    unclosed pieces, the loops' holes, the bounds' size [m] and the arcs longer than SHORT
    of it (kind, [orientation, 6-set] pairs, polyline [m]; for a recorded reference,
    thinned to about ``max_points`` of its points, which lie on the exact arc, rounded to
    1e-9 m)."""
    scale = max(s.bounds[1] - s.bounds[0], s.bounds[3] - s.bounds[2])
    arcs = []
    for lp in s.loops:
        for a in lp.arcs:
            if np.sum(np.hypot(*np.diff(a.points, axis=0).T)) >= SHORT * scale:
                pts = a.points
                if max_points is not None and len(pts) > max_points:
                    pts = np.round(pts[np.unique(np.linspace(0, len(pts) - 1, max_points).round().astype(int))], 9)
                sets = sorted([int(o), [int(i) for i in c]]
                              for o, c in zip(a.orientations or (0,) * len(a.combinations), a.combinations))
                arcs.append(dict(kind=a.kind, sets=sets, points=np.asarray(pts, dtype=float).tolist()))
    return dict(area=float(s.area), dangling=int(s.dangling), holes=sorted(bool(lp.hole) for lp in s.loops),
                scale=float(scale), arcs=arcs)


def _distance(p, polyline) -> float:
    """Distance [m] from a point to a polyline (k, 2)."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * d - p).T)))


def differences(pruned, full) -> list[str]:
    """Where the pruned cross-section differs from the exhaustive one (empty: the same):
    the area (1e-10 relative), closure, the loops (count, holes) and their arcs longer
    than SHORT of the bounds (kind, the same 6-sets: every curve that contains it, the
    middle within SHORT of the other arc).  Each is a Slice or its :func:`summary` (a recorded exhaustive arrangement)."""
    pruned, full = (x if isinstance(x, dict) else summary(x) for x in (pruned, full))
    out = []
    if abs(pruned["area"] - full["area"]) > 1e-10 * max(full["area"], 1e-300) + 1e-14:
        out.append(f"area: pruned {pruned['area']!r} vs exhaustive {full['area']!r}")
    if pruned["dangling"] or full["dangling"]:
        out.append(f"unclosed: pruned {pruned['dangling']}, exhaustive {full['dangling']}")
    if pruned["holes"] != full["holes"]:
        out.append(f"loops: pruned {pruned['holes']} vs exhaustive {full['holes']} (holes)")
        return out
    scale = full["scale"]
    mine, theirs = ([(a["kind"], {(o, tuple(c)) for o, c in a["sets"]}, np.asarray(a["points"])) for a in x["arcs"]]
                    for x in (pruned, full))
    for these, those, label in ((theirs, mine, "exhaustive"), (mine, theirs, "pruned")):
        for kind, sets, pts in these:
            mid = pts[len(pts) // 2]
            if not any(k == kind and sets == s2 and _distance(mid, p2) <= SHORT * scale for k, s2, p2 in those):
                out.append(f"arc: the {label} {kind} of {sorted(sets)[:2]} at {mid} has no match")
    return out


def compare(robot, z: float, R) -> list[str]:
    """Trace with and without candidate selection; the differences (see :func:`differences`)."""
    return differences(trace_slice(robot, z, R, prune=True), trace_slice(robot, z, R))


def large_cases(n: int, seed: int = 0) -> list[tuple]:
    """(source, robot, R, z) with m = 10..12: SEGESTA and perturbed IPAnema-like robots."""
    rng = np.random.default_rng(seed)
    ip = library.load("IPAnema 2")
    extra_base = np.array([[-4.0, 3.0, 3.0], [4.0, 3.0, 3.0], [4.0, -3.0, 3.0], [-4.0, -3.0, 3.0]])
    extra_plat = np.array([[0.7, -0.11, 0.5], [-0.7, -0.11, 0.5], [-0.7, 0.11, 0.5], [0.7, 0.11, 0.5]])
    out = []
    for k in range(n):
        if k % 4 == 0:
            robot, source = library.load("SEGESTA"), "library"
        else:
            m = 10 + k % 3
            base = np.vstack([ip.base, extra_base[:m - 8]]) + rng.normal(0, 0.05, (m, 3))
            plat = np.vstack([ip.platform, extra_plat[:m - 8]]) + rng.normal(0, 0.01, (m, 3))
            robot, source = Robot(base=base, platform=plat, name=f"perturbed IPAnema-like (m={m})"), "perturbed"
        R = rpy(*rng.uniform(-8, 8, 3)) if k % 2 else np.eye(3)
        lo, hi = robustness._z_bound(robot, R)
        out.append((source, robot, R, float(rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)))))
    return out


def extent_end_cases(n: int, seed: int = 0) -> list[tuple]:
    """(source, robot, R, z): the ends of the WCW's z-extent, 1e-9 of the z bound inside,
    of the first ``n`` robots of :func:`large_cases` (small cross-sections, where lines
    can miss a piece whole and the cover must find it; minutes each exhaustively)."""
    out = []
    for source, robot, R, _ in large_cases(n, seed):
        lo, hi = robustness._z_bound(robot, R)
        extent = robustness._z_extent(robot, R, lo, hi)
        if extent is not None:
            out += [(source, robot, R, float(end + inward * 1e-9 * (hi - lo))) for end, inward in zip(extent, (1.0, -1.0))]
    return out


def set_cases(n: int, seed: int = 0) -> list[tuple]:
    """(source, robot, Rs, z): study designs under their study's orientation set, and
    IPAnema 2 under tilt 5 and 10, at uniform heights and at the set's z-extent ends."""
    from cdpr_design import evaluate_workspace
    from cdpr_design.design import StudyConfig

    rng = np.random.default_rng(seed)
    designs = [("library", library.load("IPAnema 2"), orientation_set("tilt:5")),
               ("library", library.load("IPAnema 2"), orientation_set("tilt:10"))]
    config = StudyConfig.from_toml(ROOT / "studies" / "overnight_anchor_layout.toml")
    for k in range(max(1, n // 8)):
        space = config.design_for_trial(k)
        params = {p.name: (int(rng.choice(p.choices)) if p.choices else float(rng.uniform(p.low, p.high)))
                  for p in space.parameters}
        designs.append(("study overnight_anchor_layout", space.robot(params, name=f"overnight design {k}"),
                        config.orientations))
    out = []
    for source, robot, Rs in designs:
        ws = evaluate_workspace(robot, Rs, tol=1e-3, margin_samples=0)
        heights = list(rng.uniform(*ws.z_range, 2)) if ws.z_range else []
        if ws.z_range:  # the set's z-extent ends, as the evaluator bisected them
            zs = sorted(r.z for r in ws.slices if r.orientation_id == -1 and r.area > 0)
            heights += [zs[0], zs[-1]]
        out += [(source, robot, Rs, float(z)) for z in heights]
    return out[:n]


def run(cases, verbose: bool = True) -> tuple[int, list]:
    failures = []
    for source, robot, R, z in cases:
        try:
            problems = compare(robot, z, R)
        except Exception as exc:  # noqa: BLE001 - every failure is a finding
            problems = [f"exception: {type(exc).__name__}: {exc}"]
        if problems:
            failures.append((source, robot.name, z, problems))
            if verbose:
                print(f"  {source} {robot.name!r} z={z!r} m={robot.m} orientations={np.shape(R)[0] if np.ndim(R) == 3 else 1}:"
                      f" {problems[:3]}", flush=True)
    return len(cases), failures


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=300, help="single-orientation cases with m <= 9")
    ap.add_argument("--large", type=int, default=12, help="cases with m = 10..12")
    ap.add_argument("--ends", type=int, default=4,
                    help="m = 10..12 robots whose z-extent ends (small cross-sections, 1e-9 inside) are cases")
    ap.add_argument("--sets", type=int, default=40, help="orientation-set cases")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    rows = []
    for label, make in (("m <= 9", lambda: [(c.source, c.robot, rpy(*c.rpy), c.z) for c in robustness.cases(args.cases, args.seed)]),
                        ("m = 10..12", lambda: large_cases(args.large, args.seed)),
                        ("m = 10..12, z-extent ends", lambda: extent_end_cases(args.ends, args.seed)),
                        ("orientation sets", lambda: set_cases(args.sets, args.seed))):
        t0 = time.perf_counter()
        n, failures = run(make())
        rows.append((label, n, len(failures), time.perf_counter() - t0))
    print("| cases | count | differ | seconds |\n|---|---:|---:|---:|")
    for label, n, bad, sec in rows:
        print(f"| {label} | {n} | {bad} | {sec:.0f} |")
    return 1 if any(r[2] for r in rows) else 0


if __name__ == "__main__":
    raise SystemExit(main())
