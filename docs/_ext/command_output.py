"""Sphinx extension: ``cdpr-output``, a ``cdpr-design`` command run at build time.

The pages show what a command prints by running it while the documentation builds, so
no printed number is copied by hand and a command that stops working fails the build::

    ```{cdpr-output} check IPAnema-2 --pose 0 0 3 --rpy 0 0 10
    ```

The command runs in this process (``cdpr_design.cli.main``) from the repository root,
so ``examples/wrench_set.toml`` and ``studies/quickstart.toml`` are found; ``{tmp}`` in
the arguments is a temporary folder, for commands that write files.  Options:
``:head: N`` keeps the first N lines of the output; ``:returncode: N`` expects that exit
code (default 0).  Any other exit code, or a traceback, is a build warning (an error
under ``-W``).
"""

from __future__ import annotations

import contextlib
import io
import os
import shlex
import tempfile
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import directives
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)


class CommandOutput(SphinxDirective):
    required_arguments = 1
    final_argument_whitespace = True
    has_content = False
    option_spec = {"head": directives.nonnegative_int, "returncode": int}

    def run(self):
        from cdpr_design.cli import main

        root = Path(self.env.srcdir).parent
        line = self.arguments[0].strip()
        expected = self.options.get("returncode", 0)
        out, err = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        with tempfile.TemporaryDirectory(prefix="cdpr-docs-") as tmp:
            argv = shlex.split(line.replace("{tmp}", tmp))
            try:
                os.chdir(root)
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    code = main(argv)
            except SystemExit as exc:  # argparse refusing the arguments
                code = exc.code
            except Exception as exc:  # noqa: BLE001 - reported as a build error
                code = f"{type(exc).__name__}: {exc}"
            finally:
                os.chdir(cwd)
        text = (out.getvalue() + err.getvalue()).replace(
            tmp + os.sep, ""
        )  # files written: named, not placed
        if code != expected:
            logger.warning(
                f"cdpr-design {line}: exit {code} (expected {expected}); stderr: "
                f"{err.getvalue().strip()}",
                location=self.get_location(),
            )
        lines = text.rstrip("\n").splitlines()
        if "head" in self.options and len(lines) > self.options["head"]:
            lines = lines[: self.options["head"]] + ["..."]
        shown = "$ cdpr-design " + line.replace("{tmp}/", "") + "\n" + "\n".join(lines)
        block = nodes.literal_block(shown, shown)
        block["language"] = "console"
        return [block]


def setup(app):
    app.add_directive("cdpr-output", CommandOutput)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
