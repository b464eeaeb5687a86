"""HTML copies of the executed notebooks (written to ``reports/``, not committed)."""

from __future__ import annotations

from pathlib import Path

from nbconvert import HTMLExporter

__all__ = ["export_html"]


def export_html(nb, source: Path, reports: Path) -> Path:
    """Write the HTML copy of the executed notebook ``nb`` (read from ``source``) to ``reports``."""
    reports.mkdir(exist_ok=True)
    html, _ = HTMLExporter(template_name="lab").from_notebook_node(nb)
    target = reports / f"{source.stem}.html"
    target.write_text(html, encoding="utf-8")
    return target
