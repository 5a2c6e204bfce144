"""The objective of a design study: one design -> volume, second objectives, a trial row.

A degenerate design (two identical cables), an empty workspace, a violated constraint,
an evaluation that fails or exceeds its time limit scores a volume of 0 with its reason
recorded; it never raises.  Second objectives are still reported for such designs so
that a Pareto front stays well defined.  The workspace is evaluated in a child
process that is killed at the time limit (a C-level call, such as a polygon boolean on a
pathological slice, cannot be interrupted otherwise), whose memory is capped (an
evaluation that needs more fails alone; a child the system kills is replaced) and that
dies with the worker that started it (:func:`.lifetime.die_with_parent`); the
warnings the evaluator logs, and the Python warnings it or a library raises, are kept
in the trial row instead of the terminal.
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing as mp
import os
import time
import warnings
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass

import numpy as np

from .. import library
from ..certify import box_in_workspace
from ..errors import CdprError, InputError
from ..limits.feasible import limited_wfw_volume
from ..limits.taskbox import task_box_limits
from ..limits.volume import limited_volumes
from ..robust import guaranteed_volume, tolerance_terms
from ..section import trace_slice
from ..wfw import box_in_wfw, wfw_volume
from ..workspace import evaluate_workspace
from ..workspace.capability import tilt_capability
from .lifetime import die_with_parent

__all__ = [
    "Outcome",
    "Sandbox",
    "evaluate_design",
    "second_objective",
    "min_distance",
    "distance_violation",
]


@dataclass
class Outcome:
    """What one trial produced: objective values, the trial row and the slices frame."""

    values: list  # optuna's objective values (volume first)
    row: dict  # columns of the trial log (see log.trial_schema)
    slices: object | None  # pandas DataFrame of the boundary slices, or None


def min_distance(points: np.ndarray) -> tuple[float, int, int]:
    """Smallest distance between distinct rows of ``points`` (n, 3) [m] and the pair (1-based)."""
    d = np.linalg.norm(points[:, None] - points[None], axis=-1)
    same = np.all(points[:, None] == points[None], axis=-1)  # shared anchors are allowed
    d[same] = np.inf
    i, j = np.unravel_index(np.argmin(d), d.shape)
    return float(d[i, j]), int(min(i, j)) + 1, int(max(i, j)) + 1


#: The address space an evaluation's child process may use, as a fraction of the machine's
#: memory: two workers' runaway evaluations fail on their own instead of drawing the
#: kernel's out-of-memory killer onto the machine's processes.
MEMORY_FRACTION = 0.4


def _machine_memory() -> int:
    """Physical memory of this machine [bytes] (0 when the system does not say)."""
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (AttributeError, ValueError, OSError):
        return 0


def _init_child(limit: int, parent_pid: int) -> None:
    """Child initialiser: die with the worker ``parent_pid``; cap the address space at
    ``limit`` bytes (0: no cap)."""
    die_with_parent(parent_pid)
    if limit > 0:
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def warm_up() -> None:
    """Compile the tracer's kernels, or load them from numba's cache: two cross-sections,
    one of every curve and one from candidate curves.  Without a cache the first
    compilation takes longer than a study's time limit on one evaluation may allow, so
    the sandbox's child runs this before its first evaluation."""
    trace_slice(library.load("IPAnema 2"), 3.0, exhaustive=True)
    trace_slice(library.load("EndlessZ-PaperIAK2013"), 1.8462, prune=True)


class Sandbox:
    """Runs evaluations in one child process (spawned: its parent is this process, which it
    dies with), killed and replaced at a time limit, with its memory capped at ``memory_bytes``
    (default MEMORY_FRACTION of the machine's); a child that dies (the system's out-of-memory
    killer, a crash in C) is replaced for the next evaluation.  A new child runs :func:`warm_up`
    first, outside the time limit.  Without a time limit the evaluation runs in this process,
    uncapped."""

    def __init__(self, memory_bytes: int | None = None):
        self._pool = None
        self.memory_bytes = (
            int(MEMORY_FRACTION * _machine_memory()) if memory_bytes is None else int(memory_bytes)
        )

    def run(self, fn, args: tuple, seconds: float | None):
        if seconds is None:
            return fn(*args)
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                max_workers=1,
                mp_context=mp.get_context("spawn"),
                initializer=_init_child,
                initargs=(self.memory_bytes, os.getpid()),
            )
            self._pool.submit(
                warm_up
            ).result()  # the kernels' compilation is not the evaluation's time
        future = self._pool.submit(fn, *args)
        try:
            return future.result(timeout=seconds)
        except FutureTimeout:
            self.close(kill=True)
            raise TimeoutError(f"evaluation exceeded max_seconds = {seconds:g} s") from None
        except MemoryError:
            self.close(kill=True)  # what it had allocated goes with it
            raise MemoryError(
                f"evaluation exceeded its memory limit of {self.memory_bytes / 2**30:.1f} GiB"
            ) from None
        except BrokenProcessPool:
            self.close(kill=True)
            raise RuntimeError(
                "the evaluation's process died (killed by the system: out of memory?)"
            ) from None

    def close(self, kill: bool = False) -> None:
        if self._pool is not None:
            if kill:
                for proc in list(getattr(self._pool, "_processes", {}).values()):
                    proc.kill()
            self._pool.shutdown(wait=not kill, cancel_futures=True)
            self._pool = None


def evaluate_design(
    config, design, params: dict, *, name: str = "design", sandbox: Sandbox | None = None
) -> Outcome:
    """Evaluate ``params`` of ``design`` (a DesignSpace of ``config``); never raises.

    With a ``sandbox``, the workspace is evaluated in its child process under
    ``config.max_seconds``.  An unexpected error inside the evaluation (a bug) is
    recorded as the reason "evaluation failed: ..." with a score of 0.
    """
    t0 = time.perf_counter()
    rotations = design.rotations(params)
    row = {
        "m": design.m,
        "frame_volume": design.frame_volume(params),
        "reason": "",
        "feasible": False,
        "volume": 0.0,
        "volume_error": 0.0,
        "z_min": None,
        "z_max": None,
        "components": 0,
        "holes": 0,
        "mean_margin": None,
        "task_box_fits": None,
        "task_box_scale": None,
        "orientation_volumes": [0.0] * len(rotations),
        "robot_toml": "",
        "seconds_evaluation": 0.0,
        "warnings": "",
        "tilt_capability": 0.0,
        **{f"{v}_volume": None for v in LIMITED_VOLUMES},
        "task_box_free": None,
        "task_box_in_wfw": None,
        "task_box_certificate": None,
        "task_box_wfw_certificate": None,
        "guaranteed_volume": None,
        "tolerance_loss": None,
    }
    slices = None
    try:
        robot = design.robot(params, name=name)
        row["robot_toml"] = robot.to_toml()
        row["reason"] = distance_violation(robot, config.min_anchor_distance)
        if not row["reason"]:
            mount = design.orientations.mount(params)
            if sandbox is None:
                found, slices = _evaluate(config, robot, rotations, mount)
            else:
                found, slices = sandbox.run(
                    _evaluate, (config, robot, rotations, mount), config.max_seconds
                )
            row.update(found)
    except CdprError as exc:
        row["reason"] = f"degenerate design: {exc}"
    except Exception as exc:  # noqa: BLE001 - recorded, see the docstring
        row["reason"] = f"evaluation failed: {type(exc).__name__}: {exc}"
    row["feasible"] = not row["reason"]
    row["seconds_evaluation"] = time.perf_counter() - t0
    score = objective_volume(config, row) if row["feasible"] else 0.0
    values = [score] + [second_objective(o, design, params, row) for o in config.second_objectives]
    row["objective"] = score
    return Outcome(values=values, row=row, slices=slices)


#: The volumes besides the WCW's a trial may compute (``objective.volume``), row keys NAME_volume.
LIMITED_VOLUMES = (
    "interference_free",
    "collision_free",
    "length_limited",
    "limited",
    "wfw",
    "limited_wfw",
)


def objective_volume(config, row: dict) -> float:
    """The volume the study maximises (``objective.volume``; with ``objective.robust`` the
    guaranteed one) of a trial row [m³]."""
    if config.robust is not None:
        return float(row["guaranteed_volume"] or 0.0)
    if config.objective_volume == "wcw":
        return float(row["volume"])
    value = row[f"{config.objective_volume}_volume"]
    return 0.0 if value is None else float(value)


def second_objective(name: str, design, params: dict, row: dict) -> float:
    """The value of the second objective ``name`` (see ``StudyConfig``) of a trial."""
    if name == "frame_volume":
        return float(row["frame_volume"])
    if name == "cables":
        return float(design.m)
    if name == "tilt":
        return float(params["tilt"])
    if name == "tilt_capability":
        return float(row["tilt_capability"])
    raise ValueError(f"unknown objective {name!r}")


class _Collect(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages = []

    def emit(self, record):
        self.messages.append(record.getMessage())


@contextlib.contextmanager
def _collected_warnings():
    """The messages of the warnings logged under ``cdpr_design``, then of the Python
    warnings raised (by the project or a library it calls), inside the block; none of
    them reaches the terminal."""
    logger = logging.getLogger("cdpr_design")
    collect, propagate = _Collect(), logger.propagate
    logger.addHandler(collect)
    logger.propagate = False
    try:
        with warnings.catch_warnings(record=True) as raised:
            warnings.simplefilter("always")
            yield collect.messages
    finally:
        logger.removeHandler(collect)
        logger.propagate = propagate
        collect.messages.extend(
            f"{w.category.__name__}: {w.message} ({os.path.basename(w.filename)}:{w.lineno})"
            for w in raised
        )


def _evaluate(config, robot, rotations, mount) -> tuple[dict, object]:
    """Row fields from the workspace of ``robot`` at the orientation set ``rotations`` (n, 3, 3)
    and its slices frame (or None); the tilt capability about the mounting rotation
    ``mount`` (3, 3) when it is an objective.  Warnings go to the row's ``warnings``."""
    with _collected_warnings() as messages:
        row, frame = _evaluate_quietly(config, robot, rotations, mount)
    row["warnings"] = "; ".join(messages)[:2000]
    return row, frame


def _evaluate_quietly(config, robot, rotations, mount) -> tuple[dict, object]:
    ws = evaluate_workspace(
        robot,
        rotations,
        tol=config.tol,
        z_range=config.z_range,
        task_box=config.task_box,
        margin_samples=config.margin_samples,
        orientation_volumes=config.orientation_volumes,
        section_terms=None
        if config.robust is None
        else tolerance_terms(
            robot, rotations, anchors=config.robust[0], attachments=config.robust[1]
        ),  # the guaranteed volume's inset, on the volume's own nodes
    )
    row = dict(
        volume=float(ws.volume),
        volume_error=float(ws.volume_error),
        components=int(ws.components),
        holes=int(ws.holes),
        mean_margin=ws.mean_margin,
        task_box_fits=ws.task_box_fits,
        task_box_scale=ws.task_box_scale,
        orientation_volumes=[float(v) for v in ws.orientation_volumes],
    )
    if ws.z_range is not None:
        row["z_min"], row["z_max"] = map(float, ws.z_range)
    row["reason"] = beyond_the_anchors_box(
        ws.volume, ws.volume_error, _hull_bound(robot, rotations)
    ) or _constraint_violation(config, ws)
    if config.task_box is not None and not ws.empty:
        row["task_box_fits"], row["task_box_certificate"], why = task_box_certificate(
            robot, config.task_box, rotations
        )
        row["reason"] = row["reason"] or why
    if config.robust is not None and not row["reason"]:
        g = guaranteed_volume(
            robot,
            rotations,
            anchors=config.robust[0],
            attachments=config.robust[1],
            tol=config.tol,
            workspace=ws,
        )
        row["guaranteed_volume"], row["tolerance_loss"] = g.guaranteed, g.loss
    if not row["reason"]:
        fields, row["reason"] = _limits(config, robot, rotations, ws)
        row.update(fields)
    if "tilt_capability" in config.maximise and not row["reason"]:
        row["tilt_capability"], _ = tilt_capability(
            robot,
            config.task_box,
            mount=mount,
            max_angle=config.capability_max,
            step=config.capability_step,
        )
    if config.log_slices == "none":
        return row, None
    frame = ws.slices_frame()
    if config.log_slices == "set" and len(ws.orientations) > 1:
        frame = frame[frame["orientation_id"] == -1].reset_index(drop=True)
    return row, frame


def _limits(config, robot, rotations, ws) -> tuple[dict, str]:
    """Row fields of the limits the study asks for (limited volumes, WFW, task box) and the
    constraint they violate ("" if none)."""
    out, reason = {}, ""
    R = rotations[0]
    lim = dict(radius=config.cable_radius, lengths=config.lengths, home=config.home)
    if config.objective_volume in (
        "interference_free",
        "collision_free",
        "length_limited",
        "limited",
    ):
        lv = limited_volumes(robot, R, tol=config.tol, workspace=ws, **lim)
        for key in ("interference_free", "collision_free", "length_limited", "limited"):
            value = lv.volumes[key]
            # no body a cable can cut: nothing is lost to collisions
            out[f"{key}_volume"] = (
                float(ws.volume) if value is None and key == "collision_free" else value
            )
    if config.objective_volume == "wfw":
        out["wfw_volume"] = float(
            wfw_volume(
                robot,
                rotations if len(rotations) > 1 else R,
                config.wrench_set,
                tol=config.tol,
                z_range=config.z_range,
            ).volume
        )
    if config.objective_volume == "limited_wfw":
        lw = limited_wfw_volume(
            robot, R, config.wrench_set, tol=config.tol, z_range=config.z_range, **lim
        )
        out["wfw_volume"], out["limited_wfw_volume"] = lw.wfw, lw.limited
    if config.task_box_free:
        tb = [
            task_box_limits(robot, config.task_box, Rk, lengths=config.lengths) for Rk in rotations
        ]
        bad = next((t for t in tb if not t.free), None)
        out["task_box_free"] = bad is None
        if bad is not None:
            what = (
                [f"cables {i} and {j} can meet" for i, j in bad.interference]
                + [f"cable {c} cuts the {body}" for c, body in bad.collisions]
                + [f"cable {c} leaves its length range" for c in bad.lengths]
            )
            reason = (
                "task box not free of the limits: "
                + "; ".join(what[:4])
                + ("; ..." if len(what) > 4 else "")
            )
    if config.task_box_in_wfw:
        ok, out["task_box_wfw_certificate"], why = task_box_certificate(
            robot, config.task_box, rotations, config.wrench_set
        )
        out["task_box_in_wfw"] = ok
        reason = reason or why
    return out, reason


def task_box_certificate(robot, box, rotations, wrench_set=None) -> tuple[bool, str, str]:
    """Whether the task box is proven inside the WCW (with ``wrench_set``: the WFW) at every
    orientation of ``rotations``, the certificate's status and, unless proven, why
    (:func:`cdpr_design.certify.box_in_workspace`, :func:`cdpr_design.wfw.box_in_wfw`)."""
    space = "workspace" if wrench_set is None else "wrench-feasible workspace"
    try:
        if wrench_set is None:
            cert = box_in_workspace(robot, box, rotations)
        else:
            cert = box_in_wfw(robot, box, rotations, wrench_set)
    except InputError as exc:  # a design whose frame does not hold the task box
        return False, "outside", f"task box: {exc}"
    if cert.inside:
        return True, cert.status, ""
    if cert.status == "outside":
        where = ", ".join(f"{v:.4g}" for v in cert.witness)
        return (
            False,
            cert.status,
            f"task box not inside: the pose ({where}) m is outside the {space}",
        )
    return (
        False,
        cert.status,
        f"task box not proven inside the {space} ({len(cert.undecided)} sub-boxes undecided)",
    )


def beyond_the_anchors_box(volume: float, error: float, bound: float) -> str:
    """Why a volume [m³] cannot be (more than its estimated error above the volume of the
    anchors' box, which holds the WCW: a tracer defect), or "".  A WCW that fills the box
    reads up to its quadrature error above it."""
    if volume - error > bound:
        return (
            f"evaluation failed: volume {volume:.6g} m³ (estimated error {error:.2g}) exceeds "
            f"the bound {bound:.6g} m³ of the anchors' box (a tracer defect)"
        )
    return ""


def _hull_bound(robot, rotations) -> float:
    """Volume of the box of the points A_i - R b_i, which holds the WCW of every R [m³]."""
    pts = robot.base[None] - np.einsum("nij,mj->nmi", np.asarray(rotations), robot.platform)
    return float(np.min(np.prod(pts.max(axis=1) - pts.min(axis=1), axis=1)))


def distance_violation(robot, limit: float) -> str:
    """Why ``robot`` breaks ``min_anchor_distance = limit`` [m] (its closest pair), or ""."""
    if limit <= 0:
        return ""
    for what, pts in (("base anchors", robot.base), ("platform attachments", robot.platform)):
        d, i, j = min_distance(pts)
        if d < limit:
            return f"{what} {i} and {j} are {d:.4g} m apart (min_anchor_distance = {limit:g} m)"
    return ""


def _constraint_violation(config, ws) -> str:
    if ws.empty:
        return "empty workspace"
    if config.task_box is not None and not ws.task_box_fits:
        return f"task box does not fit (largest scale {ws.task_box_scale:.4g})"
    if config.min_mean_margin is not None and (
        ws.mean_margin is None or ws.mean_margin < config.min_mean_margin
    ):
        return (
            f"mean closure margin {ws.mean_margin} < min_mean_margin = {config.min_mean_margin:g}"
        )
    return ""
