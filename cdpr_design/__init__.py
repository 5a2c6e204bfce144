"""cdpr_design: design 6-DOF cable-driven parallel robots around their exact
wrench-closure workspace.

The names below load on first use (``cdpr_design.Robot``, ``from cdpr_design import
trace_slice``), and so do the subpackages (``cdpr_design.section``): importing the
package, or running ``cdpr-design --help``, loads none of the numerics.  cvxpy, casadi,
optuna and matplotlib load only in the modules that need them.
"""

from importlib import import_module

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


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        try:  # a subpackage or module: cdpr_design.section, cdpr_design.library ...
            return import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(import_module(f"{__name__}.{home}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
