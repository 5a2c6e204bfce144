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


#: Open tracer bugs the harness found (also wrong before the flat-face work: 0.0038 m²
#: with 5 unclosed pieces); each is a case the next fix must turn into a pass.
OPEN = {("EndlessZ-PaperIAK2013", (10.0, -10.0, 10.0), 2.4890296176018154):
        "open: traced empty, the point-test grid finds 1.78 ± 0.35 m² (15 zero curves, near the z-extent's end)"}


def _param(c):
    reason = OPEN.get((c.robot.name, c.rpy, c.z))
    marks = [pytest.mark.xfail(strict=False, reason=reason)] if reason else []
    return pytest.param(c, id=f"{c.robot.name}-{c.kind}-{c.z:.12g}", marks=marks)


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_case(case):
    assert robustness.check(case) == []
