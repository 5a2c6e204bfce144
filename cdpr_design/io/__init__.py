"""Robot files: the importers for the files users already have, and one loader for all.

- :func:`load_robot`: a robot file of any supported format, or a bundled robot by name.
- :func:`read_caspr_xml`: CASPR cables files (``*_cables.xml``), one cable set.
- :func:`read_wcrfx`: WireX / WireLib robot files (``*.wcrfx``).

The importers return a :class:`~cdpr_design.robot.Robot` in metres and raise
:class:`~cdpr_design.errors.RobotFileError` naming the file, the element and the field
for bad input; :func:`load_robot` dispatches to them on the file suffix.
"""

from .caspr_xml import read_caspr_xml
from .load import load_robot
from .wcrfx import read_wcrfx

__all__ = ["load_robot", "read_caspr_xml", "read_wcrfx"]
