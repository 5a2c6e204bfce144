"""Fuzzers of the files a user writes: robot, wrench-set and study TOML files.

Each draws a valid file (the 1 m example robot, the example wrench set, the tiny study),
damages it (keys deleted or added, values replaced by any TOML value, lists cut or grown,
then sometimes the text itself cut, spliced or made invalid UTF-8) and runs the command that
reads it, in-process.  Every file is either accepted (exit 0) or refused in one line on
stderr, naming the file, with exit code 2: never a traceback, never an exception out of
the command.  A refused study leaves no results folder.

In the suite the deterministic profile draws a few dozen cases per file kind; the closing
run draws 10,000 each::

    pytest tests/cli/test_fuzz_files.py -p no:cacheprovider \\
        --hypothesis-profile fuzz --hypothesis-show-statistics
"""

from __future__ import annotations

import contextlib
import copy
import io
import itertools
import math
import shutil
import tempfile
import warnings
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from cdpr_design import load_robot
from cdpr_design.cli import main
from cdpr_design.design import StudyConfig
from cdpr_design.errors import StudyFileError
from tests.common import EXAMPLES, FAST, tiny_study

_NAMES = itertools.count()

# -- any TOML value ---------------------------------------------------------------------
_KEY = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), min_size=1, max_size=8)
_SCALAR = st.one_of(
    st.integers(-(2**63), 2**63 - 1),
    st.sampled_from([0, 1, -1, 2, 3, 6, 7, 8, 12, 1000, 10**9]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, math.inf, -math.inf, math.nan, 0.5, -1.0]),
    st.text(max_size=12),
    st.sampled_from(
        ["", "m", "mm", "none", "posts", "free", "tpe", FAST, "IPAnema 2", "x", "xy", "bound"]
    ),
    st.booleans(),
    st.datetimes(),
    st.dates(),
)
_VALUE = st.recursive(
    _SCALAR,
    lambda inner: st.lists(inner, max_size=6) | st.dictionaries(_KEY, inner, max_size=4),
    max_leaves=10,
)


def _paths(tree, prefix=()):
    """Every path into the nested dicts and lists of ``tree``."""
    yield prefix
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield from _paths(v, prefix + (i,))


def _at(tree, path):
    for p in path:
        tree = tree[p]
    return tree


@st.composite
def damaged(draw, valid: dict) -> bytes:
    """The TOML text of ``valid`` damaged by one to four structural changes and, one time in
    four, a change of the text itself."""
    import tomli_w

    tree = copy.deepcopy(valid)
    for _ in range(draw(st.integers(1, 4))):
        path = draw(st.sampled_from(list(_paths(tree))))
        op = draw(st.sampled_from(["replace", "delete", "add", "cut", "grow", "wrap"]))
        if not path:
            if op == "add":
                tree[draw(_KEY)] = draw(_VALUE)
            continue
        parent, last = _at(tree, path[:-1]), path[-1]
        node = parent[last]
        if op == "replace":
            parent[last] = draw(_VALUE)
        elif op == "delete":
            del parent[last]
        elif op == "add" and isinstance(node, dict):
            node[draw(_KEY)] = draw(_VALUE)
        elif op == "cut" and isinstance(node, list) and node:
            del node[draw(st.integers(0, len(node) - 1)) :]
        elif op == "grow" and isinstance(node, list):
            node.append(copy.deepcopy(node[0]) if node and draw(st.booleans()) else draw(_VALUE))
        elif op == "wrap":
            parent[last] = [node]
    if not isinstance(tree, dict):
        tree = {"value": tree}
    try:
        text = tomli_w.dumps(tree).encode()
    except (TypeError, ValueError):  # a value TOML cannot hold (e.g. a key tomli_w refuses)
        text = b"x = 1\n"
    if draw(st.integers(0, 3)) == 0:
        cut = draw(st.integers(0, len(text)))
        op = draw(st.sampled_from(["truncate", "splice", "delete", "bytes"]))
        if op == "truncate":
            text = text[:cut]
        elif op == "splice":
            text = text[:cut] + draw(st.text(max_size=8)).encode() + text[cut:]
        elif op == "delete":
            text = text[:cut] + text[cut + draw(st.integers(1, 8)) :]
        else:
            text = text[:cut] + draw(st.binary(min_size=1, max_size=4)) + text[cut:]
    return text


def _run(*argv) -> tuple[int, str, str]:
    """``cdpr-design ARGV`` in-process: (exit code, stdout, stderr); an exception out of the
    command propagates (a failure of the property).  A refused file's run raises no Python
    warning either (it would print more lines in a real process)."""
    out, err = io.StringIO(), io.StringIO()
    with (
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
        warnings.catch_warnings(record=True) as raised,
    ):
        warnings.simplefilter("always")
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse
            code = exc.code
    if code != 0:
        assert not raised, [str(w.message) for w in raised]
    return code, out.getvalue(), err.getvalue()


def assert_accepted_or_one_line(code, out, err, path: Path) -> None:
    assert "Traceback" not in err and "Traceback" not in out, err
    event("accepted" if code == 0 else "refused")
    if code == 0:
        return
    assert code == 2, (code, err)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("cdpr-design: error: ") and str(path) in lines[0], lines[0]


@pytest.fixture(scope="module")
def folder():
    path = Path(tempfile.mkdtemp(prefix="cdpr-fuzz."))
    yield path
    shutil.rmtree(path, ignore_errors=True)


_FUZZ = settings(
    suppress_health_check=[
        HealthCheck.function_scoped_fixture,
        HealthCheck.too_slow,
        HealthCheck.filter_too_much,
        HealthCheck.data_too_large,
    ]
)


def _robot() -> dict:
    """The example robot with every optional key a robot file may have."""
    data = load_robot(FAST).to_dict()
    data.update(
        mass=0.5,
        gravity=9.81,
        frame={"min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 1.0]},
        platform_body={"min": [-0.05, -0.05, -0.05], "max": [0.05, 0.05, 0.05]},
        frame_body=[{"min": [0.4, 0.4, 0.0], "max": [0.6, 0.6, 0.1]}],
    )
    for k, cable in enumerate(data["cable"]):
        cable.setdefault("name", f"c{k}")
        cable.setdefault("tension", [1.0, 1000.0])
    return data


@_FUZZ
@given(text=damaged(_robot()))
def test_a_damaged_robot_file_is_read_or_refused_in_one_line(folder, text):
    path = folder / f"robot_{next(_NAMES)}.toml"
    path.write_bytes(text)
    assert_accepted_or_one_line(*_run("check", path, "--pose", 0.1, 0.2, 0.3), path)


def _wrench_set() -> dict:
    import tomllib

    return tomllib.loads((EXAMPLES / "wrench_set_small.toml").read_text())


@_FUZZ
@given(text=damaged(_wrench_set()))
def test_a_damaged_wrench_set_file_is_read_or_refused_in_one_line(folder, text):
    path = folder / f"wrench_{next(_NAMES)}.toml"
    path.write_bytes(text)
    assert_accepted_or_one_line(
        *_run("check", FAST, "--pose", 0.1, 0.2, 0.3, "--wrench-set", path), path
    )


@_FUZZ
@given(text=damaged(tiny_study()))
def test_a_damaged_study_file_is_read_or_refused_in_one_line(folder, text):
    """A study file that reads is a study (running it is not this test's business); one that
    does not is refused by ``optimise`` in one line, with no results folder made."""
    path = folder / f"study_{next(_NAMES)}.toml"
    path.write_bytes(text)
    try:
        StudyConfig.from_toml(path)
    except StudyFileError:
        pass
    else:
        event("accepted")
        return
    out = folder / f"res_{next(_NAMES)}"
    code, stdout, err = _run("optimise", path, "--out", out)
    assert code == 2 and stdout == "", (code, err)
    assert_accepted_or_one_line(code, stdout, err, path)
    assert not out.exists()
