"""Workspace volumes against Monte Carlo estimates that share no code with the tracer.

The references classify uniform samples with the Theorem-1 hyperplane test (cdpr_design.
closure.hyperplane), not the null-space test the tracer uses for its cells.
"""

import numpy as np
import pytest

from cdpr_design import evaluate_workspace, library, rpy, wrench_closure


def monte_carlo(robot, rotations, n, seed=0):
    """Volume of the set {p : p in the WCW for every rotation}, and its standard error."""
    rng = np.random.default_rng(seed)
    a = np.concatenate([robot.base - robot.platform @ R.T for R in rotations])
    lo, hi = a.min(axis=0), a.max(axis=0)
    p = rng.uniform(lo, hi, size=(n, 3))
    inside = np.ones(n, dtype=bool)
    for R in rotations:
        inside &= wrench_closure(robot, p, R, method="hyperplane")
    box = float(np.prod(hi - lo))
    frac = inside.mean()
    return frac * box, box * np.sqrt(frac * (1 - frac) / n)


@pytest.mark.parametrize(
    "name, angles", [("IPAnema 2", (0, 0, 0)), ("Example spatial cross_8_cables", (5, -4, 8))]
)
def test_volume_matches_monte_carlo(name, angles):
    robot = library.load(name)
    R = rpy(*angles)
    ws = evaluate_workspace(robot, R, tol=1e-4, margin_samples=0)
    v_mc, sigma = monte_carlo(robot, [R], 60_000)
    assert ws.volume > 0
    assert abs(ws.volume - v_mc) <= 4 * sigma + 1e-4 * ws.volume


def test_orientation_set_volume_matches_monte_carlo():
    robot = library.load("Example spatial cross_8_cables")
    ws = evaluate_workspace(robot, "tilt:5", tol=1e-3, margin_samples=0, orientation_volumes=True)
    Rs = ws.orientations
    assert len(Rs) == 7
    v_mc, sigma = monte_carlo(robot, Rs, 20_000, seed=1)
    # the set's cross-sections are exact (arcs of the union of the 7 orientations' curves)
    assert abs(ws.volume - v_mc) <= 4 * sigma + 1e-3 * ws.volume
    assert ws.volume <= ws.orientation_volumes.min() * (1 + 1e-9)
