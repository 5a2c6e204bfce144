"""cdpr_design: design 6-DOF cable-driven parallel robots around their exact
wrench-closure workspace.

The names below load on first use (``cdpr_design.Robot``, ``from cdpr_design import
trace_slice``), and so do the subpackages (``cdpr_design.section``): importing the
package, or running ``cdpr-design --help``, loads none of the numerics.  cvxpy, casadi,
optuna and matplotlib load only in the modules that need them.
"""

from ._lazy import lazy_names

__version__ = "0.1.0"

#: Where each public name lives.
_HOMES = {
    "Robot": "robot",
    "load_robot": "io",
    "rpy": "rotation",
    "matrix_to_rpy": "rotation",
    "quaternion_to_matrix": "rotation",
    "matrix_to_quaternion": "rotation",
    "wrench_matrix": "wrench",
    "wrench_closure": "closure",
    "closure_margin": "closure",
    "trace_slice": "section",
    "Slice": "section",
    "evaluate_workspace": "workspace",
    "Workspace": "workspace",
    "CdprError": "errors",
    "InputError": "errors",
    "RobotFileError": "errors",
    "StudyFileError": "errors",
}

__all__ = list(_HOMES)


__getattr__, __dir__ = lazy_names(__name__, _HOMES, globals())
