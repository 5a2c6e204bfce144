"""Exact gradients of cross-section areas and workspace volumes w.r.t. anchor coordinates.

Each boundary arc of a cross-section lies on ``f_S(x, y; theta) = 0``, the determinant of
the six unnormalised wrench columns ``[l_i ; (R b_i) x l_i]`` of a 6-set S
(:mod:`.section.curves`), where theta are the base anchors ``A_i`` and platform attachments
``b_i``.  When theta moves, the arc moves along its normal with velocity
``-(df_S/dtheta) / |grad_xy f_S|``, so the area changes by the boundary integral (outward
normal ``n``, region on the left)::

    dA/dtheta = - \u222e (df_S/dtheta) (grad_xy f_S . n) / |grad_xy f_S|^2 ds

(invariant to the scale and sign of f_S, so line and conic factors of f_S need no special
care).  ``df_S/dtheta`` and ``grad_xy f_S`` come from casadi's automatic differentiation
of the symbolic determinant, JIT-compiled when a C compiler is found.  The integral is a
midpoint rule on the traced, densified boundary; box-bound arcs do not move.

Where several 6-sets share one boundary component (symmetric robots), the boundary is
not differentiable: a positive step follows the most restrictive curve and a negative
step the least, so the area has one-sided derivatives.  We return their mean, the limit
of central finite differences (and symmetric for symmetric robots).

The volume gradient integrates ``dA/dtheta`` over z by adaptive Simpson quadrature in
``z = z0 + (z1 - z0)(1 - cos(pi t))/2`` on the evaluator's z-range; for an orientation
set, each piece of the set's boundary belongs to the orientation whose cross-section
limits it there.  Where the area vanishes at the ends of the z-range, their motion adds
nothing; a flat end (area > 0, the plane of k >= 3 horizontal coplanar cables) adds
``A(z_end) dz_end/dtheta`` (see :func:`_flat_end_motion`).  :func:`workspace_gradient`
instead takes the integrals of [dA/dtheta, loss] that the workspace evaluator made on
the volume's own nodes (:class:`SectionTerms`): no cross-section is traced again.

The wrench-feasible workspace (:func:`wfw_area_gradient`, :func:`wfw_volume_gradient`):
each facet arc of an exact WFW cross-section lies on its term ``F(x, y; theta) = 0``
(:mod:`.wfw.terms`), with ``F > 0`` inside; the same boundary integral holds with
``dF/dtheta`` and ``grad_xy F`` in closed form (:func:`facet_derivatives`), on the
Gauss–Legendre nodes of the area's own quadrature (:mod:`.wfw.area`) instead of a
midpoint rule, and the same z quadrature gives the volume gradient, with the heights
where the cross-section's type changes (kinks of ``dA/dtheta`` in z) as panel edges.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .errors import InputError
from .orientations import orientation_set
from .section import trace_slice
from .workspace import evaluate_workspace

__all__ = [
    "AreaGradient",
    "VolumeGradient",
    "SectionTerms",
    "area_gradient",
    "volume_gradient",
    "workspace_gradient",
    "design_gradient",
    "wfw_area_gradient",
    "wfw_volume_gradient",
    "facet_derivatives",
]

_CHUNK = 512  # points per call of the mapped casadi function
#: An end cross-section with area above this fraction of the mean area is a flat end.
FLAT_END = 1e-3
#: Cables horizontal within this fraction of the height at a flat end form its plane.
FLAT_END_CABLES = 1e-3
#: WFW: the changes of the cross-section's type (kinks of dA/dtheta in z) are bisected to
#: this fraction of the z-range and made edges of the quadrature's panels (a kink that far
#: from an edge costs Simpson ~ its slope jump times that width squared).
BREAK_WIDTH = 1e-6
#: WFW without a volume's cross-sections: heights scanned for those changes.
SCAN_LEVELS = 17
#: The loss density's 1/distance term at a face is measured at this fraction of the z
#: bound's height from the face, and at twice it (the density's constant term eliminated).
FACE_PROBE = 1e-5


@lru_cache(maxsize=2)
def _minor_function(jit: bool):
    """casadi Function (x, y, z, R, A_S, B_S) -> f, grad_xy
    f, df/dA_S, df/dB_S, mapped over _CHUNK points."""
    import casadi as ca

    x, y, z = ca.SX.sym("x"), ca.SX.sym("y"), ca.SX.sym("z")
    R, A, B = ca.SX.sym("R", 3, 3), ca.SX.sym("A", 3, 6), ca.SX.sym("B", 3, 6)
    p = ca.vertcat(x, y, z)
    columns = []
    for i in range(6):
        rb = R @ B[:, i]
        l = A[:, i] - p - rb
        columns.append(ca.vertcat(l, ca.cross(rb, l)))
    f = ca.det(ca.horzcat(*columns))
    outputs = [
        f,
        ca.gradient(f, ca.vertcat(x, y)),
        ca.gradient(f, ca.vec(A)),
        ca.gradient(f, ca.vec(B)),
    ]
    opts = {}
    # casadi writes (and removes) its C file and shared object in a temporary folder, not the cwd
    if jit:
        import os
        import tempfile

        folder = os.path.join(tempfile.gettempdir(), f"cdpr-design-jit-{os.getuid()}")
        os.makedirs(folder, exist_ok=True)
        opts = {
            "jit": True,
            "compiler": "shell",
            "jit_name": "minor",
            "jit_options": {"flags": ["-O1"], "verbose": False, "directory": folder + "/"},
        }
    return ca.Function("minor", [x, y, z, R, A, B], outputs, opts).map(_CHUNK)


def _have_compiler() -> bool:
    return shutil.which("gcc") is not None or shutil.which("cc") is not None


def minor_derivatives(robot, sets: np.ndarray, points: np.ndarray, z: float, R: np.ndarray):
    """f_S, grad_xy f_S (k, 2), df_S/dA_S (k, 6, 3) and df_S/db_S (k, 6, 3) at k points.

    ``sets`` (k, 6) holds 0-based cable indices of each point's 6-set; ``points`` (k, 2) [m].
    """
    k = len(points)
    fn = _minor_function(_have_compiler())
    out = [np.zeros(k), np.zeros((k, 2)), np.zeros((k, 6, 3)), np.zeros((k, 6, 3))]
    for s in range(0, k, _CHUNK):
        e = min(s + _CHUNK, k)
        n = e - s
        pad = _CHUNK - n
        S = np.concatenate([sets[s:e], np.repeat(sets[s : s + 1], pad, axis=0)])
        P = np.concatenate([points[s:e], np.repeat(points[s : s + 1], pad, axis=0)])
        A = (
            robot.base[S].transpose(2, 0, 1).reshape(3, -1)
        )  # (3, 6 * CHUNK): point-major blocks of 6 columns
        Bm = robot.platform[S].transpose(2, 0, 1).reshape(3, -1)
        Rm = np.tile(np.asarray(R, dtype=float), (1, _CHUNK))
        f, g, dA, dB = fn(P[:, 0][None], P[:, 1][None], np.full((1, _CHUNK), z), Rm, A, Bm)
        out[0][s:e] = np.asarray(f).ravel()[:n]
        out[1][s:e] = np.asarray(g).T[:n]
        out[2][s:e] = (
            np.asarray(dA).T[:n].reshape(n, 6, 3)
        )  # vec(A) is column-major: cable-major blocks of 3
        out[3][s:e] = np.asarray(dB).T[:n].reshape(n, 6, 3)
    return tuple(out)


@dataclass(frozen=True)
class AreaGradient:
    """d(area)/d(base anchors) and d(area)/d(platform attachments) of one cross-section.

    Attributes
    ----------
    z : float
    area : float
        [m^2]
    base : np.ndarray
        (m, 3) [m^2 / m]
    platform : np.ndarray
        (m, 3) [m^2 / m]
    singular : int
        Boundary segments skipped where grad f_S vanishes (double components)
    loss : float
        First-order worst-case area lost to the tolerances asked for [m^2]
    """

    z: float
    area: float  # [m^2]
    base: np.ndarray  # (m, 3) [m^2 / m]
    platform: np.ndarray  # (m, 3) [m^2 / m]
    singular: int  # boundary segments skipped where grad f_S vanishes (double components)
    loss: float = 0.0  # first-order worst-case area lost to the tolerances asked for [m^2]


def _trace(robot, z: float, Rs: np.ndarray, prune: bool | None, hint=None):
    """The cross-section at ``z`` of the stack ``Rs`` (n, 3, 3): from candidate curves for
    a set and, by default, as the evaluator traces it (:func:`.trace_slice`'s default)."""
    return trace_slice(robot, z, Rs if len(Rs) > 1 else Rs[0], prune=prune, hint=hint)


def area_gradient(
    robot,
    z: float,
    rotations=None,
    *,
    section=None,
    prune: bool | None = None,
    tolerance: tuple[float, float] | None = None,
) -> AreaGradient:
    """Gradient of the area of the cross-section at height ``z`` [m].

    ``rotations``: one rotation or a set (the cross-section of the orientation-set
    workspace, whose arcs each belong to one orientation's curve).  ``section``: that
    cross-section, if already traced (:func:`~cdpr_design.section.trace_slice` at ``z``
    and ``rotations``).  ``tolerance = (DA, DB)`` [m], each a number or an array (m, 3):
    every base anchor coordinate may be off by up to DA and every attachment coordinate by
    up to DB; ``loss`` is then the area
    that the worst such error removes, to first order: each boundary segment moves inward
    by ``sum_k |df_S/dtheta_k| D_k / |grad f_S|`` (where several 6-sets carry a segment,
    the largest of their moves).
    """
    Rs = orientation_set(rotations)
    if section is None:
        section = _trace(robot, z, Rs, prune)
    m = robot.m
    gA, gB = np.zeros((m, 3)), np.zeros((m, 3))
    rings = [np.vstack([lp.points, lp.points[:1]]) for lp in section.loops]
    area = float(section.area)
    if not rings:
        return AreaGradient(z, 0.0, gA, gB, 0)
    # which arc (of which orientation) carries each boundary segment: the nearest arc segment
    import shapely

    pieces, piece_arc, arcs = [], [], []
    for lp in section.loops:
        for arc in lp.arcs:
            pts = arc.points
            pieces.append(np.stack([pts[:-1], pts[1:]], axis=1))
            piece_arc.append(np.full(len(pts) - 1, len(arcs)))
            arcs.append(arc)
    tree = shapely.STRtree(shapely.linestrings(np.concatenate(pieces)))
    piece_arc = np.concatenate(piece_arc)
    mids = np.concatenate([0.5 * (r[1:] + r[:-1]) for r in rings])
    normals = np.concatenate(
        [np.c_[r[1:, 1] - r[:-1, 1], r[:-1, 0] - r[1:, 0]] for r in rings]
    )  # n ds, outward
    pairs = tree.query_nearest(shapely.points(mids), all_matches=False)
    nearest = np.empty(len(mids), dtype=int)
    nearest[pairs[0]] = pairs[1]
    seg_arc = piece_arc[nearest]
    # one evaluation per (segment, 6-set of its arc)
    seg_ids, sets, which = [], [], []
    for a in np.unique(seg_arc):
        arc = arcs[a]
        if arc.kind == "bound" or not arc.combinations:
            continue
        segs = np.flatnonzero(seg_arc == a)
        for c, S in enumerate(arc.combinations):
            j = arc.orientations[c] if arc.orientations else 0
            seg_ids.append(segs)
            sets.append(np.repeat(np.array(S)[None] - 1, len(segs), axis=0))
            which.append(
                np.column_stack(
                    [np.full(len(segs), j), np.full(len(segs), c), np.full(len(segs), a)]
                )
            )
    if not seg_ids:
        return AreaGradient(z, area, gA, gB, 0)
    seg_ids = np.concatenate(seg_ids)
    sets = np.concatenate(sets)
    which = np.concatenate(which)
    singular = 0
    contrib_A = np.zeros(
        (len(seg_ids), 6, 3)
    )  # per (segment, 6-set): d(area)/d(A_S), d(area)/d(b_S)
    contrib_B = np.zeros((len(seg_ids), 6, 3))
    for j in np.unique(which[:, 0]):
        rows = np.flatnonzero(which[:, 0] == j)
        _, g, dA, dB = minor_derivatives(robot, sets[rows], mids[seg_ids[rows]], z, Rs[j])
        g2 = np.sum(g * g, axis=1)
        scale = np.sqrt(g2)
        ok = scale > 1e-12 * (np.max(scale) if len(scale) else 1.0)
        singular += int(np.sum(~ok))
        w = np.where(ok, -np.sum(g * normals[seg_ids[rows]], axis=1) / np.where(ok, g2, 1.0), 0.0)
        contrib_A[rows] = dA * w[:, None, None]
        contrib_B[rows] = dB * w[:, None, None]
    loss = 0.0
    if tolerance is not None:  # worst inward move per (segment, 6-set), the largest per segment
        TA, TB = (np.broadcast_to(np.asarray(t, dtype=float), (m, 3)) for t in tolerance)
        move = (np.abs(contrib_A) * TA[sets]).sum(axis=(1, 2)) + (
            np.abs(contrib_B) * TB[sets]
        ).sum(axis=(1, 2))
        worst = np.zeros(len(mids))
        np.maximum.at(worst, seg_ids, move)
        loss = float(worst.sum())
    # segments carried by one 6-set add up directly; shared components take the mean of
    # the smallest and largest velocity per coordinate (see the module docstring)
    arc_ncomb = {a: len(arcs[a].combinations) for a in np.unique(which[:, 2])}
    single = np.array([arc_ncomb[a] == 1 for a in which[:, 2]])
    rows = np.flatnonzero(single)
    np.add.at(gA, sets[rows], contrib_A[rows])
    np.add.at(gB, sets[rows], contrib_B[rows])
    multi = np.flatnonzero(~single)
    if multi.size:
        full_A = np.zeros((len(multi), m, 3))
        full_B = np.zeros((len(multi), m, 3))
        np.add.at(full_A, (np.arange(len(multi))[:, None], sets[multi]), contrib_A[multi])
        np.add.at(full_B, (np.arange(len(multi))[:, None], sets[multi]), contrib_B[multi])
        segs = seg_ids[multi]
        for s in np.unique(segs):
            rows = np.flatnonzero(segs == s)
            gA += 0.5 * (full_A[rows].min(axis=0) + full_A[rows].max(axis=0))
            gB += 0.5 * (full_B[rows].min(axis=0) + full_B[rows].max(axis=0))
    return AreaGradient(float(z), area, gA, gB, singular, loss)


@dataclass(frozen=True)
class VolumeGradient:
    """d(volume)/d(base anchors) and d(volume)/d(platform attachments) [m³/m].

    Attributes
    ----------
    volume : float
        By the gradient's own quadrature [m³] (compare with the evaluator's)
    base : np.ndarray
        (m, 3)
    platform : np.ndarray
        (m, 3)
    z_range : tuple | None
    nodes : int
        Cross-sections traced
    end_area : tuple
        Area at the two ends of the z-range [m²]; 0 when the extent's motion is exact
    singular : int
    seconds : float
    loss : float
        First-order worst-case volume lost to the tolerances asked for [m³]
    loss_error : float
        The quadrature's error estimate of ``loss`` [m³]: on a workspace's nodes
        (:func:`workspace_gradient`), the evaluator's; of :func:`volume_gradient`, the sum
        of its panels' Richardson corrections, which the integrand's kinks (changes of
        arcs) can exceed by ten times
    """

    volume: float  # by the gradient's own quadrature [m³] (compare with the evaluator's)
    base: np.ndarray  # (m, 3)
    platform: np.ndarray  # (m, 3)
    z_range: tuple | None
    nodes: int  # cross-sections traced
    end_area: (
        tuple  # area at the two ends of the z-range [m²]; 0 when the extent's motion is exact
    )
    singular: int
    seconds: float
    loss: float = 0.0  # first-order worst-case volume lost to the tolerances asked for [m³]
    loss_error: float = 0.0  # the quadrature's error estimate of loss [m³] (see above)

    @property
    def vector(self) -> np.ndarray:
        """(6m,): base gradient then platform gradient, row-major."""
        return np.concatenate([self.base.ravel(), self.platform.ravel()])


def volume_gradient(
    robot,
    orientations=None,
    *,
    z_range=None,
    tol: float = 3e-3,
    max_evaluations: int = 800,
    workspace=None,
    prune: bool | None = None,
    tolerance: tuple[float, float] | None = None,
) -> VolumeGradient:
    """Gradient of the (orientation-set) workspace volume w.r.t. every anchor coordinate.

    Adaptive Simpson quadrature (with Richardson correction) of [A, dA/dtheta] in
    ``z = z0 + (z1 - z0)(1 - cos(pi t))/2``: a panel is split until its correction is
    below ``tol`` times the largest component of the integral (times the panel's share of
    [0, 1]); the area profile's steep parts (nearly horizontal faces of the WCW) need it.
    ``z_range`` defaults to the one of ``workspace`` (an evaluate_workspace result for the
    same robot and orientations) or, without one, of a fresh evaluation at tol 1e-4.
    ``tolerance = (DA, DB)`` [m] adds ``loss``: the integral of each cross-section's
    worst-case area loss (:func:`area_gradient`), plus a flat end's worst-case motion.
    """
    import time

    t0 = time.perf_counter()
    Rs = orientation_set(orientations)
    m = robot.m
    if z_range is None:
        if workspace is None:
            workspace = evaluate_workspace(robot, Rs, tol=1e-4, margin_samples=0)
        z_range = workspace.z_range
    if z_range is None:
        return VolumeGradient(
            0.0,
            np.zeros((m, 3)),
            np.zeros((m, 3)),
            None,
            0,
            (0.0, 0.0),
            0,
            time.perf_counter() - t0,
        )
    z0, z1 = map(float, z_range)
    hints: dict[float, frozenset] = {}  # z -> the boundary curves there: the next trace's start

    def section_gradient(z: float) -> AreaGradient:
        near = min(hints, key=lambda zz: abs(zz - z)) if hints else None
        section = _trace(robot, z, Rs, prune, hint=None if near is None else hints[near])
        hints[z] = section.boundary_curves
        return area_gradient(robot, z, Rs, section=section, tolerance=tolerance)

    total, err, nodes, ends, singular = _z_quadrature(
        section_gradient, z0, z1, m, tol, max_evaluations
    )
    return _volume_result(
        robot, Rs, total, (z0, z1), nodes, ends, singular, t0, tolerance, float(err[-1])
    )


@dataclass(frozen=True, eq=False)
class SectionTerms:
    """The volume gradient's integrand at a traced cross-section, as
    :func:`~cdpr_design.workspace.evaluate_workspace` integrates it beside the area
    (``section_terms``): ``[dA/dA_i, dA/db_i (row-major, 6m), loss]`` of
    :func:`area_gradient` (``loss`` 0 without a ``tolerance``), less the loss's
    ``c / |z - z_f|`` term next to each face (``faces``).

    Next to a face (the plane z_f of >= 4 horizontal cables), moving one of its cables
    breaks their coplanarity, and the arcs there move by ~ 1/|z - z_f|: the worst-case
    loss density grows as ``c / |z - z_f|``, whose integral diverges.  The first-order
    inset cannot remove more than the cross-section, so :func:`workspace_gradient` takes
    ``min(c / |z - z_f|, A_f)`` in closed form (``A_f`` the area next to the face) and the
    quadrature integrates the rest, which is smooth.

    Attributes
    ----------
    robot : Robot
    rotations : np.ndarray
        (n, 3, 3), the evaluator's orientation set
    tolerance : tuple | None
        (DA, DB) [m], as for :func:`area_gradient`
    singular : dict
        z [m] -> boundary segments skipped there (filled as the cross-sections come)
    faces : tuple
        (z_f [m], side +-1, c [m³], A_f [m²]) of each face with a non-empty side
        (measured next to the face; none without a tolerance)
    """

    robot: object
    rotations: np.ndarray
    tolerance: tuple | None = None
    singular: dict = field(default_factory=dict)
    faces: tuple = field(init=False, default=())

    def __post_init__(self):
        Rs = orientation_set(self.rotations)
        object.__setattr__(self, "rotations", Rs)
        if self.tolerance is not None:
            object.__setattr__(self, "faces", _face_terms(self.robot, Rs, self.tolerance))

    def __call__(self, section) -> np.ndarray:
        ag = area_gradient(
            self.robot, section.z, self.rotations, section=section, tolerance=self.tolerance
        )
        self.singular[float(section.z)] = ag.singular
        z = float(section.z)
        loss = ag.loss - sum(
            c / abs(z - zf) for zf, side, c, _ in self.faces if side * (z - zf) > 0
        )
        return np.concatenate([ag.base.ravel(), ag.platform.ravel(), [loss]])


def _face_terms(robot, Rs: np.ndarray, tolerance) -> tuple:
    """(z_f, side, c, A_f) of :class:`SectionTerms`: for each face of an orientation of
    ``Rs`` inside the z bound and each side where the cross-section is not empty, ``c``
    from the loss density l at distances d (``FACE_PROBE`` times the height) and 2 d
    (``d l(d) = c + b d``: ``c = 2 d l(d) - 2 d l(2 d)``), and ``A_f`` the area at d."""
    from .section.minors import face_heights

    zb = np.array(
        [
            [
                (robot.base - robot.platform @ R.T)[:, 2].min(),
                (robot.base - robot.platform @ R.T)[:, 2].max(),
            ]
            for R in Rs
        ]
    )
    lo, hi = float(zb[:, 0].min()), float(zb[:, 1].max())
    d = FACE_PROBE * (hi - lo)
    out = []
    for zf in sorted({c for R in Rs for c, _ in face_heights(robot, R)}):
        for side in (-1.0, 1.0):
            z = zf + side * d
            if not lo <= z <= hi:
                continue
            ag = area_gradient(robot, z, Rs, tolerance=tolerance)
            if ag.area > 0:  # d l(d) = c + b d: c by Richardson from d and 2 d
                twice = area_gradient(robot, zf + 2 * side * d, Rs, tolerance=tolerance)
                c = 2 * d * ag.loss - 2 * d * twice.loss
                out.append((float(zf), side, c, ag.area))
    return tuple(out)


def _face_loss(faces, z0: float, z1: float) -> float:
    """The integral over [z0, z1] [m] of ``min(c / |z - z_f|, A_f)`` on each face's side
    (:class:`SectionTerms`) [m³]."""
    total = 0.0
    for zf, side, c, area in faces:
        a, b = sorted((side * (z0 - zf), side * (z1 - zf)))
        a, b = max(a, 0.0), max(b, 0.0)  # distances from the face on its side
        if b <= a or c <= 0:
            continue
        knee = c / area  # where c / d meets the area
        total += area * max(min(knee, b) - a, 0.0) + c * np.log(b / max(a, knee)) * (b > knee)
    return float(total)


def workspace_gradient(workspace) -> VolumeGradient:
    """The volume gradient (and tolerance loss) of a workspace evaluated with
    ``section_terms=SectionTerms(robot, rotations, tolerance)``.

    The evaluator integrated the terms on its own nodes, with its rules and error
    estimates (:func:`~cdpr_design.workspace.evaluate_workspace`), so no cross-section is
    traced here; a flat end's motion is added as in
    :func:`volume_gradient`.  ``volume`` is the workspace's, ``nodes`` its quadrature's
    heights, ``loss_error`` the estimate of the loss's integral, ``seconds`` this
    function's own time (the terms' is in the evaluation's).
    """
    import time

    t0 = time.perf_counter()
    terms = workspace.section_terms
    if not isinstance(terms, SectionTerms) or workspace.section_integrals is None:
        raise InputError(
            "workspace_gradient: the workspace must be evaluated with "
            "section_terms=SectionTerms(robot, rotations, tolerance)"
        )
    robot, Rs = terms.robot, orientation_set(terms.rotations)
    m = robot.m
    z, area = np.asarray(workspace.profile["z"]), np.asarray(workspace.profile["area"])
    if workspace.z_range is None:
        zero = np.zeros((m, 3))
        return VolumeGradient(
            0.0, zero, zero, None, len(z), (0.0, 0.0), 0, time.perf_counter() - t0
        )
    z0, z1 = map(float, workspace.z_range)
    ends = {0.0: float(area[z == z0][0]), 1.0: float(area[z == z1][0])}
    total = np.concatenate([[workspace.volume], workspace.section_integrals])
    total[-1] += _face_loss(terms.faces, z0, z1)
    singular = sum(terms.singular.get(float(h), 0) for h in z)
    return _volume_result(
        robot,
        Rs,
        total,
        (z0, z1),
        len(z),
        ends,
        singular,
        t0,
        terms.tolerance,
        float(workspace.section_errors[-1]),
    )


def _volume_result(
    robot, Rs, total, z_range, nodes, ends, singular, t0, tolerance=None, loss_error=0.0
):
    """The :class:`VolumeGradient` of the integral ``total`` ([V, dV/dA_i, dV/db_i, loss]),
    with a flat end's motion (:func:`_flat_end_motion`) added; ``loss_error`` the
    quadrature's estimate for the loss."""
    import time

    m = robot.m
    z0, z1 = z_range
    gA, gB = total[1 : 1 + 3 * m].reshape(m, 3), total[1 + 3 * m : 1 + 6 * m].reshape(m, 3)
    loss = float(total[-1])
    end_area = (ends.get(0.0, 0.0), ends.get(1.0, 0.0))
    for z_end, area, sign in ((z0, end_area[0], -1.0), (z1, end_area[1], 1.0)):
        if area > FLAT_END * total[0] / (z1 - z0):
            dzA, dzB = _flat_end_motion(robot, Rs, z_end, z1 - z0)
            gA = gA + sign * area * dzA
            gB = gB + sign * area * dzB
            if tolerance is not None:
                TA, TB = (np.broadcast_to(np.asarray(t, dtype=float), (m, 3)) for t in tolerance)
                loss += area * float((np.abs(dzA) * TA).sum() + (np.abs(dzB) * TB).sum())
    return VolumeGradient(
        float(total[0]),
        gA,
        gB,
        (z0, z1),
        nodes,
        end_area,
        singular,
        time.perf_counter() - t0,
        loss,
        loss_error,
    )


def _z_quadrature(
    section_gradient, z0: float, z1: float, m: int, tol: float, max_evaluations, breaks=()
):
    """Adaptive Simpson (Richardson-corrected) of [A, dA/dA_i, dA/db_i, loss] over
    ``z = z0 + (z1 - z0)(1 - cos(pi t))/2`` (:func:`volume_gradient`), ``section_gradient(z)``
    an :class:`AreaGradient`; ``breaks``: heights [m] where the integrand has kinks, made
    panel edges.  Returns (the integral (2 + 6m,), its error estimate (the panels'
    Richardson corrections' magnitudes, 2 + 6m), cross-sections, their areas at t = 0 and
    1, singular segments)."""
    cache: dict[float, np.ndarray] = {}
    singular = [0]
    ends = {}

    def integrand(t: float) -> np.ndarray:
        if t not in cache:
            z = z0 + (z1 - z0) * (1 - np.cos(np.pi * t)) / 2
            ag = section_gradient(z)
            singular[0] += ag.singular
            if t in (0.0, 1.0):
                ends[t] = ag.area
            jac = (z1 - z0) * np.pi / 2 * np.sin(np.pi * t)
            cache[t] = jac * np.concatenate(
                [[ag.area], ag.base.ravel(), ag.platform.ravel(), [ag.loss]]
            )
        return cache[t]

    def simpson(a, b):
        return (b - a) / 6 * (integrand(a) + 4 * integrand((a + b) / 2) + integrand(b))

    edges = np.linspace(0.0, 1.0, 17)
    if len(breaks):
        u = np.clip(1 - 2 * (np.asarray(breaks, dtype=float) - z0) / (z1 - z0), -1.0, 1.0)
        extra = np.arccos(u) / np.pi
        near = np.min(np.abs(extra[:, None] - edges[None]), axis=1)
        edges = np.union1d(edges, extra[near > 2.0**-20])
    panels = [(a, b, simpson(a, b)) for a, b in zip(edges[:-1], edges[1:])]
    scale = max(np.abs(sum(p[2] for p in panels)).max(), 1e-300)
    total, err = np.zeros(2 + 6 * m), np.zeros(2 + 6 * m)
    while panels:
        a, b, whole = panels.pop()
        mid = (a + b) / 2
        left, right = simpson(a, mid), simpson(mid, b)
        correction = (left + right - whole) / 15
        if (
            np.abs(correction).max() <= tol * scale * (b - a)
            or b - a < 2.0**-16
            or len(cache) >= max_evaluations
        ):
            total += left + right + correction
            err += np.abs(correction)
        else:
            panels += [(a, mid, left), (mid, b, right)]
    return total, err, len(cache), ends, singular[0]


def _flat_end_motion(robot, Rs, z_end: float, height: float) -> tuple[np.ndarray, np.ndarray]:
    """d(z_end)/d(A), d(z_end)/d(b) of a flat end: the plane of the cables horizontal there.

    A flat top or bottom is the plane where k >= 3 cables lie horizontal and coplanar:
    ``z_end = A_iz - (R b_i)_z`` for each of them.  Moving the whole group moves the face;
    moving one cable breaks the coplanarity (a kink), and we give it 1/k of the motion,
    which is exact along any design space that keeps the group coplanar.
    """
    m = robot.m
    best = None
    for R in Rs:
        heights = (
            robot.base[:, 2] - robot.platform @ R[2]
        )  # the platform z that makes cable i horizontal
        near = np.flatnonzero(np.abs(heights - z_end) < FLAT_END_CABLES * height)
        if len(near) >= 3 and (best is None or len(near) > len(best[1])):
            best = (R, near)
    dzA, dzB = np.zeros((m, 3)), np.zeros((m, 3))
    if best is None:
        return dzA, dzB
    R, group = best
    dzA[group, 2] = 1.0 / len(group)
    dzB[group] = -R[2] / len(group)
    return dzA, dzB


def design_gradient(space, params: dict, grad: VolumeGradient, step: float = 1.0) -> dict:
    """Chain rule: d(volume)/d(parameter) for the float anchor parameters of a DesignSpace.

    The map parameters -> anchors is affine in each parameter (bilinear with
    ``frame_scale``), so a central difference of it with any step is exact.
    """
    out = {}
    for p in space.parameters:
        if p.choices or p.name in space.orientation_names:
            continue
        hi, lo = dict(params), dict(params)
        hi[p.name] = params[p.name] + step
        lo[p.name] = params[p.name] - step
        bh, ph, _ = space.points(hi)
        bl, pl, _ = space.points(lo)
        out[p.name] = float(np.sum(grad.base * (bh - bl)) + np.sum(grad.platform * (ph - pl))) / (
            2 * step
        )
    return out


# -- the wrench-feasible workspace ------------------------------------------------------------


def facet_derivatives(plane, arc, xy: np.ndarray):
    """A WFW facet term ``F`` (:mod:`~cdpr_design.wfw.terms`), ``grad_xy F`` (k, 2),
    ``dF/dA_i`` and ``dF/db_i`` (k, m, 3) at k points ``xy`` (k, 2) [m] of ``arc`` (a facet
    :class:`~cdpr_design.wfw.WfwArc` of a cross-section traced on ``plane``), in closed form.

    On the arc's piece ``F = n · V - threshold`` with ``V = sum_{j not in S} a_j w_j + c``
    (``a_j`` from the arc's signs and tension limits, ``c`` from its side and box vertex) and
    ``n`` the unit normal of the five columns S.  A column ``w_i`` enters ``F`` through
    ``V`` (i not in S, coefficient ``a_i``) or through ``n`` (``dn = -W_S (W_S^T W_S)^-1
    dW_S^T n``: coefficient ``-alpha_c``, ``alpha`` the least-squares coefficients of V on
    W_S), so ``dF = beta_i n · dw_i``; with ``w_i = [u_i ; B_i x u_i]``, ``B_i = R b_i / L``
    and ``g_i = n_f + n_m x B_i``::

        dF/dA_i = beta_i (I - u_i u_i^T) g_i / |l_i|,
        dF/db_i = R^T (-dF/dA_i + beta_i (u_i x n_m) / L),   grad_xy F = -sum_i dF/dA_i.

    ``L`` (the moment scale) is held fixed: the term's zero set does not depend on it.
    """
    m = plane.m
    o = arc.orientation
    C = plane.anchors[o]  # A_i - R b_i - (0, 0, z)
    Bv = plane.P[1][o]  # R b_i / L
    mid, spread, q, h = plane.P[3], plane.P[4], plane.P[5], plane.P[6]
    threshold = float(plane.sc[0])
    R, L = plane.rotations[o], plane.moment_scale
    S = np.array(arc.cables) - 1
    sigma0 = float(arc.side)
    pat = np.array(list(arc.signs) + [arc.side * v for v in arc.vertex], dtype=float)
    k = len(xy)
    lvec = C[None] - np.column_stack([xy, np.zeros(k)])[:, None, :]  # (k, m, 3)
    r = np.linalg.norm(lvec, axis=2)
    u = lvec / r[..., None]
    W = np.concatenate([u, np.cross(Bv[None], u)], axis=2).transpose(0, 2, 1)  # (k, 6, m)
    WS = W[:, :, S]
    N = np.stack(
        [
            (1.0 if row % 2 else -1.0) * np.linalg.det(np.delete(WS, row, axis=1))
            for row in range(6)
        ],
        axis=1,
    )  # generalized cross product, the sign convention of the terms
    n = N / np.linalg.norm(N, axis=1, keepdims=True)
    a = pat[:m] * spread - sigma0 * mid
    a[S] = 0.0
    c = sigma0 * q - pat[m:] * h
    V = W @ a + c  # (k, 6)
    F = np.sum(n * V, axis=1) - threshold
    G = np.einsum("krc,krd->kcd", WS, WS)
    alpha = np.linalg.solve(G, np.einsum("krc,kr->kc", WS, V)[..., None])[..., 0]
    beta = np.broadcast_to(a, (k, m)).copy()
    beta[:, S] = -alpha
    nf, nm = n[:, :3], n[:, 3:]
    g = nf[:, None, :] + np.cross(nm[:, None, :], Bv[None])  # (k, m, 3)
    Pg = g - u * np.sum(u * g, axis=2, keepdims=True)
    dA = beta[..., None] * Pg / r[..., None]
    dB = (-dA + beta[..., None] * np.cross(u, nm[:, None, :]) / L) @ R
    grad = -dA[:, :, :2].sum(axis=1)
    return F, grad, dA, dB


def _arc_nodes(plane, arc) -> np.ndarray:
    """The area's Gauss–Legendre nodes on a facet arc (:func:`~cdpr_design.wfw.area.piece_nodes`):
    (n, 6) (x, y, X'(t), Y'(t), weight, on-curve flag)."""
    from .wfw.area import GL10, GL20, piece_nodes
    from .wfw.follow import evaluate
    from .wfw.trace import AREA_TOL

    m = plane.m
    pts = np.ascontiguousarray(arc.points, dtype=float)
    pat = np.array(list(arc.signs) + [arc.side * v for v in arc.vertex], dtype=np.int8)
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    tans = np.empty_like(pts)
    for i, p in enumerate(pts):
        evaluate(plane.P, plane.sc, arc.term, p[0], p[1], pat, True, g, kv, kg)
        tans[i] = np.array([g[1], -g[0]]) / np.hypot(g[0], g[1])
    ref = (0.5 * (plane.bounds[0] + plane.bounds[1]), 0.5 * (plane.bounds[2] + plane.bounds[3]))
    size = 40 * 20 * len(pts)
    while True:
        rec, nrec, out = np.empty((size, 6)), np.zeros(1, dtype=np.int64), np.zeros(6)
        piece_nodes(
            plane.P,
            plane.sc,
            arc.term,
            pat,
            pts,
            tans,
            float(ref[0]),
            float(ref[1]),
            AREA_TOL * plane.size,
            GL10[0],
            GL10[1],
            GL20[0],
            GL20[1],
            out,
            rec,
            nrec,
        )
        if nrec[0] <= size:
            return rec[: nrec[0]]
        size = int(nrec[0])


def wfw_area_gradient(
    robot, z: float, rotations=None, wrench_set=None, *, section=None, **slice_options
) -> AreaGradient:
    """Gradient of the area of the WFW cross-section at height ``z`` [m] w.r.t. every anchor.

    Each facet arc of the exact cross-section (:mod:`~cdpr_design.wfw.trace`) moves along
    its normal with velocity ``-(dF/dtheta) / |grad_xy F|`` (:func:`facet_derivatives`), so
    ``dA/dtheta = - \u222e (dF/dtheta) (grad_xy F . n) / |grad_xy F|^2 ds``, integrated on the
    Gauss–Legendre nodes of the area's own quadrature (:mod:`~cdpr_design.wfw.area`).  The
    sides of the bounds do not move.  ``section``: that cross-section if already traced
    (:func:`~cdpr_design.wfw.trace_wfw_slice` at ``z``, ``rotations``, ``wrench_set`` and
    ``slice_options``, method "arcs").  ``singular`` counts the nodes skipped (a sub-piece
    that fell back to its chord, or ``grad F`` = 0).
    """
    from .wfw import trace_wfw_slice

    Rs = orientation_set(rotations)
    if section is None:
        R = Rs[0] if len(Rs) == 1 else Rs
        section = trace_wfw_slice(robot, z, R, wrench_set, method="arcs", **slice_options)
    m = robot.m
    gA, gB = np.zeros((m, 3)), np.zeros((m, 3))
    if section.method != "arcs":
        raise InputError("wfw_area_gradient: the cross-section must be traced as arcs")
    plane = section.context
    singular = 0
    for arc in section.arcs:
        if arc.kind == "bound":
            continue
        nodes = _arc_nodes(plane, arc)
        if not len(nodes):
            continue
        _, grad, dA, dB = facet_derivatives(plane, arc, nodes[:, :2])
        g2 = np.sum(grad * grad, axis=1)
        ok = (nodes[:, 5] > 0) & (g2 > 0)
        singular += int(np.sum(~ok))
        normal = np.column_stack([nodes[:, 3], -nodes[:, 2]])  # outward n |X'(t)|
        w = np.where(ok, -nodes[:, 4] * np.sum(grad * normal, axis=1) / np.where(ok, g2, 1.0), 0)
        gA += np.einsum("k,kmc->mc", w, dA)
        gB += np.einsum("k,kmc->mc", w, dB)
    return AreaGradient(float(z), float(section.area), gA, gB, singular)


def wfw_volume_gradient(
    robot,
    orientations=None,
    wrench_set=None,
    *,
    z_range=None,
    tol: float = 3e-3,
    max_evaluations: int = 800,
    workspace=None,
    **slice_options,
) -> VolumeGradient:
    """Gradient of the WFW volume (one orientation or an orientation set) w.r.t. every anchor.

    The quadrature of :func:`volume_gradient` (adaptive Simpson in the cos-substituted
    height, flat ends' motion) on :func:`wfw_area_gradient`.  ``z_range`` defaults to the
    one of ``workspace`` (a :func:`~cdpr_design.wfw.wfw_volume` result for the same robot,
    orientations, wrench set and options) or, without one, of a fresh one at tol 1e-4.
    ``slice_options``: ``tension``, ``mass``, ``gravity``, ``moment_scale``, ``bounds``,
    ``cover`` as for :func:`~cdpr_design.wfw.trace_wfw_slice`.
    """
    import time

    from .wfw import trace_wfw_slice, wfw_volume
    from .wfw.trace import CoverMemo

    t0 = time.perf_counter()
    Rs = orientation_set(orientations)
    R = Rs[0] if len(Rs) == 1 else Rs
    m = robot.m
    if z_range is None:
        if workspace is None:
            workspace = wfw_volume(robot, R, wrench_set, tol=1e-4, **slice_options)
        z_range = workspace.z_range
    if z_range is None:
        zero = np.zeros((m, 3))
        return VolumeGradient(0.0, zero, zero, None, 0, (0.0, 0.0), 0, time.perf_counter() - t0)
    z0, z1 = map(float, z_range)
    memo = CoverMemo()

    def trace(z: float):
        return trace_wfw_slice(robot, z, R, wrench_set, method="arcs", memo=memo, **slice_options)

    def section_gradient(z: float) -> AreaGradient:
        return wfw_area_gradient(robot, z, Rs, wrench_set, section=trace(z))

    known = dict(workspace.slices) if workspace is not None and workspace.method == "arcs" else {}
    if len(known) < 2:
        known = {float(z): trace(float(z)) for z in np.linspace(z0, z1, SCAN_LEVELS)}
    breaks = _type_changes(trace, known, z0, z1, BREAK_WIDTH * (z1 - z0))
    total, _, nodes, ends, singular = _z_quadrature(
        section_gradient, z0, z1, m, tol, max_evaluations, breaks
    )
    return _volume_result(robot, Rs, total, (z0, z1), nodes, ends, singular, t0)


def _type_changes(trace, slices: dict, z0: float, z1: float, width: float) -> list:
    """Heights [m] in (z0, z1) where the WFW cross-section's type (its loops' pieces,
    :func:`~cdpr_design.wfw.evaluate.arc_type`) changes between neighbouring heights of
    ``slices`` (z -> traced cross-section), each bisected with ``trace(z)`` to ``width``:
    there ``dA/dtheta`` has kinks."""
    from .wfw.evaluate import arc_type

    zs = sorted(z for z in slices if z0 <= z <= z1)
    kinds = {z: arc_type(slices[z]) for z in zs}
    out = []
    for a, b in zip(zs[:-1], zs[1:]):
        ka = kinds[a]
        if ka == kinds[b]:
            continue
        while b - a > width:  # (the change next to a when the bracket holds several)
            mid = 0.5 * (a + b)
            if arc_type(trace(mid)) == ka:
                a = mid
            else:
                b = mid
        out.append(0.5 * (a + b))
    return out
