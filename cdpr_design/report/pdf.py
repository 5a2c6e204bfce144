"""Printing an HTML report to PDF with headless Chromium (``chromium --print-to-pdf``).

Chromium is looked up as ``$CDPR_CHROMIUM``, then ``chromium``, ``chromium-browser``,
``google-chrome`` on the PATH (Debian: ``apt-get install chromium``).  It runs with a fresh
profile, no sandbox (it may run as root), no GPU and no network services.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from .._files import atomic_path
from ..errors import InputError

__all__ = ["find_chromium", "print_pdf", "CHROMIUM_FLAGS"]

#: Flags for a headless, offline, throwaway Chromium (a fresh --user-data-dir is added).
CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
)
PRINT_SECONDS = 120


def find_chromium() -> str:
    """The Chromium executable, or an InputError saying how to install it."""
    env = os.environ.get("CDPR_CHROMIUM")
    candidates = [env] if env else ["chromium", "chromium-browser", "google-chrome"]
    for name in candidates:
        found = shutil.which(name)
        if found:
            return found
    raise InputError(
        "--pdf: needs Chromium to print the report, but "
        + (
            f"CDPR_CHROMIUM={env!r} is not an executable"
            if env
            else "none was found (chromium, chromium-browser, google-chrome)"
        )
        + "; install it (Debian: apt-get install chromium) or leave out --pdf"
    )


def print_pdf(html_text: str, path, chromium: str) -> None:
    """Print ``html_text`` to the PDF file ``path`` with ``chromium``, atomically."""
    path = Path(path)
    with tempfile.TemporaryDirectory(prefix="cdpr-report-") as tmp:
        page = Path(tmp) / "report.html"
        page.write_text(html_text, encoding="utf-8")
        with atomic_path(path) as pdf_tmp:
            cmd = [
                chromium,
                *CHROMIUM_FLAGS,
                f"--user-data-dir={tmp}/profile",
                "--no-pdf-header-footer",
                f"--print-to-pdf={pdf_tmp}",
                page.as_uri(),
            ]
            try:
                run = subprocess.run(cmd, capture_output=True, text=True, timeout=PRINT_SECONDS)
            except subprocess.TimeoutExpired:
                raise InputError(
                    f"--pdf: Chromium did not print the report within {PRINT_SECONDS} s"
                ) from None
            if run.returncode != 0 or pdf_tmp.stat().st_size == 0:
                last = (run.stderr.strip().splitlines() or ["no message"])[-1]
                raise InputError(
                    f"--pdf: Chromium failed to print the report (exit {run.returncode}: {last})"
                )
