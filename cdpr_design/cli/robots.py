"""``cdpr-design robots [FILE]``: the bundled robot library, or what a robot file holds
(a CASPR file's cable sets with their cable counts, a WireX file's robots)."""

from __future__ import annotations

import json

__all__ = ["add_arguments", "run", "rows", "file_rows"]


def add_arguments(p) -> None:
    p.add_argument(
        "file",
        nargs="?",
        metavar="FILE",
        help="a robot file: list its cable sets (CASPR .xml) or robots (WireX .wcrfx) instead of "
        "the library",
    )
    p.add_argument("--json", action="store_true")


def rows() -> list[dict]:
    """One dict per bundled robot: name, m, frame_size [m], suspended (the ``--json`` list)."""
    from ..library import entries

    return [
        {"name": n, "m": m, "frame_size": [float(s) for s in size], "suspended": sus}
        for n, m, size, sus in entries()
    ]


def text(robots: list[dict]) -> str:
    """The table of :func:`rows`."""
    width = max(len(r["name"]) for r in robots)
    lines = [f"{'name':<{width}}  {'m':>2}  {'frame x × y × z [m]':<22} note"]
    for r in robots:
        dims = " × ".join(f"{s:.3g}" for s in r["frame_size"])
        lines.append(
            f"{r['name']:<{width}}  {r['m']:>2}  {dims:<22} "
            f"{'suspended: empty WCW' if r['suspended'] else ''}"
        )
    return "\n".join(lines)


def file_rows(path) -> dict:
    """The ``--json`` object of a robot file: its kind and its cable sets or robots."""
    from ..io import robot_file_contents

    c = robot_file_contents(path)
    out = {"file": str(c.path), "kind": c.kind}
    if c.cable_sets:
        out["cable_sets"] = [
            {
                "name": s.id,
                "m": s.m,
                "default": s.default,
                "pulleys": s.pulleys,
                "links": list(s.links),
                "usable": not s.problem,
                "problem": s.problem or None,
            }
            for s in c.cable_sets
        ]
    else:
        out["robots"] = [
            {
                "name": r.name,
                "inner_name": r.inner_name or None,
                "m": r.m,
                "motion_pattern": r.motion_pattern or None,
                "usable": r.m >= 7,
            }
            for r in c.robots
        ]
    return out


def file_text(out: dict) -> str:
    """The table of :func:`file_rows`."""
    if "cable_sets" in out:
        sets = out["cable_sets"]
        width = max(4, *(len(s["name"]) for s in sets))
        lines = [
            f"{out['file']}: {out['kind']}, {len(sets)} cable set(s); choose one with "
            "--cable-set NAME or FILE.xml#NAME",
            f"  {'set':<{width}}  {'m':>3}  note",
        ]
        for s in sets:
            note = [
                w
                for w, on in (
                    ("default", s["default"]),
                    (f"{s['pulleys']} on rotating pulleys", s["pulleys"]),
                    (s["problem"] or "", s["problem"]),
                )
                if on
            ]
            lines.append(f"  {s['name']:<{width}}  {s['m']:>3}  {'; '.join(note)}")
        return "\n".join(lines)
    robots = out["robots"]
    lines = [
        f"{out['file']}: {out['kind']}, {len(robots)} robot(s)"
        + ("; the first is read" if len(robots) > 1 else "")
    ]
    for r in robots:
        extra = "" if r["usable"] else "  (fewer than 7 cables: not a 6-DOF cable robot)"
        lines.append(f"  {r['name']}  {r['m']} cables{extra}")
    return "\n".join(lines)


def run(args) -> int:
    if args.file is not None:
        out = file_rows(args.file)
        print(json.dumps(out, indent=1) if args.json else file_text(out))
        return 0
    robots = rows()
    print(json.dumps(robots, indent=1) if args.json else text(robots))
    return 0
