"""Volume of the wrench-feasible workspace: adaptive quadrature of its cross-sections' areas.

The same tolerance logic as the WCW evaluator (:mod:`cdpr_design.workspace.evaluate`):

* the z-extent is found by a scan of the exact z bound (the anchors' heights, as for
  the WCW; with the seed "bounds" the WFW can reach beyond it: give ``z_range``) and
  bisection on emptiness to ``tol / 4`` times that height;
* every change of the cross-section's type (the sequence of interval counts per row
  between its events, :func:`signature`: components appearing, merging, holes) is bracketed by
  bisection (:func:`cdpr_design.workspace.events.resolve`), and so are the WCW's flat faces
  (planes of >= 4 horizontal cables: with a small required set the WFW's area jumps
  there too), at and 1e-9 of the height either side;
* ``V = ∫ A(z) dz`` by adaptive Simpson with Richardson correction on a
  cos-substituted variable between the brackets (the trapezoid across them) to ``tol``
  relative, each cross-section's area computed to ``tol / 4``; the error estimate
  adds the quadrature's, the brackets' and the cross-sections' own.
"""

from __future__ import annotations

import time

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation_stack
from ..section import trace_slice
from ..section.minors import face_heights
from ..workspace.events import checked_z_range, resolve
from ..workspace.events import ranges as z_ranges
from ..workspace.quadrature import simpson
from .evaluate import arcs_volume
from .section import seed_contains_wfw, trace_wfw_slice
from .types import WfwSlice, WfwVolume
from .wrench_set import WrenchSet

__all__ = ["WfwVolume", "wfw_volume"]  # WfwVolume: from .types

#: Levels of the first scan in z.
SCAN_LEVELS = 13
#: Flat faces are scanned at their height and this fraction of the z bound either side.
FACE_BRACKET = 1e-9


#: Pieces lower than this fraction of a cross-section's height do not count in its type
#: (rows along a flat edge, where the margin is zero along the whole edge, flicker).
TYPE_HEIGHT = 1e-3


def signature(sl: WfwSlice) -> tuple:
    """Type of a WFW cross-section: the interval counts per row of its pieces between
    events, bottom to top (pieces below :data:`TYPE_HEIGHT` of its height left out)."""
    if sl.empty or not sl.pieces:
        return ()
    height = sl.pieces[-1][1] - sl.pieces[0][0]
    counts = [c for a, b, c in sl.pieces if b - a > TYPE_HEIGHT * height]
    return tuple(c for k, c in enumerate(counts) if k == 0 or c != counts[k - 1])


def wfw_volume(
    robot,
    rotation=None,
    wrench_set: WrenchSet | None = None,
    *,
    tol: float = 1e-6,
    z_range=None,
    progress=None,
    method: str = "arcs",
    **slice_options,
) -> WfwVolume:
    """Volume of the wrench-feasible workspace at one orientation, to ``tol`` relative.

    Parameters
    ----------
    robot : Robot
    rotation : array_like, shape (3, 3) or (n, 3, 3), optional
        One orientation or an orientation set (positions feasible at every orientation).
    wrench_set : WrenchSet, optional
    tol : float
        Relative tolerance of the volume; each cross-section's area is computed to ``tol / 4``.
    z_range : (zmin, zmax) [m], optional
        Restrict to these heights (default: the anchors' z bound).
    progress : callable(n_cross_sections), optional
    method : {"arcs", "rows"}
        Integrate the exact cross-sections (:mod:`.evaluate`) or the row-wise ones (this
        module's quadrature, the reference).
    **slice_options
        ``tension``, ``mass``, ``gravity``, ``moment_scale``, ``samples``, ``bounds``,
        ``cover`` passed to :func:`~.section.trace_wfw_slice`.

    Returns
    -------
    WfwVolume
    """
    t0 = time.perf_counter()
    if not (np.isfinite(tol) and 0 < tol < 1):
        raise InputError(f"tol must satisfy 0 < tol < 1, got {tol}")
    if method not in ("arcs", "rows"):
        raise InputError(f"method must be 'arcs' or 'rows', got {method!r}")
    Rs = as_rotation_stack(rotation)
    R = Rs[0] if len(Rs) == 1 else Rs
    ws = wrench_set if wrench_set is not None else WrenchSet()
    seed = (
        "wcw"
        if seed_contains_wfw(
            robot, ws, mass=slice_options.get("mass"), gravity=slice_options.get("gravity")
        )
        else "bounds"
    )
    if method == "arcs":
        return arcs_volume(
            robot,
            Rs,
            ws,
            tol=tol,
            z_range=z_range,
            seed=seed,
            progress=progress,
            slice_options=slice_options,
        )
    slice_options = {k: v for k, v in slice_options.items() if k != "cover"}
    a = np.stack([robot.base - robot.platform @ Rj.T for Rj in Rs])
    lo, hi = (
        float(a[..., 2].min(axis=1).max()),
        float(a[..., 2].max(axis=1).min()),
    )  # the WCW lies in the hull of A_i - R b_i
    if z_range is not None:
        zr = checked_z_range(z_range)
        lo, hi = (max(lo, zr[0]), min(hi, zr[1])) if seed == "wcw" else zr
    slices: dict[float, WfwSlice] = {}
    area_tol = tol / 4

    def get(zs):
        for z in sorted({float(z) for z in zs} - set(slices)):
            wcw = (
                trace_slice(robot, z, R, bounds=slice_options.get("bounds"), prune=len(Rs) > 1)
                if seed == "wcw"
                else None
            )
            slices[z] = trace_wfw_slice(
                robot, z, R, ws, tol=area_tol, wcw=wcw, method="rows", **slice_options
            )
            if progress:
                progress(len(slices))
        return [slices[float(z)] for z in zs]

    class _Slicer:
        @staticmethod
        def get(tasks):
            return get([z for _, z in tasks])

    if not hi > lo:
        return WfwVolume(
            0.0,
            0.0,
            None,
            {"z": np.zeros(0), "area": np.zeros(0), "wcw_area": np.zeros(0)},
            {},
            seed,
            tol,
            0,
            time.perf_counter() - t0,
        )
    eps = FACE_BRACKET * (hi - lo)
    faces = {c for Rj in Rs for c, _ in face_heights(robot, Rj) if lo + eps < c < hi - eps}
    levels = sorted(
        set(np.linspace(lo, hi, SCAN_LEVELS)) | {c + d for c in faces for d in (-eps, 0.0, eps)}
    )
    probe = lambda zs: [(signature(s), s.area) for s in get(zs)]  # noqa: E731
    known = dict(zip(levels, probe(levels)))
    brackets: list = []
    dz = 0.25 * tol * (hi - lo)
    scan_volume = (hi - lo) / (len(levels) - 1) * sum(v[1] for v in known.values())
    jump = 0.02 * tol * scan_volume
    total = err = 0.0
    nodes: list = []
    for rounds in range(6):
        changed = resolve(known, brackets, probe, dz, jump)
        if rounds and not changed:
            break
        rng, gaps = z_ranges(known, brackets)
        breaks = sorted({z for r in rng for z in r} | {z for g in gaps for z in g})
        pieces = [
            (a, b)
            for a, b in zip(breaks[:-1], breaks[1:])
            if b > a
            and not any(g[0] <= 0.5 * (a + b) <= g[1] for g in gaps)
            and any(r[0] <= 0.5 * (a + b) <= r[1] for r in rng)
        ]
        if pieces:
            tot, e, nodes = simpson(
                _Slicer, [0], pieces, tol / 2, lambda z: np.array([get([z])[0].area])
            )
            total, err = float(tot[0]), float(e[0])
        else:
            total, err, nodes = 0.0, 0.0, []
        for a, b in gaps:
            fa, fb = get([a, b])
            total += 0.5 * (b - a) * (fa.area + fb.area)
            err += abs(fb.area - fa.area) * (b - a)
        nodes = sorted(set(nodes) | {z for g in gaps for z in g})
        for z in nodes:
            if z not in known:
                known[z] = probe([z])[0]
    for a, b in brackets:  # the z-extent's brackets: the non-empty side's area times the width
        if not (known[a][0] and known[b][0]):
            err += abs(known[b][1] - known[a][1]) * (b - a)
    err += sum(slices[z].area_error for z in nodes) * (hi - lo) / max(len(nodes), 1)
    nonempty = [z for z, s in slices.items() if s.area > 0]
    zs = np.array(nodes)
    profile = {
        "z": zs,
        "area": np.array([slices[z].area for z in nodes]),
        "wcw_area": np.array(
            [np.nan if slices[z].wcw is None else slices[z].wcw_area for z in nodes]
        ),
    }
    return WfwVolume(
        volume=max(total, 0.0),
        volume_error=err,
        z_range=(min(nonempty), max(nonempty)) if nonempty else None,
        profile=profile,
        slices=slices,
        seed=seed,
        tol=tol,
        evaluations=len(slices),
        seconds=time.perf_counter() - t0,
    )
