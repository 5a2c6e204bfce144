"""Shared robots, references and case generators for the test suite and the benchmarks.

What a test and a benchmark of this toolkit both need lives here, so that neither imports
the other (and nothing puts a folder on ``sys.path``):

* :mod:`~cdpr_design.testing.robots`: sample robots (seeded perturbations of library
  robots, a robot whose cross-section has a hole, designs sampled from a study's space);
* :mod:`~cdpr_design.testing.reference`: computations that share no code with the
  tracer or the evaluator (point-test grids, row-wise bisection with Gauss-Kronrod
  quadrature, determinants evaluated directly and in exact rational arithmetic,
  segment distances);
* :mod:`~cdpr_design.testing.checks`: assertions over one traced cross-section, built
  on those references (loops close, arcs lie on their curves, the workspace is on the
  left of each arc, the area agrees with the references);
* :mod:`~cdpr_design.testing.cases`: the case generators of the robustness and
  candidate-curve harnesses (designs, orientations and the heights where the tracer is
  probed);
* :mod:`~cdpr_design.testing.harness`: what the harnesses check on one case;
* :mod:`~cdpr_design.testing.wfw_cases`: the WFW harness's cases and checks (exact
  cross-sections against the row-wise reference, disagreements decided by an LP);
* :mod:`~cdpr_design.testing.determinism`: the same cases traced in fresh processes
  under other BLAS kernels, thread counts and SIMD paths;
* :mod:`~cdpr_design.testing.studies`: the study files of a source checkout, which the
  generators draw designs from;
* :mod:`~cdpr_design.testing.timing`: the benchmarks' medians over repeats and machine label.

The checks raise :class:`AssertionError` with a message saying what failed; they are
written for a test runner (under ``python -O`` the ``assert`` statements vanish).
Nothing here imports pytest, and importing this package imports none of its modules.
"""
