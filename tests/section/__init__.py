"""Tests of :mod:`cdpr_design.section`."""
