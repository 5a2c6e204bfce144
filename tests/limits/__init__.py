"""Tests of :mod:`cdpr_design.limits`."""
