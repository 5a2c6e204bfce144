"""The workspace evaluator (:func:`evaluate_workspace`) and what it returns.

Modules: :mod:`.evaluate` (the evaluator), :mod:`.events` (changes of cross-section type
along z), :mod:`.quadrature` (adaptive Simpson), :mod:`.descriptors` (topology, margin,
task box), :mod:`.records` (cross-section records, :class:`Workspace`, parquet I/O),
:mod:`.mesh` (the workspace's closed triangulated surface for CAD).
"""

from .evaluate import evaluate_workspace
from .mesh import SurfaceMesh, surface_mesh, write_mesh
from .records import SliceRecord, Workspace

__all__ = [
    "evaluate_workspace",
    "Workspace",
    "SliceRecord",
    "SurfaceMesh",
    "surface_mesh",
    "write_mesh",
]
