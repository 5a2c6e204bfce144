"""A design parameter: its name and its range, or its choices.

The design spaces (:mod:`.space`) and the orientation spaces (:mod:`.orientation_space`)
both describe their variables with :class:`Parameter`; the study suggests each one to
optuna as a float in ``[low, high]`` or a categorical choice.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Parameter", "is_numbers"]


@dataclass(frozen=True)
class Parameter:
    """One design parameter: a float in [low, high], or an integer choice in ``choices``."""

    name: str
    low: float = 0.0
    high: float = 1.0
    choices: tuple | None = None


def is_numbers(value, n: int) -> bool:
    """Whether a study-file value is a list of ``n`` numbers (booleans are not numbers)."""
    return (
        isinstance(value, (list, tuple))
        and len(value) == n
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    )
