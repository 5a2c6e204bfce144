"""Tests of :mod:`cdpr_design.design`."""
