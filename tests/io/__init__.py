"""Tests of :mod:`cdpr_design.io`."""
