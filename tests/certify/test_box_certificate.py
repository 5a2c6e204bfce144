"""Certified task boxes: the Bernstein arithmetic, the proofs against dense point tests,
witnesses against the LP test, the largest scale against the sampled one, and bad input.

A proof is checked with the hyperplane point test (an independent reference implementation)
at random poses of the box; a witness with the LP test.
"""

from __future__ import annotations

import json
from math import comb

import numpy as np
import pytest

from cdpr_design import InputError, Robot, evaluate_workspace, library, rpy, wrench_closure
from cdpr_design.certify import bernstein, box_in_workspace, largest_certified_scale
from cdpr_design.io import load_robot
from cdpr_design.orientations import orientation_set
from tests.common import DATA, EXAMPLES, assert_bad_input
from tests.common import run_cli as run

XL_LASER = (
    DATA
    / "peers"
    / "caspr"
    / "indev_models"
    / "CUHK"
    / "PoCaBot_family"
    / "XL_Laser"
    / "XL_Laser_cables.xml"
)
TASK_BOX = [-1.0, 1.0, -0.8, 0.8, 1.5, 3.0]  # studies/interference_free_wfw.toml's


def wirex_ipanema_1() -> Robot:
    """WireX's IPAnema 1 design: frame 4 x 3 x 2 m, cables i and i + 4 share an attachment.
    Its WCW is the box of the points A_i - b_i: x in +-1.94, y in +-1.44, z in [0, 2]."""
    corners = np.array([[-2, 1.5], [2, 1.5], [2, -1.5], [-2, -1.5]])
    base = np.vstack(
        [np.column_stack([corners, np.full(4, 2.0)]), np.column_stack([corners, np.zeros(4)])]
    )
    attach = np.array([[-0.06, 0.06, 0], [0.06, 0.06, 0], [0.06, -0.06, 0], [-0.06, -0.06, 0]] * 2)
    return Robot(base=base, platform=attach, name="IPAnema 1 (WireX)")


def perturbed(name: str, seed: int, size: float = 0.05) -> Robot:
    r = library.load(name)
    rng = np.random.default_rng(seed)
    return Robot(
        base=r.base + rng.uniform(-size, size, r.base.shape),
        platform=r.platform + rng.uniform(-size / 5, size / 5, r.platform.shape),
        name=f"{r.name} perturbed",
    )


# -- Bernstein arithmetic ---------------------------------------------------------------------


def _cubic(rng):
    """A random polynomial of total degree 3 in (x, y, z), as a function."""
    terms = [(i, j, k) for i in range(4) for j in range(4) for k in range(4) if i + j + k <= 3]
    c = rng.normal(size=len(terms))
    return lambda p: sum(
        ck * p[..., 0] ** i * p[..., 1] ** j * p[..., 2] ** k for ck, (i, j, k) in zip(c, terms)
    )


def _bernstein_value(coefficients, lo, hi, p):
    """The Bernstein form at p, summed from the basis written out here."""
    t = (p - lo) / (hi - lo)
    basis = [
        np.array([comb(3, k) * t[..., a] ** k * (1 - t[..., a]) ** (3 - k) for k in range(4)])
        for a in range(3)
    ]
    return np.einsum("ijk,i...,j...,k...->...", coefficients, *basis)


def test_bernstein_form_reproduces_the_cubic_and_bounds_it():
    rng = np.random.default_rng(0)
    f = _cubic(rng)
    lo, hi = np.array([-1.0, 0.5, 2.0]), np.array([0.5, 2.0, 2.25])
    coefficients = bernstein.from_values(f(bernstein.grid(lo, hi)))
    p = rng.uniform(lo, hi, size=(2000, 3))
    np.testing.assert_allclose(
        _bernstein_value(coefficients, lo, hi, p), f(p), rtol=1e-10, atol=1e-10
    )
    low, high = bernstein.bounds(coefficients)
    assert low <= f(p).min() and f(p).max() <= high


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_split_gives_the_coefficients_of_each_half(axis):
    rng = np.random.default_rng(axis)
    f = _cubic(rng)
    lo, hi = np.array([0.0, -1.0, 1.0]), np.array([1.0, 1.0, 4.0])
    mid = (lo + hi) / 2
    lower, upper = bernstein.split(bernstein.from_values(f(bernstein.grid(lo, hi))), axis)
    hi_low, lo_up = hi.copy(), lo.copy()
    hi_low[axis], lo_up[axis] = mid[axis], mid[axis]
    np.testing.assert_allclose(
        lower, bernstein.from_values(f(bernstein.grid(lo, hi_low))), atol=1e-9
    )
    np.testing.assert_allclose(
        upper, bernstein.from_values(f(bernstein.grid(lo_up, hi))), atol=1e-9
    )


# -- proofs and witnesses ---------------------------------------------------------------------


def _assert_sound(robot, box, R, cert, rng, n=2000):
    if cert.status == "inside":
        lo, hi = np.asarray(box)[0::2], np.asarray(box)[1::2]
        corners = np.array(
            [[a, b, c] for a in (lo[0], hi[0]) for b in (lo[1], hi[1]) for c in (lo[2], hi[2])]
        )
        p = np.vstack([rng.uniform(lo, hi, size=(n, 3)), corners])
        assert wrench_closure(robot, p, R, method="hyperplane").all(), (robot.name, box)
    elif cert.status == "outside":
        w = cert.witness
        assert np.all(w >= np.asarray(box)[0::2] - 1e-12) and np.all(
            w <= np.asarray(box)[1::2] + 1e-12
        )
        assert not wrench_closure(robot, w, R, method="lp")[0]


ROBOTS = {
    "IPAnema 2": lambda: library.load("IPAnema 2"),
    "SEGESTA": lambda: library.load("SEGESTA"),
    "IPAnema 1 (WireX)": wirex_ipanema_1,
    "IPAnema 2 perturbed": lambda: perturbed("IPAnema 2", 3),
    "XL_Laser darwin_model": lambda: load_robot(f"{XL_LASER}#darwin_model"),
}


@pytest.mark.parametrize("name", ROBOTS)
def test_random_boxes_proofs_hold_and_witnesses_are_outside(name):
    robot = ROBOTS[name]()
    rng = np.random.default_rng(7)
    frame = robot.frame_box
    seen = {"inside": 0, "outside": 0, "undecided": 0}
    for k in range(24):
        c = rng.uniform(frame[0], frame[1])
        h = rng.uniform(0.02, 0.25, 3) * (frame[1] - frame[0])
        box = np.column_stack([np.maximum(c - h, frame[0]), np.minimum(c + h, frame[1])]).reshape(
            -1
        )
        R = rpy(*rng.uniform(-8, 8, 3)) if k % 2 else np.eye(3)
        cert = box_in_workspace(robot, box, R)
        seen[cert.status] += 1
        _assert_sound(robot, box, R, cert, rng)
    assert seen["inside"] and seen["outside"], seen  # both answers were exercised


def test_ipanema_2_task_box_is_proven_inside_for_the_tilt_set():
    robot = library.load("IPAnema 2")
    cert = box_in_workspace(robot, TASK_BOX, "tilt:10")
    assert cert.status == "inside" and cert.witness is None and len(cert.undecided) == 0
    rng = np.random.default_rng(1)
    for R in orientation_set("tilt:10"):
        _assert_sound(robot, TASK_BOX, R, cert, rng, n=1000)


def test_box_shaped_workspace_of_shared_attachments():
    """WireX's IPAnema 1 design: its WCW is a box, so a box inset from its faces is proven
    inside, and one that crosses a face is not (its witness lies beyond the face)."""
    robot = wirex_ipanema_1()
    inside = box_in_workspace(robot, [-1.93, 1.93, -1.43, 1.43, 0.01, 1.99])
    assert inside.status == "inside"
    crossing = box_in_workspace(robot, [-1.0, 1.96, -1.0, 1.0, 0.5, 1.5])
    assert crossing.status == "outside" and crossing.witness[0] > 1.94
    touching = box_in_workspace(robot, [-1.0, 1.94, -1.0, 1.0, 0.5, 1.5], levels=3)
    assert touching.status != "inside"  # the face itself is not in the WCW's interior


def test_largest_certified_scale_agrees_with_the_sampled_one():
    robot = library.load("IPAnema 2")
    ws = evaluate_workspace(robot, tol=1e-4, task_box=TASK_BOX, margin_samples=0)
    step = 1e-3
    scale, cert = largest_certified_scale(robot, TASK_BOX, step=step, upper=2 * ws.task_box_scale)
    assert cert is not None and cert.inside
    assert scale <= ws.task_box_scale * (1 + 1e-9) + 1e-9
    assert ws.task_box_scale - scale <= 2 * step * max(1.0, ws.task_box_scale)
    # just past the proven scale, a pose of the box is outside (checked by the LP test)
    c, h = (
        np.array(TASK_BOX[0::2]) / 2 + np.array(TASK_BOX[1::2]) / 2,
        (np.array(TASK_BOX[1::2]) - TASK_BOX[0::2]) / 2,
    )
    beyond = np.column_stack([c - (scale + 3 * step) * h, c + (scale + 3 * step) * h]).reshape(-1)
    assert box_in_workspace(robot, beyond).status == "outside"


@pytest.mark.parametrize(
    "box, fragment",
    [
        ([1, -1, 0, 1, 2, 3], "xmin 1 > xmax -1"),
        ([-1, 1, -1, 1, 2, 9], "leaves the robot's frame, grown by the platform's radius"),
        ([-1, 1, -1, 1, 2], "six"),
        ([-1, 1, -1, 1, 2, float("nan")], "finite"),
    ],
)
def test_bad_boxes_are_refused(box, fragment):
    with pytest.raises(InputError, match=fragment):
        box_in_workspace(library.load("IPAnema 2"), box)


# -- command line -----------------------------------------------------------------------------


def test_check_box_command(capsys):
    code, out, _ = run(capsys, "check", "IPAnema-2", "--box", *TASK_BOX, "--rpy", "0", "0", "10")
    assert code == 0 and "proven inside" in out
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", -3.9, 3.9, -0.8, 0.8, 1.5, 3, "--json"
    )
    data = json.loads(out)["box_certificate"]
    assert code == 0 and data["status"] == "outside" and len(data["witness"]) == 3
    assert not wrench_closure(library.load("IPAnema 2"), data["witness"], method="lp")[0]
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", *TASK_BOX, "--orientations", "tilt:10", "--json"
    )
    assert code == 0 and json.loads(out)["box_certificate"]["status"] == "inside"


def test_check_box_json_contract_and_ranges(capsys):
    """`check --box --json` prints certificate ("inside", "not_inside", "undecided"), witness,
    undecided_boxes, sub_boxes and seconds at the top level; --tilt-range proves a range and
    --wrench-set the WFW, each witness confirmed by the LP."""
    robot = library.load("IPAnema 2")
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", -3.9, 3.9, -0.8, 0.8, 1.5, 3, "--json"
    )
    data = json.loads(out)
    assert code == 0 and data["certificate"] == "not_inside" and data["undecided_boxes"] == []
    assert data["witness"] == data["box_certificate"]["witness"] and data["sub_boxes"] >= 1
    assert data["seconds"] > 0 and data["workspace"] == "wrench-closure"
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", -2.5, 2.5, -2, 2, 1, 4, "--tilt-range", "y", 0, 45,
        "--json",
    )  # fmt: skip
    data = json.loads(out)
    angle = data["box_certificate"]["witness_angle"]
    assert data["certificate"] == "not_inside" and 0 <= angle <= 45
    R = _rotation([0, 1, 0], angle)
    assert not wrench_closure(robot, data["witness"], R, method="lp")[0]
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", *TASK_BOX, "--tilt-range", "x", -10, 10
    )
    assert code == 0 and "proven inside the wrench-closure workspace" in out
    assert "tilted by -10..10 deg about x" in out
    wrenches = EXAMPLES / "wrench_set.toml"
    code, out, _ = run(
        capsys, "check", "IPAnema-2", "--box", -0.5, 0.5, -0.4, 0.4, 2, 2.75, "--wrench-set",
        wrenches, "--json",
    )  # fmt: skip
    data = json.loads(out)
    assert code == 0 and data["certificate"] == "inside" and data["workspace"] == "wrench-feasible"


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--box", 1, -1, -1, 1, 2, 3], "--box: xmin 1 > xmax -1"),
        (["--box", -1, 1, -1, 1, 2, 3, "--tilt-range", "w", 0, 3], "--tilt-range: AXIS"),
        (["--box", -1, 1, -1, 1, 2, 3, "--tilt-range", "x", "a", 3], "--tilt-range: expected"),
        (["--box", -1, 1, -1, 1, 2, 3, "--tilt-range", "x", 5, 3], "-90 <= lo <= hi <= 90"),
        (["--pose", 0, 0, 3, "--tilt-range", "x", 0, 3], "go with --box"),
        (["--box", -1, 1, -1, 1, 2, 9], "--box: the box leaves the robot's frame"),
        (["--box", -1, 1, -1, 1, 2, 3, "--pose", 0, 0, 3], "exactly one of"),
        (["--box", -1, 1, -1, 1, 2, 3, "--box-levels", -1], "--box-levels"),
        (["--pose", 0, 0, 3, "--box-levels", 2], "go with --box"),
    ],
)
def test_check_box_bad_input(capsys, argv, fragment):
    code, out, err = run(capsys, "check", "IPAnema-2", *argv)
    assert_bad_input(code, out, err, fragment)


# -- continuous tilt ranges -------------------------------------------------------------------
def _rotation(axis, angle_deg):
    """Rot(axis, angle) by Rodrigues' formula, written out here."""
    e = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    t = np.radians(angle_deg)
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def test_tilted_minors_are_polynomials_of_degree_12_in_tau():
    """Scaled by (1 + tau^2) per column, the minors over a tilt range are (1 + tau^2)^6 times
    the plain ones at Rot(e, 2 atan tau) R0, and the Bernstein form of degrees (3, 3, 3, 12)
    built from the grid reproduces them anywhere in the (position, tau) box."""
    from cdpr_design.certify.closure import _as_tilt, _minors, _plan

    robot = perturbed("IPAnema 2", 4)
    R0 = rpy(3, -4, 5)
    tilt = _as_tilt(([0.3, 0.5, 0.8], -25, 35), robot, R0)
    sixes = _plan(robot.m)[0]
    lo, hi = np.array([-0.5, -0.4, 2.0, tilt.tau[0]]), np.array([0.6, 0.3, 3.0, tilt.tau[1]])
    degrees = (3, 3, 3, 12)
    values, _ = _minors(robot, bernstein.grid(lo, hi, degrees).reshape(-1, 4), R0, sixes, tilt)
    coefficients = bernstein.from_values(values.T.reshape(len(sixes), 4, 4, 4, 13), degrees)
    rng = np.random.default_rng(3)
    for node in rng.uniform(lo, hi, size=(5, 4)):
        R = _rotation([0.3, 0.5, 0.8], np.degrees(2 * np.arctan(node[3]))) @ R0
        l = robot.base - node[:3] - robot.platform @ R.T
        W = np.hstack([l, np.cross(robot.platform @ R.T, l) / robot.platform_scale])
        plain = np.linalg.det(W[sixes]) * (1 + node[3] ** 2) ** 6
        t = (node - lo) / (hi - lo)
        basis = [
            np.array([comb(n, k) * t[a] ** k * (1 - t[a]) ** (n - k) for k in range(n + 1)])
            for a, n in enumerate(degrees)
        ]
        form = np.einsum("sijkl,i,j,k,l->s", coefficients, *basis)
        np.testing.assert_allclose(form, plain, rtol=1e-7, atol=1e-9 * np.abs(plain).max())


TILT_ROBOTS = {
    "IPAnema 2 perturbed": lambda: perturbed("IPAnema 2", 3),
    "SEGESTA": lambda: library.load("SEGESTA"),
}


@pytest.mark.parametrize("name", TILT_ROBOTS)
def test_tilt_range_proofs_hold_and_witnesses_are_outside(name):
    """Random boxes and ranges: a proof holds at random (position, angle) pairs of the box
    and the range (hyperplane test); a witness is outside by the LP at its own angle."""
    robot = TILT_ROBOTS[name]()
    rng, check = np.random.default_rng(5), np.random.default_rng(6)
    frame = robot.frame_box
    seen = {"inside": 0, "outside": 0, "undecided": 0}
    width = frame[1] - frame[0]
    for k in range(10):
        c = rng.uniform(frame[0] + 0.3 * width, frame[1] - 0.3 * width)
        h = rng.uniform(0.02, 0.15, 3) * width
        box = np.column_stack([np.maximum(c - h, frame[0]), np.minimum(c + h, frame[1])])
        box = box.reshape(-1)
        axis = rng.normal(size=3)
        lo = rng.uniform(-25, 10)
        span = (axis, lo, lo + rng.uniform(2, 25))
        cert = box_in_workspace(robot, box, tilt=span)
        seen[cert.status] += 1
        if cert.status == "inside":
            for angle in check.uniform(span[1], span[2], 12):
                p = check.uniform(box[0::2], box[1::2], size=(200, 3))
                R = _rotation(axis, angle)
                assert wrench_closure(robot, p, R, method="hyperplane").all(), (box, angle)
        elif cert.status == "outside":
            assert span[1] - 1e-9 <= cert.witness_angle <= span[2] + 1e-9
            R = _rotation(axis, cert.witness_angle)
            assert not wrench_closure(robot, cert.witness, R, method="lp")[0]
    assert seen["inside"] and seen["outside"], seen


def test_a_range_of_one_angle_is_that_orientation():
    robot = library.load("IPAnema 2")
    for box in (TASK_BOX, [-3.0, 3.0, -2.5, 2.5, 1.0, 4.0]):
        one = box_in_workspace(robot, box, _rotation([1, 0, 0], 12.0))
        span = box_in_workspace(robot, box, tilt=("x", 12.0, 12.0))
        assert one.status == span.status


@pytest.mark.parametrize(
    "tilt, fragment",
    [
        (("w", 0, 10), "axis must be x, y, z"),
        (([0, 0, 0], 0, 10), "nonzero 3-vector"),
        (("x", 10, 0), "-90 <= lo <= hi <= 90"),
        (("x", 0, 120), "-90 <= lo <= hi <= 90"),
        (("x", 0), "expected \\(axis, lo, hi\\)"),
    ],
)
def test_bad_tilt_ranges_are_refused(tilt, fragment):
    with pytest.raises(InputError, match=fragment):
        box_in_workspace(library.load("IPAnema 2"), TASK_BOX, tilt=tilt)
