"""HTML copies of the executed notebooks (written to ``reports/``, not committed) that work offline.

* Math: MathJax 2 from the ``jupyter-server-mathjax`` package, copied once into
  ``reports/mathjax/`` and loaded by a relative path, with the STIX web fonts it
  ships (no CDN; works from ``file://``).
* No other script from the network: require.js and mermaid are left out (the
  reports hold no widgets state and no diagrams).
* Links between notebooks point at the HTML copies (``NN_x.ipynb`` -> ``NN_x.html``).
* Each page is titled with its notebook's first heading.

Widgets need a kernel; the explorers' outputs carry a static picture and a line
saying so (``text/html``), which is what the report shows.
"""

from __future__ import annotations

import html
import importlib.util
import re
import shutil
import threading
from pathlib import Path

from jinja2 import DictLoader
from nbconvert import HTMLExporter
from nbconvert.exporters.templateexporter import TemplateExporter
from nbconvert.filters.highlight import Highlight2HTML
from nbconvert.filters.widgetsdatatypefilter import WidgetsDataTypeFilter

__all__ = ["export_html", "notebook_title", "MATHJAX_DIR", "install_mathjax"]

#: Folder of ``reports/`` that holds the copy of MathJax.
MATHJAX_DIR = "mathjax"

_MATHJAX_SOURCE = Path(importlib.util.find_spec("jupyter_server_mathjax").origin).parent / "static"
_MATHJAX_SKIP = ("localization", "SVG", "a11y")

_MATHJAX_CONFIG = """
<script type="text/x-mathjax-config">
MathJax.Hub.Config({
    tex2jax: {inlineMath: [['$','$'], ["\\\\(","\\\\)"]], displayMath: [['$$','$$'], ["\\\\[","\\\\]"]],
              processEscapes: true, processEnvironments: true},
    TeX: {equationNumbers: {autoNumber: "AMS", useLabelIds: true}},
    "HTML-CSS": {availableFonts: ["STIX-Web"], preferredFont: "STIX-Web", webFont: "STIX-Web",
                 imageFont: null, linebreaks: {automatic: true}},
    displayAlign: "center", messageStyle: "none", showMathMenu: false
});
</script>
<script src="{url}"></script>
"""

_TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}{{ resources.offline_mathjax }}{%- endblock html_head_js_mathjax -%}
"""


def install_mathjax(reports: Path) -> Path:
    """Copy MathJax (without its translations and unused outputs) to ``reports/mathjax``."""
    target = reports / MATHJAX_DIR
    if not (target / "MathJax.js").exists():
        shutil.copytree(_MATHJAX_SOURCE, target, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns(*_MATHJAX_SKIP))
    return target


def notebook_title(nb, default: str) -> str:
    """The text of the notebook's first Markdown heading (``default`` if it has none)."""
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        match = re.search(r"^#+\s+(.+?)\s*#*\s*$", cell.source, re.M)
        if match:
            text = re.sub(r"[*_`]", "", match.group(1))
            return re.sub(r"\$([^$]*)\$", r"\1", text).strip()
    return default


def _relink(page: str, siblings: set[str]) -> str:
    """``href="NN_x.ipynb[#anchor]"`` -> ``href="NN_x.html[#anchor]"`` for exported notebooks."""
    def swap(match):
        name = match.group(2)
        return f'{match.group(1)}{name[:-6]}.html' if name in siblings else match.group(0)
    return re.sub(r'(href=["\'](?:\./)?)([\w.-]+\.ipynb)(?=["\'#])', swap, page)


class _OfflineExporter(HTMLExporter):
    """nbconvert's lab HTML exporter without its closing BeautifulSoup pass.

    That pass parses the whole page again to add an ``alt`` text to images that have
    none and tab stops to cells: half of the export time. :func:`_alt_texts` adds the
    ``alt`` texts; the tab stops are left out. The filters are those
    ``HTMLExporter.from_notebook_node`` registers (nbconvert 7, pinned).
    """

    def from_notebook_node(self, nb, resources=None, **kw):
        langinfo = nb.metadata.get("language_info", {})
        lexer = langinfo.get("pygments_lexer", langinfo.get("name", None))
        self.register_filter("highlight_code", self.filters.get(
            "highlight_code", Highlight2HTML(pygments_lexer=lexer, parent=self)))
        resources = self._init_resources(resources)
        self.register_filter("filter_data_type", WidgetsDataTypeFilter(
            notebook_metadata=self._nb_metadata, parent=self, resources=resources))
        return TemplateExporter.from_notebook_node(self, nb, resources, **kw)


_EXPORTER: list[_OfflineExporter] = []
_EXPORTER_LOCK = threading.Lock()   # one exporter (its templates compiled once), one page at a time


def _exporter() -> _OfflineExporter:
    if not _EXPORTER:
        _EXPORTER.append(_OfflineExporter(
            template_name="lab", extra_loaders=[DictLoader({"offline_index.html.j2": _TEMPLATE})],
            template_file="offline_index.html.j2"))
    return _EXPORTER[0]


def _alt_texts(page: str, title: str) -> str:
    """Give every ``<img>`` without an ``alt`` attribute one (a figure of the page)."""
    alt = f'alt="A figure of {html.escape(title, quote=True)}" '
    return re.sub(r"<img (?![^>]*\balt=)", lambda m: m.group(0) + alt, page)


def export_html(nb, source: Path, reports: Path) -> Path:
    """Write the HTML copy of the executed notebook ``nb`` (read from ``source``) to ``reports``."""
    reports.mkdir(parents=True, exist_ok=True)
    install_mathjax(reports)
    title = notebook_title(nb, source.stem)
    resources = {"metadata": {"name": title},
                 "offline_mathjax": _MATHJAX_CONFIG.replace(
                     "{url}", f"{MATHJAX_DIR}/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe")}
    with _EXPORTER_LOCK:
        page, _ = _exporter().from_notebook_node(nb, resources=resources)
    siblings = {p.name for p in source.parent.glob("*.ipynb")}
    target = reports / f"{source.stem}.html"
    target.write_text(_relink(_alt_texts(page, title), siblings), encoding="utf-8")
    return target


def main(argv: list[str] | None = None) -> int:
    """``python tools/html_export.py REPORTS NOTEBOOK...``: export notebooks as they are saved."""
    import argparse
    import sys

    import nbformat

    parser = argparse.ArgumentParser(description="Export saved notebooks to offline HTML.")
    parser.add_argument("reports", type=Path)
    parser.add_argument("notebooks", nargs="+", type=Path)
    args = parser.parse_args(argv if argv is not None else sys.argv[1:])
    for path in args.notebooks:
        export_html(nbformat.read(path, as_version=4), path, args.reports)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
