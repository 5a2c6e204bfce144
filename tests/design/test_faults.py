"""Studies under the faults of a long run: killed processes, a restarted database server, a
full disk, two runs on one folder.

Every test here waits on states (rows in the log, trials in the storage, a lock's holder,
processes in /proc), never on time: the timeouts are guards against a hang only
(:data:`tests.common.PATIENCE`).  They are marked ``faults``: scripts/run_tests.sh runs
them beside a process spinning on each core (``--artificial-load``).  The PostgreSQL tests
use the suite's server (``CDPR_TEST_POSTGRES_URL``); the server-restart test starts a server
of its own, which it stops and starts again.
"""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from cdpr_design.design import StudyConfig, log
from tests.common import (
    PATIENCE,
    assert_log_matches_storage,
    cli_process,
    live_processes,
    postgres_url,
    private_postgres,
    run_cli,
    storage_trials,
    tiny_study,
    wait_until,
    write_study,
)

pytestmark = pytest.mark.faults


def _storage(kind: str, tmp_path: Path, trials: int, **changes):
    """(study file, storage args for the CLI, study name, URL or None) of a tiny study on the
    journal or on the suite's PostgreSQL server (a study name of its own)."""
    if kind == "journal":
        path = write_study(tmp_path, tiny_study(**{"optimiser.trials": trials, **changes}))
        return path, [], "tiny", None
    url = postgres_url()
    name = f"tiny_faults_{os.getpid()}_{time.time_ns()}"
    path = write_study(tmp_path, tiny_study(name=name, **{"optimiser.trials": trials, **changes}))
    return path, ["--storage", url], name, url


def _running(out, name, url):
    """Whether the storage shows a trial under way (RUNNING, with its parameters drawn)."""
    return any(t.state.name == "RUNNING" and t.params for t in storage_trials(out, name, url))


def _frozen_under_way(proc: subprocess.Popen, out: Path, name: str, url) -> None:
    """Return with the run's process group stopped (SIGSTOP) while its storage shows a trial
    under way: the run cannot move on (nor end) between the look and what the caller does
    next; the caller sends SIGCONT."""
    while True:
        wait_until(lambda: _running(out, name, url), "a trial under way", proc)
        os.killpg(proc.pid, signal.SIGSTOP)
        if _running(out, name, url):
            return
        os.killpg(proc.pid, signal.SIGCONT)  # it had ended meanwhile: look again


def _study_attrs(out: Path, name: str = "tiny", url: str | None = None) -> dict:
    """The study's user attributes (the polish claims), read from its storage ({} before
    the run has made it)."""
    import optuna
    from optuna.storages.journal import JournalFileBackend

    if url is None:
        if not (out / "study.journal").exists():  # (the backend would create it)
            return {}
        storage = optuna.storages.JournalStorage(JournalFileBackend(str(out / "study.journal")))
        try:
            return dict(optuna.load_study(study_name=name, storage=storage).user_attrs)
        except KeyError:  # the study not written yet
            return {}
    storage = optuna.storages.RDBStorage(url)
    try:
        return dict(optuna.load_study(study_name=name, storage=storage).user_attrs)
    finally:
        storage.engine.dispose()


def assert_every_failed_trial_retried_once(trials) -> dict:
    """Each failed trial has exactly one retry (``retry_of``), which ran its parameters (all
    it had drawn: a trial killed before drawing them all is retried with those it had, the
    sampler draws the rest) and completed or failed in turn (then it has its own retry);
    nothing is left RUNNING or WAITING, and no other trial has a retry.  The retries by
    failed trial."""
    assert all(t.state.name in ("COMPLETE", "PRUNED", "FAIL") for t in trials), [
        (t.number, t.state.name) for t in trials
    ]
    retries: dict[int, list] = {}
    for t in trials:
        if "retry_of" in t.user_attrs:
            retries.setdefault(t.user_attrs["retry_of"], []).append(t)
    failed = {t.number for t in trials if t.state.name == "FAIL"}
    assert set(retries) == failed, (sorted(retries), sorted(failed))
    for n, rs in retries.items():
        assert len(rs) == 1, (n, [r.number for r in rs])
        assert trials[n].params.items() <= rs[0].params.items()
    return {n: rs[0] for n, rs in retries.items()}


# -- kill and resume ----------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["journal", "postgresql"])
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_study_resumes_without_losing_or_duplicating_trials(tmp_path, sig, kind):
    """Killed (the whole process group, as Ctrl-C or a kill -9 of a job) with trials under
    way, a study resumed by the same command fails each interrupted trial and runs it again
    exactly once, whatever state the kill caught it in (created, parameters half drawn,
    evaluating, being written); the log and the storage agree."""
    path, storage, name, url = _storage(kind, tmp_path, 40)  # a budget the kill comes long before
    out = tmp_path / "res"
    proc = cli_process("optimise", path, "--out", out, "--workers", 2, *storage, cwd=tmp_path)
    wait_until(lambda: len(log.logged_ids(out)) >= 2, "two logged trials", proc)
    _frozen_under_way(proc, out, name, url)
    os.killpg(proc.pid, sig)  # delivered as the group goes on
    os.killpg(proc.pid, signal.SIGCONT)
    code = proc.wait(timeout=PATIENCE)
    wait_until(lambda: not live_processes(proc.pid), "end of the killed run's processes")
    if sig == signal.SIGINT:
        _, err = proc.communicate()
        assert code == 130, err
    before = storage_trials(out, name, url)
    interrupted = [t for t in before if t.state.name in ("RUNNING", "FAIL")]
    assert interrupted, "the kill should have caught a trial under way"
    done_before = {t.number for t in before if t.state.name == "COMPLETE"}

    target = len(done_before) + len(interrupted) + 1  # the retries and one new trial
    proc = cli_process("optimise", path, "--out", out, "--trials", target, *storage, cwd=tmp_path)
    _, err = proc.communicate(timeout=PATIENCE)
    assert proc.returncode == 0, err
    assert "Traceback" not in err
    after = storage_trials(out, name, url)
    complete = assert_log_matches_storage(out, after)
    assert len(complete) == target and done_before <= complete
    retries = assert_every_failed_trial_retried_once(after)
    for t in interrupted:
        assert after[t.number].state.name == "FAIL"
        assert t.params.items() <= after[t.number].params.items()
        assert retries[t.number].state.name == "COMPLETE"


# the test leaves trials RUNNING by asking for them itself (as a killed worker leaves them);
# optuna warns that its heartbeat storage expects Study.optimize, which the workers use
@pytest.mark.filterwarnings(
    "ignore:Heartbeat of storage is supposed to be used with Study.optimize"
)
@pytest.mark.parametrize("kind", ["journal", "postgresql"])
def test_every_running_trial_of_a_dead_run_is_retried_exactly_once(tmp_path, kind):
    """The resume's reaping, on trials left in every state a kill can leave them in (RUNNING
    before any parameter, with some, with all; already failed; waiting in the queue), run
    twice as a second resume would: each is failed and enqueued again once, the queue's
    untouched."""
    from cdpr_design.design.storage import open_study
    from cdpr_design.design.study import _reap

    path, _, name, url = _storage(kind, tmp_path, 4, **{"optimiser.baselines": []})
    config = StudyConfig.from_toml(path)
    out = tmp_path / "res"
    out.mkdir()
    study = open_study(config, out, url)
    import optuna

    dist = optuna.distributions.FloatDistribution(0.0, 1.0)
    plan = {"none": 0, "half": 2, "all": 4}
    for drawn in plan.values():
        trial = study.ask()
        for k in range(drawn):
            trial.suggest_float(f"p{k}", 0.0, 1.0)
    failed = study.ask({"p0": dist})
    study.tell(failed, state=optuna.trial.TrialState.FAIL)
    study.enqueue_trial({"p0": 0.5})
    for _ in range(2):
        _reap(open_study(config, out, url), out, journal=url is None)
    trials = storage_trials(out, name, url)
    assert [t.state.name for t in trials[:5]] == ["FAIL"] * 4 + ["WAITING"]
    retries = {t.user_attrs["retry_of"]: t for t in trials if "retry_of" in t.user_attrs}
    assert sorted(retries) == [0, 1, 2, 3] and len(trials) == 9
    for n in range(4):
        assert (
            retries[n].state.name == "WAITING"
            and retries[n].system_attrs["fixed_params"] == trials[n].params
        )
    assert [len(trials[n].params) for n in range(3)] == list(plan.values())


# -- the results folder's lock ------------------------------------------------------------
def _lock_holder(out: Path) -> int | None:
    try:
        text = (out / ".lock").read_text().split()
    except OSError:
        return None
    return int(text[0]) if text else None


def test_a_second_run_on_a_folder_in_use_is_refused(tmp_path, capsys):
    """A second ``optimise`` on a results folder whose run lives is refused in one line
    (exit 2) naming the holder, and changes nothing; the first run goes on undisturbed."""
    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 4}))
    out = tmp_path / "res"
    proc = cli_process("optimise", path, "--out", out, cwd=tmp_path)
    wait_until(
        lambda: _lock_holder(out) == proc.pid and (out / "study.journal").exists(),
        "the lock held",
        proc,
    )
    os.killpg(proc.pid, signal.SIGSTOP)  # alive for sure while the second run tries
    held = [(out / name).read_bytes() for name in (".lock", "study.toml", "orientations.toml")]
    code, stdout, err = run_cli(capsys, "optimise", path, "--out", out, "--trials", 5)
    os.killpg(proc.pid, signal.SIGCONT)
    assert code == 2 and stdout == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and f"{out} is in use by another run (pid {proc.pid} on " in lines[0], (
        err
    )
    assert [
        (out / name).read_bytes() for name in (".lock", "study.toml", "orientations.toml")
    ] == held
    _, err = proc.communicate(timeout=PATIENCE)
    assert proc.returncode == 0, err
    assert len(assert_log_matches_storage(out, storage_trials(out))) == 4
    code, _, err = run_cli(capsys, "optimise", path, "--out", out, "--trials", 5)  # free again
    assert code == 0, err


def test_the_folder_lock_lets_machines_share_a_folder_on_an_rdb_storage_only(
    tmp_path, monkeypatch
):
    """Runs of one machine exclude each other; runs of several machines on an RDB storage
    (--storage) may share a folder, a journal's folder belongs to one run.  Another machine
    is played by a lock taken under another host name (its own host lock file)."""
    import socket

    from cdpr_design.design.lifetime import FolderLock
    from cdpr_design.errors import InputError

    out, here = tmp_path / "res", socket.gethostname()
    with FolderLock(out, shared=True):
        for shared in (True, False):  # this machine: refused by its host lock, naming the run
            with pytest.raises(
                InputError, match=rf"res is in use by another run \(pid {os.getpid()} on {here}\)"
            ):
                FolderLock(out, shared=shared).acquire()
        monkeypatch.setattr(socket, "gethostname", lambda: "elsewhere")
        with FolderLock(out, shared=True):  # another machine on the RDB storage: welcome
            pass
        with pytest.raises(
            InputError, match=r"res is in use by a run on another machine; wait for it"
        ):
            FolderLock(out, shared=False).acquire()  # ... on a journal: refused
    with FolderLock(out, shared=False):  # a journal run elsewhere holds the folder alone
        monkeypatch.setattr(socket, "gethostname", lambda: here)
        with pytest.raises(
            InputError,
            match=rf"res is in use by a run on another machine \(pid {os.getpid()} on "
            r"elsewhere\)",
        ):
            FolderLock(out, shared=True).acquire()
    with FolderLock(out, shared=False):  # all released
        pass


def test_a_results_folder_that_cannot_be_made_is_refused_in_one_line(tmp_path, capsys):
    path = write_study(tmp_path, tiny_study())
    (tmp_path / "file").write_text("not a folder")
    code, out, err = run_cli(capsys, "optimise", path, "--out", tmp_path / "file")
    assert code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err
    assert f"{tmp_path / 'file'}: cannot make the results folder (File exists)" in err
    assert (tmp_path / "file").read_text() == "not a folder"


def test_a_refused_storage_leaves_no_results_folder(tmp_path, capsys):
    path = write_study(tmp_path, tiny_study())
    code, out, err = run_cli(
        capsys,
        "optimise",
        path,
        "--out",
        tmp_path / "res",
        "--storage",
        "postgresql://nobody@127.0.0.1:1/none",
    )
    assert code == 2 and out == "" and err.count("\n") == 1 and "cannot open the storage" in err
    assert not (tmp_path / "res").exists()


# -- processes that outlive the run -------------------------------------------------------
@pytest.mark.parametrize("workers", [1, 2])
def test_kill_9_of_optimise_alone_leaves_no_process_of_the_study(tmp_path, workers):
    """``kill -9`` of the ``optimise`` process only, as a user kills it: its workers and
    their evaluation processes die with it (none is left in its process group)."""
    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 40}))
    out = tmp_path / "res"
    proc = cli_process("optimise", path, "--out", out, "--workers", workers, cwd=tmp_path)

    def evaluating():  # every worker has its evaluation process
        procs = live_processes(proc.pid)
        parents = {}
        for pid in procs:
            try:
                parents[pid] = int(
                    Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[1]
                )
            except OSError:
                return None
        workers_ = (
            [
                pid
                for pid, ppid in parents.items()
                if ppid == proc.pid
                and "spawn_main" in procs[pid]
                and "resource_tracker" not in procs[pid]
            ]
            if workers > 1
            else [proc.pid]
        )
        children = [
            pid for pid, ppid in parents.items() if ppid in workers_ and "spawn_main" in procs[pid]
        ]
        return procs if len(workers_) == workers and len(children) >= workers else None

    before = wait_until(evaluating, "every worker evaluating", proc)
    assert len(before) >= 1 + 2 * workers - (workers == 1), before
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=PATIENCE)
    # the kernel kills them as their parents die: a guard of minutes, not a pause
    wait_until(lambda: not live_processes(proc.pid), "end of the study's processes", timeout=300)
    # and the folder is free: the same command resumes it
    proc = cli_process(
        "optimise", path, "--out", out, "--trials", len(log.logged_ids(out)) + 1, cwd=tmp_path
    )
    _, err = proc.communicate(timeout=PATIENCE)
    assert proc.returncode == 0 and "Traceback" not in err, err


# -- a full disk --------------------------------------------------------------------------
def _full_disk(monkeypatch, fails) -> list:
    """Make the trial log's parquet writer fail like a full disk: for each file ``fails(path)``
    accepts it writes half of the file, then raises ENOSPC.  The paths refused."""
    import pyarrow.parquet as pq

    real, refused = pq.write_table, []

    def write_table(table, where, *args, **kwargs):
        real(table, where, *args, **kwargs)
        if fails(Path(where)):
            refused.append(Path(where))
            size = os.path.getsize(where)
            os.truncate(where, size // 2)
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(where))

    monkeypatch.setattr(pq, "write_table", write_table)
    return refused


def test_a_full_disk_fails_the_trial_cleanly_and_the_study_goes_on(tmp_path, capsys, monkeypatch):
    """The disk full while trial 1's row is written (its slices written before it): the
    trial fails with the reason, nothing of it is left in the log (no row, no slices, no
    temporary file), it is enqueued again, and the study completes its budget."""
    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 4}))
    out = tmp_path / "res"
    once = []

    def fails(where: Path) -> bool:
        if where.name.startswith(".trial_000001.") and not once:
            once.append(where)
            return True
        return False

    refused = _full_disk(monkeypatch, fails)
    code, stdout, err = run_cli(capsys, "optimise", path, "--out", out)
    assert code == 0 and "Traceback" not in err, err
    assert len(refused) == 1
    assert (
        "trial 1 failed: cannot write its log in" in err
        and "No space left on device; enqueued again" in err
    )
    trials = storage_trials(out)
    assert trials[1].state.name == "FAIL"
    assert "No space left on device" in trials[1].user_attrs["fail_reason"]
    assert (
        not (out / "slices" / "trial_id=1").exists()
        and not (out / "trials" / "trial_000001.parquet").exists()
    )
    assert not [p for p in out.rglob("*.tmp")]
    complete = assert_log_matches_storage(out, trials)
    assert len(complete) == 4
    retries = assert_every_failed_trial_retried_once(trials)
    assert retries[1].params == trials[1].params
    log.read_slices(out)  # every slices file reads


def test_a_disk_that_stays_full_stops_the_run_resumably(tmp_path, capsys, monkeypatch):
    """Every write refused: after a few failed trials the run stops with one line and exit
    code 75, the journal readable; once space is back the same command completes the study,
    each failed trial retried once."""
    from cdpr_design.design.study import UNWRITABLE_TRIALS

    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 3}))
    out = tmp_path / "res"
    with monkeypatch.context() as m:
        _full_disk(m, lambda where: True)
        code, stdout, err = run_cli(capsys, "optimise", path, "--out", out)
    assert code == 75 and "Traceback" not in err, err
    stopped = [ln for ln in err.splitlines() if ln.startswith("cdpr-design: stopped:")]
    assert len(stopped) == 1 and "free space and run the same command to resume" in stopped[0]
    assert err.count("No space left on device; enqueued again") == UNWRITABLE_TRIALS
    assert not log.logged_ids(out) and not [p for p in out.rglob("*.tmp")]
    code, stdout, err = run_cli(capsys, "optimise", path, "--out", out)
    assert code == 0 and "Traceback" not in err, err
    trials = storage_trials(out)
    assert len(assert_log_matches_storage(out, trials)) == 3
    assert_every_failed_trial_retried_once(trials)


def _full_journal(monkeypatch, fails) -> list:
    """Make the journal's writes fail like a full disk: an append whose records ``fails``
    accepts, and every append after it, writes half of its text and raises ENOSPC.  The
    records refused."""
    import io
    import json

    from cdpr_design.design import storage

    refused: list = []

    class Full(io.FileIO):
        def write(self, data):
            records = [json.loads(line) for line in bytes(data).decode().splitlines()]
            if refused or fails(records):
                refused.extend(records)
                super().write(bytes(data)[: len(data) // 2])
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            return super().write(data)

    def journal_open(path, mode="r", *args, **kwargs):
        if Path(path).name == "study.journal" and mode == "ab":
            return Full(path, "ab")
        return open(path, mode, *args, **kwargs)

    monkeypatch.setattr(storage, "open", journal_open, raising=False)
    return refused


def test_a_full_disk_under_the_journal_stops_the_run_resumably(tmp_path, capsys, monkeypatch):
    """The disk full from the instant trial 1 is told complete: the half-written record is
    cut off at once (the journal ends on a whole record), the run stops with one line and
    exit code 75, and the same command, once space is back, fails and retries the trial
    left running and completes the budget."""
    from optuna.storages.journal._storage import JournalOperation
    from optuna.trial import TrialState

    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 4}))
    out = tmp_path / "res"

    def completes_trial_1(records) -> bool:
        return any(
            r.get("op_code") == JournalOperation.SET_TRIAL_STATE_VALUES
            and r.get("trial_id") == 1
            and r.get("state") == TrialState.COMPLETE
            for r in records
        )

    with monkeypatch.context() as m:
        refused = _full_journal(m, completes_trial_1)
        code, stdout, err = run_cli(capsys, "optimise", path, "--out", out)
    assert refused and code == 75 and "Traceback" not in err, err
    stopped = [ln for ln in err.splitlines() if ln.startswith("cdpr-design: stopped:")]
    assert len(stopped) == 1, err
    assert "cannot write the study's storage" in stopped[0]
    assert "No space left on device" in stopped[0] and "run the same command" in stopped[0]
    assert (out / "study.journal").read_bytes().endswith(b"\n")
    trials = storage_trials(out)
    assert trials[0].state.name == "COMPLETE" and trials[1].state.name == "RUNNING"
    code, stdout, err = run_cli(capsys, "optimise", path, "--out", out)
    assert code == 0 and "Traceback" not in err and "unfinished last record" not in err, err
    trials = storage_trials(out)
    assert trials[1].state.name == "FAIL"
    assert len(assert_log_matches_storage(out, trials)) == 4
    retries = assert_every_failed_trial_retried_once(trials)
    assert retries[1].params == trials[1].params


# -- a worker killed during a polish ------------------------------------------------------
def test_a_worker_killed_during_a_polish(tmp_path):
    """A worker frozen mid-polish (its claim held, read again while it is stopped) and then
    killed: the run says so, releases its claims, replaces it and completes the budget;
    no claim is left naming the dead worker, and no trial is lost."""
    # a budget that the first polishes come long before: the dead worker is replaced
    path = write_study(
        tmp_path,
        tiny_study(
            **{
                "optimiser.trials": 16,
                "optimiser.polish_every": 2,
                "optimiser.polish_iterations": 2,
            }
        ),
    )
    out = tmp_path / "res"
    stderr = tmp_path / "stderr.txt"
    with open(stderr, "w") as fh:  # read as the run goes on
        proc = cli_process("optimise", path, "--out", out, "--workers", 2, cwd=tmp_path, stderr=fh)

    def polishing():  # (claim key, worker pid) of a polish under way
        for key, value in _study_attrs(out).items():
            if key.startswith("polish_of_") and value not in (None, "done"):
                return key, value
        return None

    while True:
        key, worker = wait_until(polishing, "a polish under way", proc)
        pid = int(worker.rpartition(":")[2])
        os.kill(pid, signal.SIGSTOP)
        if _study_attrs(out).get(key) == worker:  # frozen mid-polish
            break
        os.kill(pid, signal.SIGCONT)  # it had finished that polish meanwhile: the next one
    os.kill(pid, signal.SIGKILL)
    wait_until(
        lambda: _study_attrs(out).get(key) != worker, "the dead worker's claim released", proc
    )
    stdout, _ = proc.communicate(timeout=PATIENCE)
    err = stderr.read_text()
    assert proc.returncode == 0 and "Traceback" not in err, err
    assert f"(pid {pid}) was killed by SIGKILL" in err and "a new worker takes its place" in err
    assert worker not in _study_attrs(out).values()
    trials = storage_trials(out)
    assert len(assert_log_matches_storage(out, trials)) >= 16
    assert_every_failed_trial_retried_once(trials)


# -- the database server restarted mid-study ----------------------------------------------
@pytest.fixture
def own_postgres():
    folder = Path(tempfile.mkdtemp(prefix="cdpr-test-pg-own."))
    folder.rmdir()  # the script creates it, owned by the server's user
    server = private_postgres(folder)
    try:
        yield server
    finally:
        server.remove()


def test_postgresql_server_restarted_mid_study(tmp_path, own_postgres):
    """Two workers on PostgreSQL; the server is stopped while trials run, then started again
    on the same port: the workers say the storage is unreachable and back, and go on; the
    study completes its budget, each interrupted trial retried once, no traceback."""
    url = own_postgres.url
    path = write_study(tmp_path, tiny_study(**{"optimiser.trials": 10}))
    out = tmp_path / "res"
    stderr = tmp_path / "stderr.txt"

    def start():
        with open(stderr, "a") as fh:  # read as the run goes on
            return cli_process(
                "optimise",
                path,
                "--out",
                out,
                "--workers",
                2,
                "--storage",
                url,
                cwd=tmp_path,
                stderr=fh,
            )

    proc = start()
    wait_until(lambda: len(log.logged_ids(out)) >= 2, "two logged trials", proc)
    _frozen_under_way(proc, out, "tiny", url)
    own_postgres.stop()  # with trials under way: their workers must tell them
    os.killpg(proc.pid, signal.SIGCONT)
    wait_until(lambda: "unreachable" in stderr.read_text(), "a worker noticing the outage", proc)
    own_postgres.start()
    proc.communicate(timeout=PATIENCE)
    err = stderr.read_text()
    if proc.returncode == 75:  # a worker gave up: exit cleanly, then the same command resumes
        proc = start()
        proc.communicate(timeout=PATIENCE)
        err = stderr.read_text()
    assert proc.returncode == 0 and "Traceback" not in err, err
    assert "reachable again after" in err
    trials = storage_trials(out, "tiny", url)
    assert len(assert_log_matches_storage(out, trials)) >= 10
    assert_every_failed_trial_retried_once(trials)
