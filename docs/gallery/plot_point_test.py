"""
Point tests and the closure margin
==================================

Whether a pose is in the wrench-closure workspace (WCW) is a yes/no question with a fast
exact answer (:func:`cdpr_design.wrench_closure`); how far inside it is, is the closure
margin (:func:`cdpr_design.closure_margin`, a linear programme per pose): 1 when every
cable can pull equally, positive exactly inside, 0 or less outside.

Here both are evaluated on IPAnema 2, a published 8-cable robot of the bundled library,
at a height of 3 m with the platform yawed by 10°.
"""

import matplotlib.pyplot as plt
import numpy as np

from cdpr_design import closure_margin, library, rpy, trace_slice, wrench_closure

robot = library.load("IPAnema 2")
R = rpy(0, 0, 10)  # roll, pitch, yaw [deg]
print(robot.name, "with", robot.m, "cables")

# %%
# A few poses: the test takes positions of shape (n, 3) [m], one orientation.
poses = np.array([[0.0, 0.0, 3.0], [2.5, 0.0, 3.0], [3.5, 2.5, 3.0]])
print("inside:", wrench_closure(robot, poses, R))
print("margin:", np.round(closure_margin(robot, poses, R), 4))

# %%
# The margin over the plane z = 3 m, with the exact boundary of the cross-section
# traced by :func:`cdpr_design.trace_slice` drawn on top: the margin vanishes on it.
xs, ys = np.linspace(-4, 4, 41), np.linspace(-3, 3, 31)
X, Y = np.meshgrid(xs, ys)
P = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, 3.0)])
margin = closure_margin(robot, P, R).reshape(X.shape)

section = trace_slice(robot, 3.0, R)
fig, ax = plt.subplots(figsize=(7, 4.6))
image = ax.contourf(X, Y, np.clip(margin, 0, None), levels=12, cmap="viridis")
fig.colorbar(image, ax=ax, label="closure margin")
for loop in section.loops:
    pts = np.vstack([loop.points, loop.points[:1]])
    ax.plot(pts[:, 0], pts[:, 1], color="white", lw=2)
ax.set_aspect("equal")
ax.set(xlabel="x [m]", ylabel="y [m]", title=f"z = 3 m, yaw 10°: area {section.area:.4f} m²")
plt.show()
