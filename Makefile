# Two entry points, each bootstrapping .venv from pyproject.toml:
#   make run   — set up and run the main job on the embedded default
#   make test  — set up and run the test suite (with a throwaway PostgreSQL server), the
#                doctests and the documentation build
# and make docs — build the documentation alone (docs/_build/html, warnings are errors)
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: run test bench docs

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	OPENBLAS_NUM_THREADS=1 $(PY) -c 'from cdpr_design.design.objective import warm_up; warm_up()'  # numba's cache
	touch $(STAMP)

run: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/cdpr-design optimise studies/quickstart.toml --workers 2
	$(VENV)/bin/cdpr-design best results/quickstart
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/cdpr-design report results/quickstart
	@echo "open the report: $(CURDIR)/results/quickstart/report.html"

test: $(STAMP)
	scripts/run_tests.sh $(PY)

docs: $(STAMP)
	scripts/build_docs.sh $(PY)

bench: $(STAMP)
	$(PY) benchmarks/bench_point_test.py
