#!/usr/bin/env bash
# The import rules, then the test suite with its services: a throwaway PostgreSQL server for the distributed
# study tests (scripts/test_postgres.sh), stopped again however pytest ends, and headless
# Chromium for the report's browser test (scripts/install_chromium.sh installs it if missing).
# The fault tests (marked faults) run apart, under an artificial load (--artificial-load).
# Then the doctests of the package's docstrings and the documentation build with warnings
# as errors, which runs the gallery (scripts/build_docs.sh).  Every part runs; the script
# fails if any of them fails.
#   scripts/run_tests.sh PYTHON [pytest args...]
set -euo pipefail
py=${1:?usage: run_tests.sh PYTHON [pytest args]}
shift
here=$(cd "$(dirname "$0")" && pwd)
# the import rules first (pyproject's [tool.importlinter]): a circle, or a heavy
# dependency imported outside its module, fails the run before the suite starts
lint=$(dirname "$py")/lint-imports
[ -x "$lint" ] || lint=lint-imports
(cd "$here/.." && "$lint" --no-cache --no-logo)
# the lint rules (pyproject's [tool.ruff]): unused or undefined names, import order, line
# length; then the formatting (ruff format, line length 99), checked without rewriting
ruff=$(dirname "$py")/ruff
[ -x "$ruff" ] || ruff=ruff
(cd "$here/.." && "$ruff" check --no-cache cdpr_design tests benchmarks docs scripts)
(cd "$here/.." && "$ruff" format --check --no-cache cdpr_design tests benchmarks docs scripts)
"$here/install_chromium.sh"
export CDPR_REQUIRE_BROWSER=1
pgdir=$(mktemp -d -u /tmp/cdpr-test-pg.XXXXXX)
trap '"$here/test_postgres.sh" stop "$pgdir"' EXIT
CDPR_TEST_POSTGRES_URL=$("$here/test_postgres.sh" start "$pgdir")
export CDPR_TEST_POSTGRES_URL CDPR_REQUIRE_POSTGRES=1
failed=()
"$py" -m pytest -q -n 2 --durations=15 -m "not faults" "$@" || failed+=("test suite")
# the fault tests (killed processes, a restarted server, a full disk) beside a process
# spinning on each core: they wait on states, never on time, and must pass on a loaded machine
"$py" -m pytest -q -n 2 --durations=5 -m faults --artificial-load "$@" || failed+=("fault tests under load")
(cd "$here/.." && OPENBLAS_NUM_THREADS=1 "$py" -m pytest -q -p no:cacheprovider --doctest-modules cdpr_design) \
    || failed+=("doctests")
"$here/build_docs.sh" "$py" || failed+=("documentation build")
if ((${#failed[@]})); then
    echo "run_tests.sh: failed: ${failed[*]}" >&2
    exit 1
fi
