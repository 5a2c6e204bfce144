"""The default arrangement of a plane of few components: every curve (curves.few_components).

Symmetric robots, shared attachments and flat platforms are arranged with every curve by
default; generic designs from candidate curves.  The rule must depend on the curves only,
give the exhaustive arrangement's components unchanged, and leave the area what the
candidate curves and an independent grid of the null-space point test give.
"""

import numpy as np
import pytest

from cdpr_design import library, trace_slice
from cdpr_design.section.curves import (
    FEW_COMPONENTS,
    components,
    curve_coefficients,
    few_components,
)
from cdpr_design.section.trace import ANGLES, default_bounds
from cdpr_design.section.types import SliceFrame
from cdpr_design.testing.reference import reference_area
from cdpr_design.testing.robots import generic_robot, perturbed_robot

#: Library robots whose planes factor into few components (symmetric, shared
#: attachments or a flat platform), and generic ones whose planes do not.
FEW = ("SeGeSTA (cdpyr)", "IPAnema 1", "MACARM (WireX)")
MANY = ("IPAnema 2", "CoGiRo")


def _fit(robot, z):
    b = default_bounds(robot)
    frame = SliceFrame(
        centre=np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2]),
        scale=max(b[1] - b[0], b[3] - b[2]) / 2,
        angle=ANGLES[0],
        z=float(z),
    )
    return curve_coefficients(robot, np.eye(3), frame)


def _heights(robot, k=3):
    return np.linspace(robot.base[:, 2].min(), robot.base[:, 2].max(), k + 2)[1:-1]


@pytest.mark.parametrize("name", FEW + MANY)
def test_rule_counts_the_components(name):
    """Where the rule holds it returns the exhaustive arrangement's components, at most
    FEW_COMPONENTS of them; it holds on the symmetric robots' planes, not on generic ones."""
    robot = library.load(name)
    for z in _heights(robot):
        sets, C, zero, _, _ = _fit(robot, z)
        few = few_components(sets, C, zero)
        every = components(sets, C, zero)
        if name in FEW:
            assert few is not None
            assert len(few) == len(every) <= FEW_COMPONENTS
            for a, b in zip(few, every):
                np.testing.assert_array_equal(a.C, b.C)
                assert a.sets == b.sets
        else:
            assert few is None and len(every) > FEW_COMPONENTS


def test_rule_is_off_for_generic_and_many_cables():
    """Generic designs (perturbed 8 cables) and 12 cables keep their candidate curves."""
    for robot in (perturbed_robot(), generic_robot(12)):
        z = float(np.mean(robot.base[:, 2]))
        assert few_components(*_fit(robot, z)[:3]) is None


@pytest.mark.parametrize("name", FEW)
def test_default_area_equals_candidates_and_grid(name):
    """The default (every curve, by the rule) gives the candidate curves' area and loops,
    and the area of an independent grid of the null-space point test within its bound."""
    robot = library.load(name)
    for z in _heights(robot, 2):
        default = trace_slice(robot, float(z))
        pruned = trace_slice(robot, float(z), prune=True)
        assert default.arrangement.n_components <= FEW_COMPONENTS  # every curve, factored
        assert pruned.arrangement.n_components > FEW_COMPONENTS  # the candidates' curves
        assert default.area == pytest.approx(pruned.area, rel=1e-10, abs=1e-12)
        assert len(default.loops) == len(pruned.loops)
        area, error = reference_area(robot, float(z), np.eye(3), default.bounds, n=150)
        assert abs(default.area - area) <= error
