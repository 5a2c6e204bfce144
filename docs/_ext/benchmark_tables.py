"""Sphinx extension: the benchmarks page's tables, rendered from the benchmark JSON.

At ``builder-inited`` it renders ``benchmarks/results/targets.json``, ``cold_start.json``,
``wfw.json``, ``wfw_limits.json``, ``wfw_gradient.json``, ``certify.json`` and
``certify_wfw.json`` with ``benchmarks/render.py`` into
``docs/_generated/`` (included by ``benchmarks.md``; a missing file is said so), and warns
(an error under ``-W``) when the README's benchmark block is not the one rendered from the
same JSON.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)


def _render_module(root: Path):
    path = root / "benchmarks" / "render.py"
    spec = importlib.util.spec_from_file_location("cdpr_benchmarks_render", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _write_if_changed(path: Path, text: str) -> None:
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")


def render(app) -> None:
    docs = Path(app.srcdir)
    root = docs.parent
    render = _render_module(root)
    data = render.load(root / "benchmarks" / "results" / "targets.json")
    _write_if_changed(docs / "_generated" / "targets.md", render.docs_page(data))
    cold = render.load(render.COLD_START_JSON)
    _write_if_changed(docs / "_generated" / "cold_start.md", render.cold_start_page(cold))
    for name, page, script in (
        ("wfw", render.wfw_page, "wfw.py"),
        ("certify", render.certify_page, "certify.py"),
        ("certify_wfw", render.certify_wfw_page, "certify_wfw.py"),
        ("wfw_gradient", render.wfw_gradient_page, "wfw_gradient.py"),
        ("wfw_limits", render.wfw_limits_page, "wfw.py --rows limits,limits-exact"),
    ):
        data_file = root / "benchmarks" / "results" / f"{name}.json"
        text = (
            page(render.load(data_file))
            if data_file.exists()
            else f"Not measured in this tree: `benchmarks/{script} --json {data_file.name}`.\n"
        )
        _write_if_changed(docs / "_generated" / f"{name}.md", text)
    if not render.readme_in_sync(data, root / "README.md"):
        logger.warning(
            "README.md: the benchmark block is not the one rendered from "
            "benchmarks/results/targets.json; run benchmarks/render.py --readme"
        )


def setup(app):
    app.connect("builder-inited", render)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
