"""``python -m cdpr_design.section.kernels.build``: compile the tracer's kernels ahead of
time into the extension that :mod:`.aot` loads (numba's ``pycc``)."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

from .aot import _HERE, EXPORTS, NAME, source_hash

__all__ = ["build", "main"]


def _numba_type(arg):
    from numba import types

    if isinstance(arg, str):
        return {"float": types.float64, "int": types.int64, "bool": types.boolean}[arg]
    dtype, ndim, layout = arg
    return types.Array(getattr(types, "boolean" if dtype == "bool" else dtype), ndim, layout)


def _forwarder(name: str, kernel, n: int):
    """A function of ``n`` arguments that calls the dispatcher ``kernel``: exported, it
    compiles the kernel with the kernel's own options (error model, no fast-math)."""
    params = ", ".join(f"a{i}" for i in range(n))
    namespace = {"_kernel": kernel}
    exec(f"def {name}({params}):\n    return _kernel({params})\n", namespace)
    return namespace[name]


def build(output_dir: Path = _HERE) -> Path:
    """Compile :data:`EXPORTS` into the extension in ``output_dir`` and record the hash of
    their sources; the extension's path."""
    import warnings

    from numba.core.errors import NumbaPendingDeprecationWarning

    with warnings.catch_warnings():  # numba announces a successor to pycc, not yet released
        warnings.simplefilter("ignore", NumbaPendingDeprecationWarning)
        from numba.pycc import CC

    stamp = Path(output_dir) / f"{NAME}.sha256"
    stamp.unlink(missing_ok=True)  # no stamp while the extension is replaced
    cc = CC(NAME)
    cc.output_dir = str(output_dir)
    cc.verbose = False
    for name, (module, spec) in EXPORTS.items():
        kernel = getattr(importlib.import_module(f"{__package__}.{module}"), name)
        argtypes = tuple(_numba_type(a) for a in spec)
        kernel.compile(argtypes)
        signature = kernel.overloads[argtypes].signature
        cc.export(name, signature.return_type(*argtypes))(_forwarder(name, kernel, len(spec)))
    cc.compile()
    stamp.write_text(source_hash() + "\n")
    return next(Path(output_dir).glob(f"{NAME}.*.so"), Path(output_dir) / NAME)


def main() -> int:
    """``python -m cdpr_design.section.kernels.aot``: build; without a C compiler, say so
    (the kernels then run on numba's just-in-time path)."""
    try:
        path = build()
    except Exception as exc:  # a missing compiler or linker: the JIT path still works
        print(
            f"kernels not compiled ahead ({type(exc).__name__}: {exc}); numba's just-in-time "
            "kernels are used instead",
            file=sys.stderr,
        )
        return 1
    print(f"compiled the tracer's kernels ahead: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
