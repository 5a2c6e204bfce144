"""
The workspace of an orientation set
===================================

A task seldom holds the platform at one orientation. The workspace of a finite set of
orientations is the set of positions in the WCW at every one of them; its cross-sections
are traced exactly too (bounded by arcs of the union of the orientations' curves).
:func:`cdpr_design.evaluate_workspace` integrates them over the height.

IPAnema 2 at the identity, and under ``"tilt:5"`` (the identity and ±5° about x, y and
z: 7 orientations), at a coarse tolerance so that the example runs in seconds.
"""

import matplotlib.pyplot as plt

from cdpr_design import evaluate_workspace, library

robot = library.load("IPAnema 2")
identity = evaluate_workspace(robot, None, tol=1e-2, margin_samples=0)
tilted = evaluate_workspace(robot, "tilt:5", tol=1e-2, margin_samples=0)
for name, ws in (("identity", identity), ("tilt:5", tilted)):
    lo, hi = ws.z_range
    print(f"{name:9s} {ws.volume:9.4f} m³ (± {ws.volume_error:.2g}), z {lo:.3f} .. {hi:.3f} m")

# %%
# The area profiles A(z) whose integrals are the volumes.
fig, ax = plt.subplots(figsize=(6, 4))
for name, ws in (("identity", identity), ("tilt:5", tilted)):
    ax.plot(ws.profile["area"], ws.profile["z"], ".-", label=f"{name}: {ws.volume:.2f} m³")
ax.set(xlabel="cross-section area A(z) [m²]", ylabel="z [m]", title="IPAnema 2")
ax.grid(alpha=0.3)
ax.legend()
plt.show()
