"""Tests of :mod:`cdpr_design.report`."""
