"""The trial log: parquet datasets under a study's results folder.

::

    results/NAME/trials/trial_000012.parquet      one row per complete or pruned trial
                                                  (trial_schema())
    results/NAME/slices/trial_id=12/part.parquet  the trial's boundary slices (hive partition)

Every file is written atomically (temporary file, fsync, rename).  A trial's slices are
written before its row, and its row before the trial is marked complete in the optuna
storage, so a killed run leaves at most files of a trial the storage does not call
complete; :func:`discard` removes them when the study resumes.  Read the whole log with
``pandas.read_parquet(folder / "trials")`` (or DuckDB) or with :func:`read_trials`.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from functools import lru_cache
from pathlib import Path

import numpy as np

from .._files import atomic_path

__all__ = [
    "trial_schema",
    "write_trial",
    "read_trials",
    "read_slices",
    "logged_ids",
    "discard",
    "trial_params",
]


def _schema():
    """Built on first use: pyarrow stays out of ``import cdpr_design``."""
    import pyarrow as pa

    f64, i64, s = pa.float64(), pa.int64(), pa.string()
    return pa.schema(
        [
            ("trial_id", i64),
            ("state", s),
            ("values", pa.list_(f64)),
            ("objective", f64),
            ("params_json", s),
            ("m", i64),
            ("baseline", s),
            ("fit_residual", f64),
            ("volume", f64),
            ("volume_error", f64),
            ("frame_volume", f64),
            ("z_min", f64),
            ("z_max", f64),
            ("components", i64),
            ("holes", i64),
            ("mean_margin", f64),
            ("task_box_fits", pa.bool_()),
            ("task_box_scale", f64),
            ("orientation_volumes", pa.list_(f64)),
            ("feasible", pa.bool_()),
            ("reason", s),
            ("robot_toml", s),
            ("seconds_evaluation", f64),
            ("seconds_trial", f64),
            ("started", pa.timestamp("us", tz="UTC")),
            ("finished", pa.timestamp("us", tz="UTC")),
            ("worker", s),
            ("warnings", s),
            ("refined_from", i64),
            # the limits (issue 14) and the orientation
            # capability; null in logs written before them
            ("interference_free_volume", f64),
            ("collision_free_volume", f64),
            ("length_limited_volume", f64),
            ("limited_volume", f64),
            ("wfw_volume", f64),
            ("limited_wfw_volume", f64),
            ("task_box_free", pa.bool_()),
            ("task_box_in_wfw", pa.bool_()),
            ("tilt_capability", f64),
            # the task box's certificate: "inside", "outside"
            # or "undecided" (null without a task box)
            ("task_box_certificate", s),
            # the task box's certificate in the WFW (constraints.task_box_in_wfw), as above
            ("task_box_wfw_certificate", s),
            # objective.robust: the volume guaranteed under
            # the tolerances and what they may remove [m³]
            ("guaranteed_volume", f64),
            ("tolerance_loss", f64),
            # the trial's tolerance and its successive-halving rung (null in turns); null in
            # logs written before them
            ("rung", i64),
            ("tol", f64),
        ]
    )


@lru_cache(maxsize=1)
def trial_schema():
    """The pyarrow schema of a trial row (every file of ``trials/`` has exactly this one)."""
    return _schema()


def _trial_file(out: Path, trial_id: int) -> Path:
    return Path(out) / "trials" / f"trial_{trial_id:06d}.parquet"


def _slices_dir(out: Path, trial_id: int) -> Path:
    return Path(out) / "slices" / f"trial_id={trial_id}"


def _write_table(table, path: Path) -> None:
    import pyarrow.parquet as pq

    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def write_trial(out, row: dict, slices=None) -> None:
    """Write one trial: its slices frame (if any), then
    its row (a dict of :func:`trial_schema`'s columns)."""
    import pyarrow as pa

    out = Path(out)
    tid = int(row["trial_id"])
    if slices is not None:
        _write_table(
            pa.Table.from_pandas(slices, preserve_index=False),
            _slices_dir(out, tid) / "part.parquet",
        )
    schema = trial_schema()
    missing = [f.name for f in schema if f.name not in row]
    if missing:
        raise KeyError(f"trial row lacks columns {missing}")
    _write_table(
        pa.Table.from_pylist([{f.name: row[f.name] for f in schema}], schema=schema),
        _trial_file(out, tid),
    )


def logged_ids(out) -> set[int]:
    """Trial ids with a row in the log."""
    folder = Path(out) / "trials"
    if not folder.is_dir():
        return set()
    return {int(p.stem.split("_")[1]) for p in folder.glob("trial_*.parquet")}


def read_trials(out):
    """All trial rows as a pandas DataFrame sorted by trial_id (empty with the schema if none)."""
    import pyarrow.parquet as pq

    files = sorted((Path(out) / "trials").glob("trial_*.parquet"))
    if not files:
        return trial_schema().empty_table().to_pandas()
    import pyarrow as pa

    table = pa.concat_tables([pq.read_table(f, schema=trial_schema()) for f in files])
    return table.to_pandas().sort_values("trial_id", ignore_index=True)


def read_slices(out, trial_id: int | None = None):
    """Boundary slices of one trial (or of all, with a ``trial_id`` column) as a DataFrame."""
    import pandas as pd

    if trial_id is not None:
        frame = pd.read_parquet(_slices_dir(Path(out), int(trial_id)) / "part.parquet")
        frame.insert(0, "trial_id", int(trial_id))
        return frame
    frame = pd.read_parquet(Path(out) / "slices")
    frame["trial_id"] = frame["trial_id"].astype(np.int64)
    return frame


def trial_params(row) -> dict:
    """The optuna parameters of a trial row."""
    return json.loads(row["params_json"])


def discard_partial(out, trial_ids) -> None:
    """Remove the temporary files (``.NAME.*.tmp``, :class:`~cdpr_design._files.atomic_path`)
    of these trials' rows and slices that a writer killed mid-write left behind."""
    out, ids = Path(out), {int(t) for t in trial_ids}
    for tmp in [
        *(out / "trials").glob(".trial_*.tmp"),
        *(out / "slices").glob("trial_id=*/.*.tmp"),
    ]:
        tid = re.fullmatch(r"\.trial_(\d+)\..*", tmp.name) or re.fullmatch(
            r"trial_id=(\d+)", tmp.parent.name
        )
        if tid and int(tid.group(1)) in ids:  # files named otherwise are not the log's: left alone
            tmp.unlink(missing_ok=True)


def discard(out, trial_id: int) -> None:
    """Remove a trial's files (its row first, so a half-discarded trial reads as absent)."""
    _trial_file(Path(out), trial_id).unlink(missing_ok=True)
    shutil.rmtree(_slices_dir(Path(out), trial_id), ignore_errors=True)
