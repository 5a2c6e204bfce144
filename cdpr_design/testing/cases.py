"""Case generators of the robustness and candidate-curve harnesses.

A case is a design, an orientation (or an orientation set) and a height, chosen where the
tracer is probed on purpose.  :func:`cases` draws designs from the three studies' design
spaces (uniform parameters, each study's own orientation set), every library robot
(identity and a 10° tilt) and perturbed IPAnema-2-like robots (m = 7..9), at

* flat faces (planes of >= 4 horizontal cables) and 1e-9, 1e-6, 1e-3 m either side;
* the ends of the z bound (the convex hull of ``A_i - R b_i``) moved inwards by
  1e-9 .. 1e-2 of its height;
* the ends of the workspace's z-extent (bisected with a grid of the point test) and
  1e-9 .. 1e-3 of the height inside them;
* the two ends of brackets around changes of the cross-section's type (which 6-sets
  carry its loops' arcs; bisected with the tracer to ~1e-8 of the scan step, as the
  evaluator brackets them), on a spread subset of the designs (only for 1000 cases or
  more);
* uniform heights in between.

:func:`large_cases`, :func:`extent_end_cases` and :func:`set_cases` add robots with 10 to
12 cables and orientation-set cross-sections.  Every generator is deterministic for its
seed.  The study designs need a source checkout (:mod:`cdpr_design.testing.studies`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cdpr_design import library
from cdpr_design.closure import wrench_closure
from cdpr_design.robot import Robot
from cdpr_design.rotation import rpy

from .studies import load_study

__all__ = [
    "Case",
    "STUDY_NAMES",
    "FACE_OFFSETS",
    "END_OFFSETS",
    "MAX_M",
    "cases",
    "z_bound",
    "z_extent",
    "large_cases",
    "extent_end_cases",
    "set_cases",
]

#: Studies whose design spaces :func:`cases` draws from.
STUDY_NAMES = ("quickstart", "overnight_anchor_layout", "compare_cable_counts")
#: Offsets [m] from a flat face at which the tracer is probed.
FACE_OFFSETS = (0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3)
#: Inward offsets from the ends of the z bound, as fractions of its height.
END_OFFSETS = (1e-9, 1e-6, 1e-3, 1e-2)
#: Changes of type: scan levels, bisection steps, changes kept per design, and designs
#: scanned per 100 cases asked for (each scanned design costs ~80 traces).
CHANGE_SCAN, CHANGE_STEPS, MAX_CHANGES, CHANGE_DESIGNS = 12, 24, 3, 0.4
#: Cables above which :func:`cases` skips a design (exhaustive tracing for m >= 10 is slow).
MAX_M = 9


@dataclass(frozen=True)
class Case:
    """One cross-section to trace and check.

    Attributes
    ----------
    source : str
        Where the design comes from: ``"library"``, ``"perturbed"`` or ``"study NAME"``.
    robot : Robot
        The design.
    rpy : tuple of float [deg]
        Its orientation (roll, pitch, yaw).
    z : float [m]
        The height of the cross-section.
    kind : str
        Why this height: ``"face"``, ``"end"`` (of the z bound), ``"extent"`` (an end of the
        workspace's z-extent), ``"change"`` (of the cross-section's type) or ``"uniform"``.
    """

    source: str
    robot: Robot
    rpy: tuple
    z: float
    kind: str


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
    )


def z_bound(robot: Robot, R: np.ndarray) -> tuple[float, float]:
    """Lowest and highest height [m] of the points
    ``A_i - R b_i``, which bound the workspace in z."""
    a = robot.base - robot.platform @ R.T
    return float(a[:, 2].min()), float(a[:, 2].max())


def _heights(robot: Robot, R: np.ndarray, changes: bool) -> list[tuple[float, str]]:
    """The probed heights of one design (all but the uniform ones)."""
    from cdpr_design.section.minors import face_heights

    lo, hi = z_bound(robot, R)
    out = [
        (c + d, "face") for c, _ in face_heights(robot, R) for d in FACE_OFFSETS if lo < c + d < hi
    ]
    out += [(lo + f * (hi - lo), "end") for f in END_OFFSETS] + [
        (hi - f * (hi - lo), "end") for f in END_OFFSETS
    ]
    extent = z_extent(robot, R, lo, hi)
    if extent is not None:
        for end, inward in zip(extent, (1.0, -1.0)):
            out += [(end + inward * f * (hi - lo), "extent") for f in (0.0, 1e-9, 1e-6, 1e-3)]
    if changes:
        out += [(z, "change") for bracket in _type_changes(robot, R, lo, hi) for z in bracket]
    return out


def _type(robot, R, z):
    """The cross-section's type: per loop, hole or not and the 6-sets of its arcs."""
    from cdpr_design.section.trace import trace_slice

    try:
        s = trace_slice(robot, z, R)
    except Exception:  # noqa: BLE001 - the cases at these heights will report it
        return ("error",)
    return tuple(
        sorted((lp.hole, tuple(sorted({a.combinations for a in lp.arcs}))) for lp in s.loops)
    )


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


def z_extent(robot, R, lo, hi, n=24, steps=32):
    """Lowest and highest heights [m] where an n x n grid of the point test finds the workspace.

    Bisected from the z bound ``(lo, hi)`` (the heights the evaluator's own z-extent
    bisection ends at); None when no height of a 24-level scan holds a point inside.
    """
    a = robot.base - robot.platform @ R.T
    t = (np.arange(n) + 0.5) / n  # cell centres: never on an anchor's vertical
    x = a[:, 0].min() + t * np.ptp(a[:, 0])
    y = a[:, 1].min() + t * np.ptp(a[:, 1])
    X, Y = np.meshgrid(x, y)

    def occupied(z):
        return bool(
            wrench_closure(robot, np.c_[X.ravel(), Y.ravel(), np.full(X.size, z)], R).any()
        )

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
    from cdpr_design.rotation import matrix_to_rpy

    for name in STUDY_NAMES:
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


def cases(n_target: int, seed: int = 0) -> list[Case]:
    """About ``n_target`` cases with m <= :data:`MAX_M` (see the module docstring).

    Parameters
    ----------
    n_target : int
        Cases asked for; fewer when the designs' probed heights are fewer.
    seed : int
        Seed of ``numpy.random.default_rng``: the same seed gives the same cases.

    Returns
    -------
    list of Case
    """
    from cdpr_design.library import names as library_names

    rng = np.random.default_rng(seed)
    designs = []
    for name in library_names():
        robot = library.load(name)
        if robot.m <= MAX_M:
            designs += [
                ("library", robot, (0.0, 0.0, 0.0)),
                ("library", robot, (10.0, -10.0, 10.0)),
            ]
    for k in range(12):
        designs.append(
            (
                "perturbed",
                _perturbed(7 + k % 3, rng),
                tuple(float(x) for x in rng.uniform(-8, 8, 3)),
            )
        )
    per_study = max(4, n_target // 60)
    designs += list(_study_robots(rng, per_study))
    n_scanned = int(CHANGE_DESIGNS * n_target / 100) if n_target >= 1000 else 0
    scanned = set(np.linspace(0, len(designs) - 1, n_scanned).round().astype(int))
    fixed = [_heights(r, rpy(*a), k in scanned) for k, (_, r, a) in enumerate(designs)]
    n_uniform = max(1, (n_target - sum(map(len, fixed))) // max(1, len(designs)) + 1)
    out = []
    for (source, robot, angles), heights in zip(designs, fixed):
        lo, hi = z_bound(robot, rpy(*angles))
        heights = heights + [(float(z), "uniform") for z in rng.uniform(lo, hi, n_uniform)]
        out += [Case(source, robot, angles, float(z), kind) for z, kind in heights]
    order = rng.permutation(len(out))
    return [out[i] for i in order[:n_target]] if len(out) > n_target else out


def large_cases(n: int, seed: int = 0) -> list[tuple]:
    """Cases with m = 10..12: SEGESTA and perturbed IPAnema-like robots.

    Every fourth robot is SEGESTA, the others IPAnema 2 with two to four mid-height
    cables added and every point perturbed; every other one is tilted by up to 8° about
    each axis; heights are uniform in the middle 80 % of the z bound.

    Parameters
    ----------
    n : int
        Number of cases.
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    list of (str, Robot, ndarray (3, 3), float)
        (source, robot, rotation, z [m]).
    """
    rng = np.random.default_rng(seed)
    ip = library.load("IPAnema 2")
    extra_base = np.array([[-4.0, 3.0, 3.0], [4.0, 3.0, 3.0], [4.0, -3.0, 3.0], [-4.0, -3.0, 3.0]])
    extra_plat = np.array(
        [[0.7, -0.11, 0.5], [-0.7, -0.11, 0.5], [-0.7, 0.11, 0.5], [0.7, 0.11, 0.5]]
    )
    out = []
    for k in range(n):
        if k % 4 == 0:
            robot, source = library.load("SEGESTA"), "library"
        else:
            m = 10 + k % 3
            base = np.vstack([ip.base, extra_base[: m - 8]]) + rng.normal(0, 0.05, (m, 3))
            plat = np.vstack([ip.platform, extra_plat[: m - 8]]) + rng.normal(0, 0.01, (m, 3))
            robot, source = (
                Robot(base=base, platform=plat, name=f"perturbed IPAnema-like (m={m})"),
                "perturbed",
            )
        R = rpy(*rng.uniform(-8, 8, 3)) if k % 2 else np.eye(3)
        lo, hi = z_bound(robot, R)
        out.append(
            (source, robot, R, float(rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo))))
        )
    return out


def extent_end_cases(n: int, seed: int = 0) -> list[tuple]:
    """The ends of the workspace's z-extent, 1e-9 of the z bound inside, of the first ``n``
    robots of :func:`large_cases`.

    Small cross-sections, where lines can miss a piece whole and the cover must find it.

    Returns
    -------
    list of (str, Robot, ndarray (3, 3), float)
        (source, robot, rotation, z [m]).
    """
    out = []
    for source, robot, R, _ in large_cases(n, seed):
        lo, hi = z_bound(robot, R)
        extent = z_extent(robot, R, lo, hi)
        if extent is not None:
            out += [
                (source, robot, R, float(end + inward * 1e-9 * (hi - lo)))
                for end, inward in zip(extent, (1.0, -1.0))
            ]
    return out


def set_cases(n: int, seed: int = 0) -> list[tuple]:
    """Orientation-set cases: study designs under their study's set, and IPAnema 2 under
    ``tilt:5`` and ``tilt:10``, at uniform heights and at the set's z-extent ends.

    Parameters
    ----------
    n : int
        Largest number of cases.
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    list of (str, Robot, ndarray (k, 3, 3), float)
        (source, robot, orientation set, z [m]).
    """
    from cdpr_design.orientations import orientation_set
    from cdpr_design.workspace import evaluate_workspace

    rng = np.random.default_rng(seed)
    designs = [
        ("library", library.load("IPAnema 2"), orientation_set("tilt:5")),
        ("library", library.load("IPAnema 2"), orientation_set("tilt:10")),
    ]
    config = load_study("overnight_anchor_layout")
    for k in range(max(1, n // 8)):
        space = config.design_for_trial(k)
        params = {
            p.name: (
                int(rng.choice(p.choices)) if p.choices else float(rng.uniform(p.low, p.high))
            )
            for p in space.parameters
        }
        designs.append(
            (
                "study overnight_anchor_layout",
                space.robot(params, name=f"overnight design {k}"),
                config.orientations,
            )
        )
    out = []
    for source, robot, Rs in designs:
        ws = evaluate_workspace(robot, Rs, tol=1e-3, margin_samples=0)
        heights = list(rng.uniform(*ws.z_range, 2)) if ws.z_range else []
        if ws.z_range:  # the set's z-extent ends, as the evaluator bisected them
            zs = sorted(r.z for r in ws.slices if r.orientation_id == -1 and r.area > 0)
            heights += [zs[0], zs[-1]]
        out += [(source, robot, Rs, float(z)) for z in heights]
    return out[:n]
