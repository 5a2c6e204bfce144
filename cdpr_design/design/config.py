"""Study files: the TOML that defines a design study (design space, objective, optimiser).

Layout (every key is checked; an unknown key or a bad value raises
:class:`~cdpr_design.errors.StudyFileError` naming the file and the key)::

    name = "quickstart"                  # results/NAME is the default output folder
    description = "..."                  # optional

    [design]
    m = 8                                # cable count 7..12, or a list: one branch per m
    frame = [-4, 4, -3, 3, 0, 5]         # frame box [m]: xmin xmax ymin ymax zmin zmax ...
    frame_robot = "IPAnema 2"            # ... or the box of a library robot's anchors
    platform = [-0.5, 0.5, -0.2, 0.2, -0.1, 0.1]   # platform box [m] (default: frame_robot's)
    base = "posts"                       # posts | faces | free
    attach = "free"                      # free | corners
    symmetry = "none"                    # none | x | y | xy
    frame_scale = [0.7, 1.0]             # optional parameter: frame scaled in x and y

    [orientations]                       # as an orientation file: tilt = A | [grid] | rpy = [...]
    tilt = 10                            # ... or design variables (see .orientation_space):
                                         # tilt_range = [0, 30], mount_roll/pitch/yaw = [lo, hi],
                                         # scale = [lo, hi] (with a fixed set) [deg];
                                         # euler = "xyz": the convention of rpy / [grid]
                                         # angles (CASPR xyz, WireX zyx or wirex-py)

    [evaluation]
    tol = 1e-3                           # relative tolerance of the volume
    z_range = [0.5, 4.5]                 # optional [m]
    margin_samples = 32                  # positions for the mean closure margin (0: skip)
    max_seconds = 900                    # a longer evaluation is stopped and scores 0
    orientation_volumes = false          # also each orientation's own volume (traces each one)

    [objective]
    volume = "wcw"                       # the volume maximised: wcw | interference_free |
                                         # collision_free | length_limited | limited (all three)
                                         # | wfw | limited_wfw (the limited part of the WFW);
                                         # all but wcw for one orientation only
    minimise = ["frame_volume"]          # optional second objectives: frame_volume [m³], cables
    maximise = ["tilt"]                  # optional second objectives: tilt [deg] (the set's
                                         # tilt half-range, with orientations.tilt_range) and
                                         # tilt_capability [deg]: the largest tilt for which the
                                         # task box fits (bisection, see workspace.capability)
    robust = {anchors = 0.005, attachments = 0.001}
                                         # optional: maximise the volume guaranteed when every
                                         # base anchor coordinate is within +-anchors [m] and
                                         # every attachment coordinate within +-attachments
                                         # (the WCW only; see cdpr_design.robust)
    capability_max = 30                  # tilt_capability's range [0, capability_max] [deg]
    capability_step = 0.25               # and resolution [deg]

    [constraints]                        # all optional; a violated one scores 0 with its reason
    task_box = [-1, 1, -1, 1, 1, 3]      # must fit in the orientation-set workspace [m]
    min_anchor_distance = 0.05           # between base anchors, and between attachments [m]
    min_mean_margin = 0.05               # mean closure margin over the workspace
    task_box_free = true                 # no cable pair meets, no cable cuts a body, every length
                                         # in range anywhere in the task box ([limits])
    task_box_in_wfw = true               # the task box is proven inside the WFW ([limits]
                                         # wrench_set)

    [limits]                             # what the limited volumes and constraints use
    cable_radius = 0.005                 # [m]: cables touching within 2 r interfere
    lengths = [0.5, 9.0]                 # [m]: every cable's length range
    home = [0.0, 0.0]                    # (x, y) [m] of the region kept in each cross-section
                                         # (default: the cross-section's centroid)
    [limits.wrench_set]                  # the WFW's required wrench set (a wrench-set file's keys)
    force = [[-50, 50], [-50, 50], [-100, 100]]   # [N]
    moment = [[-5, 5], [-5, 5], [-5, 5]]          # [N m]
    mass = 5.0                           # [kg]; tension = [t_min, t_max] [N] per cable:
                                         # every design's, not its frame robot's (default
                                         # [0, 1000])

    [optimiser]
    sampler = "tpe"                      # tpe | cmaes | nsga2 | random
    seed = 0
    trials = 100                         # completed trials in the study (or hours = 10)
    baselines = ["IPAnema 2"]            # library robots fitted to the frame, enqueued first
    baseline_tilts = [0, 10, 20]         # with orientations.tilt_range: each baseline at these
                                         # tilts [deg] (default: 5 across the range)
    polish_every = 40                    # optional: after every 40 sampled trials, the exact
    polish_top = 1                       # volume gradient polishes the best 1 not yet polished
    polish_iterations = 4                # (L-BFGS-B iterations); each polished design is a trial
    pruner = "bound"                     # none | bound | median: each trial first evaluated at
    prune_tol = 1e-2                     # prune_tol (default 10 x tol); "bound" stops it when that
    prune_top = 5                        # volume + 3 x its error estimate + prune_tol x volume is
                                         # below the prune_top-th best score (single objective,
                                         # not a WFW one: the bound is the WCW volume)
    allocation = "halving"               # turns | halving: several cable counts in equal turns
                                         # (default), or by successive halving
                                         # (cdpr_design.design.halving):
    halving_tols = [1e-2, 3e-3]          # the coarse rungs' tolerances, decreasing, > tol
                                         # (default [min(10 x tol, 0.05)]); the last rung is at tol
    halving_trials = 12                  # trials per count in rung 0, doubled in each next rung

    [log]
    slices = "all"                       # boundary slices per trial: "all" traced ones (each
                                         # orientation's with orientation_volumes), "set" (the
                                         # orientation-set workspace only) or "none"

    [cost]                               # optional: the report's cable-count section then adds
    cable = 120.0                        # m x (cable + motor) to each count's m cables and
    motor = 900.0                        # m motors (prices of one of each, default 0)
    unit = "EUR"
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._files import read_toml
from ..errors import CdprError, StudyFileError
from ..io import load_robot
from ..wfw import WrenchSet
from .halving import ALLOCATIONS
from .orientation_space import OrientationSpace
from .parameter import is_numbers
from .space import DesignSpace

__all__ = ["StudyConfig", "SAMPLERS", "PRUNERS", "SECOND_OBJECTIVES", "MAXIMISED_OBJECTIVES"]

SAMPLERS = ("tpe", "cmaes", "nsga2", "random")
PRUNERS = ("none", "bound", "median")
SECOND_OBJECTIVES = ("frame_volume", "cables")
MAXIMISED_OBJECTIVES = ("tilt", "tilt_capability")
LOG_SLICES = ("all", "set", "none")
#: The volumes a study may maximise (``objective.volume``), see the module docstring.
VOLUMES = (
    "wcw",
    "interference_free",
    "collision_free",
    "length_limited",
    "limited",
    "wfw",
    "limited_wfw",
)
_KEYS = {
    "": {
        "name",
        "description",
        "design",
        "orientations",
        "evaluation",
        "objective",
        "constraints",
        "limits",
        "optimiser",
        "log",
        "cost",
    },
    "design": {
        "m",
        "frame",
        "frame_robot",
        "platform",
        "base",
        "attach",
        "symmetry",
        "frame_scale",
    },
    "evaluation": {"tol", "z_range", "margin_samples", "max_seconds", "orientation_volumes"},
    "objective": {"volume", "minimise", "maximise", "capability_max", "capability_step", "robust"},
    "constraints": {
        "task_box",
        "min_anchor_distance",
        "min_mean_margin",
        "task_box_free",
        "task_box_in_wfw",
    },
    "limits": {"cable_radius", "lengths", "home", "wrench_set"},
    "optimiser": {
        "sampler",
        "seed",
        "trials",
        "hours",
        "baselines",
        "baseline_tilts",
        "polish_every",
        "polish_top",
        "polish_iterations",
        "pruner",
        "prune_tol",
        "prune_top",
        "allocation",
        "halving_tols",
        "halving_trials",
    },
    "log": {"slices"},
    "cost": {"cable", "motor", "unit"},
}


@dataclass(frozen=True)
class StudyConfig:
    """A parsed study file (see the module docstring)."""

    name: str
    path: str
    designs: dict  # m -> DesignSpace
    orientations: np.ndarray  # (n, 3, 3): the set, or the nominal one of a variable set
    orientation_space: object = None  # OrientationSpace (the same in every design)
    tol: float = 1e-3
    z_range: tuple | None = None
    margin_samples: int = 32
    max_seconds: float | None = 900.0
    orientation_volumes: bool = False
    minimise: tuple = ()
    maximise: tuple = ()
    capability_max: float = 30.0
    capability_step: float = 0.25
    robust: tuple | None = (
        None  # (DA, DB) [m]: maximise the guaranteed volume under these tolerances
    )
    task_box: np.ndarray | None = None
    min_anchor_distance: float = 0.0
    min_mean_margin: float | None = None
    objective_volume: str = "wcw"
    task_box_free: bool = False
    task_box_in_wfw: bool = False
    cable_radius: float = 0.0
    lengths: tuple | None = None  # (L_min, L_max) [m]
    home: tuple | None = None  # (x, y) [m]
    wrench_set: object = None  # cdpr_design.wfw.WrenchSet
    sampler: str = "tpe"
    seed: int = 0
    trials: int | None = None
    hours: float | None = None
    baselines: tuple = ()
    baseline_tilts: tuple = ()
    polish_every: int | None = None
    polish_top: int = 1
    polish_iterations: int = 4
    pruner: str = "none"
    prune_tol: float = 1e-2
    prune_top: int = 5
    allocation: str = "turns"
    halving_tols: tuple = ()
    halving_trials: int = 12
    log_slices: str = "all"
    cost: dict | None = None  # {"cable", "motor", "unit"}: the price of one cable and one motor
    description: str = ""
    raw: dict = field(default_factory=dict, repr=False)

    @property
    def cable_counts(self) -> tuple[int, ...]:
        return tuple(self.designs)

    @property
    def directions(self) -> list[str]:
        """optuna directions: volume maximised, the second objectives minimised, then maximised."""
        return ["maximize"] + ["minimize"] * len(self.minimise) + ["maximize"] * len(self.maximise)

    @property
    def limited(self) -> bool:
        """Whether trials compute the limited volumes (interference, collisions, lengths)."""
        return self.objective_volume in (
            "interference_free",
            "collision_free",
            "length_limited",
            "limited",
            "limited_wfw",
        )

    @property
    def second_objectives(self) -> tuple[str, ...]:
        """Names of the objectives after the volume, in the order of ``directions``."""
        return self.minimise + self.maximise

    def design_for_trial(self, number: int, m: int | None = None) -> DesignSpace:
        """The branch of trial ``number``: cable counts taken in turn (or ``m`` if given;
        under successive halving the trial's :mod:`.halving` rung gives it)."""
        ms = self.cable_counts
        return self.designs[ms[number % len(ms)] if m is None else m]

    def param_prefix(self, m: int) -> str:
        """Prefix of optuna parameter names of the branch ``m`` ("" for one cable count)."""
        return f"m{m}_" if len(self.designs) > 1 else ""

    @classmethod
    def from_toml(cls, path) -> "StudyConfig":
        return cls.from_dict(read_toml(path, StudyFileError, "study file"), str(Path(path)))

    @classmethod
    def from_dict(cls, data: dict, where: str = "<study>") -> "StudyConfig":
        _check_keys(data, "", where)
        tables = {}
        for t in _KEYS[""] - {"name", "description", "orientations"}:
            value = data.get(t, {})
            if not isinstance(value, dict):
                raise StudyFileError(f"{where}: '{t}' must be a table")
            _check_keys(value, t, where)
            tables[t] = value
        name = data.get("name")
        if not isinstance(name, str) or not name or "/" in name or name.startswith("."):
            raise StudyFileError(
                f"{where}: 'name': expected a non-empty folder name, got {name!r}"
            )
        space = _orientation_space(data.get("orientations"), where)
        designs = _designs(tables["design"], where, space)
        orientations = space.rotations(space.nominal())
        ev, ob, co, op = (
            tables["evaluation"],
            tables["objective"],
            tables["constraints"],
            tables["optimiser"],
        )
        tol = _number(ev, "tol", where, "evaluation", 1e-3, lo=0, hi=1)
        z_range = ev.get("z_range")
        if z_range is not None and (not is_numbers(z_range, 2) or z_range[0] >= z_range[1]):
            raise StudyFileError(
                f"{where}: 'evaluation.z_range': expected [zmin, zmax] with zmin < zmax, "
                f"got {z_range!r}"
            )
        margin_samples = _integer(ev, "margin_samples", where, "evaluation", 32, lo=0)
        orientation_volumes = ev.get("orientation_volumes", False)
        if not isinstance(orientation_volumes, bool):
            raise StudyFileError(
                f"{where}: 'evaluation.orientation_volumes': expected true or false, "
                f"got {orientation_volumes!r}"
            )
        minimise = _names(ob, "minimise", SECOND_OBJECTIVES, where)
        if "cables" in minimise and len(designs) < 2:
            raise StudyFileError(
                f"{where}: 'objective.minimise': 'cables' needs several cable counts in 'design.m'"
            )
        maximise = _names(ob, "maximise", MAXIMISED_OBJECTIVES, where)
        if "tilt" in maximise and space.tilt_range is None:
            raise StudyFileError(
                f"{where}: 'objective.maximise': 'tilt' needs a variable tilt "
                "(orientations.tilt_range = [low, high])"
            )
        task_box = co.get("task_box")
        if task_box is not None:
            task_box = _as_box(task_box, "constraints.task_box", where).T.reshape(-1)
        if "tilt_capability" in maximise and task_box is None:
            raise StudyFileError(
                f"{where}: 'objective.maximise': 'tilt_capability' needs constraints.task_box"
            )
        capability_max = _number(
            ob, "capability_max", where, "objective", 30.0, lo=0, hi=90.000001
        )
        capability_step = _number(ob, "capability_step", where, "objective", 0.25, lo=0)
        if capability_step > capability_max:
            raise StudyFileError(
                f"{where}: 'objective.capability_step': expected at most capability_max = "
                f"{capability_max:g}, got {capability_step:g}"
            )
        robust = _robust(ob.get("robust"), where)
        sampler = op.get("sampler", "tpe")
        if sampler not in SAMPLERS:
            raise StudyFileError(
                f"{where}: 'optimiser.sampler': expected one of {', '.join(SAMPLERS)}, got "
                f"{sampler!r}"
            )
        if sampler == "cmaes" and any(p.choices for d in designs.values() for p in d.parameters):
            raise StudyFileError(
                f"{where}: 'optimiser.sampler': 'cmaes' handles float parameters only "
                "(design.attach = 'corners' makes categorical ones)"
            )
        trials = _integer(op, "trials", where, "optimiser", None, lo=1)
        hours = _number(op, "hours", where, "optimiser", None, lo=0)
        if trials is None and hours is None:
            raise StudyFileError(
                f"{where}: 'optimiser': give 'trials' or 'hours' (or pass --trials / --hours)"
            )
        baselines = op.get("baselines", [])
        if not isinstance(baselines, list) or not all(isinstance(b, str) for b in baselines):
            raise StudyFileError(
                f"{where}: 'optimiser.baselines': expected a list of library robot names or files"
            )
        for b in baselines:
            robot = _library_robot(b, where, "optimiser.baselines")
            if robot.m not in designs:
                raise StudyFileError(
                    f"{where}: 'optimiser.baselines': {b!r} has {robot.m} cables, not one of "
                    f"design.m = {sorted(designs)}"
                )
        limits = _limits(tables["limits"], ob, co, task_box, space, where)
        if robust is not None and limits["objective_volume"] != "wcw":
            raise StudyFileError(
                f"{where}: 'objective.robust': the guaranteed volume is the wrench-closure "
                f"workspace's; objective.volume is {limits['objective_volume']!r}"
            )
        pruner = op.get("pruner", "none")
        if pruner not in PRUNERS:
            raise StudyFileError(
                f"{where}: 'optimiser.pruner': expected one of {', '.join(PRUNERS)}, got "
                f"{pruner!r}"
            )
        if pruner != "none" and (minimise or maximise):
            raise StudyFileError(
                f"{where}: 'optimiser.pruner': pruning needs a single objective "
                f"(objective.{'minimise' if minimise else 'maximise'} is set)"
            )
        if pruner == "bound" and limits["objective_volume"] in ("wfw", "limited_wfw"):
            raise StudyFileError(
                f"{where}: 'optimiser.pruner': \"bound\" bounds a design by its coarse "
                f"wrench-closure volume, which need not hold its wrench-feasible workspace "
                f'(objective.volume = {limits["objective_volume"]!r}); use "median" or "none"'
            )
        if op.get("polish_every") is not None and limits["objective_volume"] == "limited_wfw":
            raise StudyFileError(
                f"{where}: 'optimiser.polish_every': the polish follows the exact volume "
                "gradient, and the limited WFW volume has none (the limits' own motion is not "
                'differentiated); use objective.volume = "wfw" or leave polish_every out'
            )
        baseline_tilts = op.get("baseline_tilts")
        if baseline_tilts is not None:
            lo, hi = space.tilt_range or (None, None)
            if (
                lo is None
                or not isinstance(baseline_tilts, list)
                or not baseline_tilts
                or not all(
                    isinstance(a, (int, float)) and not isinstance(a, bool) and lo <= a <= hi
                    for a in baseline_tilts
                )
            ):
                raise StudyFileError(
                    f"{where}: 'optimiser.baseline_tilts': expected a list of angles within "
                    f"orientations.tilt_range, got {baseline_tilts!r}"
                    + ("" if lo is not None else " (no orientations.tilt_range)")
                )
        elif space.tilt_range is not None:
            baseline_tilts = np.linspace(*space.tilt_range, 5).tolist()
        baseline_tilts = tuple(float(a) for a in baseline_tilts or ())
        prune_tol = _number(op, "prune_tol", where, "optimiser", min(10 * tol, 0.05), lo=0, hi=1)
        allocation, halving_tols = _allocation(op, where, tol)
        slices = tables["log"].get("slices", "all")
        if slices not in LOG_SLICES:
            raise StudyFileError(
                f"{where}: 'log.slices': expected one of {', '.join(LOG_SLICES)}, got {slices!r}"
            )
        cost = _cost(tables["cost"], where)
        description = data.get("description", "")
        if not isinstance(description, str):
            raise StudyFileError(f"{where}: 'description': expected a string")
        return cls(
            name=name,
            path=where,
            designs=designs,
            orientations=orientations,
            orientation_space=space,
            tol=tol,
            z_range=tuple(map(float, z_range)) if z_range else None,
            margin_samples=margin_samples,
            max_seconds=_number(ev, "max_seconds", where, "evaluation", 900.0, lo=0),
            orientation_volumes=orientation_volumes,
            minimise=tuple(minimise),
            maximise=tuple(maximise),
            capability_max=capability_max,
            capability_step=capability_step,
            robust=robust,
            task_box=task_box,
            min_anchor_distance=_number(
                co, "min_anchor_distance", where, "constraints", 0.0, lo=0, closed=True
            ),
            min_mean_margin=_number(co, "min_mean_margin", where, "constraints", None),
            **limits,
            sampler=sampler,
            seed=_integer(op, "seed", where, "optimiser", 0, lo=0),
            trials=trials,
            hours=hours,
            baselines=tuple(baselines),
            baseline_tilts=baseline_tilts,
            polish_every=_integer(op, "polish_every", where, "optimiser", None, lo=1),
            polish_top=_integer(op, "polish_top", where, "optimiser", 1, lo=1),
            polish_iterations=_integer(op, "polish_iterations", where, "optimiser", 4, lo=1),
            pruner=pruner,
            prune_tol=prune_tol,
            prune_top=_integer(op, "prune_top", where, "optimiser", 5, lo=1),
            allocation=allocation,
            halving_tols=halving_tols,
            halving_trials=_integer(op, "halving_trials", where, "optimiser", 12, lo=1),
            log_slices=slices,
            cost=cost,
            description=description,
            raw=data,
        )


def same_study(a: dict, b: dict, free=("seed",)) -> bool:
    """Whether two study files (parsed TOML) are equal
    but for the ``[optimiser]`` keys ``free``."""

    def strip(raw):
        return {
            **raw,
            "optimiser": {k: v for k, v in raw.get("optimiser", {}).items() if k not in free},
        }

    return strip(a) == strip(b)


def with_seed(raw: dict, seed: int) -> dict:
    """A study file (parsed TOML) with its ``[optimiser] seed`` set to ``seed``."""
    return {**raw, "optimiser": {**raw.get("optimiser", {}), "seed": int(seed)}}


def _limits(li: dict, ob: dict, co: dict, task_box, space, where: str) -> dict:
    """The [limits] table, objective.volume and the limits' task-box constraints, checked."""
    volume = ob.get("volume", "wcw")
    if volume not in VOLUMES:
        raise StudyFileError(
            f"{where}: 'objective.volume': expected one of {', '.join(VOLUMES)}, got {volume!r}"
        )
    if volume != "wcw" and (
        space.tilt_range is not None
        or space.scale is not None
        or len(space.rotations(space.nominal())) != 1
    ):
        raise StudyFileError(
            f"{where}: 'objective.volume': {volume!r} is computed for one orientation; the "
            "study's [orientations] give several"
        )
    out = {"objective_volume": volume}
    for key in ("task_box_free", "task_box_in_wfw"):
        value = co.get(key, False)
        if not isinstance(value, bool):
            raise StudyFileError(
                f"{where}: 'constraints.{key}': expected true or false, got {value!r}"
            )
        if value and task_box is None:
            raise StudyFileError(f"{where}: 'constraints.{key}': needs constraints.task_box")
        out[key] = value
    out["cable_radius"] = _number(li, "cable_radius", where, "limits", 0.0, lo=0, closed=True)
    lengths = li.get("lengths")
    if lengths is not None:
        if (
            not is_numbers(lengths, 2)
            or not 0 <= lengths[0] < lengths[1]
            or not all(map(np.isfinite, lengths))
        ):
            raise StudyFileError(
                f"{where}: 'limits.lengths': expected [L_min, L_max] in metres with "
                f"0 <= L_min < L_max, got {lengths!r}"
            )
        out["lengths"] = tuple(map(float, lengths))
    elif volume in ("length_limited",):
        raise StudyFileError(f"{where}: 'objective.volume': 'length_limited' needs limits.lengths")
    home = li.get("home")
    if home is not None:
        if not is_numbers(home, 2) or not all(map(np.isfinite, home)):
            raise StudyFileError(
                f"{where}: 'limits.home': expected [x, y] in metres, got {home!r}"
            )
        out["home"] = tuple(map(float, home))
    spec = li.get("wrench_set")
    if (
        spec is not None
    ):  # inline, so that the study file (copied to its results folder) stays complete
        if not isinstance(spec, dict):
            raise StudyFileError(
                f"{where}: 'limits.wrench_set': expected a table (force, moment, mass, gravity, "
                "tension: the layout of a wrench-set file)"
            )
        try:
            out["wrench_set"] = WrenchSet.from_dict(spec, origin=f"{where}: [limits.wrench_set]")
        except CdprError as exc:
            raise StudyFileError(str(exc)) from None
    elif volume in ("wfw", "limited_wfw") or out["task_box_in_wfw"]:
        wfw_volume = volume in ("wfw", "limited_wfw")
        asked = "objective.volume" if wfw_volume else "constraints.task_box_in_wfw"
        raise StudyFileError(f"{where}: {asked}: needs limits.wrench_set")
    return out


def _robust(table, where: str) -> tuple[float, float] | None:
    """``objective.robust = {anchors = DA, attachments = DB}`` [m], checked."""
    if table is None:
        return None
    if not isinstance(table, dict) or set(table) != {"anchors", "attachments"}:
        raise StudyFileError(
            f"{where}: 'objective.robust': expected {{anchors = DA, attachments = DB}} "
            f"(tolerances in metres), got {table!r}"
        )
    out = []
    for key in ("anchors", "attachments"):
        v = table[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or v < 0:
            raise StudyFileError(
                f"{where}: 'objective.robust.{key}': expected a number of metres >= 0, got {v!r}"
            )
        out.append(float(v))
    return out[0], out[1]


def _names(ob: dict, key: str, allowed: tuple, where: str) -> list:
    """``objective.KEY``: a name or a list of distinct names from ``allowed``."""
    names = ob.get(key, [])
    names = [names] if isinstance(names, str) else names
    if (
        not isinstance(names, list)
        or any(o not in allowed for o in names)
        or len(set(names)) != len(names)
    ):
        raise StudyFileError(
            f"{where}: 'objective.{key}': expected a list of distinct names from "
            f"{', '.join(allowed)}, got {ob.get(key)!r}"
        )
    return names


def _check_keys(table: dict, name: str, where: str) -> None:
    unknown = sorted(set(table) - _KEYS[name])
    if unknown:
        prefix = f"{name}." if name else ""
        raise StudyFileError(
            f"{where}: unknown key {prefix + unknown[0]!r}; expected one of "
            f"{', '.join(sorted(prefix + k for k in _KEYS[name]))}"
        )


def _number(table, key, where, tname, default, lo=None, hi=None, closed=False):
    """A finite number in (lo, hi), or [lo, hi) when ``closed``."""
    value = table.get(key, default)
    if value is None:
        return None
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not np.isfinite(value)
        or (lo is not None and (value < lo if closed else value <= lo))
        or (hi is not None and value >= hi)
    ):
        bounds = (
            f" in ({lo}, {hi})"
            if hi is not None
            else (f" {'>=' if closed else '>'} {lo}" if lo is not None else "")
        )
        raise StudyFileError(f"{where}: '{tname}.{key}': expected a number{bounds}, got {value!r}")
    return float(value)


def _cost(table: dict, where: str) -> dict | None:
    """``[cost]``: the price of one cable and of one motor (default 0) and their unit."""
    if not table:
        return None
    unit = table.get("unit", "")
    if not isinstance(unit, str):
        raise StudyFileError(f"{where}: 'cost.unit': expected a string, got {unit!r}")
    return {
        "cable": _number(table, "cable", where, "cost", 0.0, lo=0, closed=True),
        "motor": _number(table, "motor", where, "cost", 0.0, lo=0, closed=True),
        "unit": unit,
    }


def _allocation(op: dict, where: str, tol: float) -> tuple[str, tuple]:
    """``[optimiser] allocation`` and the halving's coarse tolerances (none for turns)."""
    allocation = op.get("allocation", "turns")
    if allocation not in ALLOCATIONS:
        raise StudyFileError(
            f"{where}: 'optimiser.allocation': expected one of {', '.join(ALLOCATIONS)}, "
            f"got {allocation!r}"
        )
    if allocation != "halving":
        if "halving_tols" in op or "halving_trials" in op:
            raise StudyFileError(
                f"{where}: 'optimiser.halving_tols', 'halving_trials': "
                'need allocation = "halving"'
            )
        return allocation, ()
    tols = op.get("halving_tols", [min(10 * tol, 0.05)])
    if (
        not isinstance(tols, list)
        or not tols
        or not all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in tols)
        or not all(tol < t < 1 for t in tols)
        or any(a <= b for a, b in zip(tols, tols[1:]))
    ):
        raise StudyFileError(
            f"{where}: 'optimiser.halving_tols': expected a non-empty decreasing list of "
            f"tolerances in ({tol:g}, 1) (above evaluation.tol), got {tols!r}"
        )
    return allocation, tuple(float(t) for t in tols)


def _integer(table, key, where, tname, default, lo=None):
    value = table.get(key, default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or (lo is not None and value < lo):
        raise StudyFileError(
            f"{where}: '{tname}.{key}': expected an integer >= {lo}, got {value!r}"
        )
    return value


def _as_box(value, key: str, where: str) -> np.ndarray:
    """A study file's box ``[xmin, xmax, ymin, ymax, zmin, zmax]`` [m] as (2, 3) ``[min, max]``."""
    box = np.asarray(value, dtype=float) if is_numbers(value, 6) else None
    if box is None or not np.all(np.isfinite(box)) or np.any(box[0::2] >= box[1::2]):
        raise StudyFileError(
            f"{where}: '{key}': expected [xmin, xmax, ymin, ymax, zmin, zmax] in metres with min "
            f"< max, got {value!r}"
        )
    return box.reshape(3, 2).T.copy()  # (2, 3): [min, max]


def _library_robot(spec: str, where: str, key: str):
    try:
        return load_robot(spec)
    except CdprError as exc:
        raise StudyFileError(f"{where}: '{key}': {exc}") from None


def _designs(d: dict, where: str, orientations) -> dict:
    tw = f"{where}: [design]"
    ms = d.get("m")
    ms = [ms] if isinstance(ms, int) and not isinstance(ms, bool) else ms
    if not isinstance(ms, list) or not ms or len(set(map(repr, ms))) != len(ms):
        raise StudyFileError(
            f"{where}: 'design.m': expected a cable count 7..12 or a list of distinct ones, "
            f"got {d.get('m')!r}"
        )
    if "frame" in d and "frame_robot" in d:
        raise StudyFileError(f"{where}: 'design': give 'frame' or 'frame_robot', not both")
    if "frame" in d:
        frame = _as_box(d["frame"], "design.frame", where)
        if "platform" not in d:
            raise StudyFileError(f"{where}: 'design.platform': required with 'design.frame'")
    elif "frame_robot" in d:
        if not isinstance(d["frame_robot"], str):
            raise StudyFileError(
                f"{where}: 'design.frame_robot': expected a library robot name or file"
            )
        ref = _library_robot(d["frame_robot"], where, "design.frame_robot")
        frame = np.array([ref.base.min(axis=0), ref.base.max(axis=0)])
        if np.any(frame[1] - frame[0] <= 0):
            raise StudyFileError(
                f"{where}: 'design.frame_robot': the anchors of {ref.name!r} span no box"
            )
    else:
        raise StudyFileError(
            f"{where}: 'design': give 'frame' (a box) or 'frame_robot' (a library robot)"
        )
    if "platform" in d:
        platform = _as_box(d["platform"], "design.platform", where)
    else:
        platform = np.array([ref.platform.min(axis=0), ref.platform.max(axis=0)])
        platform[1] = np.maximum(
            platform[1], platform[0] + 1e-3
        )  # a flat platform keeps a thin box
    opts = {k: d[k] for k in ("base", "attach", "symmetry", "frame_scale") if k in d}
    for k in ("base", "attach", "symmetry"):
        if k in opts and not isinstance(opts[k], str):
            raise StudyFileError(f"{where}: 'design.{k}': expected a string, got {opts[k]!r}")
    return {
        m: DesignSpace(m, frame, platform, orientations=orientations, where=tw, **opts) for m in ms
    }


def _orientation_space(spec, where: str):
    if spec is not None and not isinstance(spec, dict):
        raise StudyFileError(
            f"{where}: 'orientations' must be a table (tilt = A, [grid] or rpy = [...], "
            "or tilt_range / mount_* / scale ranges)"
        )
    return OrientationSpace(spec, where)
