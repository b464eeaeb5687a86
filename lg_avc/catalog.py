"""The list: thesis figure or table -> our file -> the notebook that makes it.

The README's results section and ``notebooks/00_index.ipynb`` are generated
from :data:`CATALOG`, and a test checks it against ``figures/`` both ways
(every named file exists; every file in ``figures/`` is named here).
"""

from __future__ import annotations

import dataclasses

__all__ = ["CatalogEntry", "CATALOG", "NOTEBOOKS", "notebooks_markdown", "entries_for_notebook", "ledger_status", "results_markdown",
           "README_START", "README_END", "readme_with_results"]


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

#: Every notebook of the workbook, in reading order: (file, title, what it holds).
NOTEBOOKS: tuple[tuple[str, str, str], ...] = (
    ("00_index.ipynb", "Index", "this list and the results table"),
    ("03_methodology.ipynb", "Chapter III: methodology",
     "where Table 4.1 comes from; natural against operating frequencies; the air spring"),
    (_NB4, "Chapter IV: modeling and simulation",
     "the 2-DOF AVC model, pole-zero maps, root locus, Bode plots of three approaches, time responses"),
    ("05_quarter_car_validation.ipynb", "Chapter V: quarter-car validation",
     "the three published quarter-car models rebuilt and the chapter's claims tested"),
    ("06_case_study.ipynb", "Chapter VI: case study",
     "Tables 6.1 and 6.2 recomputed, the MATLAB-grid hypothesis, the driven-force ranking, Appendix A"),
    ("07_conclusion_and_future_work.ipynb", "Chapter VII and beyond",
     "cancellation at the operating frequency, FXLMS, LQR and H-infinity"),
    ("08_reproduction_audit.ipynb", "Reproduction audit",
     "every printed equation checked symbolically; the ledger summarised"),
    ("09_explore.ipynb", "Explorer", "sliders for every model parameter"),
)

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


def notebooks_markdown(notebooks_prefix: str = "notebooks/") -> str:
    """A Markdown list of :data:`NOTEBOOKS` with links."""
    return "".join(f"- [{title}]({notebooks_prefix}{name}): {what}\n"
                   for name, title, what in NOTEBOOKS)


def ledger_status(entry: CatalogEntry, rows) -> str:
    """"3 reproduced, 1 explained" for the ledger rows of ``entry`` ("—" if none)."""
    if not entry.ledger_prefix:
        return "—"
    from .reproduction import STATUSES

    mine = [r for r in rows if r.key.startswith(entry.ledger_prefix)]
    if not mine:
        return "no ledger rows"
    counts = {s: sum(r.status == s for r in mine) for s in STATUSES}
    return ", ".join(f"{n} {s}" for s, n in counts.items() if n)


def results_markdown(rows=None, *, figures_prefix: str = "figures/",
                     notebooks_prefix: str = "notebooks/", thumbnail_width: int = 220) -> str:
    """The results table of the README and ``00_index.ipynb``, from :data:`CATALOG`.

    Parameters
    ----------
    rows : list of LedgerRow, optional
        Default: :func:`lg_avc.reproduction.ledger`.
    figures_prefix, notebooks_prefix : str
        Relative paths from the document to ``figures/`` and ``notebooks/``.
    thumbnail_width : int
        Width in pixels of the figure thumbnails.
    """
    if rows is None:
        from .reproduction import ledger

        rows = ledger()
    lines = ["| thesis | our result | notebook | ledger |", "|---|---|---|---|"]
    for e in CATALOG:
        shown = []
        for name in e.files:
            if name.endswith(".png"):
                shown.append(f'<a href="{figures_prefix}{name}"><img src="{figures_prefix}{name}" '
                             f'width="{thumbnail_width}" alt="{e.item}"></a>')
            else:
                shown.append(f"[`{name}`]({figures_prefix}{name})")
        nb = f"[`{e.notebook}`]({notebooks_prefix}{e.notebook})"
        lines.append(f"| **{e.item}**<br>{e.caption} | {'<br>'.join(shown)} | {nb} | "
                     f"{ledger_status(e, rows)} |")
    return "\n".join(lines) + "\n"


#: Markers around the generated results section of README.md.
README_START = "<!-- results:start (generated by tools/build_reports.py from lg_avc.catalog) -->"
README_END = "<!-- results:end -->"


def readme_with_results(text: str, rows=None) -> str:
    """``text`` (the README) with its results section regenerated.

    Raises
    ------
    ValueError
        If the markers :data:`README_START` and :data:`README_END` are missing.
    """
    head, sep, rest = text.partition(README_START)
    _, sep2, tail = rest.partition(README_END)
    if not (sep and sep2):
        raise ValueError(f"the README lacks the markers {README_START!r} ... {README_END!r}")
    return f"{head}{README_START}\n{results_markdown(rows)}{README_END}{tail}"
