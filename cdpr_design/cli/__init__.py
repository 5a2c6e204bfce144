"""Command-line interface: ``cdpr-design COMMAND ...``.

Thin layer: parse arguments, call the library, print.  Each command is a module of this
package with ``add_arguments(parser)`` and ``run(args) -> int``, listed in
:data:`COMMANDS`; a command with ``--json`` builds one dict and prints it either as JSON
or as text.  Bad input (a :class:`~cdpr_design.errors.CdprError`) prints one line on
stderr and exits with code 2, without a traceback and without writing a partial output
file.  A command stopped by its ``--time-limit`` exits with code 3: it prints what it had
(``"complete": false`` in its JSON) and a one-line reason on stderr, and writes no output
file.  A study stopped by an outside fault (:class:`~cdpr_design.errors.ResumableError`)
prints one line and exits with code 75 (the same command resumes it); one whose worker
failed (:class:`~cdpr_design.errors.WorkerError`, its traceback printed by the worker)
exits with code 1.  The command modules import the library only when they run, so that building the
parser (``cdpr-design --help``) loads none of it.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from typing import NamedTuple

from ..errors import CdprError, ResumableError, TimeLimitReached, WorkerError

__all__ = ["main", "build_parser", "COMMANDS", "CommandInfo", "RESUMABLE"]

#: Exit code of a run stopped by an outside fault (sysexits' EX_TEMPFAIL): run it again.
RESUMABLE = 75


class CommandInfo(NamedTuple):
    """A command: the module that implements it and its one-line summary."""

    module: str
    summary: str


#: The commands, in the order ``--help`` lists them.
COMMANDS: dict[str, CommandInfo] = {
    "robots": CommandInfo(
        f"{__name__}.robots", "list the bundled robot library, or a robot file's cable sets"
    ),
    "check": CommandInfo(f"{__name__}.check", "wrench closure and margin at poses"),
    "slice": CommandInfo(
        f"{__name__}.slice", "trace the exact boundary of a cross-section of the WCW"
    ),
    "volume": CommandInfo(
        f"{__name__}.volume", "volume and shape of the WCW over an orientation set"
    ),
    "demo": CommandInfo(
        f"{__name__}.demo", "closure, an exact cross-section and the workspace of a bundled robot"
    ),
    "optimise": CommandInfo(
        f"{__name__}.optimise", "run or resume an anchor-layout study (optuna)"
    ),
    "best": CommandInfo(f"{__name__}.best", "the best design of a study as a robot file"),
    "report": CommandInfo(
        f"{__name__}.report", "a self-contained HTML (or PDF) report of a study's results folder"
    ),
    "refine": CommandInfo(
        f"{__name__}.refine",
        "polish a study's best trials with the exact volume gradient (L-BFGS-B)",
    ),
}


def build_parser() -> argparse.ArgumentParser:
    """The ``cdpr-design`` argument parser, every command's arguments included."""
    parser = argparse.ArgumentParser(
        prog="cdpr-design",
        description="Design cable robots around their exact wrench-closure workspace.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, info in COMMANDS.items():
        module = importlib.import_module(info.module)
        p = sub.add_parser(name, help=info.summary)
        module.add_arguments(p)
        p.set_defaults(run=module.run)
    return parser


#: The characters that end a line (``str.splitlines``), escaped in an error's one line.
_LINE_ENDS = {
    c: c.encode("unicode_escape").decode() for c in "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
}


def one_line(text: str) -> str:
    """``text`` on one line: the characters that would end it (from a file's key or value
    quoted in a message) escaped."""
    return text.translate(str.maketrans(_LINE_ENDS))


def main(argv=None) -> int:
    """Run ``cdpr-design`` with ``argv`` (default: the command line); the exit code."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except BrokenPipeError:  # the reader stopped early (| head): no traceback on the way out
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except CdprError as exc:
        print(f"cdpr-design: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except TimeLimitReached as exc:  # stopped where there was nothing partial to print
        from ._common import limit_reason

        seconds = getattr(args, "time_limit", None)
        print(
            f"cdpr-design: {limit_reason(exc, seconds) if seconds else exc.reason}; no "
            "output written",
            file=sys.stderr,
        )
        return 3
    except ResumableError as exc:
        print(f"cdpr-design: stopped: {one_line(str(exc))}", file=sys.stderr)
        return RESUMABLE
    except WorkerError as exc:
        print(f"cdpr-design: error: {one_line(str(exc))}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("cdpr-design: interrupted", file=sys.stderr)
        return 130
