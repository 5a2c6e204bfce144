"""Tolerance-robust workspaces: the volume a robot keeps when it is built within tolerances.

Anchors are mounted to millimetres and attachments to a fraction of that. With every base
anchor coordinate within +-DA of its design value and every attachment coordinate within
+-DB, each boundary arc of a cross-section, on ``f_S(x, y; theta) = 0``, moves along its
normal by ``-(sum_k df_S/dtheta_k dtheta_k) / |grad f_S|`` to first order, and at worst
inward by ``sum_k |df_S/dtheta_k| D_k / |grad f_S|`` (the exact shape derivative of
:mod:`cdpr_design.gradient`). Integrated over the boundary and over z, that worst-case
inset is ``loss``; :func:`guaranteed_volume` reports the nominal volume minus it.  The
inset is integrated over z on the nominal volume's own cross-sections, nodes and rules
(:class:`~cdpr_design.gradient.SectionTerms`, which the evaluator integrates beside the
area), so it costs no cross-section of its own and comes with the quadrature's error
estimate.

The guarantee is first order: the neglected term is of second order in the tolerances
(the arcs' curvature and the change of the derivatives). :func:`perturbed_robots` draws
robots built within the tolerances (Latin hypercube samples), :func:`perturbed_volumes`
measures their volumes, and :func:`worst_vertex` builds the one robot that loses most to
first order (``sum_k |dV/dtheta_k| D_k``). The inset takes every coordinate's worst case
at every point of the boundary, which no single robot reaches, so the guaranteed volume
lies below that robot's volume: it is the volume of the positions in the workspace of
every robot built within the tolerances.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .gradient import SectionTerms, workspace_gradient
from .orientations import orientation_set
from .workspace import evaluate_workspace

__all__ = [
    "GuaranteedVolume",
    "guaranteed_volume",
    "perturbed_robots",
    "perturbed_volumes",
    "worst_vertex",
    "tolerances",
    "tolerance_terms",
]


@dataclass(frozen=True)
class GuaranteedVolume:
    """The workspace volume guaranteed under mounting tolerances.

    Attributes
    ----------
    volume, volume_error : float [m³]
        The nominal volume and its estimated error (the evaluator's).
    loss : float [m³]
        First-order worst-case volume lost to the tolerances.
    loss_error : float [m³]
        The estimated error of ``loss``'s quadrature over z (on the volume's nodes).
    guaranteed : float [m³]
        ``max(volume - loss, 0)``; 0 is "empty under tolerance".
    anchors, attachments : float [m]
        The tolerances: +- per base anchor coordinate, +- per attachment coordinate.
    base, platform : ndarray, shape (m, 3) [m³/m]
        dV/dA_i and dV/db_i, the sensitivity of the nominal volume.
    seconds : float
    """

    volume: float
    volume_error: float
    loss: float
    loss_error: float
    guaranteed: float
    anchors: float
    attachments: float
    base: np.ndarray
    platform: np.ndarray
    seconds: float

    @property
    def empty(self) -> bool:
        """True when the tolerances can remove the whole workspace."""
        return self.guaranteed <= 0.0

    def summary(self) -> dict:
        """A JSON-ready dict."""
        return {
            "tolerance_loss": self.loss,
            "tolerance_loss_error": self.loss_error,
            "guaranteed_volume": self.guaranteed,
            "tolerance": [self.anchors, self.attachments],
            "empty_under_tolerance": self.empty,
            "sensitivity_base": self.base.tolist(),
            "sensitivity_platform": self.platform.tolist(),
            "seconds_tolerance": self.seconds,
        }


def tolerances(anchors, attachments, where: str = "tolerance") -> tuple[float, float]:
    """Validate the tolerances (DA, DB) [m]: finite and >= 0."""
    out = []
    for name, value in (("anchors", anchors), ("attachments", attachments)):
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise InputError(
                f"{where}: {name} must be a number of metres >= 0, got {value!r}"
            ) from None
        if not np.isfinite(v) or v < 0:
            raise InputError(
                f"{where}: {name} must be a finite number of metres >= 0, got {value!r}"
            )
        out.append(v)
    return out[0], out[1]


def tolerance_terms(robot, orientations=None, *, anchors: float, attachments: float):
    """What :func:`~cdpr_design.workspace.evaluate_workspace` integrates beside the area
    (``section_terms``) so that :func:`guaranteed_volume` can reuse its workspace: the
    volume gradient's integrand and the worst-case inset's at the tolerances [m]."""
    da, db = tolerances(anchors, attachments)
    return SectionTerms(robot, orientation_set(orientations), (da, db))


def _carries(ws, robot, Rs, da: float, db: float) -> bool:
    """Whether ``ws`` was evaluated with :func:`tolerance_terms` of these arguments."""
    t = ws.section_terms
    return (
        isinstance(t, SectionTerms)
        and ws.section_integrals is not None
        and t.tolerance == (da, db)
        and (
            t.robot is robot
            or (
                np.array_equal(t.robot.base, robot.base)
                and np.array_equal(t.robot.platform, robot.platform)
            )
        )
        and np.array_equal(orientation_set(t.rotations), Rs)
    )


def guaranteed_volume(
    robot,
    orientations=None,
    *,
    anchors: float,
    attachments: float,
    tol: float = 1e-4,
    workspace=None,
) -> GuaranteedVolume:
    """The volume [m³] that every robot built within the tolerances keeps, to first order.

    Parameters
    ----------
    robot : Robot
    orientations : rotation, orientation set or spec, optional
        As for :func:`~cdpr_design.workspace.evaluate_workspace`; identity by default.
    anchors, attachments : float [m]
        +- tolerance of every base anchor and every attachment coordinate.
    tol : float
        The nominal volume's relative tolerance, when it is evaluated here.
    workspace : Workspace, optional
        The nominal workspace, if already evaluated (same robot and orientations).  One
        evaluated with ``section_terms=tolerance_terms(robot, orientations, anchors=...,
        attachments=...)`` costs nothing more; another is evaluated again with them
        (its tolerance, on its z-range) for the loss.

    Returns
    -------
    GuaranteedVolume
    """
    t0 = time.perf_counter()
    da, db = tolerances(anchors, attachments)
    Rs = orientation_set(orientations)
    terms = SectionTerms(robot, Rs, (da, db))
    ws = (
        workspace
        if workspace is not None
        else evaluate_workspace(robot, Rs, tol=tol, margin_samples=0, section_terms=terms)
    )
    m = robot.m
    if ws.z_range is None or ws.volume <= 0:
        zero = np.zeros((m, 3))
        return GuaranteedVolume(
            float(ws.volume),
            float(ws.volume_error),
            0.0,
            0.0,
            0.0,
            da,
            db,
            zero,
            zero,
            time.perf_counter() - t0,
        )
    carrier = (
        ws
        if _carries(ws, robot, Rs, da, db)
        else evaluate_workspace(
            robot, Rs, tol=ws.tol, z_range=ws.z_range, margin_samples=0, section_terms=terms
        )
    )
    grad = workspace_gradient(carrier)
    guaranteed = max(float(ws.volume) - grad.loss, 0.0)
    return GuaranteedVolume(
        float(ws.volume),
        float(ws.volume_error),
        grad.loss,
        grad.loss_error,
        guaranteed,
        da,
        db,
        grad.base,
        grad.platform,
        time.perf_counter() - t0,
    )


def worst_vertex(robot, result: GuaranteedVolume):
    """The robot built at the corner of the tolerance box that loses most volume to first
    order: every coordinate moved by its tolerance against the sign of its dV/dtheta."""
    return robot.replace(
        base=robot.base - result.anchors * np.sign(result.base),
        platform=robot.platform - result.attachments * np.sign(result.platform),
    )


def perturbed_robots(
    robot, *, anchors: float, attachments: float, n: int = 200, seed: int = 0
) -> list:
    """``n`` robots built within the tolerances, drawn by Latin hypercube sampling of the
    6m coordinates' errors (each stratum of each coordinate drawn once)."""
    da, db = tolerances(anchors, attachments)
    rng = np.random.default_rng(seed)
    m = robot.m
    strata = np.stack([rng.permutation(n) for _ in range(6 * m)], axis=1)
    u = (strata + rng.uniform(size=(n, 6 * m))) / n * 2 - 1  # in [-1, 1]
    return [
        robot.replace(
            base=robot.base + da * u[k, : 3 * m].reshape(m, 3),
            platform=robot.platform + db * u[k, 3 * m :].reshape(m, 3),
        )
        for k in range(n)
    ]


def perturbed_volumes(
    robot,
    orientations=None,
    *,
    anchors: float,
    attachments: float,
    n: int = 200,
    tol: float = 1e-4,
    seed: int = 0,
) -> np.ndarray:
    """Volumes [m³] of the ``n`` robots of :func:`perturbed_robots`."""
    Rs = orientation_set(orientations)
    robots = perturbed_robots(robot, anchors=anchors, attachments=attachments, n=n, seed=seed)
    return np.array([evaluate_workspace(r, Rs, tol=tol, margin_samples=0).volume for r in robots])
