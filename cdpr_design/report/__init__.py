"""Figures and reports (matplotlib is imported only here, lazily)."""
