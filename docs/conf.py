"""Sphinx configuration of the cdpr_design documentation.

Build with ``make docs`` (warnings are errors).  The gallery scripts under ``gallery/``
run during the build, and ``_ext/benchmark_tables.py`` renders the benchmarks page from
``benchmarks/results/targets.json``.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS / "_ext"))  # the local extensions (not the package: it is installed)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

import cdpr_design  # noqa: E402

project = "cdpr_design"
author = "the cdpr_design developers"
copyright = "the cdpr_design developers"
version = release = cdpr_design.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "sphinxarg.ext",
    "benchmark_tables",
    "docstrings",
    "command_output",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "_generated", "gallery/GALLERY_HEADER.rst", "**.ipynb_checkpoints"]
templates_path = ["_templates"]
nitpicky = False

# MyST: $...$ maths, ::: fences, heading anchors for cross-page links
myst_enable_extensions = ["dollarmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# API reference: one page per module, generated at build time into api/generated/.  Each
# public name is documented once, on the page of the package that exports it (listed in
# api/index.md); a module page leaves out what its package re-exports and links there.
PUBLIC_PACKAGES = [
    "cdpr_design.robot",
    "cdpr_design.rotation",
    "cdpr_design.wrench",
    "cdpr_design.orientations",
    "cdpr_design.errors",
    "cdpr_design.gauss_legendre",
    "cdpr_design.closure",
    "cdpr_design.section",
    "cdpr_design.workspace",
    "cdpr_design.wfw",
    "cdpr_design.limits",
    "cdpr_design.gradient",
    "cdpr_design.design",
    "cdpr_design.io",
    "cdpr_design.library",
    "cdpr_design.report",
]


def _api_context() -> dict:
    """Template context: where each top-level name is documented, and what each module
    page leaves out because its package re-exports it."""
    import importlib
    import pkgutil

    packages = {name: importlib.import_module(name) for name in PUBLIC_PACKAGES}
    top = []
    for name in cdpr_design.__all__:
        obj = getattr(cdpr_design, name)
        home = next(
            p
            for p, mod in packages.items()
            if getattr(mod, name, None) is obj and name in getattr(mod, "__all__", ())
        )
        top.append(f"{home}.{name}")
    exclude = {}
    for pname, pkg in packages.items():
        if not hasattr(pkg, "__path__"):
            continue
        for info in pkgutil.walk_packages(pkg.__path__, pname + "."):
            mod = importlib.import_module(info.name)
            parent = importlib.import_module(info.name.rsplit(".", 1)[0])
            shared = [
                n
                for n in getattr(mod, "__all__", ())
                if n in getattr(parent, "__all__", ())
                and getattr(parent, n, None) is getattr(mod, n, None)
                and callable(getattr(mod, n))
            ]
            if shared:
                exclude[info.name] = (parent.__name__, shared)
    return {"api_top": top, "api_exclude": exclude}


autosummary_context = _api_context()
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "none"  # numpydoc's parameter lists carry the types, shapes and units
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# the gallery: each script runs at build time (a few seconds each)
sphinx_gallery_conf = {
    "examples_dirs": ["gallery"],
    "gallery_dirs": ["auto_examples"],
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "abort_on_example_error": True,
    "within_subsection_order": "FileNameSortKey",
    "matplotlib_animations": False,
    "reset_modules": ("matplotlib",),
}

html_theme = "pydata_sphinx_theme"
html_title = "cdpr_design"
html_static_path = ["_static"]
html_css_files = ["custom.css"]
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": [],
}
html_sidebars = {"index": [], "installation": [], "quickstart": [], "changelog": []}
html_last_updated_fmt = None

nitpicky = True  # a reference that resolves to nothing is an error under -W
nitpick_ignore_regex = [
    # the standard library, numpy and the other dependencies
    # are not cross-linked (no intersphinx: builds offline)
    (
        r"py:(class|obj|exc|func|meth|mod|data|attr)",
        r"(typing|collections|dataclasses|enum|abc|pathlib|numpy|np|pandas|pd|shapely|optuna|numba|argparse)(\..*)?",
    ),
    (
        r"py:(class|obj|exc)",
        r"(Exception|ValueError|RuntimeError|TypeError|KeyError|NamedTuple|tuple|float|int|str|"
        r"bool|dict|list|object|None)",
    ),
]
