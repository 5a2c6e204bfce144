"""Changes of topology predicted in space (section/critical.py, workspace/events.py).

The predicted points are checked with the null-space point test (``wrench_closure``),
which shares nothing with the fitted minors and Newton that predict them; the
evaluator's use of them is checked by what it costs and by its volume.
"""

from functools import partial

import numpy as np

from cdpr_design import evaluate_workspace, trace_slice, wrench_closure
from cdpr_design.section.critical import vanishing_point
from cdpr_design.testing.robots import perturbed_robot
from cdpr_design.workspace.events import critical_points
from cdpr_design.workspace.records import record

IDENTITY = np.eye(3)[None]


def predicted(robot, z: float) -> list:
    return critical_points(
        record(0, trace_slice(robot, z, prune=True)), partial(vanishing_point, robot, IDENTITY)
    )


def inside_near(robot, p, dz: float, half: float, n: int = 201) -> int:
    """Positions of an n x n grid of half-width ``half`` [m] about p's (x, y), at p_z + dz,
    inside the WCW."""
    g = np.linspace(-half, half, n)
    X, Y = np.meshgrid(p[0] + g, p[1] + g)
    return int(
        wrench_closure(
            robot, np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, p[2] + dz)])
        ).sum()
    )


def test_the_crossed_robot_s_workspace_begins_at_the_vertex_its_lowest_loop_predicts():
    """The perturbed crossed robot's WCW starts at a vertex of three minors' surfaces near
    z = -0.045 m: from the single loop traced at z = -0.0157 (the evaluator's scan
    level above it) the loop's curves meet at p.  The point test finds no position
    within 5 cm of p 1e-5 m below it, and positions 1e-5 m above (the new loop is
    ~6e-4 m across there, p at its corner)."""
    robot = perturbed_robot()
    points = [p for p in predicted(robot, -0.0157) if -0.05 < p[2] < -0.04]
    assert len(points) == 1, points
    p = points[0]
    assert inside_near(robot, p, -1e-5, 0.05) == 0 and inside_near(robot, p, -1e-5, 0.002) == 0
    assert inside_near(robot, p, 1e-5, 0.002) > 50


def test_two_loops_of_the_crossed_robot_merge_where_they_are_predicted_to_touch():
    """At z = -0.0415 m the cross-section has two loops, one loop 0.03 m higher: where the
    curves at their nearest points touch (f_1 = f_2 = 0, parallel gradients in the
    plane), the point test is outside 1e-6 m below and inside 1e-6 m above: the neck
    of the merged loop."""
    robot = perturbed_robot()
    assert len(trace_slice(robot, -0.0415, prune=True).loops) == 2
    points = [p for p in predicted(robot, -0.0415) if -0.0415 < p[2] < -0.0157]
    assert points
    p = min(points, key=lambda p: p[2])
    below, above = (
        wrench_closure(robot, np.array([[p[0], p[1], p[2] + d]]))[0] for d in (-1e-6, 1e-6)
    )
    assert not below and above, (p, below, above)


def test_predicted_changes_spare_the_evaluator_bisections():
    """The crossed robot at tol 1e-4 brackets its 8 changes of topology (ends of the
    z-extent, loops appearing and merging) by probing either side of the predicted
    heights, in fewer cross-sections than bisection alone needs.  The volume stays
    within its error estimate of the tol 1e-8 value (0.7367097769 m³, two quadrature
    rules agreeing to 5e-10)."""
    w = evaluate_workspace(perturbed_robot(), tol=1e-4, margin_samples=0)
    assert w.evaluations <= 185, w.evaluations
    assert abs(w.volume - 0.7367097769) <= w.volume_error, (w.volume, w.volume_error)
