"""The study files of a source checkout, which the case generators draw designs from.

The generators of :mod:`~cdpr_design.testing.cases` and the sampled designs of
:mod:`~cdpr_design.testing.robots` take their design spaces and orientation sets from the
checkout's ``studies/`` folder.  A wheel does not ship that folder: these helpers need a
source checkout (an editable install, or ``PYTHONPATH`` pointing at the checkout).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["CHECKOUT", "STUDIES", "load_study"]

#: The source checkout holding this package.
CHECKOUT = Path(__file__).resolve().parents[2]
#: Its folder of study files.
STUDIES = CHECKOUT / "studies"


def load_study(name: str):
    """The study ``studies/NAME.toml`` of the checkout.

    Parameters
    ----------
    name : str
        File name without ``.toml``, e.g. ``"quickstart"``.

    Returns
    -------
    cdpr_design.design.StudyConfig
        The parsed study.

    Raises
    ------
    cdpr_design.errors.StudyFileError
        If the file is missing (no source checkout) or invalid.
    """
    from cdpr_design.design import StudyConfig

    return StudyConfig.from_toml(STUDIES / f"{name}.toml")
