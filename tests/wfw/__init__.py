"""Tests of :mod:`cdpr_design.wfw`."""
