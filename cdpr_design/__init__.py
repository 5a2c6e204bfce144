"""cdpr_design: design 6-DOF cable-driven parallel robots around their exact
wrench-closure workspace.

Nothing heavy is imported here: cvxpy, casadi, optuna and matplotlib load only in the
modules that need them.
"""

from .closure import closure_margin, wrench_closure
from .errors import CdprError, InputError, RobotFileError, StudyFileError
from .io import load_robot
from .robot import Robot
from .rotation import matrix_to_quaternion, matrix_to_rpy, quaternion_to_matrix, rpy
from .section import Slice, trace_slice
from .workspace import Workspace, evaluate_workspace
from .wrench import wrench_matrix

__version__ = "0.1.0"

__all__ = [
    "Robot",
    "load_robot",
    "rpy",
    "matrix_to_rpy",
    "quaternion_to_matrix",
    "matrix_to_quaternion",
    "wrench_matrix",
    "wrench_closure",
    "closure_margin",
    "trace_slice",
    "Slice",
    "evaluate_workspace",
    "Workspace",
    "CdprError",
    "InputError",
    "RobotFileError",
    "StudyFileError",
]
