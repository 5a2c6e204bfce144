#!/usr/bin/env python3
"""Build the bundled robot library (``cdpr_design/library/*.toml``) from the peer TSV.

Reads ``shared/robots/peer_geometries.tsv`` (one row per cable, '#' comment lines) and
writes one robot TOML per (robot, variant) with :meth:`Robot.to_toml`:

- ``name``: the TSV robot, plus the variant for CASPR cable sets other than
  ``original``; names that collide (ignoring case and non-alphanumerics) keep the CASPR
  one plain and suffix the others with `` (WireX)``, `` (cdpyr)`` or `` (WiPy3)``;
- ``source``: repository, path and commit from the TSV;
- ``notes``: the TSV's wrench-closure spot check for the variant (the
  ``# ---- Sanity check`` lines) and what the B_ref / pulley columns say;
- ``tension``: fmin/fmax when the TSV gives them for every cable;
- ``suspended = true`` for the suspended designs the TSV's sanity-check header names.

File names are slugs of the names.  Stale ``*.toml`` files in the output folder are
removed.  Usage::

    python scripts/build_library.py [TSV] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import fnmatch
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULT_TSV = REPO.parent / "shared" / "robots" / "peer_geometries.tsv"
DEFAULT_OUT = REPO / "cdpr_design" / "library"

if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from cdpr_design.robot import Robot  # noqa: E402

COLUMNS = [
    "robot",
    "variant",
    "n_cables",
    "cable",
    "Ax",
    "Ay",
    "Az",
    "Bx",
    "By",
    "Bz",
    "units",
    "B_ref",
    "fmin",
    "fmax",
    "source_repo",
    "source_path",
    "commit",
]
UNITS = {"m": 1.0, "mm": 1e-3}
CASPR = "darwinlau/CASPR"
#: Name suffix for the non-CASPR copy of a robot whose name collides with another one.
SUFFIX = {
    "gldkhoward/WireX": "WireX",
    "cable-robots/cdpyr": "cdpyr",
    "aadithyaram1997/my_projects": "WiPy3",
}
TSV_REF = "shared/robots/peer_geometries.tsv"

# '# <robot:26> <variant:30> m= 8 zspread=  2.00 xy=  4.00 WC 729/729 (0.66 ms/pose)'
_ROBOT_W, _VARIANT_W = 26, 30
_CHECK = re.compile(
    rf"^# (?P<robot>.{{{_ROBOT_W}}}) (?P<variant>.{{{_VARIANT_W}}}) m=\s*(?P<m>\d+)\s+"
    r"zspread=\s*(?P<zspread>[\d.]+)\s+xy=\s*(?P<xy>[\d.]+)\s+WC\s+(?P<wc>\d+)/(?P<n>\d+)"
)
_SUSPENDED = re.compile(r"Suspended[^(]*designs\s*\((?P<names>[^)]*)\)")


@dataclass
class Variant:
    """All TSV rows of one (robot, variant)."""

    robot: str
    variant: str
    repo: str
    path: str
    commit: str
    rows: list[dict] = field(default_factory=list)


@dataclass
class Check:
    """One wrench-closure spot-check line of the TSV."""

    robot: str
    variant: str
    m: int
    wc: int
    n: int


def read_tsv(path: Path) -> tuple[list[Variant], list[str]]:
    """Variants in file order and the comment lines of the TSV."""
    comments, data = [], []
    with open(path, encoding="utf-8", newline="") as fh:
        for line in fh:
            line = line.rstrip("\n").rstrip("\r")
            if line.startswith("#"):
                comments.append(line)
            elif line.strip():
                data.append(line)
    reader = csv.reader(data, delimiter="\t", quoting=csv.QUOTE_NONE)
    header = next(reader)
    if header != COLUMNS:
        raise ValueError(f"{path}: unexpected header {header}; expected {COLUMNS}")
    variants: dict[tuple[str, str], Variant] = {}
    for lineno, values in enumerate(reader, start=2):
        if len(values) != len(COLUMNS):
            raise ValueError(
                f"{path}: data row {lineno}: {len(values)} columns, expected {len(COLUMNS)}"
            )
        row = dict(zip(COLUMNS, values))
        key = (row["robot"], row["variant"])
        if key not in variants:
            variants[key] = Variant(
                row["robot"], row["variant"], row["source_repo"], row["source_path"], row["commit"]
            )
        v = variants[key]
        if (row["source_repo"], row["source_path"], row["commit"]) != (v.repo, v.path, v.commit):
            raise ValueError(
                f"{path}: {key}: cable {row['cable']} cites another source than cable 1"
            )
        v.rows.append(row)
    for v in variants.values():
        m = len(v.rows)
        if [r["cable"] for r in v.rows] != [str(i) for i in range(1, m + 1)] or any(
            int(r["n_cables"]) != m for r in v.rows
        ):
            raise ValueError(
                f"{path}: {v.robot!r} {v.variant!r}: cables must be numbered 1..n_cables in order"
            )
    return list(variants.values()), comments


def read_checks(comments: list[str], variants: list[Variant]) -> dict[int, Check]:
    """The spot-check line of each variant, keyed by the variant's index.

    The robot and variant columns of those lines are cut at 26 and 30 characters; a
    column that fills its width is matched as a prefix, any other exactly.
    """
    checks: dict[int, Check] = {}
    for line in comments:
        match = _CHECK.match(line)
        if not match:
            continue
        robot, variant = match["robot"].rstrip(), match["variant"].rstrip()
        m = int(match["m"])

        def same(full: str, cut: str, width: int) -> bool:
            return full == cut or (len(cut) == width and full.startswith(cut))

        found = [
            i
            for i, v in enumerate(variants)
            if len(v.rows) == m
            and same(v.robot, robot, _ROBOT_W)
            and same(v.variant, variant, _VARIANT_W)
        ]
        if len(found) != 1:
            raise ValueError(f"spot-check line matches {len(found)} variants: {line!r}")
        if found[0] in checks:
            raise ValueError(
                f"two spot-check lines for {variants[found[0]].robot!r} "
                f"{variants[found[0]].variant!r}"
            )
        checks[found[0]] = Check(robot, variant, m, int(match["wc"]), int(match["n"]))
    missing = [f"{v.robot} | {v.variant}" for i, v in enumerate(variants) if i not in checks]
    if missing:
        raise ValueError(f"no spot-check line for: {missing}")
    return checks


def suspended_patterns(comments: list[str]) -> list[str]:
    """The robot name patterns of the 'Suspended/planar-anchor designs (...)' comment."""
    for line in comments:
        match = _SUSPENDED.search(line)
        if match:
            return [p.strip() for p in match["names"].split(",") if p.strip()]
    raise ValueError(
        "the TSV does not name its suspended designs ('Suspended/planar-anchor designs (...)')"
    )


def is_suspended(robot: str, patterns: list[str]) -> bool:
    """Whether ``robot`` matches a pattern (case-insensitive, '*' wildcard)."""
    return any(fnmatch.fnmatch(robot.lower(), p.lower()) for p in patterns)


def base_name(v: Variant) -> str:
    """The robot name before collisions are resolved.

    The TSV robot alone for the "original" variant, WireX files ("wcrfx ..."), cdpyr
    samples ("sample.*") and the WiPy3 scripts (whose variant column says how the one
    geometry of the script was read); otherwise robot and variant (CASPR cable sets).
    """
    plain = (
        v.variant == "original"
        or v.variant.startswith("wcrfx")
        or v.variant.startswith("sample.")
        or v.repo != CASPR
    )
    return v.robot if plain else f"{v.robot} {v.variant}"


def key(name: str) -> str:
    """Lookup key: lower case, alphanumerics only (as :func:`cdpr_design.library.load`)."""
    return re.sub(r"[^0-9a-z]", "", name.lower())


def slug(name: str) -> str:
    """File stem: lower case, runs of non-alphanumerics replaced by '-'."""
    return re.sub(r"[^0-9a-z]+", "-", name.lower()).strip("-")


def assign_names(variants: list[Variant]) -> list[str]:
    """Unique names: on a collision the CASPR robot stays plain, others get a suffix."""
    names = [base_name(v) for v in variants]
    groups: dict[str, list[int]] = {}
    for i, n in enumerate(names):
        groups.setdefault(key(n), []).append(i)
    for members in groups.values():
        if len(members) < 2:
            continue
        caspr = [i for i in members if variants[i].repo == CASPR]
        if len(caspr) > 1:
            raise ValueError(f"CASPR names collide: {[names[i] for i in caspr]}")
        plain = caspr[0] if caspr else members[0]
        for i in members:
            if i != plain:
                if variants[i].repo not in SUFFIX:
                    raise ValueError(
                        f"no name suffix for repository {variants[i].repo!r} ({names[i]!r})"
                    )
                names[i] = f"{names[i]} ({SUFFIX[variants[i].repo]})"
    for what, fn in (("lookup key", key), ("file name", slug)):
        seen: dict[str, str] = {}
        for n in names:
            if fn(n) in seen:
                raise ValueError(f"{seen[fn(n)]!r} and {n!r} have the same {what} {fn(n)!r}")
            seen[fn(n)] = n
    return names


def notes_for(v: Variant, check: Check, suspended: bool) -> str:
    """The ``notes`` text: provenance details and the spot-check result."""
    parts = [f"From {TSV_REF}: robot {v.robot!r}, variant {v.variant!r}."]
    refs = {r["B_ref"] for r in v.rows}
    if refs == {"com"}:
        parts.append(
            "Platform points are given relative to the centre of mass, which the source file "
            "puts at 0 0 0 (the platform reference point)."
        )
    elif refs == {"joint"}:
        parts.append("Platform points are given relative to the platform joint (reference point).")
    if "(pulley)" in v.variant:
        parts.append("Base anchors are the fixed_location of CASPR base_rotating_pulley elements.")
    parts.append(
        "Wrench-closure spot check in the TSV (LP W t = 0, t >= 1, rank W = 6; identity "
        "orientation; 9x9x9 grid over the central 60% of the anchor bounding box"
        + (", placed below the anchors" if suspended else "")
        + f"): wrench closure at {check.wc}/{check.n} poses."
    )
    if suspended:
        parts.append(
            "Suspended design: its wrench-closure workspace is empty by construction; "
            "do not use it as a wrench-closure workspace fixture."
        )
    elif check.wc == 0:
        parts.append(
            "The spot check found no wrench-closure pose: this design may have an empty "
            "wrench-closure workspace (not a suspended design)."
        )
    return " ".join(parts)


def build_robot(v: Variant, name: str, check: Check, suspended: bool) -> Robot:
    """The :class:`Robot` of one TSV variant."""
    units = {r["units"] for r in v.rows}
    if len(units) != 1 or next(iter(units)) not in UNITS:
        raise ValueError(
            f"{v.robot!r} {v.variant!r}: units {sorted(units)}; expected one of {sorted(UNITS)}"
        )
    scale = UNITS[units.pop()]
    base = [[float(r[c]) * scale for c in ("Ax", "Ay", "Az")] for r in v.rows]
    platform = [[float(r[c]) * scale for c in ("Bx", "By", "Bz")] for r in v.rows]
    given = [r["fmin"].strip() != "" and r["fmax"].strip() != "" for r in v.rows]
    tension = [[float(r["fmin"]), float(r["fmax"])] for r in v.rows] if all(given) else None
    return Robot(
        base=base,
        platform=platform,
        name=name,
        source=f"{v.repo} {v.path} @ {v.commit}, via {TSV_REF}",
        notes=notes_for(v, check, suspended),
        tension_limits=tension,
        suspended=suspended,
        origin=f"{TSV_REF}: {v.robot} | {v.variant}",
    )


def build(tsv: Path) -> list[tuple[str, Robot]]:
    """(file stem, robot) for every variant of the TSV, in file order."""
    variants, comments = read_tsv(tsv)
    checks = read_checks(comments, variants)
    patterns = suspended_patterns(comments)
    names = assign_names(variants)
    out = []
    for i, (v, name) in enumerate(zip(variants, names)):
        robot = build_robot(v, name, checks[i], is_suspended(v.robot, patterns))
        out.append((slug(name), robot))
    return out


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "tsv", nargs="?", type=Path, default=DEFAULT_TSV, help=f"peer TSV (default {DEFAULT_TSV})"
    )
    parser.add_argument(
        "--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})"
    )
    args = parser.parse_args(argv)
    try:
        robots = build(args.tsv)
    except (OSError, ValueError) as exc:
        print(f"build_library: {exc}", file=sys.stderr)
        return 1
    args.out.mkdir(parents=True, exist_ok=True)
    written = set()
    for stem, robot in robots:
        target = args.out / f"{stem}.toml"
        robot.to_toml(target)
        written.add(target.name)
        flag = "  suspended" if robot.suspended else ""
        print(f"{target.name:48s} {robot.name!r:52s} m={robot.m}{flag}")
    for stale in sorted(args.out.glob("*.toml")):
        if stale.name not in written:
            stale.unlink()
            print(f"removed stale {stale.name}")
    print(f"{len(robots)} robots written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
