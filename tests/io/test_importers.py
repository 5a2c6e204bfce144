"""CASPR XML and WireX importers, and the bundled robot library, against the peer TSV.

The TSV (``shared/robots/peer_geometries.tsv``) and the two real robot files beside it
live outside the repository; tests that need them skip when ``shared/`` is absent.
The TSV is parsed here independently of ``scripts/build_library.py``.
"""

from __future__ import annotations

import csv
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import pytest

from cdpr_design import InputError, Robot, RobotFileError, library, load_robot
from cdpr_design.io import read_caspr_xml, read_wcrfx
from tests.common import REPO, SHARED

TSV = SHARED / "robots" / "peer_geometries.tsv"
FORMATS = SHARED / "robots" / "formats"
LIBRARY_DIR = Path(library.__file__).resolve().parent

needs_shared = pytest.mark.skipif(not TSV.is_file(), reason=f"peer data not found at {SHARED}")

CASPR, WIREX, CDPYR, WIPY3 = (
    "darwinlau/CASPR",
    "gldkhoward/WireX",
    "cable-robots/cdpyr",
    "aadithyaram1997/my_projects",
)


# -- an independent reading of the peer TSV --------------------------------------------------


@dataclass(frozen=True)
class Peer:
    """All rows of one (robot, variant) of the TSV."""

    robot: str
    variant: str
    repo: str
    path: str
    commit: str
    rows: tuple[dict, ...]

    @property
    def base(self) -> np.ndarray:
        return np.array([[float(r[k]) for k in ("Ax", "Ay", "Az")] for r in self.rows])

    @property
    def platform(self) -> np.ndarray:
        return np.array([[float(r[k]) for k in ("Bx", "By", "Bz")] for r in self.rows])

    @property
    def tension(self) -> np.ndarray | None:
        if all(r["fmin"] and r["fmax"] for r in self.rows):
            return np.array([[float(r["fmin"]), float(r["fmax"])] for r in self.rows])
        return None

    @property
    def uniform_tension(self) -> bool:
        return self.tension is not None and len({(r["fmin"], r["fmax"]) for r in self.rows}) == 1

    @property
    def label(self) -> str:
        return f"{self.robot} | {self.variant}"


def read_peers(path: Path) -> tuple[list[Peer], list[str]]:
    """Variants in file order, and the comment lines."""
    with open(path, encoding="utf-8", newline="") as fh:
        lines = fh.read().splitlines()
    comments = [line for line in lines if line.startswith("#")]
    rows = list(
        csv.DictReader(
            (line for line in lines if line and not line.startswith("#")), delimiter="\t"
        )
    )
    groups: dict[tuple[str, str], list[dict]] = {}
    for row in rows:
        assert row["units"] == "m", f"the TSV rows are in metres: {row}"
        groups.setdefault((row["robot"], row["variant"]), []).append(row)
    peers = []
    for (robot, variant), group in groups.items():
        first = group[0]
        assert all(int(r["n_cables"]) == len(group) for r in group)
        peers.append(
            Peer(
                robot,
                variant,
                first["source_repo"],
                first["source_path"],
                first["commit"],
                tuple(group),
            )
        )
    return peers, comments


PEERS, COMMENTS = read_peers(TSV) if TSV.is_file() else ([], [])


def norm(name: str) -> str:
    """Case, spaces, '-', '_' and parentheses ignored (the library's matching rule)."""
    return re.sub(r"[\s\-_()]", "", name.lower())


def expected_names(peers: list[Peer]) -> dict[str, Peer]:
    """The library name of every TSV variant, by the naming rule of the library issue."""
    names = []
    for p in peers:
        plain = (
            p.variant == "original"
            or p.variant.startswith("wcrfx")
            or (p.repo == CDPYR and p.variant.startswith("sample."))
            or p.repo == WIPY3
        )
        names.append(p.robot if plain else f"{p.robot} {p.variant}")
    suffix = {WIREX: " (WireX)", CDPYR: " (cdpyr)", WIPY3: " (WiPy3)"}
    clashes: dict[str, list[int]] = {}
    for i, n in enumerate(names):
        clashes.setdefault(norm(n), []).append(i)
    for members in clashes.values():
        if len(members) > 1:
            keep = next((i for i in members if peers[i].repo == CASPR), members[0])
            for i in members:
                if i != keep:
                    names[i] += suffix[peers[i].repo]
    return dict(zip(names, peers, strict=True))


EXPECTED = expected_names(PEERS) if PEERS else {}

SUSPENDED = {
    "CoGiRo",
    "CoGiRo (WireX)",
    "CoGiRo (cdpyr)",
    "CAROCA",
    "CAROCA gazebo_sim",
    "CAROCA with_rotating_pulleys (pulley)",
    "ACROBOT",
    "HRPCables",
    "ExpoLeft",
    "ExpoRight",
    "EXPO2015_Lucia",
    "EXPO2015_Roberto",
}
NO_WC_NOT_SUSPENDED = {"CableMasterRobot", "Sample 3R3T robot", "Segesta (WireX)"}


def assert_same_numbers(robot: Robot, peer: Peer, tension: bool = True) -> None:
    np.testing.assert_array_equal(robot.base, peer.base, err_msg=f"{peer.label}: base")
    np.testing.assert_array_equal(robot.platform, peer.platform, err_msg=f"{peer.label}: platform")
    if tension:
        if peer.tension is None:
            assert robot.tension_limits is None, peer.label
        else:
            np.testing.assert_array_equal(
                robot.tension_limits, peer.tension, err_msg=f"{peer.label}: tension"
            )


# -- writers of CASPR and WireX files from TSV rows -------------------------------------------


def caspr_cable(row: dict, pulley: bool = False, kind: str = "cable_ideal") -> str:
    props = ""
    if row["fmin"] or row["fmax"]:
        props = "      <properties>\n"
        props += f"        <force_min>{row['fmin']}</force_min>\n" if row["fmin"] else ""
        props += f"        <force_max>{row['fmax']}</force_max>\n" if row["fmax"] else ""
        props += "      </properties>\n"
    a = f"{row['Ax']} {row['Ay']} {row['Az']}"
    b = f"{row['Bx']} {row['By']} {row['Bz']}"
    if pulley:
        base = (
            f"        <base_rotating_pulley>\n          <fixed_location>{a}</fixed_location>\n"
            "          <pulley_radius>0.045</pulley_radius>\n          <cable_entry_vector>0 0 "
            "1</cable_entry_vector>\n        </base_rotating_pulley>\n"
        )
    else:
        base = (
            "        <attachment>\n          <link>0</link>\n          "
            f"<location>{a}</location>\n        </attachment>\n"
        )
    return (
        f"    <{kind} name={quoteattr('cable ' + row['cable'])} "
        f"attachment_reference={quoteattr(row.get('B_ref', 'joint'))}>\n{props}      "
        f"<attachments>\n{base}        <attachment>\n          <link>1</link>\n          "
        f"<location>{b}</location>\n        </attachment>\n      </attachments>\n    </{kind}>\n"
    )


def caspr_file(sets: dict[str, list[str]], default: str | None) -> str:
    """A cables file; ``sets`` maps a set id to its cable element texts."""
    attr = f" default_cable_set={quoteattr(default)}" if default is not None else ""
    body = "".join(
        f"  <cable_set id={quoteattr(sid)}>\n{''.join(cables)}  </cable_set>\n"
        for sid, cables in sets.items()
    )
    return (
        '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE cables SYSTEM '
        '"../../../../templates/cables.dtd">\n'
        f"<cables{attr}>\n{body}</cables>\n"
    )


def set_id(peer: Peer) -> str:
    return peer.variant.replace(" (pulley)", "")


def wcrfx_chain(i: int, base: tuple[str, str, str], platform: tuple[str, str, str]) -> str:
    rot = (
        'a11="1.000000" a21="0.000000" a31="0.000000" a12="0.000000" a22="1.000000" '
        'a32="0.000000" a13="0.000000" a23="0.000000" a33="1.000000"'
    )
    return (
        f'            <chain id="{i}" winchtype="Winde">\n'
        f'                <base x="{base[0]}" y="{base[1]}" z="{base[2]}" {rot} '
        f'radius="0.025000" />\n                <platform x="{platform[0]}" '
        f'y="{platform[1]}" z="{platform[2]}" '
        f"{rot} />\n"
        "            </chain>\n"
    )


def wcrfx_file(
    chains: list[str],
    name: str = "robot",
    author: str = "tests",
    loads: tuple[str, str] | None = None,
) -> str:
    app = (
        f'        <application name="app" id="1" min_cable_load="{loads[0]}" '
        f'max_cable_load="{loads[1]}" />\n'
        if loads
        else ""
    )
    return (
        '<models version="0.31">\n'
        f'    <robot name={quoteattr(name)} id="1.0" author={quoteattr(author)} '
        'motionpattern="3R3T">\n'
        f"        <geometry>\n{''.join(chains)}        </geometry>\n"
        '        <platform name="p" mass="25.000000">\n'
        '            <centerofgravity x="0.000000" y="1.000000" z="0.200000" />\n'
        "        </platform>\n"
        f"{app}    </robot>\n"
        '    <cable name="defaultCable" elasticity="1.1e11" radius="0.006" minimum_load="0.0" />\n'
        '    <winch name="Winde"><cable nr_cables="1" f_max="720.0" /></winch>\n'
        "</models>\n"
    )


def peer_wcrfx(peer: Peer) -> str:
    chains = [
        wcrfx_chain(int(r["cable"]), (r["Ax"], r["Ay"], r["Az"]), (r["Bx"], r["By"], r["Bz"]))
        for r in peer.rows
    ]
    loads = (peer.rows[0]["fmin"], peer.rows[0]["fmax"]) if peer.uniform_tension else None
    author = peer.variant.split("author=", 1)[1] if "author=" in peer.variant else "tests"
    return wcrfx_file(chains, name=peer.robot, author=author, loads=loads)


# -- the two real files ------------------------------------------------------------------------


def peer(robot: str, variant_prefix: str) -> Peer:
    found = [p for p in PEERS if p.robot == robot and p.variant.startswith(variant_prefix)]
    assert len(found) == 1, (robot, variant_prefix, found)
    return found[0]


@needs_shared
def test_caspr_ipanema_2_file_gives_the_tsv_numbers():
    path = FORMATS / "IPAnema_2_cables.xml"
    robot = read_caspr_xml(path)
    assert robot.name == "IPAnema 2"
    assert robot.cable_names == tuple(f"cable {i}" for i in range(1, 9))
    assert_same_numbers(robot, peer("IPAnema 2", "original"))
    assert "IPAnema_2_cables.xml" in robot.source and "original" in robot.source
    iros = read_caspr_xml(path, cable_set="IROS_CASPR_2016")
    assert iros.name == "IPAnema 2 IROS_CASPR_2016"
    assert_same_numbers(iros, peer("IPAnema 2", "IROS_CASPR_2016"))
    # load_robot dispatches on the suffix; the library's IPAnema 2 has the same numbers
    assert load_robot(path) == robot
    assert_same_numbers(library.load("IPAnema 2"), peer("IPAnema 2", "original"))


@needs_shared
def test_wirex_segesta_file_gives_the_tsv_numbers():
    path = FORMATS / "Segesta.wcrfx"
    robot = read_wcrfx(path)
    segesta = peer("Segesta", "wcrfx")
    assert_same_numbers(robot, segesta)
    np.testing.assert_array_equal(robot.tension_limits, [[40.0, 1000.0]] * 8)
    assert robot.name == "SEGESTA" and "Uni. Duisburg" in robot.source
    # several cables share a platform point on this robot, which is valid
    assert len({tuple(b) for b in robot.platform.tolist()}) < robot.m
    assert load_robot(path) == robot
    assert_same_numbers(library.load("Segesta (WireX)"), segesta)


# -- round trips TSV -> file -> importer == library TOML -----------------------------------------

CASPR_FILES = sorted({p.path for p in PEERS if p.repo == CASPR})


@needs_shared
@pytest.mark.parametrize("source_path", CASPR_FILES, ids=[Path(p).stem for p in CASPR_FILES])
def test_caspr_file_with_all_cable_sets_round_trips(tmp_path, source_path):
    """Each CASPR source file rebuilt from the TSV, with all its cable sets."""
    by_name = {id(p): n for n, p in EXPECTED.items()}
    peers = [p for p in PEERS if p.path == source_path]
    sets = {
        set_id(p): [caspr_cable(r, pulley="(pulley)" in p.variant) for r in p.rows] for p in peers
    }
    default = "original" if "original" in sets else next(iter(sets))
    path = tmp_path / Path(source_path).name
    path.write_text(caspr_file(sets, default), encoding="utf-8")
    for p in peers:
        robot = read_caspr_xml(path, cable_set=set_id(p))
        assert_same_numbers(robot, p)
        stored = library.load(by_name[id(p)])
        np.testing.assert_array_equal(robot.base, stored.base)
        np.testing.assert_array_equal(robot.platform, stored.platform)
        if p.tension is not None:
            np.testing.assert_array_equal(robot.tension_limits, stored.tension_limits)
    assert_same_numbers(read_caspr_xml(path), next(p for p in peers if set_id(p) == default))


@needs_shared
@pytest.mark.parametrize("fmt", ["caspr", "wcrfx"])
@pytest.mark.parametrize("name", sorted(EXPECTED), ids=sorted(EXPECTED))
def test_every_tsv_robot_round_trips_through_both_formats(tmp_path, name, fmt):
    """Every TSV variant (CASPR, WireX, cdpyr and WiPy3 rows alike) written in both formats."""
    p = EXPECTED[name]
    if fmt == "caspr":
        path = tmp_path / "robot_cables.xml"
        path.write_text(
            caspr_file({"only": [caspr_cable(r) for r in p.rows]}, None), encoding="utf-8"
        )
        robot = read_caspr_xml(path)
        assert robot.name == "robot"
        tension = True
    else:
        path = tmp_path / "robot.wcrfx"
        path.write_text(peer_wcrfx(p), encoding="utf-8")
        robot = read_wcrfx(path)
        assert robot.name == f"robot (inner name {p.robot})"  # the file's name, the robot's kept
        tension = p.tension is None or p.uniform_tension
    stored = library.load(name)
    assert_same_numbers(robot, p, tension=tension)
    np.testing.assert_array_equal(robot.base, stored.base)
    np.testing.assert_array_equal(robot.platform, stored.platform)
    assert load_robot(path) == robot


# -- importer errors: one line naming the file, the cable and the field ---------------------------

BASE = [
    ("-4.0", "3.0", "5.0"),
    ("4.0", "3.0", "5.0"),
    ("4.0", "-3.0", "5.0"),
    ("-4.0", "-3.0", "5.0"),
    ("-4.0", "3.0", "1.0"),
    ("4.0", "3.0", "1.0"),
    ("4.0", "-3.0", "1.0"),
    ("-4.0", "-3.0", "1.0"),
]
PLAT = [
    ("-0.65", "0.125", "0.25"),
    ("0.65", "0.125", "0.25"),
    ("0.65", "-0.125", "0.25"),
    ("-0.65", "-0.125", "0.25"),
    ("-0.75", "0.1", "0.75"),
    ("0.75", "0.1", "0.75"),
    ("0.75", "-0.1", "0.75"),
    ("-0.75", "-0.1", "0.75"),
]


def rows(m: int = 8) -> list[dict]:
    return [
        {
            "cable": str(i + 1),
            "Ax": BASE[i][0],
            "Ay": BASE[i][1],
            "Az": BASE[i][2],
            "Bx": PLAT[i][0],
            "By": PLAT[i][1],
            "Bz": PLAT[i][2],
            "fmin": "0.0",
            "fmax": "200",
            "B_ref": "joint",
        }
        for i in range(m)
    ]


def caspr_with_cable3(tmp_path, old: str | None = None, new: str = "", m: int = 8) -> Path:
    """A valid 8-cable CASPR file whose cable 3 has ``old`` replaced by ``new``."""
    cables = [caspr_cable(r) for r in rows(m)]
    if old is not None:
        assert old in cables[2], old
        cables[2] = cables[2].replace(old, new, 1)
    path = tmp_path / "Test_cables.xml"
    path.write_text(
        caspr_file({"original": cables, "other": [caspr_cable(r) for r in rows()]}, "original"),
        encoding="utf-8",
    )
    return path


def check_message(exc: pytest.ExceptionInfo, path: Path, words: list[str]) -> None:
    message = str(exc.value)
    assert "\n" not in message, message
    assert str(path) in message, message
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"


BASE3 = "<location>4.0 -3.0 5.0</location>"
PLAT3 = "<location>0.65 -0.125 0.25</location>"
PLAT3_BLOCK = (
    f"        <attachment>\n          <link>1</link>\n          {PLAT3}\n        </attachment>\n"
)
CASPR_CABLE_ERRORS = {
    "location-not-a-number": (
        PLAT3,
        "<location>0.65 abc 0.25</location>",
        ["'location'", "'abc'"],
    ),
    "location-nan": (PLAT3, "<location>nan 0 0</location>", ["'location'", "finite"]),
    "location-inf": (BASE3, "<location>4.0 inf 5.0</location>", ["'location'", "finite"]),
    "location-two-numbers": (BASE3, "<location>4.0 -3.0</location>", ["'location'", "3 numbers"]),
    "location-empty": (BASE3, "<location></location>", ["'location'", "3 numbers"]),
    "location-missing": (BASE3, "", ["'location'", "missing"]),
    "link-missing": ("<link>0</link>", "", ["'link'", "missing"]),
    "link-two": ("<link>1</link>", "<link>2</link>", ["'link'", "'2'"]),
    "link-word": ("<link>0</link>", "<link>base</link>", ["'link'", "'base'"]),
    "two-base-attachments": (
        "<link>1</link>",
        "<link>0</link>",
        ["'attachments'", "2 on the base"],
    ),
    "no-platform-attachment": (PLAT3_BLOCK, "", ["'attachments'", "0 on the platform"]),
    "unknown-attachment": (PLAT3_BLOCK, "        <via_point/>\n", ["<via_point>", "unsupported"]),
    "no-attachments": (
        "<attachments>",
        "<attachments_gone/><attachments>",
        ["'attachments'", "missing"],
    ),
    "force-min-word": (
        "<force_min>0.0</force_min>",
        "<force_min>zero</force_min>",
        ["'force_min'", "'zero'"],
    ),
    "force-max-nan": (
        "<force_max>200</force_max>",
        "<force_max>NaN</force_max>",
        ["'force_max'", "finite"],
    ),
    "force-min-above-max": (
        "<force_min>0.0</force_min>",
        "<force_min>500</force_min>",
        ["'force_min'", "force_max"],
    ),
    "force-min-negative": (
        "<force_min>0.0</force_min>",
        "<force_min>-1</force_min>",
        ["'force_min'", "0 <="],
    ),
}


@pytest.mark.parametrize(
    "old,new,words", CASPR_CABLE_ERRORS.values(), ids=CASPR_CABLE_ERRORS.keys()
)
def test_caspr_bad_cable_names_file_cable_and_field(tmp_path, old, new, words):
    path = caspr_with_cable3(tmp_path, old, new)
    if old == "<attachments>":  # the cable_ideal keeps no <attachments> element at all
        text = path.read_text(encoding="utf-8")
        start = text.index("<attachments_gone/>")
        end = text.index("</attachments>", start) + len("</attachments>")
        path.write_text(text[:start] + text[end:], encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["cable set 'original'", "cable 3", "'cable 3'"] + words)


def test_caspr_cable_set_choice_and_errors(tmp_path):
    cables = [caspr_cable(r) for r in rows()]
    path = tmp_path / "Sets_cables.xml"
    moved = [caspr_cable(dict(r, Az="9.0")) for r in rows()]

    path.write_text(caspr_file({"a": cables, "b": moved}, "b"), encoding="utf-8")
    assert read_caspr_xml(path).base[0, 2] == 9.0
    assert read_caspr_xml(path).name == "Sets"
    assert read_caspr_xml(path, cable_set="a").name == "Sets a"
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path, cable_set="nope")
    check_message(exc, path, ["'nope'", "'a'", "'b'"])

    path.write_text(caspr_file({"a": cables, "b": moved}, "missing_set"), encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["default_cable_set", "'missing_set'", "'a'", "'b'"])

    path.write_text(caspr_file({"a": cables, "b": moved}, None), encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["default_cable_set"])
    assert read_caspr_xml(path, cable_set="b").base[0, 2] == 9.0

    path.write_text(caspr_file({"only": cables}, None), encoding="utf-8")
    assert read_caspr_xml(path).m == 8


@pytest.mark.parametrize(
    "text,words",
    [
        (caspr_file({"original": []}, "original"), ["cable set 'original'", "no cables"]),
        (caspr_file({}, None), ["cable_set"]),
        ('<?xml version="1.0"?>\n<bodies><link_rigid/></bodies>\n', ["<cables>", "<bodies>"]),
        ("<cables><cable_set id='a'>", ["XML"]),
        ("", ["XML"]),
    ],
    ids=["empty-set", "no-sets", "wrong-root", "truncated", "empty-file"],
)
def test_caspr_bad_file(tmp_path, text, words):
    path = tmp_path / "Bad_cables.xml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, words)


def test_caspr_missing_file(tmp_path):
    path = tmp_path / "missing_cables.xml"
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["cannot read"])
    with pytest.raises(RobotFileError) as exc:
        load_robot(path)
    check_message(exc, path, [])


def test_caspr_fewer_than_seven_cables(tmp_path):
    path = caspr_with_cable3(tmp_path, m=6)
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["6 cables", "7", "'original'"])


def test_caspr_identical_cables(tmp_path):
    cables = [caspr_cable(r) for r in rows()]
    cables[4] = cables[1].replace('name="cable 2"', 'name="cable 5"')
    path = tmp_path / "Twins_cables.xml"
    path.write_text(caspr_file({"original": cables}, "original"), encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["cable 5", "cable 2", "identical"])


def test_caspr_other_cable_kinds_shared_points_and_partial_limits(tmp_path):
    r = rows()
    r[1] = dict(
        r[1], Bx=r[0]["Bx"], By=r[0]["By"], Bz=r[0]["Bz"]
    )  # cables 1 and 2 share a platform point
    r[6] = dict(r[6], fmax="")  # cable 7 states no upper limit: no tension limits at all
    cables = [caspr_cable(x) for x in r]
    cables[3] = caspr_cable(r[3], kind="cable_linear_spring")
    path = tmp_path / "Mixed_cables.xml"
    text = caspr_file({"original": cables}, "original")
    text = text.replace(
        "  </cable_set>",
        "    <cable_note>no attachments: not a cable</cable_note>\n  </cable_set>",
    )
    path.write_text(text, encoding="utf-8")
    robot = read_caspr_xml(path)
    assert robot.m == 8 and robot.tension_limits is None
    np.testing.assert_array_equal(robot.platform[0], robot.platform[1])
    np.testing.assert_array_equal(robot.base, [[float(v) for v in b] for b in BASE])


def test_caspr_pulley_anchor_and_escaped_names(tmp_path):
    cables = [caspr_cable(r, pulley=(i % 2 == 0)) for i, r in enumerate(rows())]
    odd_name = 'cable <1> & "a"'
    cables[0] = cables[0].replace('name="cable 1"', "name=" + quoteattr(odd_name))
    path = tmp_path / "Pulley_cables.xml"
    path.write_text(caspr_file({"original": cables}, "original"), encoding="utf-8")
    robot = read_caspr_xml(path)
    np.testing.assert_array_equal(robot.base, [[float(v) for v in b] for b in BASE])
    assert robot.cable_names[0] == odd_name
    bad = path.read_text(encoding="utf-8").replace(
        "<fixed_location>4.0 -3.0 5.0", "<fixed_location>4.0 x 5.0", 1
    )
    path.write_text(bad, encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_caspr_xml(path)
    check_message(exc, path, ["cable 3", "'fixed_location'", "'x'"])


def wcrfx_with_chain3(
    tmp_path,
    old: str | None = None,
    new: str = "",
    m: int = 8,
    loads: tuple[str, str] | None = ("40.000000", "1000.000000"),
) -> Path:
    chains = [wcrfx_chain(i + 1, BASE[i], PLAT[i]) for i in range(m)]
    if old is not None:
        assert old in chains[2], old
        chains[2] = chains[2].replace(old, new, 1)
    path = tmp_path / "Test.wcrfx"
    path.write_text(wcrfx_file(chains, name="TEST", loads=loads), encoding="utf-8")
    return path


WCRFX_CHAIN_ERRORS = {
    "platform-y-missing": ('y="-0.125" ', "", ["<platform>", "'y'", "missing"]),
    "base-x-word": ('x="4.0"', 'x="four"', ["<base>", "'x'", "'four'"]),
    "base-z-nan": ('z="5.0"', 'z="nan"', ["<base>", "'z'", "finite"]),
    "platform-x-inf": ('x="0.65"', 'x="-inf"', ["<platform>", "'x'", "finite"]),
    "base-y-empty": ('y="-3.0"', 'y=""', ["<base>", "'y'", "number"]),
    "platform-missing": ("<platform ", "<platform_gone ", ["<platform>", "missing"]),
    "base-missing": ("<base ", "<base_gone ", ["<base>", "missing"]),
}


@pytest.mark.parametrize(
    "old,new,words", WCRFX_CHAIN_ERRORS.values(), ids=WCRFX_CHAIN_ERRORS.keys()
)
def test_wcrfx_bad_chain_names_file_chain_and_field(tmp_path, old, new, words):
    path = wcrfx_with_chain3(tmp_path, old, new)
    with pytest.raises(RobotFileError) as exc:
        read_wcrfx(path)
    check_message(exc, path, ["chain 3", "id '3'"] + words)


@pytest.mark.parametrize(
    "loads,words",
    [
        (("abc", "1000"), ["'min_cable_load'", "'abc'"]),
        (("40", "nan"), ["'max_cable_load'", "finite"]),
        (("500", "100"), ["min_cable_load <= max_cable_load"]),
        (("-1", "100"), ["0 <="]),
    ],
    ids=["min-word", "max-nan", "min-above-max", "negative"],
)
def test_wcrfx_bad_cable_loads(tmp_path, loads, words):
    path = wcrfx_with_chain3(tmp_path, loads=loads)
    with pytest.raises(RobotFileError) as exc:
        read_wcrfx(path)
    check_message(exc, path, ["<application>"] + words)


def test_wcrfx_valid_file_details(tmp_path):
    robot = read_wcrfx(wcrfx_with_chain3(tmp_path))
    assert robot.name == "TEST" and robot.m == 8
    assert robot.cable_names == tuple(f"chain {i}" for i in range(1, 9))
    np.testing.assert_array_equal(robot.tension_limits, [[40.0, 1000.0]] * 8)
    np.testing.assert_array_equal(robot.platform, [[float(v) for v in p] for p in PLAT])
    no_loads = read_wcrfx(wcrfx_with_chain3(tmp_path, loads=None))
    assert no_loads.tension_limits is None
    path = tmp_path / "Stem.wcrfx"
    path.write_text(
        wcrfx_file([wcrfx_chain(i + 1, BASE[i], PLAT[i]) for i in range(8)]).replace(
            ' name="robot"', ""
        ),
        encoding="utf-8",
    )
    assert read_wcrfx(path).name == "Stem"


@pytest.mark.parametrize(
    "text,words",
    [
        (wcrfx_file([]), ["no cables", "<chain>"]),
        ('<models version="0.31"><winch name="w"/></models>', ["<robot>"]),
        ('<models version="0.31"><robot name="x">', ["XML"]),
    ],
    ids=["no-chains", "no-robot", "truncated"],
)
def test_wcrfx_bad_file(tmp_path, text, words):
    path = tmp_path / "Bad.wcrfx"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_wcrfx(path)
    check_message(exc, path, words)


def test_wcrfx_fewer_than_seven_and_identical_chains(tmp_path):
    path = wcrfx_with_chain3(tmp_path, m=6)
    with pytest.raises(RobotFileError) as exc:
        read_wcrfx(path)
    check_message(exc, path, ["6 cables", "7"])
    chains = [wcrfx_chain(i + 1, BASE[i], PLAT[i]) for i in range(8)]
    chains[6] = wcrfx_chain(7, BASE[0], PLAT[0])
    path.write_text(wcrfx_file(chains), encoding="utf-8")
    with pytest.raises(RobotFileError) as exc:
        read_wcrfx(path)
    check_message(exc, path, ["cable 7", "cable 1", "identical"])


# -- the bundled library -----------------------------------------------------------------------


def test_library_robots_load_and_are_named_uniquely():
    names = library.names()
    assert len(names) == 40
    assert len({norm(n) for n in names}) == len(names)
    assert names == sorted(names, key=str.lower)
    for name in names:
        robot = library.load(name)
        assert robot.name == name
        assert robot.m >= 7
        assert robot.source and " @ " in robot.source and "peer_geometries.tsv" in robot.source
        assert re.search(r"@ [0-9a-f]{40}", robot.source), robot.source
        assert robot.notes
        assert library.load(name) == robot


def test_library_files_are_canonical_and_slugged():
    files = sorted(LIBRARY_DIR.glob("*.toml"))
    assert len(files) == 40
    for path in files:
        robot = Robot.from_toml(path)
        assert path.read_text(encoding="utf-8") == robot.to_toml(), (
            f"{path.name} is not what to_toml writes"
        )
        assert path.stem == re.sub(r"[^0-9a-z]+", "-", robot.name.lower()).strip("-")


@pytest.mark.parametrize(
    "spelling", ["IPAnema 2", "IPAnema-2", "ipanema_2", "IPANEMA 2", " ipanema (2) ", "ipanema-2"]
)
def test_library_lookup_ignores_case_and_separators(spelling):
    robot = library.load(spelling)
    assert robot.name == "IPAnema 2"
    assert "darwinlau/CASPR" in robot.source and "IPAnema_2_cables.xml" in robot.source
    assert "'original'" in robot.notes
    assert load_robot(spelling) == robot


def test_library_distinguishes_colliding_names():
    assert "WireX" in library.load("IPAnema2 (WireX)").source
    assert "darwinlau/CASPR" in library.load("CoGiRo").source
    assert "WireX" in library.load("cogiro-wirex").source
    assert "cdpyr" in library.load("CoGiRo (cdpyr)").source
    assert library.load("SEGESTA").m == 10
    assert library.load("Segesta (WireX)").m == 8 and library.load("SeGeSTA (cdpyr)").m == 8
    assert "darwinlau/CASPR" in library.load("MACARM").source
    assert "WireX" in library.load("MACARM (WireX)").source


def test_library_unknown_name_suggests_close_matches():
    with pytest.raises(InputError) as exc:
        library.load("IPAnema 9")
    message = str(exc.value)
    assert "'IPAnema 9'" in message and "did you mean" in message and "'IPAnema 2'" in message
    with pytest.raises(InputError):
        library.load("no such robot at all")


def test_library_entries():
    entries = library.entries()
    assert [e.name for e in entries] == library.names()
    for e in entries:
        name, m, size, suspended = e
        robot = library.load(name)
        assert m == robot.m and suspended is robot.suspended
        assert size.shape == (3,)
        np.testing.assert_array_equal(size, robot.frame_size)
        assert np.all(size >= 0)


def test_library_suspended_and_no_closure_notes():
    suspended = {n for n in library.names() if library.load(n).suspended}
    assert suspended == SUSPENDED
    for name in library.names():
        notes = library.load(name).notes
        if name in NO_WC_NOT_SUSPENDED:
            assert "0/729" in notes and "no wrench-closure pose" in notes
        else:
            assert "no wrench-closure pose" not in notes
        if name in SUSPENDED:
            assert "0/729" in notes and "Suspended" in notes


def test_library_is_not_read_at_import():
    code = (
        "import cdpr_design, cdpr_design.library as lib; "
        "assert lib._index.cache_info().currsize == 0; assert "
        "lib._load_file.cache_info().currsize == 0"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=REPO)


@needs_shared
def test_library_names_follow_the_tsv():
    assert len(PEERS) == 40
    assert sorted(EXPECTED) == sorted(library.names())


@needs_shared
@pytest.mark.parametrize("name", sorted(EXPECTED), ids=sorted(EXPECTED))
def test_library_numbers_equal_the_tsv(name):
    p = EXPECTED[name]
    robot = library.load(name)
    assert_same_numbers(robot, p)
    assert robot.m == len(p.rows)
    assert robot.source == f"{p.repo} {p.path} @ {p.commit}, via shared/robots/peer_geometries.tsv"
    assert repr(p.variant) in robot.notes
    assert robot.suspended is (name in SUSPENDED)


@needs_shared
def test_library_notes_quote_the_tsv_spot_check():
    pattern = re.compile(r"^# (.{26}) (.{30}) m=\s*(\d+) .* WC\s+(\d+)/(\d+)")
    checks = [m.groups() for m in map(pattern.match, COMMENTS) if m]
    assert len(checks) == len(PEERS)
    names = {id(p): n for n, p in EXPECTED.items()}
    for (robot_col, variant_col, m, wc, n), p in zip(checks, PEERS):  # same order as the data
        assert p.robot.startswith(robot_col.rstrip()) and int(m) == len(p.rows), (
            robot_col,
            p.label,
        )
        assert p.variant.startswith(variant_col.rstrip()), (variant_col, p.label)
        notes = library.load(names[id(p)]).notes
        assert f"wrench closure at {wc}/{n} poses" in notes, (p.label, notes)


@needs_shared
def test_build_script_reproduces_the_library(tmp_path):
    result = subprocess.run(
        [
            sys.executable,
            str(REPO / "scripts" / "build_library.py"),
            str(TSV),
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        cwd=REPO,
    )
    assert result.returncode == 0, result.stderr
    built = {p.name: p.read_text(encoding="utf-8") for p in tmp_path.glob("*.toml")}
    bundled = {p.name: p.read_text(encoding="utf-8") for p in LIBRARY_DIR.glob("*.toml")}
    assert built.keys() == bundled.keys()
    for file_name, text in built.items():
        assert text == bundled[file_name], (
            f"{file_name} differs from a fresh build: run scripts/build_library.py"
        )
