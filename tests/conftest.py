"""Shared test configuration: assertion rewriting for the helper modules, and a
deterministic hypothesis profile.

The checks of ``cdpr_design.testing`` and the helpers of ``tests/common.py`` are plain
modules, not test files: registering them has pytest rewrite their asserts (as in test
files), so that a failure shows the values compared.

``derandomize=True`` makes every run draw the same examples (like scipy's test
profile), so a failure reproduces and timings are stable; ``max_examples`` is kept
modest because some properties solve LPs.  Set ``HYPOTHESIS_PROFILE=thorough`` for a
longer randomised search.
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
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))
