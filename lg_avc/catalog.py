"""The list: thesis figure or table -> our file -> the notebook that makes it.

The README's results section and ``notebooks/00_index.ipynb`` are generated
from :data:`CATALOG`, and a test checks it against ``figures/`` both ways
(every named file exists; every file in ``figures/`` is named here).
"""

from __future__ import annotations

import dataclasses

__all__ = ["CatalogEntry", "CATALOG", "entries_for_notebook"]


@dataclasses.dataclass(frozen=True)
class CatalogEntry:
    """One thesis figure or table, or one workbook figure beyond the thesis.

    Attributes
    ----------
    item : str
        "Figure 4.5", "Table 6.2", or "Workbook" for figures with no thesis
        counterpart.
    caption : str
        Short caption.
    notebook : str
        File name under ``notebooks/``.
    files : tuple of str
        Files under ``figures/`` (PNG figures, or the ledger CSV for tables).
    ledger_prefix : str
        Key prefix of the ledger rows that check this item ("" if none).
    """

    item: str
    caption: str
    notebook: str
    files: tuple[str, ...]
    ledger_prefix: str = ""


_NB4 = "04_modeling_and_simulation.ipynb"

# One block per chapter notebook; each block is edited only by the work on
# that chapter.

_CHAPTER_3: tuple[CatalogEntry, ...] = (
)

_CHAPTER_4: tuple[CatalogEntry, ...] = (
    CatalogEntry("Figure 4.3", "Pole-zero maps of 3BM and 3BC, before and after AVC",
                 _NB4, ("fig4_03_pole_zero_3bm_3bc.png",)),
    CatalogEntry("Figure 4.4", "Pole-zero maps of 5BM, before and after AVC",
                 _NB4, ("fig4_04_pole_zero_5bm.png",)),
    CatalogEntry("Figure 4.5", "Root locus of the LG over the damping rate c",
                 _NB4, ("fig4_05_root_locus.png",)),
    CatalogEntry("Figure 4.6", "Bode plot before AVC (transfer-function approach)",
                 _NB4, ("fig4_06_bode_before_avc.png",)),
    CatalogEntry("Figure 4.7", "Magnitude after AVC, transfer-function approach",
                 _NB4, ("fig4_07_magnitude_tf.png",)),
    CatalogEntry("Figure 4.8", "Phase after AVC, transfer-function approach",
                 _NB4, ("fig4_08_phase_tf.png",)),
    CatalogEntry("Figure 4.9", "Complex-mode (non-proportional) time response, 3BM and 3BC",
                 _NB4, ("fig4_09_complex_modes_3bm_3bc.png",)),
    CatalogEntry("Figure 4.10", "Complex-mode (non-proportional) time response, 5BM",
                 _NB4, ("fig4_10_complex_modes_5bm.png",)),
    CatalogEntry("Figure 4.11", "Magnitude after AVC, state-space approach",
                 _NB4, ("fig4_11_magnitude_ss.png",)),
    CatalogEntry("Figure 4.12", "Phase after AVC, state-space approach",
                 _NB4, ("fig4_12_phase_ss.png",)),
    CatalogEntry("Figure 4.13", "Proportional-damped time response, 3BM and 3BC",
                 _NB4, ("fig4_13_proportional_3bm_3bc.png",)),
    CatalogEntry("Figure 4.14", "Proportional-damped time response, 5BM",
                 _NB4, ("fig4_14_proportional_5bm.png",)),
    CatalogEntry("Figure 4.15", "Magnitude after AVC, modal state-space approach",
                 _NB4, ("fig4_15_magnitude_modal.png",)),
    CatalogEntry("Figure 4.16", "Phase after AVC, modal state-space approach",
                 _NB4, ("fig4_16_phase_modal.png",)),
    CatalogEntry("Workbook", "Free response from the static deflection: exact "
                 "(non-proportional) against proportional damping",
                 _NB4, ("ext4_01_free_response_exact_vs_proportional.png",)),
)

_CHAPTER_5: tuple[CatalogEntry, ...] = (
)

_CHAPTER_6: tuple[CatalogEntry, ...] = (
)

_CHAPTER_7: tuple[CatalogEntry, ...] = (
)

_AUDIT: tuple[CatalogEntry, ...] = (
)

CATALOG: tuple[CatalogEntry, ...] = (
    _CHAPTER_3 + _CHAPTER_4 + _CHAPTER_5 + _CHAPTER_6 + _CHAPTER_7 + _AUDIT
)


def entries_for_notebook(notebook: str) -> tuple[CatalogEntry, ...]:
    """The catalog entries made by one notebook."""
    return tuple(e for e in CATALOG if e.notebook == notebook)
