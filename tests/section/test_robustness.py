"""The robustness harness's 200-case subset (benchmarks/robustness.py runs the full set).

Designs from the three studies' spaces, library robots and perturbed robots, at flat
faces ±1e-9 .. 1e-3 m, the ends of the z bound and of the z-extent, and uniform heights;
each traced cross-section must raise nothing, warn nothing, be finite, close all its
loops and have its area within the error of a point-test grid (no shared code).
"""

import pytest

from cdpr_design import library
from cdpr_design.testing.cases import Case, cases
from cdpr_design.testing.harness import check

CASES = cases(200, seed=11)


def test_the_subset_covers_the_probed_heights():
    kinds = {c.kind for c in CASES}
    sources = {c.source.split()[0] for c in CASES}
    assert len(CASES) == 200 and {"face", "end", "extent", "uniform"} <= kinds
    assert {"library", "perturbed", "study"} <= sources


#: Open tracer bugs of the subset, (robot name, rpy, z) -> reason: none at present.
OPEN: dict = {}


def _param(c):
    reason = OPEN.get((c.robot.name, c.rpy, c.z))
    marks = [pytest.mark.xfail(strict=False, reason=reason)] if reason else []
    return pytest.param(c, id=f"{c.robot.name}-{c.kind}-{c.z:.12g}", marks=marks)


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_a_harness_case_traces_without_a_problem(case):
    assert check(case) == []


#: Cases of the full harness (benchmarks/robustness.py, seed 0) where two vertices of one
#: cluster lie 3e-11 .. 7e-11 apart (local units), below the tracer's resolution: their
#: loops must still close.
CLUSTER_CASES = [
    ("EndlessZ-PaperIAK2013", (10.0, -10.0, 10.0), 0.02604969178863229, "extent"),
    ("IPAnema 1 IROS_CASPR_2016", (0.0, 0.0, 0.0), 4.749999999, "face"),
    ("IPAnema 2 IROS_CASPR_2016", (0.0, 0.0, 0.0), 4.749999999, "face"),
]


@pytest.mark.parametrize("name, angles, z, kind", CLUSTER_CASES)
def test_vertices_of_one_cluster_closer_than_the_resolution_close_their_loop(
    name, angles, z, kind
):
    case = Case("library", library.load(name), angles, z, kind)
    assert check(case) == []
