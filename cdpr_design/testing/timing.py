"""Timing helpers of the benchmark scripts: medians over repeats and the machine's label."""

from __future__ import annotations

import platform
import statistics
import time

__all__ = ["median_time", "machine_label"]


def median_time(fn, repeats: int):
    """(median seconds of ``repeats`` calls of ``fn()``, the last call's result)."""
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def machine_label() -> str:
    """Host, processor and Python version, for a benchmark's output."""
    return (
        f"{platform.node()} {platform.processor() or platform.machine()}, Python "
        f"{platform.python_version()}"
    )
