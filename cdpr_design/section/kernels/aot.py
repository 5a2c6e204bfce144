"""The tracer's kernels compiled ahead of time into an extension module, so that a command
starts without numba.

Numba's cache spares a process the compilation, not numba itself: importing it and
preparing its compiler for the first cached kernel take about a second, several times
a small volume's own time.  ``python -m cdpr_design.section.kernels.build`` (run by the
setup of ``make run`` and ``make test``) compiles the public kernels of this package with
numba's ahead-of-time compiler into ``_aot`` next to this file and records the hash of
their sources beside it (``_aot.sha256``).  Each exported function calls the kernel
itself, compiled with the kernel's own options: the same machine code as numba's
just-in-time path on the machine that built it, so the same answers.

:func:`load` returns the extension's kernels only if that hash matches the sources:
without a build, or after a kernel changed, the tracer uses numba's just-in-time kernels
until the next build.  The extension checks only an array's item size, so every
argument is first converted to the dtype, layout and scalar type it was compiled for
(:data:`EXPORTS`; no copy when it already is).
"""

from __future__ import annotations

import hashlib
import importlib
from pathlib import Path

import numpy as np

__all__ = ["EXPORTS", "NAME", "SOURCES", "source_hash", "load"]

#: The extension module's name, in this package.
NAME = "_aot"

_HERE = Path(__file__).resolve().parent

#: The files whose text the extension is compiled from.
SOURCES = (
    "signs.py",
    "real_roots.py",
    "intersect.py",
    "clusters.py",
    "curves.py",
    "aot.py",
    "build.py",
)

_F8, _I8, _I4, _I1, _B1, _C16 = "float64", "int64", "int32", "int8", "bool", "complex128"

#: Every exported kernel: its module and its arguments, an array as (dtype, ndim,
#: layout: "C" contiguous, "A" any strides), a scalar as "float", "int" or "bool".
EXPORTS: dict[str, tuple[str, tuple]] = {
    "closure_points": ("signs", ((_F8, 3, "C"), (_F8, 2, "C"), (_I4, 2, "C"), (_F8, 2, "C"))),
    "closure_lines": (
        "signs",
        (
            (_F8, 3, "C"),
            (_F8, 2, "C"),
            (_I8, 2, "C"),
            (_I1, 2, "C"),
            (_I4, 2, "C"),
            (_I8, 3, "C"),
            (_F8, 2, "C"),
            (_B1, 1, "C"),
            (_I8, 1, "A"),
            (_I8, 1, "A"),
        ),
    ),
    "certified_radius": (
        "signs",
        (
            (_F8, 3, "C"),
            (_F8, 2, "C"),
            (_F8, 2, "C"),
            (_I8, 2, "C"),
            (_I1, 2, "C"),
            (_F8, 2, "C"),
            "float",
            "float",
        ),
    ),
    "refine_line": ("curves", ((_F8, 2, "C"), "float", "float", "int")),
    "roots": ("real_roots", ((_F8, 2, "C"), "int")),
    "line_roots": (
        "real_roots",
        (
            (_F8, 3, "C"),
            (_I8, 1, "C"),
            (_F8, 1, "C"),
            "bool",
            (_F8, 2, "C"),
            (_F8, 1, "C"),
            (_F8, 1, "C"),
            (_F8, 1, "C"),
            (_F8, 1, "C"),
            "float",
        ),
    ),
    "box_contains": ("real_roots", ((_F8, 2, "C"), (_F8, 2, "C"), (_F8, 1, "C"), (_F8, 1, "C"))),
    "chebyshev_roots": ("intersect", ((_F8, 2, "C"), (_F8, 2, "C"), (_C16, 1, "C"), "int")),
    "det": ("intersect", ((_F8, 3, "C"),)),
    "polish": ("intersect", ((_F8, 3, "C"),) * 6 + ((_F8, 2, "C"), "int")),
    "cluster_keys": (
        "clusters",
        ((_I8, 1, "C"), (_I8, 1, "C"), (_F8, 2, "C"), (_F8, 1, "C"), "float", "float"),
    ),
}

_SCALARS = {"float": float, "int": int, "bool": bool}


def source_hash() -> str:
    """SHA-256 of the kernels' sources and of numpy's version (the extension's ABI)."""
    h = hashlib.sha256(np.__version__.encode())
    for name in SOURCES:
        h.update((_HERE / name).read_bytes())
    return h.hexdigest()


def _converter(arg):
    if isinstance(arg, str):
        return _SCALARS[arg]
    dtype, _, layout = arg
    dtype = np.dtype(dtype)
    if layout == "C":
        return lambda a: np.ascontiguousarray(a, dtype=dtype)
    return lambda a: np.asarray(a, dtype=dtype)


def _guarded(fn, spec: tuple):
    """``fn`` with its arguments converted to the types ``spec`` names."""
    convert = tuple(_converter(a) for a in spec)

    def kernel(*args):
        if len(args) != len(convert):
            raise TypeError(f"{fn.__name__}: expected {len(convert)} arguments, got {len(args)}")
        return fn(*[c(a) for c, a in zip(convert, args)])

    kernel.__name__ = kernel.__qualname__ = fn.__name__
    kernel.__doc__ = f"The ahead-of-time compiled kernel {fn.__name__} (:mod:`{__name__}`)."
    return kernel


def load() -> dict | None:
    """The extension's kernels by name (arguments converted), or None when it is not built
    or was built from other sources."""
    try:
        stamp = (_HERE / f"{NAME}.sha256").read_text().strip()
    except OSError:
        return None
    if stamp != source_hash():
        return None
    try:
        module = importlib.import_module(f"{__package__}.{NAME}")
    except ImportError:
        return None
    return {name: _guarded(getattr(module, name), spec) for name, (_, spec) in EXPORTS.items()}
