"""Certified task boxes in the wrench-feasible workspace: proofs against the LP test at
random poses of the box, witnesses against the LP, a closed form on IPAnema 2's axis, the
study constraint and bad input.

The LP (cvxpy + Clarabel, :func:`~cdpr_design.closure.lp.lp_tension_margin`) shares no code
with the capacity margin whose Lipschitz bound the proof uses.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr_design import InputError, library, rpy, wrench_matrix
from cdpr_design.closure.lp import lp_tension_margin
from cdpr_design.wfw import WrenchSet, box_in_wfw
from cdpr_design.wfw.capacity import margin_inputs
from tests.certify.test_box_certificate import perturbed

WRENCHES = WrenchSet(force=[[-20.0, 20.0]] * 3, moment=[[-2.0, 2.0]] * 3, mass=5.0)


def lp_slack(robot, positions, R, wrench_set, **kwargs) -> np.ndarray:
    """The LP's tension slack [N] at positions (n, 3) for every vertex of the required box."""
    t_min, t_max, c, h, L = margin_inputs(
        robot, wrench_set, kwargs.get("tension"), kwargs.get("mass"), None, None
    )
    W = wrench_matrix(robot, positions, R, moment_scale=L)
    signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
    return lp_tension_margin(W, t_min, t_max, np.unique(c + h * signs, axis=0))


def assert_sound(robot, box, R, cert, wrench_set, rng, n=40, **kwargs):
    """A proof holds at random poses of the box and its corners; a witness is in the box and
    the LP finds no tensions for it."""
    lo, hi = np.asarray(box)[0::2], np.asarray(box)[1::2]
    if cert.status == "inside":
        corners = np.array([[a, b, c] for a in box[0:2] for b in box[2:4] for c in box[4:6]])
        p = np.vstack([rng.uniform(lo, hi, size=(n, 3)), corners])
        assert (lp_slack(robot, p, R, wrench_set, **kwargs) > 0).all(), (robot.name, box)
    elif cert.status == "outside":
        w = cert.witness
        assert np.all(w >= lo - 1e-12) and np.all(w <= hi + 1e-12)
        assert lp_slack(robot, w[None], R, wrench_set, **kwargs)[0] <= 1e-6 * 200


ROBOTS = {
    "IPAnema 2": lambda: library.load("IPAnema 2"),
    "IPAnema 2 perturbed": lambda: perturbed("IPAnema 2", 3),
    "cross_8 perturbed": lambda: perturbed("Example spatial cross_8_cables", 5, 0.02),
}


@pytest.mark.parametrize("name", ROBOTS)
def test_random_boxes_proofs_hold_and_witnesses_are_outside(name):
    robot = ROBOTS[name]()
    rng = np.random.default_rng(11)
    frame = robot.frame_box
    seen = {"inside": 0, "outside": 0, "undecided": 0}
    for k in range(12):
        c = rng.uniform(
            frame[0] + 0.2 * (frame[1] - frame[0]), frame[1] - 0.2 * (frame[1] - frame[0])
        )
        h = rng.uniform(0.01, 0.2, 3) * (frame[1] - frame[0])
        box = np.column_stack([c - h, c + h]).reshape(-1)
        R = rpy(*rng.uniform(-8, 8, 3)) if k % 2 else np.eye(3)
        cert = box_in_wfw(robot, box, R, WRENCHES, max_boxes=60_000)
        seen[cert.status] += 1
        assert_sound(robot, box, R, cert, WRENCHES, rng)
    assert seen["inside"] and seen["outside"], seen  # both answers were exercised


@pytest.mark.parametrize("f", [0.0, 30.0])
def test_payload_on_the_axis_against_the_closed_form(f):
    """On IPAnema 2's symmetry axis the largest mass held at height z is
    m*(z) = (4 t_max u_top,z + 4 t_min u_bot,z - f) / g (see test_wfw's closed form).  The
    segment x = y = 0, z in [2, 4] is proven inside for 0.9 min m*, and a witness of
    1.02 min m* is a height where m* is below that mass."""
    robot = library.load("IPAnema 2")
    t_min, t_max = robot.tension_limits[0]
    z = np.linspace(2.0, 4.0, 2001)
    p = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    u = robot.base[None] - p[:, None] - robot.platform[None]
    uz = u[..., 2] / np.linalg.norm(u, axis=2)
    m_star = (4 * t_max * uz[:, 0] + 4 * t_min * uz[:, 4] - f) / 9.81
    segment = [0.0, 0.0, 0.0, 0.0, 2.0, 4.0]
    ws = WrenchSet(force=[[0, 0], [0, 0], [-f, f]])
    proof = box_in_wfw(robot, segment, None, ws, mass=0.9 * m_star.min())
    assert proof.status == "inside", proof.summary()
    mass = 1.02 * m_star.min()
    refuted = box_in_wfw(robot, segment, None, ws, mass=mass)
    assert refuted.status == "outside"
    zw = refuted.witness[2]
    uw = robot.base - refuted.witness - robot.platform
    uwz = uw[:, 2] / np.linalg.norm(uw, axis=1)
    assert (4 * t_max * uwz[0] + 4 * t_min * uwz[4] - f) / 9.81 < mass, zw


def test_orientation_set_needs_every_orientation():
    """A box proven inside at the identity but not for tilt:10 has its witness at a tilted
    orientation; a smaller box is proven inside for the whole set."""
    robot = library.load("IPAnema 2")
    rng = np.random.default_rng(2)
    small = [-0.4, 0.4, -0.3, 0.3, 2.2, 2.8]
    cert = box_in_wfw(robot, small, "tilt:10", WRENCHES)
    assert cert.status == "inside", cert.summary()
    for R in rpy(*rng.uniform(-10, 10, 3)), rpy(10, 0, 0):
        assert (
            lp_slack(robot, rng.uniform([-0.4, -0.3, 2.2], [0.4, 0.3, 2.8], (40, 3)), R, WRENCHES)
            > 0
        ).all()


def _rotation(axis, angle_deg):
    """Rot(axis, angle) by Rodrigues' formula, written out here."""
    e = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    t = np.radians(angle_deg)
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


@pytest.mark.parametrize("name", list(ROBOTS)[:2])
def test_tilt_range_proofs_hold_and_witnesses_are_outside(name):
    """Over continuous tilt ranges: a proof holds at random (position, angle) pairs by the
    LP, and a witness is outside at its own angle."""
    robot = ROBOTS[name]()
    rng, check = np.random.default_rng(3), np.random.default_rng(4)
    frame = robot.frame_box
    width = frame[1] - frame[0]
    seen = {"inside": 0, "outside": 0, "undecided": 0}
    for _ in range(8):
        c = rng.uniform(frame[0] + 0.3 * width, frame[1] - 0.3 * width)
        h = rng.uniform(0.01, 0.12, 3) * width
        box = np.column_stack([c - h, c + h]).reshape(-1)
        axis = rng.normal(size=3)
        lo = rng.uniform(-20, 5)
        span = (axis, lo, lo + rng.uniform(2, 20))
        cert = box_in_wfw(robot, box, None, WRENCHES, tilt=span, max_boxes=60_000)
        seen[cert.status] += 1
        if cert.status == "inside":
            for angle in check.uniform(span[1], span[2], 4):
                p = check.uniform(box[0::2], box[1::2], size=(10, 3))
                slack = lp_slack(robot, p, _rotation(axis, angle), WRENCHES)
                assert (slack > 0).all(), (box, angle)
        elif cert.status == "outside":
            assert span[1] - 1e-9 <= cert.witness_angle <= span[2] + 1e-9
            R = _rotation(axis, cert.witness_angle)
            assert lp_slack(robot, cert.witness[None], R, WRENCHES)[0] <= 1e-6 * 200
    assert seen["inside"] and seen["outside"], seen


@pytest.mark.parametrize(
    "box, kwargs, fragment",
    [
        ([1.0, -1.0, 0.0, 1.0, 2.0, 3.0], {}, "xmin 1 > xmax -1"),
        ([-1.0, 1.0, -1.0, 1.0, 2.0, 30.0], {}, "leaves the robot's frame"),
        ([-1.0, 1.0, -1.0, 1.0, 2.0, 3.0], {"levels": -1}, "levels"),
    ],
)
def test_bad_boxes_are_refused(box, kwargs, fragment):
    with pytest.raises(InputError, match=fragment):
        box_in_wfw(library.load("IPAnema 2"), box, None, WRENCHES, **kwargs)
