"""Tolerance-robust volumes: the first-order inset against the intersection of the
extreme robots' exact cross-sections, and the guaranteed volume against robots built
within the tolerances (Latin hypercube samples and the first-order worst corner).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely

from cdpr_design import InputError, evaluate_workspace, library, rpy, trace_slice
from cdpr_design.gradient import area_gradient, volume_gradient, workspace_gradient
from cdpr_design.robust import (
    guaranteed_volume,
    perturbed_volumes,
    second_order_term,
    tolerance_terms,
    tolerances,
    worst_vertex,
)
from cdpr_design.testing.robots import perturbed_robot
from tests.common import assert_bad_input
from tests.common import run_cli as run


def region(robot, z, R) -> shapely.Geometry:
    sl = trace_slice(robot, z, R, exhaustive=True) if robot.m < 8 else trace_slice(robot, z, R)
    polys = [shapely.Polygon(lp.points) for lp in sl.loops]
    return shapely.union_all([p.buffer(0) for p in polys])


@pytest.mark.parametrize("coords", [[(0, 0)], [(2, 1), (5, 2)]])
def test_inset_area_against_the_extreme_robots_intersection(coords):
    """With tolerances on a few coordinates only, the positions inside every robot built
    within them are, to first order, the intersection over the tolerance box's corners."""
    robot = library.load("IPAnema 2")
    z, R, d = 2.5, rpy(0, 0, 10), 2e-3
    TA = np.zeros((robot.m, 3))
    for i, c in coords:
        TA[i, c] = d
    loss = area_gradient(robot, z, R, tolerance=(TA, 0.0)).loss
    corners = []
    for signs in np.array(np.meshgrid(*[[-1, 1]] * len(coords))).T.reshape(-1, len(coords)):
        base = robot.base.copy()
        for s, (i, c) in zip(signs, coords):
            base[i, c] += s * d
        corners.append(region(robot.replace(base=base), z, R))
    common = shapely.intersection_all(corners)
    expected = region(robot, z, R).area - common.area
    assert expected > 0
    assert loss == pytest.approx(expected, rel=0.05)


def test_guaranteed_volume_lies_below_every_robot_built_within_the_tolerances():
    robot = library.load("IPAnema 2")
    g = guaranteed_volume(robot, anchors=5e-3, attachments=1e-3, tol=1e-3)
    sampled = perturbed_volumes(robot, anchors=5e-3, attachments=1e-3, n=8, tol=1e-3, seed=1)
    corner = evaluate_workspace(worst_vertex(robot, g), tol=1e-4, margin_samples=0).volume
    worst = min(sampled.min(), corner)
    assert 0 < g.guaranteed < worst
    assert (
        corner <= sampled.min() + 1e-3 * g.volume
    )  # the first-order worst corner is the worst robot seen
    assert g.loss <= 2 * (g.volume - worst)  # within twice the worst loss seen
    # the first-order worst corner loses sum |dV/dtheta| D
    linear = np.abs(g.base).sum() * 5e-3 + np.abs(g.platform).sum() * 1e-3
    assert g.volume - corner == pytest.approx(linear, rel=0.1)


def test_the_inset_integrated_on_the_volumes_nodes_matches_a_quadrature_of_its_own():
    """The evaluator integrates the inset and the gradient beside the area (section_terms)
    without changing the volume; against volume_gradient's adaptive quadrature on
    cross-sections of its own, they agree within the error estimates.  A slab of the
    workspace of an orientation set: no flat end, where the inset grows as 1/distance."""
    robot, slab = perturbed_robot(), (0.2, 0.8)
    Rs = np.stack([rpy(0.0, 0.0, 0.0), rpy(4.0, -3.0, 6.0)])
    da, db = 5e-3, 1e-3
    terms = tolerance_terms(robot, Rs, anchors=da, attachments=db)
    ws = evaluate_workspace(
        robot, Rs, tol=1e-3, margin_samples=0, z_range=slab, section_terms=terms
    )
    plain = evaluate_workspace(robot, Rs, tol=1e-3, margin_samples=0, z_range=slab)
    assert (ws.volume, ws.volume_error) == (plain.volume, plain.volume_error)
    assert np.array_equal(ws.profile["z"], plain.profile["z"])
    g = workspace_gradient(ws)
    ref = volume_gradient(robot, Rs, workspace=ws, tol=3e-3, z_range=slab, tolerance=(da, db))
    assert 0 < g.loss_error < 0.01 * g.loss
    assert abs(g.loss - ref.loss) <= g.loss_error + ref.loss_error
    scale = max(np.abs(ref.base).max(), np.abs(ref.platform).max())
    assert np.abs(g.vector - ref.vector).max() <= 3e-3 * scale
    got = guaranteed_volume(robot, Rs, anchors=da, attachments=db, workspace=ws)
    assert (got.loss, got.loss_error) == (g.loss, g.loss_error)
    assert got.guaranteed == ws.volume - g.loss
    # a workspace evaluated without the terms: they are integrated on its z-range
    again = guaranteed_volume(robot, Rs, anchors=da, attachments=db, workspace=plain)
    assert abs(again.loss - g.loss) <= again.loss_error + g.loss_error


def test_the_inset_next_to_a_face_does_not_depend_on_the_quadratures_nodes():
    """IPAnema 2's workspace ends at two faces (4 horizontal cables each), where the
    loss density grows as c / distance: less that term, what is left stays bounded from 1 cm
    to 0.1 mm of the faces, and the loss, its closed form next to the faces included,
    agrees on the nodes of two tolerances within their error estimates."""
    robot = library.load("IPAnema 2")
    terms = tolerance_terms(robot, anchors=5e-3, attachments=1e-3)
    assert [(zf, side) for zf, side, _, _ in terms.faces] == [(0.25, 1.0), (4.75, -1.0)]
    for zf, side, c, _ in terms.faces:
        rest = [
            area_gradient(robot, zf + side * d, None, tolerance=(5e-3, 1e-3)).loss - c / d
            for d in (1e-4, 1e-3, 1e-2)
        ]  # [m²], beside c / d = 300 to 3 m² (c to 2.5e-4: the density to 1e-4 of itself)
        assert max(rest) - min(rest) < 0.1 and max(np.abs(rest)) < 1.0, rest
    coarse, fine = (
        guaranteed_volume(robot, anchors=5e-3, attachments=1e-3, tol=t) for t in (1e-3, 1e-4)
    )
    assert abs(coarse.loss - fine.loss) <= coarse.loss_error + fine.loss_error
    assert coarse.loss_error < 1e-3 * coarse.loss


def test_the_face_term_in_closed_form():
    from scipy.integrate import quad

    from cdpr_design.gradient import _face_loss

    faces = ((0.25, 1.0, 0.04, 34.0), (4.75, -1.0, 0.03, 36.0))
    for z0, z1 in ((0.25, 4.75), (0.25 + 1e-9, 4.75 - 1e-9), (0.2501, 2.0), (1.0, 4.7)):
        expected = sum(
            quad(
                lambda z: min(c / abs(z - zf), a) if side * (z - zf) > 0 else 0.0,
                z0,
                z1,
                points=[zf + side * c / a],
                limit=200,
            )[0]
            for zf, side, c, a in faces
        )
        assert _face_loss(faces, z0, z1) == pytest.approx(expected, rel=1e-7)


def test_the_inset_does_not_depend_on_the_number_of_workers():
    robot = library.load("IPAnema 2")
    terms = tolerance_terms(robot, anchors=5e-3, attachments=1e-3)
    one, two = (
        evaluate_workspace(robot, tol=1e-3, margin_samples=0, workers=w, section_terms=terms)
        for w in (1, 2)
    )
    assert np.array_equal(one.section_integrals, two.section_integrals)
    assert np.array_equal(one.section_errors, two.section_errors)


def test_tolerances_that_remove_the_workspace_are_an_answer():
    g = guaranteed_volume(library.load("IPAnema 2"), anchors=0.8, attachments=0.4, tol=1e-3)
    assert g.empty and g.guaranteed == 0 and g.loss > g.volume


@pytest.mark.parametrize(
    "value, fragment", [(-1e-3, ">= 0"), ("x", "number"), (float("nan"), "finite")]
)
def test_bad_tolerances(value, fragment):
    with pytest.raises(InputError, match=fragment):
        tolerances(value, 1e-3)


def test_volume_tolerance_command(capsys):
    code, out, _ = run(
        capsys,
        "volume",
        "IPAnema-2",
        "--tol",
        "1e-3",
        "--margin-samples",
        "0",
        "--tolerance",
        "5e-3",
        "1e-3",
        "--json",
    )
    data = json.loads(out)
    assert code == 0 and 0 < data["guaranteed_volume"] < data["volume"]
    assert data["tolerance"] == [5e-3, 1e-3] and not data["empty_under_tolerance"]
    assert np.shape(data["sensitivity_base"]) == (8, 3)
    second = data["tolerance_second_order"]
    assert data["guaranteed_volume_error"] >= abs(second) > 0
    code, out, _ = run(
        capsys,
        "volume",
        "IPAnema-2",
        "--tol",
        "1e-3",
        "--margin-samples",
        "0",
        "--tolerance",
        "0.8",
        "0.4",
    )
    assert code == 0 and "empty under tolerance" in out


def test_the_second_order_term_is_of_second_order():
    """IPAnema 2: the worst corner's volume against its first-order prediction quarters
    when the tolerances halve (volumes to 3e-7, far below the term)."""
    robot = library.load("IPAnema 2")
    terms = []
    for scale in (1.0, 0.5):
        g = guaranteed_volume(robot, anchors=5e-3 * scale, attachments=1e-3 * scale, tol=3e-7)
        g = second_order_term(robot, g, tol=3e-7)
        assert g.error == pytest.approx(g.volume_error + g.loss_error + abs(g.second_order))
        terms.append(g.second_order)
    assert terms[1] > 0 and terms[0] / terms[1] == pytest.approx(4.0, rel=0.05)


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--tolerance", "-1", "1e-3"], "--tolerance: anchors"),
        (["--tolerance", "1e-3", "abc"], "--tolerance: attachments"),
    ],
)
def test_volume_tolerance_bad_input(capsys, argv, fragment):
    code, out, err = run(capsys, "volume", "IPAnema-2", *argv)
    assert_bad_input(code, out, err, fragment)


def test_robust_study_maximises_the_guaranteed_volume():
    from cdpr_design import load_robot
    from cdpr_design.design import StudyConfig
    from cdpr_design.design.objective import evaluate_design
    from tests.common import FAST, tiny_study

    config = StudyConfig.from_dict(
        tiny_study(**{"objective.robust": {"anchors": 2e-3, "attachments": 5e-4}})
    )
    assert config.robust == (2e-3, 5e-4)
    design = config.designs[8]
    params, _ = design.project(load_robot(FAST))
    found = evaluate_design(config, design, params)
    assert found.row["feasible"], found.row["reason"]
    row = found.row
    assert (
        found.values[0]
        == row["guaranteed_volume"]
        == pytest.approx(row["volume"] - row["tolerance_loss"])
    )
    assert 0 < row["tolerance_loss"] < row["volume"]
    # against one robot built at the tolerance box's first-order worst corner
    g = guaranteed_volume(design.robot(params), anchors=2e-3, attachments=5e-4, tol=1e-2)
    corner = evaluate_workspace(
        worst_vertex(design.robot(params), g), tol=1e-4, margin_samples=0
    ).volume
    assert row["guaranteed_volume"] < corner


@pytest.mark.parametrize(
    "robust, fragment",
    [
        ({"anchors": -1, "attachments": 0}, "'objective.robust.anchors'"),
        ({"anchors": 1e-3}, "'objective.robust'"),
        ("5mm", "'objective.robust'"),
    ],
)
def test_bad_robust_objective(robust, fragment):
    from cdpr_design.design import StudyConfig
    from cdpr_design.errors import StudyFileError
    from tests.common import tiny_study

    with pytest.raises(StudyFileError, match=fragment):
        StudyConfig.from_dict(tiny_study(**{"objective.robust": robust}))
