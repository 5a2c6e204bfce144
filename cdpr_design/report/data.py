"""The data of a study report, read from a results folder only (no workspace is re-evaluated).

Sources: ``study.toml``, the parquet trial log (``trials/``, ``slices/``) and the study's
optuna storage, read only (trial states and parameter importances): the journal
``study.journal`` of the embedded storage, or the RDB URL (PostgreSQL) the study ran on
(``load_report(folder, storage=URL)``, ``cdpr-design report DIR --storage URL``).  Every
function here is pure apart from reading those sources; the figures and the HTML are
rendered from what they return (:mod:`.figures`, :mod:`.html`).
"""

from __future__ import annotations

import re
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..design import log
from ..design.best import best_design, pareto_mask
from ..design.config import StudyConfig, same_study
from ..errors import CdprError, InputError
from ..orientations import describe
from ..robot import Robot

__all__ = [
    "ReportData",
    "DesignData",
    "load_report",
    "slice_areas",
    "slice_outlines",
    "best_so_far",
    "best_per_m",
    "spread_per_m",
    "reason_summary",
    "trial_health",
    "study_progress",
    "journal_states",
    "param_importances",
    "pareto_front",
    "trial_rotations",
    "Importances",
    "importances",
    "open_storage_study",
]

#: Fewer complete trials (of one cable count) than this give no parameter importances.
MIN_IMPORTANCE_TRIALS = 10
#: Parameter importances explain reaching this top fraction of the volumes.
IMPORTANCE_QUANTILE = 0.25


@dataclass
class DesignData:
    """One design of the report (a baseline or the best): its trial row, robot and logged
    workspace.

    Attributes
    ----------
    label : str
        "baseline IPAnema 2", "best"
    trial_id : int
    row : dict
        The trial log's row
    robot : object | None
        Robot, or None when the trial has no robot (degenerate)
    areas : object
        DataFrame orientation_id, z [m], area [m²] of the logged slices
    outlines : list
        (z [m], points (k, 2) [m], hole) of the displayed workspace, sorted by z
    shown_orientation : int
        Orientation_id of ``outlines``: -1 the orientation set, else one orientation
    centre : np.ndarray
        (3,) [m]: a point of the workspace at mid-height (the frame centre if empty)
    rotations : np.ndarray | None
        (n, 3, 3): the design's orientation set
    """

    label: str  # "baseline IPAnema 2", "best"
    trial_id: int
    row: dict  # the trial log's row
    robot: object | None  # Robot, or None when the trial has no robot (degenerate)
    areas: object  # DataFrame orientation_id, z [m], area [m²] of the logged slices
    outlines: list  # (z [m], points (k, 2) [m], hole) of the displayed workspace, sorted by z
    shown_orientation: (
        int  # orientation_id of ``outlines``: -1 the orientation set, else one orientation
    )
    centre: (
        np.ndarray
    )  # (3,) [m]: a point of the workspace at mid-height (the frame centre if empty)
    rotations: np.ndarray | None = None  # (n, 3, 3): the design's orientation set


@dataclass
class ReportData:
    """Everything the report shows (see :func:`load_report`).

    Attributes
    ----------
    folder : Path
    config : object
        StudyConfig
    study_text : str
        Study.toml as stored
    trials : object
        DataFrame, the trial log
    progress : dict
        See study_progress
    orientations_rpy : list
        [[roll, pitch, yaw] deg]: the study's set (a varied set: the best design's)
    baselines : list
        DesignData
    best : DesignData | None
    best_info : dict | None
        Cdpr_design.design.best.best_design, or None
    best_note : str
        Why there is no best design
    history : object
        DataFrame (best_so_far)
    importances : dict
        m -> {param: importance}
    importance_note : str
    importance_method : str
        "fANOVA" or "PED-ANOVA" (the fallback without scikit-learn), "" if none
    storage : str
        Where the trial states come from: the journal file or the RDB URL (password hidden)
    per_m : object
        DataFrame (best_per_m) when the study has several cable counts
    per_m_designs : list
        DesignData of each cable count's best feasible trial, in increasing m
    runs : list
        "folder (seed n)" of this run and the other seeds' runs
    spread : object
        DataFrame (spread_per_m) over ``runs``, when other seeds' runs are given
    reasons : object
        DataFrame (reason_summary)
    health : dict
        Trial_health
    front : object
        DataFrame (pareto_front) of a multi-objective study
    """

    folder: Path
    config: object  # StudyConfig
    study_text: str  # study.toml as stored
    trials: object  # DataFrame, the trial log
    progress: dict  # see study_progress
    orientations_rpy: (
        list  # [[roll, pitch, yaw] deg]: the study's set (a varied set: the best design's)
    )
    baselines: list = field(default_factory=list)  # DesignData
    best: DesignData | None = None
    best_info: dict | None = None  # cdpr_design.design.best.best_design, or None
    best_note: str = ""  # why there is no best design
    history: object = None  # DataFrame (best_so_far)
    importances: dict = field(default_factory=dict)  # m -> {param: importance}
    importance_note: str = ""
    importance_method: str = (
        ""  # "fANOVA" or "PED-ANOVA" (the fallback without scikit-learn), "" if none
    )
    storage: str = (
        ""  # where the trial states come from: the journal file or the RDB URL (password hidden)
    )
    per_m: object = None  # DataFrame (best_per_m) when the study has several cable counts
    per_m_designs: list = field(default_factory=list)  # DesignData of each m's best
    runs: list = field(
        default_factory=list
    )  # "folder (seed n)" of this run and the other seeds' runs
    spread: object = (
        None  # DataFrame (spread_per_m) over ``runs``, when other seeds' runs are given
    )
    reasons: object = None  # DataFrame (reason_summary)
    health: dict = field(default_factory=dict)  # trial_health
    front: object = None  # DataFrame (pareto_front) of a multi-objective study

    @property
    def designs(self) -> list:
        """The baselines, then the best design (once, when it is a baseline)."""
        if self.best is None:
            return list(self.baselines)
        return [b for b in self.baselines if b.trial_id != self.best.trial_id] + [self.best]

    @property
    def baseline_volume(self) -> float | None:
        """The largest feasible baseline volume [m³], or None."""
        vols = [d.row["volume"] for d in self.baselines if d.row["feasible"]]
        return max(vols) if vols else None


# -- the logged slices ----------------------------------------------------------------
def slice_areas(frame):
    """Area of every logged cross-section: DataFrame orientation_id, z [m], area [m²].

    Outer loops are united and holes subtracted with shapely (the logged loops are the
    densified exact arcs, so this is the traced area up to the densification).
    """
    import pandas as pd
    import shapely

    rows = []
    for (j, z), group in frame.groupby(["orientation_id", "z"], sort=True):
        outer, holes = [], []
        for _, lp in group.sort_values(["loop_id", "point_index"]).groupby("loop_id", sort=True):
            if len(lp) < 3:
                continue
            poly = shapely.make_valid(shapely.Polygon(lp[["x", "y"]].to_numpy()))
            (holes if bool(lp["hole"].iloc[0]) else outer).append(poly)
        geom = shapely.union_all(outer) if outer else shapely.Polygon()
        if holes:
            geom = geom.difference(shapely.union_all(holes))
        rows.append((int(j), float(z), float(geom.area)))
    return pd.DataFrame(rows, columns=["orientation_id", "z", "area"])


def slice_outlines(frame, orientation_id: int) -> list:
    """Loops of one orientation (or -1: the set) as
    (z [m], points (k, 2) [m], hole), sorted by z."""
    sel = frame[frame["orientation_id"] == orientation_id]
    out = []
    for (z, _), lp in sel.sort_values(["z", "loop_id", "point_index"]).groupby(
        ["z", "loop_id"], sort=True
    ):
        out.append((float(z), lp[["x", "y"]].to_numpy(), bool(lp["hole"].iloc[0])))
    return out


def trial_rotations(config, row) -> np.ndarray:
    """The orientation set (n, 3, 3) a trial row was evaluated with."""
    if not config.orientation_space.variable:
        return config.orientations
    prefix = config.param_prefix(int(row["m"]))
    params = {k[len(prefix) :]: v for k, v in log.trial_params(row).items()}
    return config.orientation_space.rotations(params)


def pareto_front(config, trials):
    """Feasible complete trials of a multi-objective study with their objective values and
    ``on_front`` (non-dominated among them); None for a single objective."""
    import pandas as pd

    if len(config.directions) == 1:
        return None
    ok = trials[trials["feasible"]]
    values = np.array(ok["values"].tolist(), dtype=float).reshape(len(ok), len(config.directions))
    front = pd.DataFrame(values, columns=["volume", *config.second_objectives])
    front.insert(0, "trial_id", ok["trial_id"].to_numpy())
    front["baseline"] = ok["baseline"].to_numpy()
    front["on_front"] = (
        pareto_mask(values, config.directions) if len(ok) else np.zeros(0, dtype=bool)
    )
    return front


def _design(folder: Path, row, label: str, rotations=None) -> DesignData:
    import pandas as pd

    row = row.to_dict()
    robot = Robot.from_dict(tomllib.loads(row["robot_toml"]), label) if row["robot_toml"] else None
    slices_dir = folder / "slices" / f"trial_id={int(row['trial_id'])}"
    if (slices_dir / "part.parquet").is_file():
        frame = log.read_slices(folder, int(row["trial_id"]))
    else:
        frame = pd.DataFrame(
            columns=["orientation_id", "z", "loop_id", "hole", "point_index", "x", "y"]
        )
    ids = set(frame["orientation_id"].astype(int))
    shown = -1 if -1 in ids else 0
    outlines = slice_outlines(frame, shown)
    return DesignData(
        label=label,
        trial_id=int(row["trial_id"]),
        row=row,
        robot=robot,
        areas=slice_areas(frame),
        outlines=outlines,
        shown_orientation=shown,
        centre=_centre(outlines, robot),
        rotations=rotations,
    )


def _centre(outlines: list, robot) -> np.ndarray:
    """Centroid of the outer loops at the logged height nearest mid-height [m]."""
    import shapely

    outer = [(z, pts) for z, pts, hole in outlines if not hole and len(pts) >= 3]
    if not outer:
        return robot.frame_box.mean(axis=0) if robot is not None else np.zeros(3)
    zs = np.array([z for z, _ in outer])
    z = zs[np.argmin(abs(zs - (zs.min() + zs.max()) / 2))]
    c = shapely.union_all(
        [shapely.make_valid(shapely.Polygon(p)) for zz, p in outer if zz == z]
    ).centroid
    return np.array([c.x, c.y, z])


# -- the trial log --------------------------------------------------------------------
def best_so_far(trials):
    """Per complete trial, in trial order: trial_id, score [m³], best score so far [m³], minutes
    from the study's first start to the trial's end."""
    import pandas as pd

    t = trials[trials["state"] == "COMPLETE"].sort_values("trial_id")
    if t.empty:
        return pd.DataFrame(columns=["trial_id", "score", "best", "minutes", "feasible"])
    start = trials["started"].min()
    return pd.DataFrame(
        {
            "trial_id": t["trial_id"].to_numpy(),
            "score": t["objective"].to_numpy(),
            "best": np.maximum.accumulate(t["objective"].to_numpy()),
            "minutes": ((t["finished"] - start).dt.total_seconds() / 60).to_numpy(),
            "feasible": t["feasible"].to_numpy(),
        }
    )


def best_per_m(trials):
    """Per cable count: trials, feasible trials, best volume [m³] and its trial, the
    tolerance the best trial ran at (None in logs without one), and the trials per
    tolerance (``{tol: n}``, decreasing tol: the rungs of successive halving)."""
    import pandas as pd

    rows = []
    for m, g in trials.groupby("m", sort=True):
        ok = g[g["feasible"]]
        best = ok.loc[ok["volume"].idxmax()] if len(ok) else None
        tols = g["tol"].dropna() if "tol" in g else g["m"].iloc[:0]
        rows.append(
            {
                "m": int(m),
                "trials": len(g),
                "feasible": len(ok),
                "best_volume": float(best["volume"]) if best is not None else 0.0,
                "best_trial": int(best["trial_id"]) if best is not None else None,
                "best_tol": (
                    float(best["tol"])
                    if best is not None and "tol" in best and best["tol"] == best["tol"]
                    else None
                ),
                "per_tol": {
                    float(t): int(n)
                    for t, n in tols.value_counts().sort_index(ascending=False).items()
                },
            }
        )
    return pd.DataFrame(rows)


def held_equal(config) -> dict:
    """Whether every cable count of ``config`` has the same frame and platform boxes:
    ``{"frame": bool, "platform": bool}``."""
    spaces = list(config.designs.values())
    return {
        key: all(np.array_equal(getattr(s, key), getattr(spaces[0], key)) for s in spaces)
        for key in ("frame", "platform")
    }


def spread_per_m(runs):
    """Per cable count, the best volume [m³] of each run (``runs``: trial logs of one study
    under different sampler seeds) and the median, least and largest of them: m, runs
    (those with a feasible trial of m), best (tuple in the runs' order, 0 without one),
    median, low, high."""
    import pandas as pd

    best = [best_per_m(t).set_index("m")["best_volume"] for t in runs]
    rows = []
    for m in sorted(set().union(*(b.index for b in best))):
        v = np.array([float(b.get(m, 0.0)) for b in best])
        rows.append(
            {
                "m": int(m),
                "runs": int(np.count_nonzero(v > 0)),
                "best": tuple(v.tolist()),
                "median": float(np.median(v)),
                "low": float(v.min()),
                "high": float(v.max()),
            }
        )
    return pd.DataFrame(rows)


def _complete_trials(folder: Path):
    """A results folder's trial log and its complete trials (InputError when it has none)."""
    logged = log.read_trials(folder)
    trials = logged[logged["state"] == "COMPLETE"].reset_index(drop=True)
    if trials.empty:
        raise InputError(
            f"{folder}: no complete trial yet; run the study first (cdpr-design optimise)"
        )
    return logged, trials


_NUMBER = re.compile(r"[-+]?\d+(\.\d+)?([eE][-+]?\d+)?")


def reason_summary(trials):
    """Infeasible trials grouped by their reason with
    the numbers blanked: reason, trials, example."""
    import pandas as pd

    bad = trials[~trials["feasible"]]
    if bad.empty:
        return pd.DataFrame(columns=["reason", "trials", "example"])
    kinds = bad["reason"].fillna("").map(lambda r: _NUMBER.sub("#", r) or "(no reason recorded)")
    rows = [
        {"reason": k, "trials": len(g), "example": g["reason"].iloc[0]}
        for k, g in bad.groupby(kinds, sort=False)
    ]
    return pd.DataFrame(rows).sort_values("trials", ascending=False, ignore_index=True)


def trial_health(trials) -> dict:
    """Counts of complete trials whose evaluation logged warnings, failed (the reason
    "evaluation failed: ..."), or ran out of time: all 0 on a clean run."""
    reason = trials["reason"].fillna("")
    return {
        "trials": len(trials),
        "warnings": int((trials["warnings"].fillna("") != "").sum()),
        "failed": int(reason.str.startswith("evaluation failed").sum()),
        "timed_out": int(reason.str.contains("exceeded max_seconds").sum()),
    }


# -- the optuna storage ---------------------------------------------------------------
def _journal_study(folder: Path, name: str):
    """The study in ``study.journal`` (read only), or None without a journal."""
    path = folder / "study.journal"
    if not path.is_file() or path.stat().st_size == 0:
        return None
    import optuna
    from optuna.storages.journal import JournalFileBackend, JournalFileOpenLock

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = optuna.storages.JournalStorage(
        JournalFileBackend(str(path), lock_obj=JournalFileOpenLock(str(path)))
    )
    try:
        return optuna.load_study(study_name=name, storage=storage)
    except KeyError:
        return None


def _safe_url(url: str) -> str:
    """The URL with its password replaced by ``***`` (for messages and the report)."""
    try:
        from sqlalchemy.engine import make_url

        return make_url(url).render_as_string(hide_password=True)
    except Exception:  # noqa: BLE001 - not a URL sqlalchemy parses: show it as given
        return url


def open_storage_study(url: str, name: str):
    """The study ``name`` in the optuna RDB storage at ``url`` (e.g. PostgreSQL), read only.

    Raises :class:`~cdpr_design.errors.InputError` naming ``--storage`` when the URL is not
    an RDB URL, the database cannot be opened, or it holds no study of that name.
    """
    if not isinstance(url, str) or not url.startswith(("postgresql", "mysql", "sqlite")):
        raise InputError(
            "--storage: expected an RDB URL (postgresql://..., mysql://..., "
            f"sqlite:///...), got {url!r}"
        )
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    shown = _safe_url(url)
    try:
        storage = optuna.storages.RDBStorage(
            url, skip_table_creation=True, skip_compatibility_check=True
        )
        names = [s.study_name for s in storage.get_all_studies()]
    except (
        Exception
    ) as exc:  # sqlalchemy raises many types for a bad URL, a refused connection, no tables
        first = str(exc).splitlines()[0] if str(exc) else ""
        raise InputError(
            f"--storage {shown}: cannot read the storage ({type(exc).__name__}: {first})"
        ) from None
    if name not in names:
        raise InputError(
            f"--storage {shown}: no study named {name!r} (the results folder's study.toml); "
            f"the storage holds {sorted(names) or 'no study'}"
        )
    return optuna.load_study(study_name=name, storage=storage)


def journal_states(study) -> dict:
    """Trial counts by optuna state name (COMPLETE, RUNNING, FAIL, WAITING, ...)."""
    counts: dict = {}
    for t in study.get_trials(deepcopy=False):
        counts[t.state.name] = counts.get(t.state.name, 0) + 1
    return counts


class Importances(NamedTuple):
    """Parameter importances of a study: ``values`` {m: {param: importance}} (each sums to 1),
    ``note`` (why some cable count has none, or ""), ``method`` ("fANOVA", "PED-ANOVA", or "").

    Attributes
    ----------
    values : dict
    note : str
    method : str
    """

    values: dict
    note: str
    method: str


#: Seed of fANOVA's random forest: the same study gives the same report.
FANOVA_SEED = 0


def _evaluator(method: str):
    """(optuna importance evaluator, its name) for ``method`` "auto", "fanova" or "ped-anova".

    "auto" is fANOVA (optuna's :class:`~optuna.importance.FanovaImportanceEvaluator`, a
    random forest of scikit-learn) and falls back on PED-ANOVA when scikit-learn is missing.
    """
    import optuna

    if method not in ("auto", "fanova", "ped-anova"):
        raise InputError(
            f"importance method: expected 'auto', 'fanova' or 'ped-anova', got {method!r}"
        )
    if method in ("auto", "fanova"):
        try:
            import sklearn.ensemble  # noqa: F401 - fANOVA's forest
        except ImportError:
            if method == "fanova":
                raise InputError(
                    "importance method 'fanova' needs scikit-learn (pip install scikit-learn)"
                ) from None
        else:
            return optuna.importance.FanovaImportanceEvaluator(seed=FANOVA_SEED), "fANOVA"
    return optuna.importance.PedAnovaImportanceEvaluator(
        target_quantile=IMPORTANCE_QUANTILE
    ), "PED-ANOVA"


def importances(study, config, method: str = "auto") -> Importances:
    """Importances of the design parameters for the volume, per cable count.

    fANOVA (``method="auto"``, the default, or ``"fanova"``): the fraction of the
    volume's variance over the design space that each parameter explains, from a random
    forest fitted to the complete trials (needs scikit-learn; seeded by
    :data:`FANOVA_SEED`).  PED-ANOVA (``"ped-anova"``, and the fallback of ``"auto"``
    without scikit-learn): how much each parameter decides whether a trial lands in the
    top :data:`IMPORTANCE_QUANTILE` of volumes.  Parameters of one cable count are named
    with its prefix, which selects its trials.  A cable count with fewer than
    :data:`MIN_IMPORTANCE_TRIALS` complete trials gets none; the note says why.
    """
    if study is None:
        return Importances(
            {},
            "no optuna journal in the results folder (the study used another storage: "
            "give it with --storage URL): importances need the study's parameter distributions",
            "",
        )
    import optuna
    from optuna.trial import TrialState

    complete = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    out, notes, used = {}, [], ""
    for m in config.cable_counts:
        prefix = config.param_prefix(m)
        mine = [t for t in complete if t.user_attrs.get("m") == m]
        if len(mine) < MIN_IMPORTANCE_TRIALS:
            notes.append(
                f"m = {m}: {len(mine)} complete trial(s), importances need at least "
                f"{MIN_IMPORTANCE_TRIALS}"
            )
            continue
        params = sorted(set.intersection(*(set(t.params) for t in mine)))
        if len({round(t.values[0], 12) for t in mine}) < 2:
            notes.append(f"m = {m}: every trial scored the same volume, no parameter matters yet")
            continue
        evaluator, used = _evaluator(method)
        # PED-ANOVA warns that low targets are good: hence
        # -volume (fANOVA explains variance: sign-free)
        target = (lambda t: t.values[0]) if used == "fANOVA" else (lambda t: -t.values[0])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            imp = optuna.importance.get_param_importances(
                study, evaluator=evaluator, params=params, target=target
            )
        out[m] = {k[len(prefix) :]: float(v) for k, v in imp.items()}
    return Importances(out, "; ".join(notes), used)


def param_importances(study, config) -> tuple[dict, str]:
    """``(values, note)`` of :func:`importances` with
    its default method (fANOVA, else PED-ANOVA)."""
    got = importances(study, config)
    return got.values, got.note


def study_progress(
    config, trials, states: dict | None, pruned: int = 0, source: str = "journal"
) -> dict:
    """How far the study is: complete trials against the study file's target (trials or hours).

    ``states`` are the storage's trial counts (:func:`journal_states`) and ``source`` names
    that storage in the text ("journal", or the RDB URL).

    Returns ``complete, target_trials, target_hours, hours (elapsed, first start to last end),
    fraction (0..1), running, failed, waiting, pruned, finished (bool), text``.
    """
    complete = int((trials["state"] == "COMPLETE").sum())
    hours = 0.0
    if len(trials):
        hours = float((trials["finished"].max() - trials["started"].min()).total_seconds() / 3600)
    if config.trials is not None:
        fraction = min(complete / config.trials, 1.0)
        target = f"{config.trials} trials"
    else:
        fraction = min(hours / config.hours, 1.0) if config.hours else 1.0
        target = f"{config.hours:g} h"
    states = states or {}
    running, failed, waiting = (states.get(s, 0) for s in ("RUNNING", "FAIL", "WAITING"))
    finished = fraction >= 1.0 and running == 0
    text = (
        f"{complete} complete trial(s) in {hours * 60:.1f} min; target {target} "
        f"({fraction:.0%} done)"
    )
    if pruned:
        text += f"; {pruned} more pruned after their coarse evaluation (logged with its figures)"
    if states:
        text += f"; {source}: {running} running, {failed} failed, {waiting} waiting"
    else:
        text += (
            "; no optuna journal here (a study on PostgreSQL: --storage URL), running and "
            "failed trials unknown"
        )
    text = ("finished: " if finished else "in progress: ") + text
    return {
        "complete": complete,
        "target_trials": config.trials,
        "target_hours": config.hours,
        "hours": hours,
        "fraction": fraction,
        "running": running,
        "failed": failed,
        "waiting": waiting,
        "pruned": pruned,
        "finished": finished,
        "text": text,
    }


# -- everything -----------------------------------------------------------------------
def load_report(results, storage: str | None = None, seeds=()) -> ReportData:
    """Read a study's results folder into a :class:`ReportData`.

    ``storage`` is the optuna RDB URL the study ran on (``optimise --storage``); by
    default the trial states come from the folder's journal, if any.  ``seeds`` are
    results folders of the same study run under other seeds (``optimise --seed``): the
    best volume per cable count is then given per run with its spread
    (:func:`spread_per_m`).  Raises :class:`~cdpr_design.errors.InputError` for a folder
    without ``study.toml`` or without any complete trial, for a seeds folder of another
    study, and for a storage that cannot be read or lacks the study.
    """
    folder = Path(results)
    if not folder.is_dir():
        raise InputError(f"{folder}: no such results folder")
    if not (folder / "study.toml").is_file():
        raise InputError(f"{folder}: not a study results folder (no study.toml)")
    config = StudyConfig.from_toml(folder / "study.toml")
    logged, trials = _complete_trials(folder)
    others = []
    for other in map(Path, seeds):  # read before any work: a bad folder fails at once
        if not (other / "study.toml").is_file():
            raise InputError(f"--seeds {other}: not a study results folder (no study.toml)")
        other_config = StudyConfig.from_toml(other / "study.toml")
        if not same_study(other_config.raw, config.raw, ("seed", "hours", "trials")):
            raise InputError(
                f"--seeds {other}/study.toml: not the study of {folder}/study.toml (they may "
                "differ only in [optimiser] seed, hours and trials)"
            )
        others.append((other, other_config.seed, _complete_trials(other)[1]))
    if storage is not None:
        study, source = open_storage_study(storage, config.name), f"storage {_safe_url(storage)}"
    else:
        study, source = _journal_study(folder, config.name), "journal"
    data = ReportData(
        folder=folder,
        config=config,
        study_text=(folder / "study.toml").read_text(encoding="utf-8"),
        trials=trials,
        progress=study_progress(
            config,
            trials,
            journal_states(study) if study else None,
            int((logged["state"] == "PRUNED").sum()),
            source,
        ),
        orientations_rpy=describe(config.orientations),
        storage=(
            _safe_url(storage)
            if storage is not None
            else str(folder / "study.journal")
            if study is not None
            else ""
        ),
    )
    for _, row in trials[trials["baseline"].notna()].iterrows():
        data.baselines.append(
            _design(folder, row, f"baseline {row['baseline']}", trial_rotations(config, row))
        )
    try:
        data.best_info = best_design(folder)
    except CdprError as exc:
        data.best_note = str(exc)
    else:
        row = trials[trials["trial_id"] == data.best_info["trial_id"]].iloc[0]
        label = (
            f"best = baseline {row['baseline']}" if isinstance(row["baseline"], str) else "best"
        )
        data.best = _design(folder, row, label, trial_rotations(config, row))
        data.orientations_rpy = describe(data.best.rotations)
    data.history = best_so_far(trials)
    data.importances, data.importance_note, data.importance_method = importances(study, config)
    if storage is not None:  # everything is read: close the database connections
        rdb = getattr(study._storage, "_backend", study._storage)  # optuna wraps it in a cache
        rdb.remove_session()
        rdb.engine.dispose()
    if trials["m"].nunique() > 1 or len(config.cable_counts) > 1:
        data.per_m = best_per_m(trials)
        for m, trial_id in zip(data.per_m["m"], data.per_m["best_trial"]):
            if trial_id is None or trial_id != trial_id:
                continue
            row = trials[trials["trial_id"] == int(trial_id)].iloc[0]
            data.per_m_designs.append(
                _design(folder, row, f"best of {int(m)} cables", trial_rotations(config, row))
            )
    if others:
        data.runs = [
            f"{f.resolve().name} (seed {s})" for f, s, _ in [(folder, config.seed, None)] + others
        ]
        data.spread = spread_per_m([trials] + [t for _, _, t in others])
    data.reasons = reason_summary(trials)
    data.health = trial_health(trials)
    data.front = pareto_front(config, trials)
    return data
