"""Design reports: content read back from the HTML, bad input, partial studies, and the page in a
browser.

The browser test drives Debian's headless Chromium through its own chromedriver
(``/usr/bin/chromium``, ``/usr/bin/chromedriver``; scripts/install_chromium.sh installs
them).  It skips when they are missing unless ``CDPR_REQUIRE_BROWSER=1`` (set by
``make test``), which turns the skip into a failure.
"""

from __future__ import annotations

import base64
import os
import shutil
import tempfile
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from cdpr_design.design import StudyConfig, log
from cdpr_design.design.study import run_study
from cdpr_design.report.data import load_report
from tests.common import REPO, run_cli, tiny_study, write_study

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"


class _Page(HTMLParser):
    """Images, links and table cells of a report."""

    def __init__(self):
        super().__init__()
        self.imgs, self.urls, self.cells, self._cell = [], [], [], None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.imgs.append(attrs.get("src", ""))
        for key in ("src", "href"):
            if key in attrs:
                self.urls.append(attrs[key])
        if tag in ("td", "th"):
            self._cell = ""

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.cells.append(self._cell.strip())
            self._cell = None


def parse(path: Path) -> _Page:
    page = _Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


def make_study(tmp: Path, trials: int | None = None, **changes) -> Path:
    config = StudyConfig.from_toml(write_study(tmp, tiny_study(**changes)))
    run_study(config, tmp / "res", trials=trials)
    return tmp / "res"


@pytest.fixture(scope="module")
def study8(tmp_path_factory):
    return make_study(tmp_path_factory.mktemp("report8"), **{"optimiser.trials": 5})


@pytest.fixture(scope="module")
def study78(tmp_path_factory):
    return make_study(
        tmp_path_factory.mktemp("report78"),
        **{
            "design.m": [7, 8],
            "design.symmetry": "none",
            "optimiser.baselines": [],
            "optimiser.trials": 4,
            "optimiser.allocation": "halving",
            "optimiser.halving_tols": [5e-2],
            "optimiser.halving_trials": 1,
            "cost.cable": 100.0,
            "cost.motor": 900.0,
            "cost.unit": "EUR",
        },
    )


@pytest.fixture(scope="module")
def report78(study78, tmp_path_factory):
    from cdpr_design.cli import main

    out = tmp_path_factory.mktemp("html78") / "report.html"
    assert main(["report", str(study78), "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def report8(study8, tmp_path_factory):
    from cdpr_design.cli import main

    out = tmp_path_factory.mktemp("html") / "report.html"
    assert main(["report", str(study8), "--out", str(out)]) == 0
    return out


def assert_self_contained(page: _Page) -> None:
    assert page.imgs, "no figure"
    for src in page.imgs:
        assert src.startswith("data:image/png;base64,"), src[:60]
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    assert all(u.startswith("data:") or u.startswith("#") for u in page.urls), [
        u[:40] for u in page.urls
    ]


# -- content ----------------------------------------------------------------------------
def test_report_holds_the_best_and_baseline_designs(study8, report8):
    rows = log.read_trials(study8)
    page = parse(report8)
    assert_self_contained(page)
    text = report8.read_text(encoding="utf-8")
    best = rows[rows["feasible"]].sort_values("volume").iloc[-1]
    base = rows[rows["baseline"].notna()].iloc[0]
    assert f"{best['volume']:.6g}" in page.cells and f"{base['volume']:.6g}" in page.cells
    assert f"×{best['volume'] / base['volume']:.3f}" in page.cells  # gain over the baseline
    for heading in (
        "Key figures",
        "Study definition",
        "Designs",
        "Workspaces",
        "Volume per orientation",
        "Baseline against best",
        "Optimisation history",
        "Infeasible trials",
        "Sensitivity to mounting tolerances",
    ):
        assert f">{heading}<" in text, heading
    assert "finished: 5 complete trial(s)" in text and "target 5 trials (100% done)" in text
    # anchor tables: the best robot's base anchors, cable by cable, in metres
    import tomllib

    from cdpr_design import Robot

    robot = Robot.from_dict(tomllib.loads(best["robot_toml"]))
    label = " = baseline " + best["baseline"] if best["trial_id"] == base["trial_id"] else ""
    assert f"best{label} (trial {best['trial_id']})" in text
    for k, A in enumerate(robot.base):
        assert all(f"{v:.4f}" in page.cells for v in A), k
    assert "importances need at least 10" in text  # 5 trials: too few, and the report says so
    n_warned = int((rows["warnings"].fillna("") != "").sum())
    n_failed = int(rows["reason"].fillna("").str.startswith("evaluation failed").sum())
    assert (
        f"Evaluations: {n_warned} of {len(rows)} trials logged warnings, {n_failed} failed" in text
    )
    assert "Cable counts" not in text  # one cable count


def test_area_profile_from_the_logged_loops_integrates_to_the_logged_volume(study8):
    data = load_report(study8)
    for d in data.designs:
        a = d.areas[d.areas["orientation_id"] == d.shown_orientation].sort_values("z")
        if d.row["volume"] > 0:
            # the logged nodes are the quadrature's: the
            # trapezoid rule on them is close to the volume
            assert np.trapezoid(a["area"], a["z"]) == pytest.approx(d.row["volume"], rel=3e-2)
    h = data.history
    assert np.all(np.diff(h["best"]) >= 0) and h["best"].iloc[-1] == pytest.approx(
        data.best.row["volume"]
    )


def test_cable_count_study_reports_the_best_volume_per_m(study78, tmp_path, capsys):
    out = tmp_path / "r.html"
    code, stdout, err = run_cli(capsys, "report", study78, "--out", out)
    assert code == 0, err
    assert f"report written to {out}" in stdout
    page = parse(out)
    assert_self_contained(page)
    text = out.read_text(encoding="utf-8")
    assert ">Cable counts<" in text and "no baseline trial" in text
    assert "same frame and platform boxes" in text
    rows = log.read_trials(study78)
    rows = rows[rows["state"] == "COMPLETE"]
    i = page.cells.index("cables and motors [EUR]")  # the last header
    assert page.cells[i - 9 : i] == [
        "m",
        "trials",
        "feasible",
        "best volume [m³]",
        "best trial",
        "its tol",
        "trials per tol",
        "cables",
        "motors",
    ]
    table = page.cells[i + 1 : i + 1 + 10 * rows["m"].nunique()]
    assert set(rows["m"]) == {7, 8} and set(rows["tol"]) <= {5e-2, 1e-2}
    for m, g in rows.groupby("m"):
        ok = g[g["feasible"]]
        best = ok.loc[ok["volume"].idxmax()] if len(ok) else None
        k = table.index(str(m))
        per_tol = [
            f"{(g['tol'] == t).sum()} at {t:g}" for t in (5e-2, 1e-2) if (g["tol"] == t).any()
        ]
        assert table[k : k + 10] == [
            str(m),
            str(len(g)),
            str(len(ok)),
            f"{best['volume'] if best is not None else 0.0:.6g}",
            str(int(best["trial_id"])) if best is not None else "–",
            f"{best['tol']:g}" if best is not None else "–",
            ", ".join(per_tol),
            str(m),
            str(m),
            f"{1000 * m:.6g}",
        ], (m, table)


def test_cable_count_study_reports_the_spread_across_seeds(study78, tmp_path, capsys):
    """``report DIR --seeds DIR2``: the best volume per m of each run (labelled by the seed
    its folder records), their median and range."""
    config = StudyConfig.from_toml(study78 / "study.toml")
    other = tmp_path / "seed1"
    run_study(config, other, trials=4, seed=1)
    out = tmp_path / "r.html"
    code, _, err = run_cli(capsys, "report", study78, "--seeds", other, "--out", out)
    assert code == 0, err
    page = parse(out)
    assert_self_contained(page)
    i = page.cells.index("median")
    assert page.cells[i - 3 : i] == [
        "m",
        f"{study78.name} (seed {config.seed})",
        f"{other.name} (seed 1)",
    ]
    table = page.cells[i + 2 :]
    for m in (7, 8):
        best = []
        for folder in (study78, other):
            rows = log.read_trials(folder)
            ok = rows[(rows["m"] == m) & rows["feasible"] & (rows["state"] == "COMPLETE")]
            best.append(ok["volume"].max() if len(ok) else 0.0)
        k = table.index(str(m))
        assert table[k + 1 : k + 5] == [
            f"{best[0]:.6g}",
            f"{best[1]:.6g}",
            f"{np.median(best):.6g}",
            f"{min(best):.6g} – {max(best):.6g}",
        ], (m, table)


def test_seeds_of_another_study_are_a_clear_error(study78, study8, tmp_path, capsys):
    out = tmp_path / "r.html"
    _one_line_error(
        *run_cli(capsys, "report", study78, "--seeds", study8, "--out", out), "not the study of"
    )
    _one_line_error(
        *run_cli(capsys, "report", study78, "--seeds", tmp_path, "--out", out),
        "not a study results folder",
    )
    assert not out.exists()


# -- progress -------------------------------------------------------------------------
def test_report_of_an_unfinished_study_says_how_far_it_is(tmp_path, capsys):
    import optuna
    from optuna.storages.journal import JournalFileBackend

    res = make_study(tmp_path, trials=2, **{"optimiser.trials": 6, "optimiser.baselines": []})
    storage = optuna.storages.JournalStorage(JournalFileBackend(str(res / "study.journal")))
    optuna.load_study(study_name="tiny", storage=storage).ask()  # a trial a worker is running
    code, _, err = run_cli(capsys, "report", res)
    assert code == 0, err
    text = (res / "report.html").read_text(encoding="utf-8")
    assert "in progress: 2 complete trial(s)" in text and "target 6 trials (33% done)" in text
    assert "1 running, 0 failed" in text


# -- bad input ------------------------------------------------------------------------
def _one_line_error(code, out, err, fragment):
    assert code == 2 and not out
    assert err.count("\n") == 1 and "Traceback" not in err and fragment in err, err


def test_not_a_results_folder(tmp_path, capsys):
    _one_line_error(*run_cli(capsys, "report", tmp_path), "not a study results folder")
    _one_line_error(*run_cli(capsys, "report", tmp_path / "missing"), "no such results folder")
    assert not list(tmp_path.iterdir())


def test_empty_study(tmp_path, capsys):
    import tomli_w

    (tmp_path / "study.toml").write_text(tomli_w.dumps(tiny_study()))
    _one_line_error(*run_cli(capsys, "report", tmp_path), "no complete trial yet")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--out", "r.txt"], "expected a .html file name"),
        (["--out", "r.pdf"], "expected a .html file name"),
        (["--out", "r.png", "--pdf"], "expected a .html or .pdf file name"),
    ],
)
def test_wrong_output_suffix(study8, tmp_path, capsys, argv, fragment):
    argv = [a if a.startswith("--") else str(tmp_path / a) for a in argv]
    _one_line_error(*run_cli(capsys, "report", study8, *argv), fragment)
    assert not list(tmp_path.iterdir())


def test_pdf_without_chromium_is_a_clear_error(study8, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("CDPR_CHROMIUM", str(tmp_path / "no-chromium"))
    _one_line_error(
        *run_cli(capsys, "report", study8, "--out", tmp_path / "r.html", "--pdf"), "needs Chromium"
    )
    assert not list(tmp_path.iterdir())


# -- in the browser -------------------------------------------------------------------
def need_browser():
    if os.path.exists(CHROMIUM) and os.path.exists(CHROMEDRIVER):
        return
    message = f"{CHROMIUM} and {CHROMEDRIVER} are needed (scripts/install_chromium.sh)"
    if os.environ.get("CDPR_REQUIRE_BROWSER") == "1":
        pytest.fail(message)
    pytest.skip(message)


def test_pdf_report(study8, tmp_path, capsys):
    need_browser()
    code, stdout, err = run_cli(capsys, "report", study8, "--out", tmp_path / "r.pdf", "--pdf")
    assert code == 0, err
    assert (tmp_path / "r.pdf").read_bytes()[:5] == b"%PDF-" and (tmp_path / "r.html").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html", "r.pdf"]


@pytest.mark.parametrize("which", ["report8", "report78"])
def test_report_opens_in_headless_chromium(which, request):
    need_browser()
    report = request.getfixturevalue(which)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="cdpr-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in (
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-dev-shm-usage",
        f"--user-data-dir={profile}",
        "--window-size=1200,900",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    try:
        driver.set_page_load_timeout(30)
        driver.get(report.as_uri())
        images = driver.execute_script(
            "return Array.from(document.images).map(i => [i.alt, i.complete, i.naturalWidth]);"
        )
        assert len(images) >= 6
        assert all(complete and width > 0 for _, complete, width in images), images
        alts = [alt for alt, _, _ in images]
        headings = driver.execute_script(
            "return Array.from(document.querySelectorAll('h2')).map(h => h.textContent);"
        )
        if which == "report8":
            assert "volume sensitivity to the anchors" in alts
            assert "Sensitivity to mounting tolerances" in headings
            assert "Cable counts" not in headings
        else:  # the cable-count section: its plot and the winning designs side by side
            assert "Cable counts" in headings
            assert "best volume per cable count" in alts
            assert "winning design of each cable count" in alts
        assert driver.title.endswith("design report")
        errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
        assert not errors, errors
        height = driver.execute_script("return document.documentElement.scrollHeight;")
        driver.set_window_size(1200, min(int(height) + 100, 12000))
        name = "report_screenshot.png" if which == "report8" else "report78_screenshot.png"
        shot = REPO / "results" / name
        shot.parent.mkdir(exist_ok=True)
        assert driver.save_screenshot(str(shot)) and shot.stat().st_size > 10_000
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def test_trial_health_counts_warnings_failures_and_timeouts():
    import pandas as pd

    from cdpr_design.report.data import trial_health

    trials = pd.DataFrame(
        {
            "warnings": ["", None, "trace_slice: 1 boundary pieces did not close", ""],
            "reason": [
                "",
                "evaluation failed: TimeoutError: evaluation exceeded max_seconds = 900 s",
                "",
                "evaluation failed: TracerError: non-finite",
            ],
        }
    )
    assert trial_health(trials) == {"trials": 4, "warnings": 1, "failed": 2, "timed_out": 1}


def test_sensitivity_table_matches_finite_differences_of_the_volume(study8, report8):
    """The table's dV/dA of the best design's most sensitive anchor coordinate against a
    central difference of two exact volumes."""
    import re
    import tomllib

    from cdpr_design import Robot, evaluate_workspace

    rows = log.read_trials(study8)
    best = rows[rows["feasible"]].sort_values("volume").iloc[-1]
    robot = Robot.from_dict(tomllib.loads(best["robot_toml"]))
    text = report8.read_text(encoding="utf-8")
    section = text[text.index(">Sensitivity to mounting tolerances<") :]
    table = section[section.index("<table") : section.index("</table>")]
    cells = [
        re.findall(r"<td[^>]*>([^<]*)</td>", r)
        for r in re.findall(r"<tr>(.*?)</tr>", table, flags=re.S)
    ]
    cells = [c for c in cells if c]
    grads = np.array([[float(v.replace("−", "-")) for v in c[1:4]] for c in cells])
    i, k = np.unravel_index(np.argmax(np.abs(grads)), grads.shape)
    h = 2e-3
    vols = []
    for s in (1, -1):
        base = robot.base.copy()
        base[i, k] += s * h
        vols.append(
            evaluate_workspace(robot.replace(base=base), tol=1e-7, margin_samples=0).volume
        )
    fd = (vols[0] - vols[1]) / (2 * h)
    assert grads[i, k] == pytest.approx(fd, rel=0.03, abs=1e-3 * abs(fd) + 1e-6)
    assert "Mount anchors" in section and "guaranteed for every robot built within them" in section
