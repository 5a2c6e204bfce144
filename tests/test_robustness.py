"""The robustness harness's 200-case subset (benchmarks/robustness.py runs the full set).

Designs from the three studies' spaces, library robots and perturbed robots, at flat
faces ±1e-9 .. 1e-3 m, the ends of the z bound and of the z-extent, and uniform heights;
each traced cross-section must raise nothing, warn nothing, be finite, close all its
loops and have its area within the error of a point-test grid (no shared code).
"""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import robustness  # noqa: E402

CASES = robustness.cases(200, seed=11)


def test_the_subset_covers_the_probed_heights():
    kinds = {c.kind for c in CASES}
    sources = {c.source.split()[0] for c in CASES}
    assert len(CASES) == 200 and {"face", "end", "extent", "uniform"} <= kinds
    assert {"library", "perturbed", "study"} <= sources


#: Open tracer bugs the harness found, (robot name, rpy, z) -> reason: none at present
#: (EndlessZ tilted at z = 2.48903, traced empty against 1.78 m², was fixed by the
#: 50-eps zero threshold for minors: cables sharing an attachment point make real
#: minors ~3e-13 of the Hadamard bound).
OPEN: dict = {}


def _param(c):
    reason = OPEN.get((c.robot.name, c.rpy, c.z))
    marks = [pytest.mark.xfail(strict=False, reason=reason)] if reason else []
    return pytest.param(c, id=f"{c.robot.name}-{c.kind}-{c.z:.12g}", marks=marks)


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_case(case):
    assert robustness.check(case) == []


#: Cases the full run found (5000 cases, seed 0): loops left open by two vertices of one
#: cluster 3e-11 .. 7e-11 apart (local units), below the tracer's resolution.
FOUND = [("EndlessZ-PaperIAK2013", (10.0, -10.0, 10.0), 0.02604969178863229, "extent"),
         ("IPAnema 1 IROS_CASPR_2016", (0.0, 0.0, 0.0), 4.749999999, "face"),
         ("IPAnema 2 IROS_CASPR_2016", (0.0, 0.0, 0.0), 4.749999999, "face")]


@pytest.mark.parametrize("name, angles, z, kind", FOUND)
def test_found_by_the_full_run(name, angles, z, kind):
    case = robustness.Case("library", robustness.library.load(name), angles, z, kind)
    assert robustness.check(case) == []
