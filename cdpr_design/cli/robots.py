"""``cdpr-design robots``: the bundled robot library."""

from __future__ import annotations

import json

__all__ = ["add_arguments", "run", "rows"]


def add_arguments(p) -> None:
    p.add_argument("--json", action="store_true")


def rows() -> list[dict]:
    """One dict per bundled robot: name, m, frame_size [m], suspended (the ``--json`` list)."""
    from ..library import entries

    return [{"name": n, "m": m, "frame_size": [float(s) for s in size], "suspended": sus} for n, m, size, sus in entries()]


def text(robots: list[dict]) -> str:
    """The table of :func:`rows`."""
    width = max(len(r["name"]) for r in robots)
    lines = [f"{'name':<{width}}  {'m':>2}  {'frame x × y × z [m]':<22} note"]
    for r in robots:
        dims = " × ".join(f"{s:.3g}" for s in r["frame_size"])
        lines.append(f"{r['name']:<{width}}  {r['m']:>2}  {dims:<22} {'suspended: empty WCW' if r['suspended'] else ''}")
    return "\n".join(lines)


def run(args) -> int:
    robots = rows()
    print(json.dumps(robots, indent=1) if args.json else text(robots))
    return 0
