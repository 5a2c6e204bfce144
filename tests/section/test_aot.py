"""The kernels compiled ahead of time (:mod:`cdpr_design.section.kernels.aot`).

Whole cross-sections and a volume traced with the ahead-of-time kernels equal, bit for
bit, those traced with numba's just-in-time kernels (the same sources), on real robots
and a perturbed 12-cable one; the argument conversion is checked against the pure-numpy
determinant of LAPACK (no shared code); a build from other sources is not loaded.  Skipped where
the extension is not built (``python -m cdpr_design.section.kernels.build``; the setup
of ``make test`` builds it).
"""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from cdpr_design import evaluate_workspace, library, rpy
from cdpr_design.orientations import orientation_set
from cdpr_design.section import kernels, trace_slice
from cdpr_design.section.kernels import aot
from cdpr_design.testing.robots import generic_robot

pytestmark = pytest.mark.skipif(not kernels.AHEAD, reason="kernels not compiled ahead")


def _jit(monkeypatch):
    """Swap the package's kernels for numba's just-in-time ones."""
    for name, (module, _) in aot.EXPORTS.items():
        jitted = getattr(importlib.import_module(f"{kernels.__name__}.{module}"), name)
        monkeypatch.setattr(kernels, name, jitted)


CASES = [
    ("IPAnema 2", lambda: library.load("IPAnema 2"), lambda: orientation_set("tilt:5"), 2.0),
    ("SEGESTA", lambda: library.load("SEGESTA"), lambda: rpy(0, 0, 0), None),
    ("EndlessZ", lambda: library.load("EndlessZ-PaperIAK2013"), lambda: rpy(3, 0, 0), None),
    ("perturbed m = 12", lambda: generic_robot(12), lambda: rpy(4.0, -3.0, 8.0), 3.0),
]


@pytest.mark.parametrize(
    "name, make_robot, make_R, z, prune",
    [c + (True,) for c in CASES] + [CASES[2] + (False,)],
    ids=[f"{c[0]}, candidates" for c in CASES] + [f"{CASES[2][0]}, every curve"],
)
def test_ahead_kernels_trace_the_jit_cross_sections(
    name, make_robot, make_R, z, prune, monkeypatch
):
    robot, R = make_robot(), make_R()
    z = float(np.mean(robot.base[:, 2])) if z is None else z
    ahead = trace_slice(robot, z, R, prune=prune)
    _jit(monkeypatch)
    jit = trace_slice(robot, z, R, prune=prune)
    assert ahead.area > 0
    assert ahead.area == jit.area
    assert [len(lp.arcs) for lp in ahead.loops] == [len(lp.arcs) for lp in jit.loops]
    assert [lp.hole for lp in ahead.loops] == [lp.hole for lp in jit.loops]


def test_ahead_kernels_give_the_jit_volume(monkeypatch):
    robot = library.load("IPAnema 2")
    ahead = evaluate_workspace(robot, tol=1e-4, margin_samples=0)
    _jit(monkeypatch)
    jit = evaluate_workspace(robot, tol=1e-4, margin_samples=0)
    assert ahead.volume > 100
    assert ahead.volume == jit.volume
    assert len(ahead.slices) == len(jit.slices)


def test_arguments_are_converted_to_the_compiled_types():
    """Integer and strided stacks give LAPACK's determinants (the extension itself reads
    only the item size, so these would be garbage unconverted)."""
    rng = np.random.default_rng(7)
    M = rng.integers(-5, 6, size=(20, 4, 4))
    assert np.allclose(kernels.det(M), np.linalg.det(M.astype(float)), rtol=1e-12, atol=1e-9)
    wide = rng.normal(size=(20, 4, 8))
    strided = wide[:, :, ::2]
    assert np.allclose(kernels.det(strided), np.linalg.det(strided), rtol=1e-10, atol=1e-12)
    with pytest.raises(TypeError, match="det: expected 1 arguments, got 2"):
        kernels.det(M, M)


def test_a_build_from_other_sources_is_not_loaded(monkeypatch):
    assert aot.load() is not None
    monkeypatch.setattr(aot, "source_hash", lambda: "0" * 64)
    assert aot.load() is None
