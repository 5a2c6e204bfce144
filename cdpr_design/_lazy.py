"""Names of a package that load on first use (PEP 562)."""

from __future__ import annotations

from importlib import import_module


def lazy_names(package: str, homes: dict, namespace: dict):
    """``__getattr__`` and ``__dir__`` for ``package``: a name of ``homes`` (name -> module
    of the package) loads from its module on first use and is kept in ``namespace`` (the
    package's globals); any other name is tried as a submodule."""

    def __getattr__(name: str):
        home = homes.get(name)
        if home is None:
            try:  # a submodule or subpackage
                return import_module(f"{package}.{name}")
            except ModuleNotFoundError as exc:
                if exc.name != f"{package}.{name}":
                    raise
                raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(import_module(f"{package}.{home}"), name)
        namespace[name] = value
        return value

    def __dir__():
        return sorted(set(namespace) | set(homes))

    return __getattr__, __dir__
