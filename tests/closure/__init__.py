"""Tests of :mod:`cdpr_design.closure`."""
