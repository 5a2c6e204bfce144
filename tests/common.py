"""The test suite's own helpers: paths, the command line in-process, study files, storages.

What needs pytest (``capsys``, ``pytest.raises``, skips) or only makes sense in this suite
lives here; robots, references and case generators that the benchmarks share are in
:mod:`cdpr_design.testing`.  Test modules import these by package name
(``from tests.common import run_cli``); ``tests/conftest.py`` has pytest rewrite their
asserts.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cdpr_design.cli import main
from cdpr_design.design import StudyConfig, log
from cdpr_design.errors import StudyFileError

#: The checkout: studies/, examples/, scripts/, results/.
REPO = Path(__file__).resolve().parents[1]
#: Study files and examples of the checkout.
STUDIES = REPO / "studies"
EXAMPLES = REPO / "examples"
#: Reference data kept with the tests (robot files of regression cases, recorded results).
DATA = Path(__file__).resolve().parent / "data"
#: The peer data (robot TSV and files in the peers' formats), outside the repository:
#: ``$CDPR_TEST_SHARED``, or ``shared/`` beside the checkout.  Tests that need it skip
#: when it is absent.
SHARED = Path(os.environ.get("CDPR_TEST_SHARED") or REPO.parent / "shared")

#: The robot of the small studies: a 1 m cube, the cheapest volume of the library.
FAST = "Example spatial cross_8_cables"


# -- the command line ------------------------------------------------------------------------
def run_cli(capsys, *argv):
    """Run ``cdpr-design ARGV`` in-process: (exit code, stdout, stderr).

    argparse errors exit through SystemExit, whose code is returned.
    """
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def assert_bad_input(code, out, err, *fragments):
    """Exit code 2, no traceback, one line on stderr holding every fragment."""
    assert code == 2
    assert "Traceback" not in err and "Traceback" not in out
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    for f in fragments:
        assert f in lines[0], (f, lines[0])


def _as_in_a_terminal() -> None:
    """In the child before it runs: Ctrl-C (SIGINT) acts as in a terminal.  A suite started
    in the background of a script inherits SIGINT ignored, and Python started so would
    ignore it too."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)


def cli_process(*argv, cwd, **kwargs) -> subprocess.Popen:
    """``cdpr-design ARGV`` in its own process (and session), single-threaded BLAS, pipes
    open (``kwargs`` replace Popen's), SIGINT not ignored."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", PYTHONUNBUFFERED="1")
    options = dict(
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        preexec_fn=_as_in_a_terminal,
    )
    return subprocess.Popen(
        [sys.executable, "-m", "cdpr_design.cli", *map(str, argv)], **{**options, **kwargs}
    )


# -- study files -----------------------------------------------------------------------------
def tiny_study(**changes) -> dict:
    """A four-trial study on :data:`FAST` at tol 1e-2, with ``changes`` applied.

    Keys are dotted (``"optimiser.trials"``); a value of None removes the key.
    """
    data = {
        "name": "tiny",
        "design": {
            "m": 8,
            "frame_robot": FAST,
            "base": "posts",
            "attach": "free",
            "symmetry": "xy",
        },
        "evaluation": {"tol": 1e-2, "margin_samples": 0, "max_seconds": 120},
        "optimiser": {"sampler": "tpe", "seed": 3, "trials": 4, "baselines": [FAST]},
    }
    for key, value in changes.items():
        table, _, field = key.rpartition(".")
        target = data.setdefault(table, {}) if table else data
        if value is None:
            target.pop(field, None)
        else:
            target[field] = value
    return data


def write_study(tmp_path: Path, data: dict, name: str = "study.toml") -> Path:
    """Write a study dict as TOML in ``tmp_path``; its path."""
    import tomli_w

    path = tmp_path / name
    path.write_text(tomli_w.dumps(data))
    return path


def assert_bad_study(tmp_path, capsys, data: dict, fragment: str) -> None:
    """The study file of ``data`` is refused naming the file and ``fragment``; ``optimise``
    says so in one line with exit code 2 and makes no results folder."""
    path = write_study(tmp_path, data)
    with pytest.raises(StudyFileError) as info:
        StudyConfig.from_toml(path)
    assert fragment in str(info.value) and str(path) in str(info.value)
    code, out, err = run_cli(capsys, "optimise", path, "--out", tmp_path / "res")
    assert code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "res").exists()


# -- storages --------------------------------------------------------------------------------
def storage_trials(out: Path, study_name: str = "tiny", url: str | None = None):
    """The trials of a study in its journal file under ``out``, or on the RDB at ``url``."""
    import optuna
    from optuna.storages.journal import JournalFileBackend

    if url is None:
        storage = optuna.storages.JournalStorage(JournalFileBackend(str(out / "study.journal")))
        return optuna.load_study(study_name=study_name, storage=storage).get_trials(deepcopy=False)
    storage = optuna.storages.RDBStorage(url)
    try:  # the pool's connections closed here, not by the garbage collector in a later test
        return optuna.load_study(study_name=study_name, storage=storage).get_trials(deepcopy=True)
    finally:
        storage.engine.dispose()


def assert_log_matches_storage(out, trials) -> set[int]:
    """Each complete or pruned trial has exactly one parquet row and nothing else has one,
    in the results folder ``out`` or across the folders ``out`` (a list: the machines of one
    study); returns the complete ones."""
    import pandas as pd

    outs = [Path(out)] if isinstance(out, (str, Path)) else [Path(o) for o in out]
    complete = {t.number for t in trials if t.state.name == "COMPLETE"}
    pruned = {t.number for t in trials if t.state.name == "PRUNED"}
    rows = pd.concat([log.read_trials(o) for o in outs], ignore_index=True)
    assert sorted(rows["trial_id"]) == sorted(complete | pruned)
    assert set(rows.loc[rows["state"] == "PRUNED", "trial_id"]) == pruned
    assert rows["trial_id"].is_unique
    for o in outs:
        assert not list((o / "trials").glob(".*")), "temporary files left behind"
    for t in trials:
        if t.state.name == "COMPLETE":
            row = rows[rows["trial_id"] == t.number].iloc[0]
            assert row["objective"] == pytest.approx(t.values[0], rel=0, abs=0)
            assert json.loads(row["params_json"]) == t.params
    return complete


def postgres_url() -> str:
    """The URL of the test PostgreSQL server that ``make test`` starts
    (``CDPR_TEST_POSTGRES_URL``).

    Skips without it, or fails when ``CDPR_REQUIRE_POSTGRES`` says it must be there.
    """
    url = os.environ.get("CDPR_TEST_POSTGRES_URL")
    if not url:
        if os.environ.get("CDPR_REQUIRE_POSTGRES"):
            pytest.fail(
                "CDPR_REQUIRE_POSTGRES is set but no CDPR_TEST_POSTGRES_URL: the server did "
                "not start"
            )
        pytest.skip("no PostgreSQL test server (run `make test`, which starts one)")
    return url


# -- faults ----------------------------------------------------------------------------------
#: How long a fault test waits for a state before it calls the run hung [s]: a guard against
#: a hang only, never a pause (on a machine loaded 5x, a tiny study's trial takes minutes).
PATIENCE = 1800.0


def wait_until(
    predicate, what: str, proc: subprocess.Popen | None = None, timeout: float = PATIENCE
):
    """Poll ``predicate()`` until it returns a true value (returned); fails when ``proc``
    ends first (with its output) or after ``timeout`` seconds (a hang)."""
    import time

    t0 = time.monotonic()
    while not (value := predicate()):
        if proc is not None and proc.poll() is not None:
            out, err = proc.communicate()
            pytest.fail(f"the run ended (exit {proc.returncode}) before {what}:\n{out}\n{err}")
        if time.monotonic() - t0 > timeout:
            pytest.fail(f"no {what} after {timeout:g} s")
        time.sleep(0.02)
    return value


def live_processes(pgid: int) -> dict[int, str]:
    """The processes of process group ``pgid`` that are not zombies: {pid: command line}."""
    found = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            cmd = (
                (entry / "cmdline")
                .read_bytes()
                .replace(b"\0", b" ")
                .decode(errors="replace")
                .strip()
            )
        except OSError:  # ended meanwhile
            continue
        fields = stat.rpartition(")")[2].split()
        if fields[0] != "Z" and int(fields[2]) == pgid:
            found[int(entry.name)] = cmd
    return found


class artificial_load:
    """A process spinning on each core while the block runs (the fault tests'
    ``--artificial-load``); each spinner also stops by itself when its parent dies."""

    def __enter__(self):
        spin = "import os\nparent = os.getppid()\nwhile os.getppid() == parent:\n    pass\n"
        self.procs = [
            subprocess.Popen([sys.executable, "-c", spin]) for _ in range(os.cpu_count() or 1)
        ]
        return self

    def __exit__(self, *exc):
        for p in self.procs:
            p.kill()
        for p in self.procs:
            p.wait()
        return False


class PrivatePostgres:
    """A PostgreSQL server of one test's own (scripts/test_postgres.sh), which it may stop
    and start again on the same port without touching the suite's shared server."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        script = REPO / "scripts" / "test_postgres.sh"
        self._script = str(script)
        self.url = subprocess.run(
            [self._script, "start", str(self.folder)], check=True, capture_output=True, text=True
        ).stdout.strip()

    def stop(self) -> None:
        """Stop the server (its data and port kept)."""
        subprocess.run([self._script, "pause", str(self.folder)], check=True, capture_output=True)

    def start(self) -> None:
        """Start it again on the same port."""
        subprocess.run([self._script, "resume", str(self.folder)], check=True, capture_output=True)

    def remove(self) -> None:
        subprocess.run([self._script, "stop", str(self.folder)], check=False, capture_output=True)


def private_postgres(folder: Path) -> PrivatePostgres:
    """Start a :class:`PrivatePostgres` in ``folder``; skips where the suite has no
    PostgreSQL (as :func:`postgres_url`)."""
    postgres_url()
    return PrivatePostgres(folder)
