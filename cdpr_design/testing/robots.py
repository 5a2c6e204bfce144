"""Sample robots for tests and benchmarks: seeded perturbations of library robots, a robot
whose cross-section has a hole, and designs drawn from a study's space.

Symmetric library robots give degenerate curves (lines, conics, flat faces); perturbing
every anchor and attachment breaks the symmetry, so that the determinants of the method
are true cubics.  Every robot here is deterministic: seeded noise, or hard-coded numbers.
"""

from __future__ import annotations

import numpy as np

from cdpr_design import library
from cdpr_design.robot import Robot

from .studies import load_study

__all__ = [
    "perturbed_robot",
    "perturbed_ipanema2",
    "generic_robot",
    "robot_12",
    "hole_robot",
    "HOLE_CASE",
    "sampled_params",
    "sampled_designs",
    "wirex_ipanema1",
]


def perturbed_robot(seed: int = 7) -> Robot:
    """The crossed 8-cable example with seeded noise on every anchor and attachment.

    The attachments are no longer an affine image of the anchors, so the determinants
    are true cubics.

    Parameters
    ----------
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    Robot
        "Example spatial cross_8_cables" with normal noise of 3 cm on the anchors and
        1 cm on the attachments.
    """
    ref = library.load("Example spatial cross_8_cables")
    rng = np.random.default_rng(seed)
    return Robot(
        base=ref.base + rng.normal(0.0, 0.03, ref.base.shape),
        platform=ref.platform + rng.normal(0.0, 0.01, ref.platform.shape),
        name=f"perturbed cross_8 (seed {seed})",
    )


def wirex_ipanema1() -> Robot:
    """WireX's built-in IPAnema 1 design with WireLib's default tension limits.

    The geometry of WireX's ``CIPAnema1Design::setGeometry`` (WireLib, GeometryGenerator.cpp):
    a 4 x 3 x 2 m frame with anchors at (±2, ±1.5, 2) and the same four corners at z = 0;
    platform attachments (±0.06, ±0.06, 0), cables i and i + 4 sharing one.  Tensions in
    [1, 10] N (WireLib's ``CRobotData`` defaults); WireLib's workspace test applies no
    external wrench and no weight, i.e. ``WrenchSet()`` with ``mass=0``.

    Returns
    -------
    Robot
    """
    corners = np.array([[-1.0, 1.0], [1.0, 1.0], [1.0, -1.0], [-1.0, -1.0]])
    base = np.vstack([np.column_stack([corners * [2.0, 1.5], np.full(4, z)]) for z in (2.0, 0.0)])
    platform = np.vstack([np.column_stack([corners * 0.06, np.zeros(4)])] * 2)
    return Robot(
        base=base,
        platform=platform,
        name="WireX IPAnema1Design",
        tension_limits=np.tile([1.0, 10.0], (8, 1)),
    )


def perturbed_ipanema2(seed: int, base_sigma: float = 0.2, platform_sigma: float = 0.02) -> Robot:
    """IPAnema 2 with every anchor and attachment moved (seeded): true cubic curves.

    Parameters
    ----------
    seed : int
        Seed of ``numpy.random.default_rng``.
    base_sigma, platform_sigma : float [m]
        Standard deviations of the normal noise on the anchors and the attachments.

    Returns
    -------
    Robot
    """
    rng = np.random.default_rng(seed)
    ip = library.load("IPAnema 2")
    return Robot(
        base=ip.base + rng.normal(0, base_sigma, ip.base.shape),
        platform=ip.platform + rng.normal(0, platform_sigma, ip.platform.shape),
        name=f"IPAnema 2 perturbed (seed {seed})",
    )


def generic_robot(m: int, seed: int = 1) -> Robot:
    """An IPAnema-2-like robot with m cables (7..12), every point perturbed (seeded).

    Cables beyond the eighth are added at mid-faces of the frame; the seven-cable robot
    keeps six of IPAnema 2's cables and adds one.  The perturbation (5 cm on the anchors,
    1 cm on the attachments) breaks the symmetry, so the curves are true cubics.

    Parameters
    ----------
    m : int
        Cable count, 7 to 12.
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    Robot
    """
    rng = np.random.default_rng(seed)
    ip = library.load("IPAnema 2")
    extra_base = np.array([[0.0, 3.0, 5.0], [0.0, -3.0, 1.0], [4.0, 0.0, 5.0], [-4.0, 0.0, 1.0]])
    extra_plat = np.array(
        [[0.0, 0.125, 0.25], [0.0, -0.1, 0.75], [0.65, 0.0, 0.25], [-0.75, 0.0, 0.75]]
    )
    if m == 7:
        base, plat = ip.base[[0, 1, 2, 3, 4, 5, 6]], ip.platform[[0, 1, 2, 3, 4, 5, 6]]
        base = np.vstack([base[:6], [[-4.0, -3.0, 1.0]]])
        plat = np.vstack([plat[:6], [[-0.75, -0.1, 0.75]]])
    else:
        base = np.vstack([ip.base, extra_base[: m - 8]])
        plat = np.vstack([ip.platform, extra_plat[: m - 8]])
    base = base + rng.normal(0, 0.05, base.shape)
    plat = plat + rng.normal(0, 0.01, plat.shape)
    return Robot(base=base, platform=plat, name=f"perturbed IPAnema 2, m={m}")


def robot_12() -> Robot:
    """A 12-cable IPAnema-like box robot: IPAnema 2 plus 4 mid-height cables, crossed.

    Returns
    -------
    Robot
        Unperturbed: its curves are still degenerate where IPAnema 2's are.
    """
    ip = library.load("IPAnema 2")
    extra_base = np.array([[-4.0, 3.0, 3.0], [4.0, 3.0, 3.0], [4.0, -3.0, 3.0], [-4.0, -3.0, 3.0]])
    extra_platform = np.array(
        [[0.7, -0.11, 0.5], [-0.7, -0.11, 0.5], [-0.7, 0.11, 0.5], [0.7, 0.11, 0.5]]
    )
    return Robot(
        base=np.vstack([ip.base, extra_base]),
        platform=np.vstack([ip.platform, extra_platform]),
        name="IPAnema-like, 12 cables",
    )


def hole_robot() -> Robot:
    """A random 8-cable box robot whose cross-section at :data:`HOLE_CASE` has a hole.

    Anchors on the faces of [-4, 4] x [-3, 3] x [1, 5], attachments in [-0.6, 0.6]^3.  The
    numbers are hard-coded, independent of numpy's generators.

    Returns
    -------
    Robot
    """
    base = [
        [2.4579427822678523, 3.0, 3.51885116296052],
        [1.522790648918539, -3.0, 2.366465911836279],
        [-1.3275827810176288, -3.0, 3.996592607880229],
        [2.2733186290357548, -3.0, 2.6891347369222207],
        [0.15670237737890336, 2.309505144562719, 5.0],
        [3.561583925194819, 1.0513875667198087, 1.0],
        [-4.0, 2.480513880209048, 3.641915837806755],
        [3.0002367902853218, -0.781348158180021, 5.0],
    ]
    platform = [
        [-0.5749229792821917, -0.13143688917098167, 0.5024729328666669],
        [-0.17083962339471392, -0.3867041337293817, 0.06825414595408763],
        [-0.5678741142035645, -0.3073939120120462, 0.5522824812319981],
        [-0.21284346948557498, -0.5460839962543157, -0.11010719434207716],
        [0.27806820834012025, -0.09996892390231782, 0.08052888920445977],
        [0.38774245207712277, -0.43342816738044976, -0.4816073587375651],
        [-0.31918776280209166, -0.22222557393246656, 0.12842312541322598],
        [-0.4999926967387415, 0.3651641073957351, -0.5032257455173136],
    ]
    return Robot(base=base, platform=platform, name="random box robot with a hole")


#: (roll, pitch, yaw) [deg] and height z [m] where :func:`hole_robot`'s cross-section is
#: one outer loop with one hole.
HOLE_CASE = ((5.770370203099288, -5.22532242705698, 6.802844965305856), 2.8702254554291713)


def sampled_params(
    m: int, n: int, seed: int = 0, study: str = "compare_cable_counts"
) -> list[dict]:
    """The first ``n`` parameter sets of ``m`` cables drawn uniformly from a study's space.

    Every parameter is drawn uniformly (``default_rng(seed)``: a choice index, or a value
    in its range); sets that break the study's ``min_anchor_distance`` are skipped, as a
    study scores them 0 at once.

    Parameters
    ----------
    m : int
        Cable count; one of the study's.
    n : int
        Number of parameter sets.
    seed : int
        Seed of ``numpy.random.default_rng``.
    study : str
        Study file of the checkout (:func:`~cdpr_design.testing.studies.load_study`).

    Returns
    -------
    list of dict
        Parameter name to value, in the design space's own names.
    """
    from cdpr_design.design.objective import distance_violation

    config = load_study(study)
    design, rng, out = config.designs[m], np.random.default_rng(seed), []
    while len(out) < n:
        p = {
            q.name: int(rng.integers(len(q.choices)))
            if q.choices
            else float(rng.uniform(q.low, q.high))
            for q in design.parameters
        }
        if not distance_violation(design.robot(p), config.min_anchor_distance):
            out.append(p)
    return out


def sampled_designs(
    m: int, n: int, seed: int = 0, study: str = "compare_cable_counts"
) -> list[Robot]:
    """The robots of :func:`sampled_params`, named ``"sampled m=M #K"`` (K from 1).

    Parameters
    ----------
    m, n, seed, study
        As for :func:`sampled_params`.

    Returns
    -------
    list of Robot
    """
    design = load_study(study).designs[m]
    return [
        design.robot(p, name=f"sampled m={m} #{k + 1}")
        for k, p in enumerate(sampled_params(m, n, seed, study))
    ]
