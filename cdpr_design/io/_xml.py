"""Helpers shared by the XML importers: parsing and number reading with clear errors, and
the record of what an import simplified."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import NamedTuple

from ..errors import RobotFileError
from ..robot import Robot

__all__ = [
    "parse_xml",
    "finite_number",
    "finite_numbers",
    "Imported",
    "ranges",
    "cables_phrase",
    "metres",
]


def parse_xml(path: Path, kind: str) -> ET.Element:
    """Parse ``path`` and return its root element.

    Parameters
    ----------
    path : Path
        The XML file.
    kind : str
        What the file should be (for the message), e.g. ``"CASPR cables file"``.

    Returns
    -------
    xml.etree.ElementTree.Element

    Raises
    ------
    RobotFileError
        If the file cannot be read or is not well-formed XML.
    """
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise RobotFileError(f"{path}: cannot read {kind} ({exc.strerror or exc})") from None
    try:
        return ET.fromstring(data)
    except ET.ParseError as exc:
        raise RobotFileError(f"{path}: not a valid {kind}: XML error ({exc})") from None


def finite_number(text: str | None, what: str) -> float:
    """``text`` as a finite float; ``what`` prefixes the error message.

    Raises
    ------
    RobotFileError
        If ``text`` is missing, not a number, NaN or infinite.
    """
    if text is None or not text.strip():
        raise RobotFileError(f"{what}: expected a number, got nothing")
    try:
        value = float(text)
    except ValueError:
        raise RobotFileError(f"{what}: expected a number, got {text.strip()!r}") from None
    if not math.isfinite(value):
        raise RobotFileError(f"{what}: expected a finite number, got {text.strip()!r}")
    return value


def finite_numbers(text: str | None, n: int, what: str) -> list[float]:
    """``n`` whitespace-separated finite floats from ``text``.

    Raises
    ------
    RobotFileError
        If there are not exactly ``n`` numbers or one is not a finite number.
    """
    parts = (text or "").split()
    if len(parts) != n:
        raise RobotFileError(
            f"{what}: expected {n} numbers separated by spaces, got {(text or '').strip()!r}"
        )
    values = []
    for part in parts:
        try:
            value = float(part)
        except ValueError:
            raise RobotFileError(
                f"{what}: expected {n} numbers, got {text.strip()!r} ({part!r} is not a number)"
            ) from None
        if not math.isfinite(value):
            raise RobotFileError(f"{what}: expected {n} finite numbers, got {text.strip()!r}")
        values.append(value)
    return values


class Imported(NamedTuple):
    """A robot read from a peer's file, with what the import simplified.

    ``notes`` are one-line sentences (e.g. that rotating pulleys are taken as fixed
    anchors, with the largest displacement that neglects), for the user to read; the
    numbers of ``robot`` are the file's.

    Attributes
    ----------
    robot : Robot
    notes : tuple[str, ...]
    """

    robot: Robot
    notes: tuple[str, ...] = ()


def ranges(numbers) -> str:
    """1-based cable numbers as ranges: ``[1, 2, 3, 5]`` -> ``"1-3, 5"``."""
    numbers = sorted(numbers)
    out, start = [], None
    for k, n in enumerate(numbers):
        if start is None:
            start = n
        if k + 1 == len(numbers) or numbers[k + 1] != n + 1:
            out.append(f"{start}" if start == n else f"{start}-{n}")
            start = None
    return ", ".join(out)


def cables_phrase(numbers, m: int) -> str:
    """``"every cable"``, ``"cable 3"`` or ``"cables 1-3, 5"``."""
    numbers = sorted(numbers)
    if len(numbers) == m:
        return "every cable"
    return f"cable {numbers[0]}" if len(numbers) == 1 else f"cables {ranges(numbers)}"


def metres(values) -> str:
    """A value or a range of values [m], e.g. ``"0.045 m"`` or ``"0.025-0.1 m"``."""
    lo, hi = min(values), max(values)
    return f"{lo:.4g} m" if lo == hi else f"{lo:.4g}-{hi:.4g} m"
