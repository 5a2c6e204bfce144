"""Tests of :mod:`cdpr_design.workspace`."""
