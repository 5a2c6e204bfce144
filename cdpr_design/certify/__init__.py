"""Certificates: proofs that a task box lies in a robot's workspace, or witnesses that it does not.

:func:`box_in_workspace` proves a box inside the wrench-closure workspace from Bernstein
bounds of the wrench matrix's minors (:mod:`~cdpr_design.certify.closure`);
:func:`largest_certified_scale` bisects on those proofs.
"""

from .closure import BoxCertificate, box_in_workspace, largest_certified_scale

__all__ = ["BoxCertificate", "box_in_workspace", "largest_certified_scale"]
