"""Sphinx extension: read the package's docstrings as they are written.

Two conventions of the docstrings that plain Sphinx reads differently:

* ``|x|`` is an absolute value or a norm, never an rST substitution: the bars are
  escaped before docutils parses the docstring (not inside literal blocks, doctest
  blocks, inline literals or roles).
* A cross-reference names its target the short way a reader of the module would:
  ``:func:`capacity.feasibility``` from ``cdpr_design.wfw.section`` means
  ``cdpr_design.wfw.capacity.feasibility``, ``:attr:`Arc.orientations``` an attribute of
  the documented class ``Arc``.  A reference Sphinx cannot resolve is looked up by
  suffix among the documented objects, nearest to the referring module first, then in
  the code as the referring module reads it (a sibling module, a re-export documented
  with its package, a class's attribute, linked to its class).  A name that exists in
  the code but not in the documented API (a private helper, an undocumented constant)
  is shown as code without a link.  A name that exists nowhere (or is found twice at the
  same distance) stays a warning, hence an error under ``-W``.
"""

from __future__ import annotations

import importlib

from sphinx.util import logging
from sphinx.util.nodes import make_refnode

logger = logging.getLogger(__name__)


# -- bars -----------------------------------------------------------------------------------


def _escape_bars(line: str) -> str:
    out, i = [], 0
    while i < len(line):
        if line.startswith("``", i):
            j = line.find("``", i + 2)
            j = len(line) if j < 0 else j + 2
        elif line[i] == "`":
            j = line.find("`", i + 1)
            j = len(line) if j < 0 else j + 1
        else:
            out.append("\\|" if line[i] == "|" else line[i])
            i += 1
            continue
        out.append(line[i:j])
        i = j
    return "".join(out)


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def escape_bars(app, what, name, obj, options, lines) -> None:
    literal_at = None  # indent of the paragraph that opened a literal block
    doctest = False
    for k, line in enumerate(lines):
        stripped = line.strip()
        if literal_at is not None:
            if stripped and _indent(line) <= literal_at:
                literal_at = None
            else:
                continue
        if doctest:
            if stripped:
                continue
            doctest = False
        if stripped.startswith(">>>"):
            doctest = True
            continue
        if "|" in line:
            lines[k] = _escape_bars(line)
        if stripped.endswith("::"):
            literal_at = _indent(line)


# -- short references -----------------------------------------------------------------------


def _common(a: str, b: str) -> int:
    """Number of leading dotted components ``a`` and ``b`` share."""
    n = 0
    for x, y in zip(a.split("."), b.split(".")):
        if x != y:
            break
        n += 1
    return n


def _nearest(names, here: str):
    """The names sharing the most leading components with ``here``; None if tied."""
    if not names:
        return None
    scored = sorted(((_common(n, here), n) for n in names), reverse=True)
    if len(scored) > 1 and scored[0][0] == scored[1][0]:
        return None
    return scored[0][1]


def _by_suffix(domain, target: str, here: str, classes_only: bool = False):
    entries = {}
    for name, entry in domain.objects.items():
        if (name == target or name.endswith("." + target)) and (
            not classes_only or entry.objtype in ("class", "exception")
        ):
            entries[name] = (entry.docname, entry.node_id)
    if not classes_only:
        for name, entry in domain.modules.items():
            if name == target or name.endswith("." + target):
                entries[name] = (entry.docname, entry.node_id)
    best = _nearest(list(entries), here)
    return (best, *entries[best]) if best else None


_MISSING = object()


def _import_path(path: str):
    """The object a dotted path names (a module, then attributes), or _MISSING."""
    parts = path.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attr in parts[cut:]:
            fields = getattr(obj, "__dataclass_fields__", {})
            if hasattr(obj, attr):
                obj = getattr(obj, attr)
            elif attr in fields or attr in getattr(obj, "__annotations__", {}):
                obj = fields.get(attr, attr)  # a field without a class default
            else:
                return _MISSING
        return obj
    return _MISSING


def _in_code(target: str, here: str, klass: str | None):
    """(full path, object) of ``target`` read as the referring module would, or None."""
    homes = [here]
    if klass:  # a re-exported class: also where it is defined
        cls = _import_path(f"{here}.{klass}")
        if isinstance(cls, type) and cls.__module__ != here:
            homes.append(cls.__module__)
    bases = [f"{h}.{klass}" for h in homes] if klass else []
    for h in homes:
        parts = h.split(".")
        bases += [".".join(parts[:k]) for k in range(len(parts), 0, -1)]
    for base in bases + [""]:
        path = f"{base}.{target}" if base else target
        obj = _import_path(path)
        if obj is not _MISSING:
            return path, obj
    return None


def _documented_as(domain, path: str, obj):
    """A documented name of the same object (a re-export documented with its package)."""
    last = path.rsplit(".", 1)[-1]
    for name, entry in domain.objects.items():
        if name.rsplit(".", 1)[-1] == last and _import_path(name) is obj:
            return name, entry.docname, entry.node_id
    return None


def resolve_short(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip(".~")
    # the referring module; an API page is named after its module
    here = node.get("py:module") or node["refdoc"].rsplit("/", 1)[-1]
    if target.rsplit(".", 1)[-1].startswith("_") and not target.endswith("__"):
        return contnode  # a private helper: named, not linked
    domain = env.get_domain("py")
    top = app.config.docstrings_top_level
    if target in top:
        target = top[target]
    found = _by_suffix(domain, target, here)
    code = None if found else _in_code(target, here, node.get("py:class"))
    if code is not None:
        found = _documented_as(domain, *code)
        if found is None and "." in code[0]:  # an attribute of a documented class
            owner = code[0].rsplit(".", 1)[0]
            if isinstance(_import_path(owner), type):
                found = _by_suffix(domain, owner, here, classes_only=True)
    if found is None:
        return (
            contnode if code is not None else None
        )  # in the code, not in the documented API: shown as code
    name, docname, node_id = found
    return make_refnode(app.builder, node["refdoc"], docname, node_id, contnode, name)


def _top_level(app, config) -> None:
    """``cdpr_design.NAME`` -> the documented name, for the top-level re-exports."""
    homes = getattr(config, "autosummary_context", {}).get("api_top", [])
    config.docstrings_top_level = {"cdpr_design." + h.rsplit(".", 1)[-1]: h for h in homes}


def setup(app):
    app.add_config_value("docstrings_top_level", {}, "env")
    app.connect("config-inited", _top_level)
    app.connect("autodoc-process-docstring", escape_bars, priority=600)  # after numpydoc's
    app.connect("missing-reference", resolve_short, priority=900)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
