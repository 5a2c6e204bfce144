"""The study in the optuna ecosystem: optuna-dashboard on its journal or its PostgreSQL URL,
fANOVA importances (PED-ANOVA the fallback), and ``report --storage URL``.

Independent references: what the dashboard's HTTP API serves is compared with the parquet
trial log (written by the study, read without optuna); trial states with optuna's own
storage API; importances with the closed-form variance shares of an additive function.
The PostgreSQL tests use the server that ``make test`` starts (``CDPR_TEST_POSTGRES_URL``)
and skip without it unless ``CDPR_REQUIRE_POSTGRES`` is set.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from cdpr_design.design import StudyConfig, log
from cdpr_design.design.study import run_study
from cdpr_design.report.data import importances, load_report
from tests.common import postgres_url, run_cli, tiny_study, write_study

pytest.importorskip("optuna_dashboard")


# -- the dashboard --------------------------------------------------------------------
def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def dashboard_command() -> list[str]:
    """The ``optuna-dashboard`` console script of this interpreter's environment."""
    script = Path(sys.executable).with_name("optuna-dashboard")
    if script.is_file():
        return [str(script)]
    found = shutil.which("optuna-dashboard")
    return (
        [found]
        if found
        else [sys.executable, "-c", "from optuna_dashboard._cli import main; main()"]
    )


class Dashboard:
    """``optuna-dashboard STORAGE`` in a subprocess on a free port; killed on exit."""

    def __init__(self, storage: str):
        self.port = free_port()
        self.proc = subprocess.Popen(
            [
                *dashboard_command(),
                storage,
                "--host",
                "127.0.0.1",
                "--port",
                str(self.port),
                "--server",
                "wsgiref",
                "--quiet",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
        )

    def get(self, route: str, timeout: float = 60.0):
        """GET ``route`` of the API as JSON, waiting for the server to come up."""
        t0 = time.time()
        while True:
            assert self.proc.poll() is None, self.proc.communicate()
            try:
                with urllib.request.urlopen(
                    f"http://127.0.0.1:{self.port}{route}", timeout=10
                ) as r:
                    assert r.status == 200
                    return json.loads(r.read().decode("utf-8"))
            except (urllib.error.URLError, ConnectionError):
                assert time.time() - t0 < timeout, "the dashboard did not answer"
                time.sleep(0.2)

    def study(self, name: str, complete: int, timeout: float = 30.0) -> dict:
        """The detail of study ``name`` (GET /api/studies, then /api/studies/ID) once it
        serves ``complete`` complete trials (the dashboard re-reads its storage every 2 s)."""
        t0 = time.time()
        while True:
            ids = [
                s["study_id"]
                for s in self.get("/api/studies")["study_summaries"]
                if s["study_name"] == name
            ]
            assert len(ids) == 1, f"study {name!r} not served"
            detail = self.get(f"/api/studies/{ids[0]}")
            if sum(t["state"] == "Complete" for t in detail["trials"]) == complete:
                return detail
            assert time.time() - t0 < timeout, f"the dashboard serves {detail['trials']}"
            time.sleep(0.5)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.proc.terminate()
        try:
            self.proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.communicate()


def assert_served_like_the_log(detail: dict, out: Path) -> dict:
    """Every trial the dashboard calls complete has the parquet row's objective and
    parameters; complete trials and logged complete rows are the same. Returns {number: state}."""
    rows = log.read_trials(out)
    logged = rows[rows["state"] == "COMPLETE"].set_index("trial_id")
    served = {t["number"]: t for t in detail["trials"]}
    complete = {n for n, t in served.items() if t["state"] == "Complete"}
    assert complete == set(logged.index)
    for n in complete:
        t, row = served[n], logged.loc[n]
        assert t["values"][0] == row["objective"]
        params = json.loads(row["params_json"])
        assert {p["name"]: float(p["param_external_value"]) for p in t["params"]} == pytest.approx(
            params, rel=1e-15
        )
    return {n: t["state"] for n, t in served.items()}


def test_dashboard_follows_a_running_study_from_its_journal(tmp_path, capsys):
    """A study made by ``cdpr-design optimise``, a worker's trial still running: the
    dashboard opened on ``results/NAME/study.journal`` serves it, and serves the next
    trial of the same study when another run adds it."""
    import optuna
    from optuna.storages.journal import JournalFileBackend, JournalFileOpenLock

    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 3}))
    out = tmp_path / "res"
    code, _, err = run_cli(capsys, "optimise", path, "--out", out)
    assert code == 0, err
    journal = out / "study.journal"
    storage = optuna.storages.JournalStorage(
        JournalFileBackend(str(journal), lock_obj=JournalFileOpenLock(str(journal)))
    )
    running = optuna.load_study(
        study_name="tiny", storage=storage
    ).ask()  # a worker's trial under way
    with Dashboard(str(journal)) as dash:
        detail = dash.study("tiny", complete=3)
        states = assert_served_like_the_log(detail, out)
        assert states[running.number] == "Running" and list(states.values()).count("Complete") == 3
        assert detail["directions"] == ["maximize"]
        optuna.load_study(study_name="tiny", storage=storage).tell(
            running, state=optuna.trial.TrialState.FAIL
        )
        code, _, err = run_cli(
            capsys, "optimise", path, "--out", out, "--trials", "4"
        )  # the study goes on
        assert code == 0, err
        states = assert_served_like_the_log(dash.study("tiny", complete=4), out)
        assert list(states.values()).count("Complete") == 4 and states[running.number] == "Fail"


def test_dashboard_opens_a_study_on_postgresql(tmp_path, capsys):
    url = postgres_url()
    name = f"dash_pg_{os.getpid()}_{int(time.time())}"
    path = write_study(tmp_path, tiny_study(name=name, **{"optimiser.trials": 3}))
    code, _, err = run_cli(capsys, "optimise", path, "--out", tmp_path / "res", "--storage", url)
    assert code == 0, err
    with Dashboard(url) as dash:
        states = assert_served_like_the_log(dash.study(name, complete=3), tmp_path / "res")
        assert list(states.values()).count("Complete") == 3


# -- report --storage -----------------------------------------------------------------
def _states(url: str, name: str) -> dict:
    import optuna

    counts: dict = {}
    for t in optuna.load_study(study_name=name, storage=url).get_trials(deepcopy=False):
        counts[t.state.name] = counts.get(t.state.name, 0) + 1
    return counts


def _report_from_storage(tmp_path, capsys, url: str, name: str, trials: int) -> str:
    """Run a study on ``url``, leave one trial running and one failed, report it with --storage."""
    import optuna

    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(name=name, **{"optimiser.trials": trials}))
    )
    out = tmp_path / "res"
    run_study(config, out, storage=url)
    study = optuna.load_study(study_name=name, storage=url)
    study.tell(
        study.ask(), state=optuna.trial.TrialState.FAIL
    )  # a worker's evaluation that crashed
    study.ask()  # one still running
    counts = _states(url, name)
    assert counts == {"COMPLETE": trials, "FAIL": 1, "RUNNING": 1}

    without = load_report(out)  # without --storage: no journal, the report says so
    assert (
        "running and failed trials unknown" in without.progress["text"] and not without.importances
    )
    code, stdout, err = run_cli(capsys, "report", out, "--storage", url)
    assert code == 0, err
    text = (out / "report.html").read_text(encoding="utf-8")
    assert f"{trials} complete trial(s)" in text and "1 running, 1 failed, 0 waiting" in text
    return text


def test_report_of_a_study_on_an_rdb_storage_counts_running_and_failed_trials(tmp_path, capsys):
    """The same code path as PostgreSQL on a SQLite URL (no server needed); with 10
    trials the importances are computed from the storage too, by fANOVA."""
    text = _report_from_storage(
        tmp_path, capsys, f"sqlite:///{tmp_path / 'study.db'}", "tiny_sqlite", 10
    )
    assert "Parameter importances by <b>fANOVA</b>" in text and "importance (fANOVA)" in text


def test_report_of_a_study_on_postgresql(tmp_path, capsys):
    url = postgres_url()
    _report_from_storage(tmp_path, capsys, url, f"report_pg_{os.getpid()}_{int(time.time())}", 3)


def test_report_storage_bad_input(tmp_path, capsys):
    import optuna

    res = tmp_path / "res"
    config = StudyConfig.from_toml(
        write_study(tmp_path, tiny_study(**{"optimiser.trials": 1, "optimiser.baselines": []}))
    )
    run_study(config, res)
    other = f"sqlite:///{tmp_path / 'other.db'}"
    optuna.create_study(study_name="someone_else", storage=other)
    cases = [
        ("redis://localhost", "expected an RDB URL"),
        (f"sqlite:///{tmp_path / 'empty.db'}", "cannot read the storage"),
        ("postgresql://nobody:secret@127.0.0.1:1/none", "cannot read the storage"),
        (other, "no study named 'tiny'"),
    ]
    for url, fragment in cases:
        code, out, err = run_cli(capsys, "report", res, "--storage", url)
        assert (
            code == 2
            and not out
            and err.count("\n") == 1
            and "Traceback" not in err
            and fragment in err
        ), err
        assert "secret" not in err  # the password is not printed
        assert not (res / "report.html").exists()


# -- importances ----------------------------------------------------------------------
def _synthetic_study(config, f, n: int = 200, seed: int = 0):
    """An in-memory study over ``config``'s m = 8
    parameters, uniformly sampled, scored ``f(x)``."""
    import optuna

    space = config.designs[8]
    prefix = config.param_prefix(8)
    dists = {
        prefix + p.name: optuna.distributions.FloatDistribution(p.low, p.high)
        for p in space.parameters
    }
    rng = np.random.default_rng(seed)
    study = optuna.create_study(directions=config.directions)
    for _ in range(n):
        params = {k: float(rng.uniform(d.low, d.high)) for k, d in dists.items()}
        x = np.array([(params[k] - d.low) / (d.high - d.low) for k, d in dists.items()])
        values = [float(f(x))] + [8.0] * (len(config.directions) - 1)
        study.add_trial(
            optuna.trial.create_trial(
                params=params, distributions=dists, values=values, user_attrs={"m": 8}
            )
        )
    return study, [p.name for p in space.parameters]


def test_fanova_recovers_the_variance_shares_of_an_additive_volume(tmp_path):
    """V = 2 x0 + x1 with x uniform: the variance shares are 4/5 and 1/5 (closed form),
    every other parameter 0."""
    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study()))
    study, names = _synthetic_study(config, lambda x: 100 + 2 * x[0] + x[1])
    got = importances(study, config)
    assert got.method == "fANOVA" and got.note == ""
    imp = got.values[8]
    assert imp[names[0]] == pytest.approx(0.8, abs=0.06)
    assert imp[names[1]] == pytest.approx(0.2, abs=0.06)
    assert sum(v for k, v in imp.items() if k not in names[:2]) < 0.05
    assert importances(study, config) == got  # seeded: the same report twice


def test_without_scikit_learn_importances_fall_back_on_ped_anova(tmp_path, monkeypatch):
    config = StudyConfig.from_toml(write_study(tmp_path, tiny_study()))
    study, names = _synthetic_study(config, lambda x: 100 + 3 * x[0] + 0.1 * x[1])
    monkeypatch.setitem(
        sys.modules, "sklearn.ensemble", None
    )  # import sklearn.ensemble raises ImportError
    got = importances(study, config)
    assert got.method == "PED-ANOVA"
    assert max(got.values[8], key=got.values[8].get) == names[0]
