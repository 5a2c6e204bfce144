# Two entry points, each bootstrapping .venv from pyproject.toml:
#   make run   — set up and run the main job on the embedded default
#   make test  — set up and run the test suite (with a throwaway PostgreSQL server), the
#                doctests and the documentation build
# and make docs — build the documentation alone (docs/_build/html, warnings are errors)
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
# the tracer's kernels compiled ahead of time (numba's pycc): a command then starts without
# numba; without a C compiler the build says so and the kernels run just in time
KERNELS := cdpr_design/section/kernels/_aot.sha256

.PHONY: run test bench docs

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	OPENBLAS_NUM_THREADS=1 $(PY) -c 'from cdpr_design.design.objective import warm_up; warm_up()'  # numba's cache
	touch $(STAMP)

$(KERNELS): $(STAMP) $(wildcard cdpr_design/section/kernels/*.py)
	OPENBLAS_NUM_THREADS=1 $(PY) -m cdpr_design.section.kernels.build || true

run: $(STAMP) $(KERNELS)
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/cdpr-design optimise studies/quickstart.toml --workers 2
	$(VENV)/bin/cdpr-design best results/quickstart
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/cdpr-design report results/quickstart
	@echo "open the report: $(CURDIR)/results/quickstart/report.html"

test: $(STAMP) $(KERNELS)
	scripts/run_tests.sh $(PY)

docs: $(STAMP)
	scripts/build_docs.sh $(PY)

bench: $(STAMP) $(KERNELS)
	$(PY) benchmarks/bench_point_test.py
