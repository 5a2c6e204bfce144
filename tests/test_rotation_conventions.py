"""Euler conventions for pasting angles from CASPR and WireX (``--euler``, ``euler = NAME``).

Each convention is checked against constructions that share no code with
:mod:`cdpr_design.rotation`: scipy's ``Rotation.from_euler`` with explicit intrinsic and
extrinsic sequences, and the peers' own formulas transcribed from their sources (CASPR's
``SphericalEulerXYZ.RelRotationMatrix``, WireX's ``getMatrixFromXYZ`` and the elementary
matrices of its ``EigenPlugins.h``).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cdpr_design.errors import InputError, StudyFileError
from cdpr_design.orientations import orientation_set
from cdpr_design.rotation import EULER_CONVENTIONS, euler, matrix_to_euler, rpy

ANGLES = np.random.default_rng(3).uniform(-170, 170, (200, 3)) * [
    1,
    0.5,
    1,
]  # middle angle within ±85


def scipy_matrix(convention: str, angles: np.ndarray, intrinsic: bool) -> np.ndarray:
    """The convention's rotation built by scipy, as an intrinsic or an extrinsic sequence."""
    a, b, c = angles.T
    # (axes in the order of the product R = R1·R2·R3, the angles of those factors)
    factors = {
        "rpy": ("zyx", (c, b, a)),
        "xyz": ("xyz", (a, b, c)),
        "zyx": ("zyx", (a, b, c)),
        "wirex-py": ("zyx", (c, -b, a)),
    }[convention]
    axes, values = factors
    values = np.stack(values, axis=1)
    if intrinsic:  # R1·R2·R3 is the intrinsic sequence of those axes, in that order
        return Rotation.from_euler(axes.upper(), values, degrees=True).as_matrix()
    # ... and the extrinsic sequence in the reverse order
    return Rotation.from_euler(axes[::-1], values[:, ::-1], degrees=True).as_matrix()


@pytest.mark.parametrize("intrinsic", [True, False], ids=["intrinsic", "extrinsic"])
@pytest.mark.parametrize("convention", list(EULER_CONVENTIONS))
def test_each_convention_is_scipys_sequence(convention, intrinsic):
    np.testing.assert_allclose(
        euler(ANGLES, convention), scipy_matrix(convention, ANGLES, intrinsic), atol=1e-13
    )


def test_rpy_is_the_toolkits_convention():
    """rpy keeps R = Rz(yaw)·Ry(pitch)·Rx(roll): scipy's lower-case (extrinsic) "xyz"."""
    np.testing.assert_allclose(euler(ANGLES, "rpy"), rpy(*ANGLES.T), atol=0)
    np.testing.assert_allclose(
        euler(ANGLES, "rpy"),
        Rotation.from_euler("xyz", ANGLES, degrees=True).as_matrix(),
        atol=1e-13,
    )


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


@pytest.mark.parametrize("a, b, c", ANGLES[:20].tolist())
def test_conventions_are_the_peers_formulas(a, b, c):
    """CASPR: R_pe = R_01·R_12·R_23 = RevoluteX(alpha)·RevoluteY(beta)·RevoluteZ(gamma), q in
    radians.  WireX: getMatrixFromXYZ(abc) = ZRotationMatrix3d(a)·YRotationMatrix3d(b)·
    XRotationMatrix3d(c); its Python setRotationXYZ(x, y, z) passes (z, -y, x)."""
    r = np.deg2rad([a, b, c])
    np.testing.assert_allclose(
        euler([a, b, c], "xyz"), _rx(r[0]) @ _ry(r[1]) @ _rz(r[2]), atol=1e-14
    )
    np.testing.assert_allclose(
        euler([a, b, c], "zyx"), _rz(r[0]) @ _ry(r[1]) @ _rx(r[2]), atol=1e-14
    )
    x, y, z = r
    np.testing.assert_allclose(euler([a, b, c], "wirex-py"), _rz(z) @ _ry(-y) @ _rx(x), atol=1e-14)


@pytest.mark.parametrize("convention", list(EULER_CONVENTIONS))
def test_matrix_to_euler_inverts_euler(convention):
    np.testing.assert_allclose(
        matrix_to_euler(euler(ANGLES, convention), convention), ANGLES, atol=1e-9
    )
    locked = np.array([[0, 90, 0], [10, 90, 20], [10, -90, 20], [-30, 90, 45]], dtype=float)
    R = euler(locked, convention)
    np.testing.assert_allclose(euler(matrix_to_euler(R, convention), convention), R, atol=1e-12)


def test_caspr_angles_pasted_as_rpy_are_three_degrees_off():
    """The issue's case: CASPR's (10, -10, 10) read as roll, pitch, yaw."""
    R = euler([10, -10, 10], "xyz")
    angle = np.degrees(Rotation.from_matrix(R.T @ rpy(10, -10, 10)).magnitude())
    assert 2.9 < angle < 3.1
    np.testing.assert_allclose(rpy(*matrix_to_euler(R, "rpy")), R, atol=1e-14)


@pytest.mark.parametrize("name", ["XYZ", "ZYX", "euler", "", None, 3])
def test_unknown_conventions_are_refused_with_the_list(name):
    with pytest.raises(InputError) as exc:
        euler([1, 2, 3], name)
    message = str(exc.value)
    assert all(c in message for c in EULER_CONVENTIONS) and "\n" not in message
    if name in ("XYZ", "ZYX"):
        assert "lower case" in message


def test_orientation_tables_take_a_convention():
    triples = [[10, -10, 10], [0, 5, 20]]
    np.testing.assert_allclose(
        orientation_set({"rpy": triples, "euler": "xyz"}), euler(triples, "xyz")
    )
    np.testing.assert_allclose(orientation_set({"rpy": triples}), euler(triples, "rpy"))
    grid = orientation_set({"grid": {"a": [0, 10, 2], "c": [-5, 5, 3]}, "euler": "zyx"})
    expected = [[a, 0, c] for a in (0, 10) for c in (-5, 0, 5)]
    np.testing.assert_allclose(grid, euler(expected, "zyx"))


@pytest.mark.parametrize(
    "table, words",
    [
        ({"tilt": 10, "euler": "xyz"}, ["'euler'", "'tilt'"]),
        ({"rpy": [[1, 2, 3]], "euler": "XYZ"}, ["'euler'", "lower case"]),
        ({"grid": {"roll": [0, 10, 2]}, "euler": "xyz"}, ["a/b/c"]),
        ({"grid": {"a": [0, 10, 2]}}, ["roll/pitch/yaw"]),
        ({"euler": "xyz"}, ["exactly one of"]),
        ({"grid": {"roll": 5}}, ["grid roll"]),
    ],
)
def test_bad_orientation_tables_name_the_key(table, words):
    with pytest.raises(InputError) as exc:
        orientation_set(table)
    assert all(w in str(exc.value) for w in words), str(exc.value)


def test_study_orientation_sets_scale_the_tables_own_angles():
    from cdpr_design.design.orientation_space import OrientationSpace

    space = OrientationSpace(
        {"rpy": [[10, 0, 0], [0, 10, 20]], "euler": "xyz", "scale": [0.5, 1.5]}, "study.toml"
    )
    np.testing.assert_allclose(
        space.rotations({"orientation_scale": 0.5}), euler([[5, 0, 0], [0, 5, 10]], "xyz")
    )
    np.testing.assert_allclose(
        space.rotations({"orientation_scale": 1.0}), euler([[10, 0, 0], [0, 10, 20]], "xyz")
    )
    with pytest.raises(StudyFileError) as exc:
        OrientationSpace({"rpy": [[1, 2, 3]], "euler": "caspr"}, "study.toml")
    assert "study.toml" in str(exc.value) and "'euler'" in str(exc.value)
