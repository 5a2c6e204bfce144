#!/usr/bin/env bash
# Build the documentation as make test does: a fresh Sphinx environment, every gallery
# example run again, warnings as errors (a broken reference, a failing example or a
# failing cdpr-output command fails the build).  HTML in docs/_build/html.
#   scripts/build_docs.sh [PYTHON] [sphinx-build options...]
set -euo pipefail
py=${1:-.venv/bin/python}
shift || true
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 MPLBACKEND=Agg
# generated sources are made again (API pages, gallery, benchmark tables): stale pages of
# modules that moved would fail the build, and every gallery example runs
rm -rf docs/api/generated docs/_generated docs/auto_examples docs/sg_execution_times.rst
"$py" -m sphinx -W --keep-going -E -q -b html "$@" docs docs/_build/html
echo "documentation built: $PWD/docs/_build/html/index.html"
