"""Helpers shared by the XML importers: parsing and number reading with clear errors."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import RobotFileError

__all__ = ["parse_xml", "finite_number", "finite_numbers"]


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
        raise RobotFileError(f"{what}: expected {n} numbers separated by spaces, got {(text or '').strip()!r}")
    values = []
    for part in parts:
        try:
            value = float(part)
        except ValueError:
            raise RobotFileError(f"{what}: expected {n} numbers, got {text.strip()!r} ({part!r} is not a number)") from None
        if not math.isfinite(value):
            raise RobotFileError(f"{what}: expected {n} finite numbers, got {text.strip()!r}")
        values.append(value)
    return values
