"""The exact WFW gradients against central differences that differentiate nothing.

References: the capacity margin of :mod:`cdpr_design.wfw.capacity` (numpy QR, no term
code) for the facet terms' derivatives; the traced WFW areas and the WFW volumes for the
area and volume gradients, by central differences with their own error estimated from two
steps (Richardson).  Robots: IPAnema 2 (symmetric) and IPAnema 2 with seeded noise on every
anchor and attachment, with the example wrench set.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from cdpr_design import library
from cdpr_design.gradient import (
    _arc_nodes,
    facet_derivatives,
    wfw_area_gradient,
    wfw_volume_gradient,
)
from cdpr_design.wfw import WrenchSet, capacity_margin, trace_wfw_slice, wfw_volume
from cdpr_design.wfw.evaluate import arc_type
from tests.common import EXAMPLES

WRENCH = WrenchSet.from_toml(EXAMPLES / "wrench_set.toml")


@lru_cache(maxsize=None)
def robots():
    ref = library.load("IPAnema 2")
    rng = np.random.default_rng(7)
    noisy = ref.replace(
        base=ref.base + rng.normal(0.0, 0.05, ref.base.shape),
        platform=ref.platform + rng.normal(0.0, 0.01, ref.platform.shape),
        name="perturbed IPAnema 2",
    )
    return ref, noisy


def moved(robot, part: str, i: int, c: int, h: float):
    arr = getattr(robot, part).copy()
    arr[i, c] += h
    return robot.replace(**{part: arr})


def central(f, h: float) -> tuple[float, float]:
    """Central difference of f at 0 with step h and its error estimate (two steps)."""
    d1 = (f(h) - f(-h)) / (2 * h)
    d2 = (f(2 * h) - f(-2 * h)) / (4 * h)
    return d1, abs(d1 - d2) / 3


@pytest.mark.parametrize("which", [0, 1])
def test_facet_derivatives_match_central_differences_of_the_capacity_margin(which):
    robot = robots()[which]
    z = 2.5
    sl = trace_wfw_slice(robot, z, None, WRENCH)
    plane = sl.context
    L = plane.moment_scale
    arcs = [a for a in sl.arcs if a.kind == "facet"]
    assert arcs and sl.unclosed == 0
    for arc in arcs[:: max(1, len(arcs) // 4)]:
        nodes = _arc_nodes(plane, arc)
        xy = nodes[len(nodes) // 2, :2]  # inside the arc: its term is the margin's least there
        F, grad, dA, dB = facet_derivatives(plane, arc, xy[None])
        assert abs(F[0]) <= 1e-10 * plane.sc[2] * plane.size  # on the curve: F = 0 (t_scale)

        def margin(r, p=xy):
            return float(capacity_margin(r, [p[0], p[1], z], None, WRENCH, moment_scale=L)[0])

        for c in range(2):
            e = np.zeros(2)
            e[c] = 1.0
            fd, err = central(lambda h: margin(robot, xy + h * e), 1e-6)
            assert abs(grad[0, c] - fd) <= 4 * err + 1e-6 * np.abs(grad).max()
        for part, d in (("base", dA), ("platform", dB)):
            for i, c in ((0, 0), (3, 2), (5, 1), (6, 0)):
                fd, err = central(lambda h: margin(moved(robot, part, i, c, h)), 1e-6)
                assert abs(d[0, i, c] - fd) <= 4 * err + 1e-6 * np.abs(grad).max(), (part, i, c)


@pytest.mark.parametrize("which", [0, 1])
def test_wfw_area_gradient_matches_central_differences_of_areas(which):
    robot = robots()[which]
    z = 1.5
    ag = wfw_area_gradient(robot, z, None, WRENCH)
    assert ag.singular == 0
    assert ag.area == pytest.approx(trace_wfw_slice(robot, z, None, WRENCH).area, rel=1e-12)
    scale = max(np.abs(ag.base).max(), np.abs(ag.platform).max())
    for part, i, c in (("base", 0, 0), ("base", 5, 2), ("platform", 1, 1), ("platform", 6, 0)):
        fd, err = central(
            lambda h: trace_wfw_slice(moved(robot, part, i, c, h), z, None, WRENCH).area, 1e-5
        )
        # areas exact to ~1e-12 m²: 1e-7 of noise over the step
        assert abs(getattr(ag, part)[i, c] - fd) <= 4 * err + 1e-6 * scale, (part, i, c)


@pytest.mark.parametrize("which", [0, 1])
def test_wfw_volume_gradient_of_a_slab_matches_central_differences_of_volumes(which):
    """On a slab of one cross-section type the area is smooth in z: Gauss–Legendre on 12
    traced areas is its volume (checked against the evaluator's), and its central
    differences are the reference."""
    robot = robots()[which]
    slab = (1.5, 1.6)
    x, w = np.polynomial.legendre.leggauss(12)
    zs, ws = slab[0] + (x + 1) / 2 * (slab[1] - slab[0]), w / 2 * (slab[1] - slab[0])
    types = {arc_type(trace_wfw_slice(robot, z, None, WRENCH)) for z in (*slab, *zs)}
    assert len(types) == 1  # the premise: no kink of A(z) in the slab

    def volume(r):
        return float(sum(wk * trace_wfw_slice(r, z, None, WRENCH).area for z, wk in zip(zs, ws)))

    assert volume(robot) == pytest.approx(
        wfw_volume(robot, None, WRENCH, tol=1e-9, z_range=slab).volume, rel=1e-9
    )
    g = wfw_volume_gradient(robot, None, WRENCH, z_range=slab, tol=1e-8)
    assert g.volume == pytest.approx(volume(robot), rel=1e-9)
    scale = max(np.abs(g.base).max(), np.abs(g.platform).max())
    for part, i, c in (("base", 5, 2), ("platform", 1, 1)):
        fd, err = central(lambda h: volume(moved(robot, part, i, c, h)), 1e-4)
        assert abs(getattr(g, part)[i, c] - fd) <= 4 * err + 1e-6 * scale, (part, i, c)
