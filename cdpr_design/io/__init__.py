"""Robot files: the importers for the files users already have, and one loader for all.

- :func:`load_robot`: a robot file of any supported format, or a bundled robot by name;
  :func:`open_robot` also returns the notes on what an import simplified, and
  :func:`robot_file_contents` lists a file's cable sets or robots.
- :func:`read_caspr_xml`: CASPR cables files (``*_cables.xml``), one cable set.
- :func:`read_wcrfx`: WireX / WireLib robot files (``*.wcrfx``).

The importers return a :class:`~cdpr_design.robot.Robot` in metres and raise
:class:`~cdpr_design.errors.RobotFileError` naming the file, the element and the field
for bad input; :func:`load_robot` dispatches to them on the file suffix.
"""

from .caspr_xml import CableSetError, caspr_cable_sets, import_caspr_xml, read_caspr_xml
from .load import FileContents, Imported, load_robot, open_robot, robot_file_contents, split_spec
from .wcrfx import import_wcrfx, read_wcrfx, wcrfx_robots

__all__ = [
    "load_robot",
    "open_robot",
    "robot_file_contents",
    "split_spec",
    "FileContents",
    "Imported",
    "read_caspr_xml",
    "import_caspr_xml",
    "caspr_cable_sets",
    "CableSetError",
    "read_wcrfx",
    "import_wcrfx",
    "wcrfx_robots",
]
