"""Tests of :mod:`cdpr_design.cli`."""
