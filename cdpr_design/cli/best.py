"""``cdpr-design best``: the best design of a study as a robot file."""

from __future__ import annotations

import json
from pathlib import Path

from . import _common

__all__ = ["add_arguments", "run", "result", "text"]


def add_arguments(p) -> None:
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument(
        "--out", metavar="FILE.toml", help="robot file to write (default: DIR/best.toml)"
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")


def result(args) -> dict:
    """Write the best design's robot file (and its orientation set when the study varies it);
    the ``--json`` object."""
    from .._files import write_text_atomic
    from ..design.best import best_design

    _common.check_suffix("--out", args.out, {".toml"})
    target = Path(args.out) if args.out else Path(args.results) / "best.toml"
    best = best_design(args.results, target)
    write_text_atomic(target, best["robot_toml"])
    if best["orientations_toml"] is not None:
        write_text_atomic(Path(best["orientations_file"]), best["orientations_toml"])
    info = {k: v for k, v in best.items() if k not in ("robot_toml", "orientations_toml")}
    info["robot_file"] = str(target)
    info["orientations_written"] = best["orientations_toml"] is not None
    return info


def text(info: dict) -> str:
    """The lines of :func:`result`."""
    lines = [
        f"trial {info['trial_id']}: volume {info['volume']:.8g} m³ ({info['m']} cables)"
        + (f", baseline {info['baseline']}" if info["baseline"] else "")
    ]
    if info["pareto_size"] > 1:
        lines.append(
            f"  one of {info['pareto_size']} designs on the Pareto front (the one of "
            "largest volume)"
        )
    lines.append(
        f"  written to {info['robot_file']}"
        + (f" and {info['orientations_file']}" if info["orientations_written"] else "")
    )
    lines.append(f"  reproduce: {info['reproduce']}")
    return "\n".join(lines)


def run(args) -> int:
    info = result(args)
    print(json.dumps(info) if args.json else text(info))
    return 0
