"""Importers for the robot files users already have.

- :func:`read_caspr_xml`: CASPR cables files (``*_cables.xml``), one cable set.
- :func:`read_wcrfx`: WireX / WireLib robot files (``*.wcrfx``).

Both return a :class:`~cdpr_design.robot.Robot` in metres and raise
:class:`~cdpr_design.errors.RobotFileError` naming the file, the element and the field
for bad input.  :meth:`Robot.load <cdpr_design.robot.Robot.load>` dispatches to them on
the file suffix.
"""

from .caspr_xml import read_caspr_xml
from .wcrfx import read_wcrfx

__all__ = ["read_caspr_xml", "read_wcrfx"]
