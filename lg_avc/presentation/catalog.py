"""The claim findings table under the name notebook 08 imports it by.

:func:`lg_avc.presentation.tables.findings_markdown` is defined in
:mod:`lg_avc.presentation.tables`; the catalogue of figures and the README's generated
sections are report tooling (``tools/catalog.py``).
"""

from lg_avc.presentation.tables import findings_markdown  # noqa: F401  (notebook 08)

__all__: list[str] = []
