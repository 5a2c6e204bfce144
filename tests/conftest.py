"""Shared test configuration: a deterministic hypothesis profile.

``derandomize=True`` makes every run draw the same examples (like scipy's test
profile), so a failure reproduces and timings are stable; ``max_examples`` is kept
modest because some properties solve LPs.  Set ``HYPOTHESIS_PROFILE=thorough`` for a
longer randomised search.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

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
