"""
An exact cross-section, drawn as the paper's Fig. 2
===================================================

At a fixed orientation and height, the boundary of the WCW cross-section is made of arcs
of the curves :math:`\\det W_S(x, y) = 0`, one per set S of six cables. The tracer finds
every curve, their intersections, classifies the cells between them and keeps the arcs
whose two sides differ; the area is integrated on those exact arcs.

The bundled crossed 8-cable example, rolled and pitched by 10° at z = 0.5 m.
"""

import matplotlib.pyplot as plt

from cdpr_design import library, rpy, trace_slice
from cdpr_design.report.figures import draw_slice

robot = library.load("Example spatial cross_8_cables")
section = trace_slice(robot, 0.5, rpy(10, 10, 0))
print(f"area {section.area:.10f} m², {len(section.loops)} loop(s)")
for k, loop in enumerate(section.loops):
    sets = ", ".join("".join(map(str, arc.combination)) for arc in loop.arcs)
    print(f"loop {k}: {'hole' if loop.hole else 'outer'}, arcs on the 6-sets {sets}")

# %%
# Every curve (thin), their intersection points (dots), the boundary (thick) and the
# workspace (shaded). ``draw_slice`` is the renderer the command line's ``slice --plot``
# and the study report use.
fig, ax = plt.subplots(figsize=(8, 5.5))
draw_slice(ax, section)
fig.tight_layout()
plt.show()
