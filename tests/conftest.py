"""Shared test configuration: assertion rewriting for the helper modules, hypothesis
profiles, and the artificial load of the fault tests.

The checks of ``cdpr_design.testing`` and the helpers of ``tests/common.py`` are plain
modules, not test files: registering them has pytest rewrite their asserts (as in test
files), so that a failure shows the values compared.

``derandomize=True`` makes every run draw the same examples (like scipy's test
profile), so a failure reproduces and timings are stable; ``max_examples`` is kept
modest because some properties solve LPs.  Set ``HYPOTHESIS_PROFILE=thorough`` for a
longer randomised search, or ``--hypothesis-profile fuzz`` for the file fuzzers' long run
(10,000 random cases each, ``tests/cli/test_fuzz_files.py``).

``--artificial-load`` (or ``CDPR_TEST_LOAD=1``) runs every test marked ``faults`` with a
process spinning on each core beside it (:func:`tests.common.artificial_load`): the fault
tests must wait on states, never on time, and so pass on a loaded machine too.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

pytest.register_assert_rewrite("cdpr_design.testing", "tests.common")

settings.register_profile(
    "deterministic",
    derandomize=True,
    max_examples=25,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("thorough", max_examples=500, deadline=None)
settings.register_profile(
    "fuzz",
    max_examples=10_000,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))


def pytest_addoption(parser):
    parser.addoption(
        "--artificial-load",
        action="store_true",
        default=bool(os.environ.get("CDPR_TEST_LOAD")),
        help="run the tests marked 'faults' beside a process spinning on each core",
    )


@pytest.fixture(autouse=True)
def _fault_load(request):
    """A spinning process per core around each test marked ``faults``, with --artificial-load."""
    if request.node.get_closest_marker("faults") is None or not request.config.getoption(
        "--artificial-load"
    ):
        yield
        return
    from tests.common import artificial_load

    with artificial_load():
        yield
