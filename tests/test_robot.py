"""The Robot value: TOML round trip, immutability, and one clear error per bad input."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cdpr_design import Robot, RobotFileError, load_robot
from cdpr_design.robot import MIN_CABLES

# An IPAnema-like 8-cable robot [m]; exact binary fractions and awkward decimals alike.
BASE = [
    [-4.0, 3.0, 5.0],
    [4.0, 3.0, 5.0],
    [4.0, -3.0, 5.0],
    [-4.0, -3.0, 5.0],
    [-4.0, 3.0, 1.0],
    [4.0, 3.0, 1.0],
    [4.0, -3.0, 1.0],
    [-4.0, -3.0, 1.0],
]
PLATFORM = [
    [-0.65, 0.125, 0.25],
    [0.65, 0.125, 0.25],
    [0.65, -0.125, 0.25],
    [-0.65, -0.125, 0.25],
    [-0.75, 0.1, 0.75],
    [0.75, 0.1, 0.75],
    [0.75, -0.1, 0.75],
    [-0.75, -0.1, 0.75],
]


def _fmt(v) -> str:
    """A TOML value: lists inline, other values verbatim (so tests can write `nan`)."""
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def toml_text(
    cables: list[dict], top: str = 'name = "test robot"\nunits = "m"\nsource = "unit test"\n'
) -> str:
    """TOML text of a robot, written by hand so that any value can be injected.

    Each cable is a dict of key -> value; string values are inserted verbatim
    (write ``'"c1"'`` for a TOML string, ``"nan"`` for a NaN literal).
    """
    parts = [top]
    for cable in cables:
        parts.append("[[cable]]")
        parts.extend(f"{k} = {_fmt(v)}" for k, v in cable.items())
        parts.append("")
    return "\n".join(parts) + "\n"


def good_cables(m: int = 8) -> list[dict]:
    return [
        {
            "name": f'"c{i + 1}"',
            "base": list(BASE[i]),
            "platform": list(PLATFORM[i]),
            "tension": [0.0, 200.0],
        }
        for i in range(m)
    ]


def make_robot(**changes) -> Robot:
    fields = dict(
        base=BASE,
        platform=PLATFORM,
        name="IPAnema-like",
        source="unit test",
        notes='line one\nline "two" with unicode: µ ±',
        cable_names=tuple(f"c{i}" for i in range(1, 9)),
        tension_limits=[[0.0, 200.0]] * 7 + [[1.5, 1e9]],
        frame=[[-4.5, -3.5, 0.0], [4.5, 3.5, 5.5]],
        suspended=False,
    )
    fields.update(changes)
    return Robot(**fields)


# -- round trip ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "robot",
    [
        make_robot(),
        make_robot(suspended=True, name='quoted "name" / ü'),
        make_robot(cable_names=None, tension_limits=None, frame=None, notes=""),
        # floats whose decimal form is not short: the file must keep every bit
        make_robot(base=np.array(BASE) / 3.0 + 1e-13, platform=np.array(PLATFORM) * (1 + 2**-52)),
        make_robot(base=np.array(BASE) * 1e-300, platform=np.array(PLATFORM) * 1e-300, frame=None),
    ],
    ids=["full", "suspended-quoted", "minimal", "awkward-floats", "tiny"],
)
def test_toml_round_trip_is_exact(robot, tmp_path):
    path = tmp_path / "robot.toml"
    text = robot.to_toml(path)
    assert path.read_text(encoding="utf-8") == text
    again = Robot.from_toml(path)
    assert again == robot
    np.testing.assert_array_equal(again.base, robot.base)
    np.testing.assert_array_equal(again.platform, robot.platform)
    assert again.cable_names == robot.cable_names
    assert again.name == robot.name and again.source == robot.source and again.notes == robot.notes
    assert again.suspended == robot.suspended
    for a, b in ((again.tension_limits, robot.tension_limits), (again.frame, robot.frame)):
        assert (a is None) == (b is None)
        if a is not None:
            assert a.tobytes() == b.tobytes()
    assert again.base.tobytes() == robot.base.tobytes()
    assert again.platform.tobytes() == robot.platform.tobytes()
    # and writing the loaded robot again gives the same file
    assert again.to_toml() == text


def test_equality_notices_every_field():
    robot = make_robot()
    assert robot == make_robot()
    assert robot != make_robot(name="other")
    assert robot != make_robot(suspended=True)
    assert robot != make_robot(tension_limits=None)
    assert robot != make_robot(frame=None)
    assert robot != make_robot(cable_names=None)
    moved = np.array(BASE)
    moved[3, 2] += 1e-12
    assert robot != make_robot(base=moved)


def test_loaded_file_with_hand_written_toml(tmp_path):
    path = tmp_path / "hand.toml"
    path.write_text(toml_text(good_cables()), encoding="utf-8")
    robot = Robot.from_toml(path)
    assert robot.m == 8 and robot.name == "test robot"
    assert robot.cable_names == tuple(f"c{i}" for i in range(1, 9))
    np.testing.assert_array_equal(robot.base, BASE)
    np.testing.assert_array_equal(robot.tension_limits, [[0.0, 200.0]] * 8)
    assert robot.frame is None
    np.testing.assert_array_equal(robot.frame_box, [[-4, -3, 1], [4, 3, 5]])
    assert load_robot(path) == robot


def test_name_defaults_to_file_stem(tmp_path):
    path = tmp_path / "my_robot.toml"
    path.write_text(toml_text(good_cables(), top=""), encoding="utf-8")
    assert Robot.from_toml(path).name == "my_robot"


# -- immutability ------------------------------------------------------------------------


def test_arrays_are_read_only_and_copied():
    base = np.array(BASE)
    robot = make_robot(base=base)
    base[0, 0] = 99.0
    assert robot.base[0, 0] == -4.0, "the robot must not share the caller's array"
    for arr in (robot.base, robot.platform, robot.tension_limits, robot.frame):
        assert not arr.flags.writeable
        with pytest.raises(ValueError):
            arr[0, 0] = 1.0
    assert not robot.frame_box.flags.writeable


@pytest.mark.parametrize(
    "attr",
    [
        "base",
        "platform",
        "name",
        "source",
        "notes",
        "cable_names",
        "tension_limits",
        "frame",
        "suspended",
    ],
)
def test_attributes_are_frozen(attr):
    robot = make_robot()
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(robot, attr, None)


def test_replace_returns_a_validated_copy():
    robot = make_robot()
    other = robot.replace(name="copy")
    assert other.name == "copy" and robot.name == "IPAnema-like"
    np.testing.assert_array_equal(other.base, robot.base)
    with pytest.raises(RobotFileError, match="7"):
        robot.replace(base=BASE[:6], platform=PLATFORM[:6], cable_names=None, tension_limits=None)


def test_hash_is_usable():
    assert len({make_robot(), make_robot()}) == 1


# -- valid edge cases --------------------------------------------------------------------


def test_shared_points_are_valid(tmp_path):
    """Several cables on one platform point (and on one base point) are a real design."""
    cables = good_cables()
    for i in (1, 2, 3):
        cables[i]["platform"] = list(PLATFORM[0])
    cables[5]["base"] = list(BASE[4])
    path = tmp_path / "shared.toml"
    path.write_text(toml_text(cables), encoding="utf-8")
    robot = Robot.from_toml(path)
    assert robot.m == 8
    np.testing.assert_array_equal(robot.platform[1], robot.platform[0])


def test_exactly_seven_cables_is_enough(tmp_path):
    path = tmp_path / "seven.toml"
    path.write_text(toml_text(good_cables(MIN_CABLES)), encoding="utf-8")
    assert Robot.from_toml(path).m == 7


def test_integers_are_numbers(tmp_path):
    cables = good_cables()
    cables[0]["base"] = [-4, 3, 5]
    path = tmp_path / "ints.toml"
    path.write_text(toml_text(cables), encoding="utf-8")
    robot = Robot.from_toml(path)
    assert robot.base.dtype == float and robot.base[0].tolist() == [-4.0, 3.0, 5.0]


def test_millimetres_are_converted_to_metres(tmp_path):
    cables = good_cables()
    for c in cables:
        c["base"] = [v * 1000 for v in c["base"]]
        c["platform"] = [v * 1000 for v in c["platform"]]
    top = (
        'name = "mm robot"\nunits = "mm"\nsource = "unit test"\n[frame]\nmin = [-4500, -3500, '
        "0]\nmax = [4500, 3500, 5500]\n"
    )
    path = tmp_path / "mm.toml"
    path.write_text(toml_text(cables, top=top), encoding="utf-8")
    robot = Robot.from_toml(path)
    np.testing.assert_allclose(robot.base, BASE, rtol=1e-15, atol=0)
    np.testing.assert_allclose(robot.platform, PLATFORM, rtol=1e-15, atol=1e-18)
    np.testing.assert_allclose(robot.frame, [[-4.5, -3.5, 0.0], [4.5, 3.5, 5.5]], rtol=1e-15)
    np.testing.assert_array_equal(robot.tension_limits, [[0.0, 200.0]] * 8)  # newtons: not scaled
    # saved in metres, and the metres file loads to the same robot
    saved = tmp_path / "m.toml"
    robot.to_toml(saved)
    assert 'units = "m"' in saved.read_text(encoding="utf-8")
    assert Robot.from_toml(saved) == robot


# -- bad input: one line naming the file, the cable and the field ---------------------------

CABLE_ERRORS = {
    # id: (key, value for cable 3 (None removes the key), words the message must hold)
    "base-string-items": ("base", '["a", 0, 0]', ["'base'"]),
    "base-not-a-list": ("base", '"1 2 3"', ["'base'"]),
    "base-bool": ("base", "[true, 0, 0]", ["'base'"]),
    "base-two-numbers": ("base", "[1.0, 2.0]", ["'base'", "3"]),
    "base-four-numbers": ("base", "[1.0, 2.0, 3.0, 4.0]", ["'base'", "3"]),
    "base-nested": ("base", "[[1.0, 2.0, 3.0]]", ["'base'"]),
    "base-nan": ("base", "[nan, 0.0, 0.0]", ["'base'", "finite"]),
    "base-inf": ("base", "[0.0, inf, 0.0]", ["'base'", "finite"]),
    "base-minus-inf": ("base", "[0.0, 0.0, -inf]", ["'base'", "finite"]),
    "platform-nan": ("platform", "[0.0, 0.0, nan]", ["'platform'", "finite"]),
    "platform-table": ("platform", "{x = 1.0, y = 2.0, z = 3.0}", ["'platform'"]),
    "platform-missing": ("platform", None, ["'platform'", "missing"]),
    "base-missing": ("base", None, ["'base'", "missing"]),
    "tension-nan": ("tension", "[nan, 10.0]", ["'tension'", "finite"]),
    "tension-inf": ("tension", "[0.0, inf]", ["'tension'", "finite"]),
    "tension-min-above-max": ("tension", "[20.0, 10.0]", ["'tension'", "min <= max"]),
    "tension-negative": ("tension", "[-1.0, 10.0]", ["'tension'", "0 <= min"]),
    "tension-three": ("tension", "[0.0, 1.0, 2.0]", ["'tension'", "2"]),
    "tension-string": ("tension", '"0..200"', ["'tension'"]),
    "name-number": ("name", "5", ["'name'", "string"]),
    "unknown-key": ("colour", '"red"', ["'colour'", "unknown"]),
}


@pytest.mark.parametrize("key,value,words", CABLE_ERRORS.values(), ids=CABLE_ERRORS.keys())
def test_bad_cable_field_names_file_cable_and_field(tmp_path, key, value, words):
    cables = good_cables()
    if value is None:
        del cables[2][key]
    else:
        cables[2][key] = value
    path = tmp_path / "bad_cable.toml"
    path.write_text(toml_text(cables), encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.from_toml(path)
    message = str(info.value)
    assert "\n" not in message
    assert str(path) in message
    assert "cable 3" in message
    assert "np.float64" not in message
    for word in words:
        assert word in message


TOP = 'name = "test robot"\nunits = "m"\nsource = "unit test"\n'
TOP_ERRORS = {
    # id: (top-level text, words the message must hold)
    "unknown-top-key": (TOP + "payload = 3.0\n", ["'payload'", "unknown"]),
    "mass-negative": (TOP + "mass = -3.0\n", ["'mass'", ">= 0"]),
    "mass-string": (TOP + 'mass = "3 kg"\n', ["'mass'", "number"]),
    "gravity-nan": (TOP + "gravity = nan\n", ["'gravity'", "finite"]),
    "units-cm": ('units = "cm"\n', ["'units'", "'cm'"]),
    "units-inch": ('units = "inch"\n', ["'units'"]),
    "units-number": ("units = 1\n", ["'units'"]),
    "units-list": ('units = ["m"]\n', ["'units'"]),
    "name-number": ("name = 3\n", ["'name'", "string"]),
    "source-list": ('source = ["a"]\n', ["'source'", "string"]),
    "notes-number": ("notes = 1\n", ["'notes'", "string"]),
    "suspended-string": ('suspended = "yes"\n', ["'suspended'"]),
    "frame-min-above-max": (
        TOP + "[frame]\nmin = [0.0, 0.0, 10.0]\nmax = [1.0, 1.0, 1.0]\n",
        ["'frame'", "min <= max"],
    ),
    "frame-missing-max": (TOP + "[frame]\nmin = [0.0, 0.0, 0.0]\n", ["'frame'"]),
    "frame-nan": (
        TOP + "[frame]\nmin = [nan, 0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\n",
        ["'frame.min'", "finite"],
    ),
    "frame-short": (TOP + "[frame]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\n", ["'frame.min'"]),
}


@pytest.mark.parametrize("top,words", TOP_ERRORS.values(), ids=TOP_ERRORS.keys())
def test_bad_top_level_field_names_file_and_field(tmp_path, top, words):
    path = tmp_path / "bad_top.toml"
    path.write_text(toml_text(good_cables(), top=top), encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.from_toml(path)
    message = str(info.value)
    assert "\n" not in message
    assert str(path) in message
    for word in words:
        assert word in message


@pytest.mark.parametrize("m", [0, 1, 6])
def test_fewer_than_seven_cables(tmp_path, m):
    path = tmp_path / "few.toml"
    text = toml_text(good_cables(m)) if m else TOP + "cable = []\n"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.from_toml(path)
    message = str(info.value)
    assert str(path) in message and "7" in message and "\n" not in message
    if m:
        assert f"{m} cables" in message


def test_no_cable_tables(tmp_path):
    path = tmp_path / "none.toml"
    path.write_text(TOP, encoding="utf-8")
    with pytest.raises(RobotFileError, match=r"\[\[cable\]\]") as info:
        Robot.from_toml(path)
    assert str(path) in str(info.value)


def test_identical_cables(tmp_path):
    cables = good_cables()
    cables[4] = dict(cables[1], name='"c5"')
    path = tmp_path / "twins.toml"
    path.write_text(toml_text(cables), encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.from_toml(path)
    message = str(info.value)
    assert str(path) in message and "cable 5" in message and "cable 2" in message
    assert "base" in message and "platform" in message


def test_same_base_different_platform_is_not_identical(tmp_path):
    cables = good_cables()
    cables[4]["base"] = list(BASE[1])
    path = tmp_path / "not_twins.toml"
    path.write_text(toml_text(cables), encoding="utf-8")
    assert Robot.from_toml(path).m == 8


def test_names_or_tensions_for_some_cables_only(tmp_path):
    for key in ("name", "tension"):
        cables = good_cables()
        del cables[3][key]
        path = tmp_path / f"some_{key}.toml"
        path.write_text(toml_text(cables), encoding="utf-8")
        with pytest.raises(RobotFileError, match=f"'{key}'") as info:
            Robot.from_toml(path)
        assert str(path) in str(info.value)


def test_not_toml_and_missing_file(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("name = \n[[cable]\n", encoding="utf-8")
    with pytest.raises(RobotFileError, match="TOML") as info:
        Robot.from_toml(path)
    assert str(path) in str(info.value)
    missing = tmp_path / "missing.toml"
    with pytest.raises(RobotFileError) as info:
        Robot.from_toml(missing)
    assert str(missing) in str(info.value)
    with pytest.raises(RobotFileError) as info:
        load_robot(missing)
    assert str(missing) in str(info.value)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_constructor_rejects_non_finite_points(bad):
    base = np.array(BASE)
    base[5, 1] = bad
    with pytest.raises(RobotFileError, match="cable 6") as info:
        Robot(base=base, platform=PLATFORM)
    assert "'base'" in str(info.value)


def test_constructor_rejects_wrong_shapes():
    with pytest.raises(RobotFileError, match="'base'"):
        Robot(base=np.zeros((8, 2)), platform=PLATFORM)
    with pytest.raises(RobotFileError, match="8 cables"):
        Robot(base=BASE, platform=PLATFORM[:7])
    with pytest.raises(RobotFileError, match="tension"):
        Robot(base=BASE, platform=PLATFORM, tension_limits=[[0.0, 1.0]] * 7)
    with pytest.raises(RobotFileError, match="names"):
        Robot(base=BASE, platform=PLATFORM, cable_names=("a", "b"))
    with pytest.raises(RobotFileError, match="frame"):
        Robot(base=BASE, platform=PLATFORM, frame=[[0, 0, 0], [-1, 1, 1]])
