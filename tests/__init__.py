"""The test suite; ``tests/<package>/`` holds the tests of ``cdpr_design.<package>``.

Every test folder is a package, so that same-named test files in two folders stay
distinct (under pytest's default import mode, with or without xdist) and the suite's
helpers import by name (``from tests.common import run_cli``).  Robots, references and
case generators shared with the benchmarks are in :mod:`cdpr_design.testing`.
"""
