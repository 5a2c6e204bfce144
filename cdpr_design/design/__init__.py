"""Anchor-layout optimisation: design spaces, study files, the objective, the trial log.

optuna is imported only when a study runs (:mod:`cdpr_design.design.study`).
"""

from .config import StudyConfig
from .space import DesignSpace, fit_to_boxes

__all__ = ["StudyConfig", "DesignSpace", "fit_to_boxes"]
