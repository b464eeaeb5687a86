"""The workbook's catalogue and the derived Markdown: the README's findings, notebook 00's tables.

:data:`CATALOG` lists every thesis figure or table (and every workbook figure beyond the
thesis) with our file under ``figures/`` and the notebook that makes it; :data:`NOTEBOOKS`
lists the notebooks in reading order. The report builder (``build_reports.py``), once the
notebooks have run, writes from them and from the CSV tables notebook 08 saves
(``figures/reproduction_ledger.csv``, ``figures/claims.csv``)

* the findings section of ``README.md`` (between its markers): the verdict and status
  counts and the claims that do not hold;
* the generated Markdown cells of ``notebooks/00_index.ipynb`` (:func:`index_cells`): the list
  of notebooks and the results table.

Nothing here imports ``lg_avc``: the numbers are read from the tables the notebooks wrote.
:func:`render` gives the new text of every derived file from the current files; the tests
check that the committed README and notebook 00 are what it gives.
"""

from __future__ import annotations

import csv
import dataclasses
import io
from collections import Counter
from collections.abc import Callable

__all__ = ["CatalogEntry", "NOTEBOOKS", "CATALOG", "INDEX", "STATUSES", "VERDICTS",
           "LEDGER_CSV", "CLAIMS_CSV", "rows", "notebooks_markdown", "results_markdown",
           "findings_summary", "index_cells", "readme_with_findings", "render"]

#: The tables notebook 08 writes, relative to the project root.
LEDGER_CSV = "figures/reproduction_ledger.csv"
CLAIMS_CSV = "figures/claims.csv"

#: The order in which the ledger's statuses and the claims' verdicts are counted: the
#: vocabularies of ``lg_avc.audit.reproduction.STATUSES`` and ``lg_avc.audit.claims.VERDICTS``
#: (``tests/test_catalog.py`` checks that they agree).
STATUSES = ("reproduced", "consistent", "explained", "not reproducible", "input")
VERDICTS = ("holds", "holds with a caveat", "does not hold", "cannot be checked")


def rows(text: str) -> list[dict[str, str]]:
    """The rows of a CSV table (its header gives the keys)."""
    return list(csv.DictReader(io.StringIO(text)))


@dataclasses.dataclass(frozen=True)
class CatalogEntry:
    """One thesis figure or table ("Figure 4.5", "Table 6.2", or "Workbook" for a figure
    with no thesis counterpart): a short caption, the notebook (a file name under
    ``notebooks/``) and its files under ``figures/``; ``ledger_prefix`` is the key prefix of
    the ledger rows that check the item ("" if none)."""

    item: str
    caption: str
    notebook: str
    files: tuple[str, ...]
    ledger_prefix: str = ""


_NB4 = "04_modeling_and_simulation.ipynb"


#: Every notebook of the workbook, in reading order: (file, title, what it holds).
NOTEBOOKS: tuple[tuple[str, str, str], ...] = (
    ("00_index.ipynb", "Index", "this list, the results table and the glossary"),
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
    ("09_explore.ipynb", "Explorers",
     "sliders for the AVC model, the cancellation at the cycle rate, the quarter cars and the "
     "absorber on its mount"),
    ("10_design_study.ipynb", "Design study",
     "base force, tuned and adaptive absorbers, actuator sizing, transients, mounts, the designer's chart"),
)


_NB3 = "03_methodology.ipynb"


_CHAPTER_3: tuple[CatalogEntry, ...] = (
    CatalogEntry("Figure 3.3", "Force profile of 3BM (measured, from [3, 13]): not recomputable; "
                 "its impact force against eq. 3.6", _NB3, ("reproduction_ledger.csv",),
                 "section_3_3.3bm."),
    CatalogEntry("Figure 3.4", "Force profile of 5BM (measured, from [3, 13]): not recomputable; "
                 "its impact force against eq. 3.6", _NB3, ("reproduction_ledger.csv",),
                 "section_3_3.5bm."),
    CatalogEntry("Figure 3.5", "Force profile of 3BC (measured, from [3, 13]): not recomputable; "
                 "its impact force against eq. 3.6", _NB3, ("reproduction_ledger.csv",),
                 "section_3_3.3bc."),
    CatalogEntry("Table 4.1", "Stiffnesses and damping rate from the cycle-time rule "
                 "k = 2r/T^2, k2 = k1 + k3, c = 2 zeta sqrt(k2 M2)", _NB3,
                 ("ext3_01_table_4_1_rule.png", "reproduction_ledger.csv"), "table_4_1."),
    CatalogEntry("Workbook", "Normalised LG response k3|z22| on a frequency axis scaled by the engine "
                 "cycle rate, resolved: the three cases are one model, resonances far below 2 pi/T",
                 _NB3,
                 ("ext3_02_lg_response_vs_cycle_rate.png",)),
    CatalogEntry("Workbook", "Air spring of eq. 3.1-3.4 with the Table A.1 geometry: force and "
                 "linearised stiffness against k3", _NB3, ("ext3_03_air_spring.png",)),
)


_CHAPTER_4: tuple[CatalogEntry, ...] = (
    CatalogEntry("Figure 4.3", "Pole-zero maps of 3BM and 3BC, before and after AVC, with the zeros "
                 "of z22 and z11 and an inset on the in-phase pole off the imaginary axis",
                 _NB4, ("fig4_03_pole_zero_3bm_3bc.png",)),
    CatalogEntry("Figure 4.4", "Pole-zero maps of 5BM, before and after AVC, with the zeros of z22 "
                 "and z11 and an inset on the in-phase pole",
                 _NB4, ("fig4_04_pole_zero_5bm.png",)),
    CatalogEntry("Figure 4.5", "Root locus of the AVC poles over the damping rate c, gains refined "
                 "where the poles move fast; the in-phase branch at its own scale",
                 _NB4, ("fig4_05_root_locus.png",)),
    CatalogEntry("Figure 4.6", "Bode plot before AVC (transfer-function approach, inputs in N): "
                 "the undamped peak marked as unbounded",
                 _NB4, ("fig4_06_bode_before_avc.png",)),
    CatalogEntry("Figure 4.7", "Magnitude after AVC, transfer-function approach, resolved: exact "
                 "peaks marked, the first peak of z22 labelled with its level",
                 _NB4, ("fig4_07_magnitude_tf.png",)),
    CatalogEntry("Figure 4.8", "Phase after AVC, transfer-function approach (one lag convention; "
                 "3BM and 3BC are one curve)",
                 _NB4, ("fig4_08_phase_tf.png",)),
    CatalogEntry("Figure 4.9", "Complex-mode (non-proportional) time response, 3BM and 3BC",
                 _NB4, ("fig4_09_complex_modes_3bm_3bc.png",)),
    CatalogEntry("Figure 4.10", "Complex-mode (non-proportional) time response, 5BM",
                 _NB4, ("fig4_10_complex_modes_5bm.png",)),
    CatalogEntry("Figure 4.11", "Magnitude after AVC, state-space approach, resolved: the 3BM "
                 "spike lies under the 3BC spike, its exact peak marked below it",
                 _NB4, ("fig4_11_magnitude_ss.png",)),
    CatalogEntry("Figure 4.12", "Phase after AVC, state-space approach: 3BM (dotted) lies under "
                 "3BC in every panel",
                 _NB4, ("fig4_12_phase_ss.png",)),
    CatalogEntry("Figure 4.13", "Proportional-damped time response, 3BM and 3BC, beside the "
                 "thesis's rigid-body mode (eq. 4.42a: no motion)",
                 _NB4, ("fig4_13_proportional_3bm_3bc.png",)),
    CatalogEntry("Figure 4.14", "Proportional-damped time response, 5BM, beside the thesis's "
                 "rigid-body mode (eq. 4.42a)",
                 _NB4, ("fig4_14_proportional_5bm.png",)),
    CatalogEntry("Figure 4.15", "Magnitude after AVC, modal state-space approach: two elastic "
                 "modes beside the thesis's eq. 4.44 (rigid-body mode), resolved",
                 _NB4, ("fig4_15_magnitude_modal.png",)),
    CatalogEntry("Figure 4.16", "Phase after AVC, modal state-space approach: two elastic modes "
                 "beside the thesis's eq. 4.44",
                 _NB4, ("fig4_16_phase_modal.png",)),
    CatalogEntry("Workbook", "Free response from the static deflection: exact "
                 "(non-proportional) against proportional damping, 3BM and 5BM (3BC is 3BM times the "
                 "force ratio)",
                 _NB4, ("ext4_01_free_response_exact_vs_proportional.png",)),
)


_NB5 = "05_quarter_car_validation.ipynb"


_CHAPTER_5: tuple[CatalogEntry, ...] = (
    CatalogEntry("Figure 5.5", "[44] suspension deflection for a road-velocity and a "
                 "road-displacement step: passive, semi-active, smart",
                 _NB5, ("fig5_05_time_response_44.png",)),
    CatalogEntry("Figure 5.7", "[44] suspension-deflection frequency response on the papers' Hz "
                 "axis and on rad/s, resolved, with the printed resonance bands", _NB5,
                 ("fig5_07_frequency_response_44.png",)),
    CatalogEntry("Figure 5.11", "[45] suspension travel for a unit road step: plant alone "
                 "and LQR A-E in eq. 5.17's absolute coordinates and in physical coordinates, with "
                 "the printed range", _NB5,
                 ("fig5_11_time_response_45.png",)),
    CatalogEntry("Figure 5.12", "[45] suspension travel per road displacement, LQR A-E, in both "
                 "formulations, resolved",
                 _NB5, ("fig5_12_lqr_frequency_response_45.png",)),
    CatalogEntry("Figure 5.13", "[45] eq. 5.17 without controller, per road displacement and "
                 "per actuator force; derived and printed A, resolved", _NB5,
                 ("fig5_13_frequency_response_45.png",)),
    CatalogEntry("Figure 5.16", "[46] suspension travel, passive against active (H2 stand-in), "
                 "with and without tyre damping; the invariant point; resolved", _NB5,
                 ("fig5_16_suspension_travel_46.png",)),
    CatalogEntry("Figure 5.17", "[46] eq. 5.20-5.23 without controller: acceleration and "
                 "travel per road velocity, resolved, with the printed bands", _NB5,
                 ("fig5_17_frequency_response_46.png",)),
    CatalogEntry("Workbook", "[44] sweep over the constant semi-active and smart elements "
                 "v, v1, v2: exact largest peak, its frequency (broken where it jumps to another "
                 "mode), settling time", _NB5,
                 ("ext5_01_semi_active_smart_sweep_44.png",)),
    CatalogEntry("Section 5.1.5", "[44] resonance bands and settling-time ratio, recomputed",
                 _NB5, ("reproduction_ledger.csv",), "section_5_1_5."),
    CatalogEntry("Section 5.2.2", "[45] resonance frequency and displacement range, recomputed",
                 _NB5, ("reproduction_ledger.csv",), "section_5_2_2."),
    CatalogEntry("Section 5.3.1", "[46] resonance bands, recomputed",
                 _NB5, ("reproduction_ledger.csv",), "section_5_3_1."),
)


_NB6 = "06_case_study.ipynb"


_CHAPTER_6: tuple[CatalogEntry, ...] = (
    CatalogEntry("Figure 6.1", "Bode plot of the LG before AVC, three driven forces: on "
                 "logspace(0, 2, 200) with Table 6.1's cells, and resolved (undamped peaks marked)",
                 _NB6, ("fig6_01_bode_lg_before_avc.png",)),
    CatalogEntry("Figure 6.2", "Bode plot of the LG (z22) after AVC, state-space approach: on "
                 "logspace(0, 2, 200) with Table 6.2's cells, and resolved; Table 4.1's model beside "
                 "the model of the section 6.4 hypotheses",
                 _NB6, ("fig6_02_bode_lg_after_avc.png",)),
    CatalogEntry("Table 6.1", "Magnitudes of the poles before AVC, recomputed",
                 _NB6, ("reproduction_ledger.csv",), "table_6_1."),
    CatalogEntry("Table 6.2", "Magnitudes of the poles and zeros after AVC, recomputed",
                 _NB6, ("reproduction_ledger.csv",), "table_6_2."),
    CatalogEntry("Workbook", "Every printed frequency of Tables 6.1 and 6.2 lies on "
                 "logspace(0, 2, 200): the count per grid size (points) and each frequency's "
                 "rounding", _NB6, ("ext6_01_grid_hypothesis.png",)),
    CatalogEntry("Workbook", "Table 6.2 magnitudes: the model as printed and under the stated "
                 "hypotheses, resolved and on the MATLAB grid",
                 _NB6, ("ext6_02_table_6_2_hypotheses.png",)),
    CatalogEntry("Workbook", "LG response after AVC normalised by cycle time and force, "
                 "resolved: the three driven forces on one curve", _NB6,
                 ("ext6_03_normalised_lg_response.png",)),
    CatalogEntry("Workbook", "Appendix A: the LG before AVC as transfer function, state space, "
                 "proper modal form and the printed eq. A.11, resolved (the undamped peak marked)",
                 _NB6,
                 ("ext6_04_appendix_a_modal.png",)),
)


_NB7 = "07_conclusion_and_future_work.ipynb"


_CHAPTER_7: tuple[CatalogEntry, ...] = (
    CatalogEntry("Workbook", "Idealised impact force: half-sine impacts at the stroke ends, "
                 "alternating in sign, and its Fourier amplitudes", _NB7,
                 ("ext7_01_impact_force_profile.png",)),
    CatalogEntry("Workbook", "LG response beyond the thesis's frequency axis and the "
                 "counter-force needed to cancel z2 through the LM spring", _NB7,
                 ("ext7_02_response_beyond_cycle_rate.png",)),
    CatalogEntry("Workbook", "Simulated periodic steady state of z2 and of the force on the "
                 "base: none, F1 = F2, ideal LM counter-force, collocated", _NB7,
                 ("ext7_03_steady_state_waveforms.png",)),
    CatalogEntry("Workbook", "Residual against the counter-force's amplitude and phase error, "
                 "and against +/-20 % errors in k1, k2, k3, c", _NB7,
                 ("ext7_04_sensitivity.png",)),
    CatalogEntry("Workbook", "Filtered-x LMS canceller: convergence over cycles and the "
                 "90-degree phase limit of its equivalent loop", _NB7,
                 ("ext7_05_fxlms_convergence.png",)),
    CatalogEntry("Workbook", "LQR, LQR with an internal model and H-infinity: closed-loop "
                 "z2/F2 and control effort", _NB7,
                 ("ext7_06_feedback_closed_loop.png",)),
)


_NB10 = "10_design_study.ipynb"


_DESIGN: tuple[CatalogEntry, ...] = (
    CatalogEntry("Workbook", "Force transmissibility and LG response before AVC, after AVC and "
                 "under each strategy, with the exact peaks", _NB10,
                 ("ext10_01_transmissibility.png",)),
    CatalogEntry("Workbook", "The LM retuned as a tuned vibration absorber: undamped, Den Hartog, "
                 "band-optimal, adaptive, against cycle-rate drift", _NB10,
                 ("ext10_02_tuned_absorber.png",)),
    CatalogEntry("Workbook", "Run-up and misfire ringing on the base; FXLMS and internal-model "
                 "LQR under drift and jitter", _NB10, ("ext10_03_transients_and_drift.png",)),
    CatalogEntry("Workbook", "The workbook's conclusions over decades of mount frequency, with "
                 "mount damping", _NB10, ("ext10_04_mount_sweep.png",)),
    CatalogEntry("Workbook", "Impact forces consistent with the PRA's travel, over the impact "
                 "width", _NB10, ("ext10_05_consistent_excitation.png",)),
    CatalogEntry("Workbook", "The designer's chart: the cheapest strategy that meets a base-force "
                 "target under drift, over cycle times and mounts", _NB10,
                 ("ext10_06_designers_chart.png",)),
)


_NB8 = "08_reproduction_audit.ipynb"


_AUDIT: tuple[CatalogEntry, ...] = (
    CatalogEntry("Workbook", "Roots of the derived and the printed eq. 4.8: the abstract's real "
                 "RHP pole comes from the misprinted constant term or the indefinite eq. 4.40",
                 _NB8, ("ext8_01_characteristic_roots.png",), "abstract."),
    CatalogEntry("Sections 4.2.3-4.3.5", "Stability, phase levels, peak counts and peak signs "
                 "of the Chapter IV Bode plots, recomputed", _NB8, ("reproduction_ledger.csv",),
                 "section_4_"),
    CatalogEntry("Sections 6.1-6.2", "Phase levels, peak counts and peak signs of Figures 6.1 "
                 "and 6.2, recomputed", _NB8, ("reproduction_ledger.csv",), "section_6_"),
    CatalogEntry("Workbook", "z22 with the derived and the printed eq. 4.9d numerator, against "
                 "Table 6.2's LG zeros", _NB8, ("ext8_02_z22_numerator.png",)),
    CatalogEntry("Workbook", "z22 of the exact, the derived modal and the printed modal "
                 "(eq. 4.44, rigid-body mode) models", _NB8, ("ext8_03_modal_models.png",)),
    CatalogEntry("Workbook", "Every claim sentence of the abstract and sections 4.5, 6.2, "
                 "7.3-7.6 with its computed evidence and verdict (holds, holds with a caveat, does "
                 "not hold, cannot be checked)", _NB8, ("claims.csv",)),
    CatalogEntry("Workbook", "The hypotheses the ledger names: how each was found, its choices, "
                 "what it explains and how strong that makes it", _NB8, ("hypotheses.csv",)),
    CatalogEntry("Workbook", "Reproduction ledger by chapter: statuses, explained rows by the "
                 "strength of their hypothesis", _NB8, ("ext8_04_ledger_status.png",)),
)


_NB9 = "09_explore.ipynb"


_EXPLORERS: tuple[CatalogEntry, ...] = (
    CatalogEntry("Workbook", "Explorer of the AVC model, default state (Table 4.1, 3BM): "
                 "pole-zero map, Bode plot of z22, response to the forces switched on", _NB9,
                 ("ext9_01_avc_model_explorer.png",)),
    CatalogEntry("Workbook", "Explorer of the cancellation at the cycle rate, default state: "
                 "z2 and FT over two cycles, harmonic levels, with a 10 % and 10 degree error",
                 _NB9, ("ext9_02_cancellation_explorer.png",)),
    CatalogEntry("Workbook", "Explorer of the Chapter V quarter cars, default state ([45], LQR C): "
                 "travel per road displacement, step response, poles", _NB9,
                 ("ext9_03_quarter_car_explorer.png",)),
    CatalogEntry("Workbook", "Explorer of the absorber and the mount (design study), default state "
                 "(3BM, 3 Hz mount with 5 % damping, the LM retuned to the cycle rate): force on "
                 "the base per impact force and absorber stroke over the drift band", _NB9,
                 ("ext9_04_design_explorer.png",)),
)


#: Every thesis figure and table, and every workbook figure, in the order of the README.
CATALOG: tuple[CatalogEntry, ...] = (
    _CHAPTER_3 + _CHAPTER_4 + _CHAPTER_5 + _CHAPTER_6 + _CHAPTER_7 + _AUDIT + _EXPLORERS + _DESIGN
)


#: The index notebook, whose cells :func:`index_cells` generates.
INDEX = "notebooks/00_index.ipynb"


def notebooks_markdown(notebooks_prefix: str = "notebooks/") -> str:
    """A Markdown list of :data:`NOTEBOOKS` with links."""
    return "".join(f"- [{title}]({notebooks_prefix}{name}): {what}\n"
                   for name, title, what in NOTEBOOKS)


def _ledger_status(entry: CatalogEntry, ledger: list[dict[str, str]]) -> str:
    """"3 reproduced, 1 explained" for the ledger rows of ``entry`` ("—" if none)."""
    if not entry.ledger_prefix:
        return "—"
    mine = [r["status"] for r in ledger if r["key"].startswith(entry.ledger_prefix)]
    if not mine:
        return "no ledger rows"
    counts = Counter(mine)
    return ", ".join(f"{counts[s]} {s}" for s in STATUSES if counts[s])


def results_markdown(ledger: list[dict[str, str]], *, figures_prefix: str = "figures/",
                     notebooks_prefix: str = "notebooks/", thumbnail_width: int = 220) -> str:
    """The results table: one row per entry of :data:`CATALOG`, with thumbnails, the
    notebook and the statuses of its ledger rows (``ledger``: the rows of
    :data:`LEDGER_CSV`). The prefixes are the paths from the page to ``figures/`` and
    ``notebooks/``."""
    lines = ["| thesis | our result | notebook | ledger |", "|---|---|---|---|"]
    for e in CATALOG:
        shown = [f'<a href="{figures_prefix}{name}"><img src="{figures_prefix}{name}" '
                 f'width="{thumbnail_width}" alt="{e.item}"></a>' if name.endswith(".png")
                 else f"[`{name}`]({figures_prefix}{name})" for name in e.files]
        nb = f"[`{e.notebook}`]({notebooks_prefix}{e.notebook})"
        lines.append(f"| **{e.item}**<br>{e.caption} | {'<br>'.join(shown)} | {nb} | "
                     f"{_ledger_status(e, ledger)} |")
    return "\n".join(lines) + "\n"


def _short(text: str, words: int) -> str:
    split = text.split()
    return text if len(split) <= words else " ".join(split[:words]) + " …"


def findings_summary(claims: list[dict[str, str]], ledger: list[dict[str, str]]) -> str:
    """The README's findings: the claims' verdicts and the ledger's statuses counted, then
    every claim that does not hold with the quantity that decides it (``claims``, ``ledger``:
    the rows of :data:`CLAIMS_CSV` and :data:`LEDGER_CSV`)."""
    verdicts, statuses = Counter(c["verdict"] for c in claims), Counter(r["status"] for r in ledger)
    lines = [f"**{len(claims)} claim sentences** of the abstract and of sections 4.5, 6.2 and "
             "7.3–7.6, each decided by a quantity the model computes: "
             + ", ".join(f"{verdicts[v]} {v}" for v in VERDICTS if verdicts[v]) + ". "
             f"**{len(ledger)} values the thesis prints**, each against the model: "
             + ", ".join(f"{statuses[s]} {s}" for s in STATUSES if statuses[s]) + ".", "",
             "The claims that do not hold, with the quantity that decides each:", ""]
    for c in claims:
        if c["verdict"] == "does not hold":
            value = f"{c['value']} {c['unit']}".strip() if c["value"] else "—"
            lines.append(f"- **{c['location']}**: “{_short(c['claim'], 14)}” — {c['quantity']}: "
                         f"{value}.")
    return "\n".join(lines) + "\n"


_GENERATED = "<!-- generated by tools/build_reports.py from tools/catalog.py: edit there -->\n"


def index_cells(ledger: list[dict[str, str]]) -> dict[str, str]:
    """The generated Markdown cells of notebook 00, by cell id: the list of notebooks and
    the results table (links relative to ``notebooks/``)."""
    return {"notebooks": _GENERATED + notebooks_markdown(notebooks_prefix="").rstrip("\n"),
            "results": _GENERATED + results_markdown(ledger, figures_prefix="../figures/",
                                                     notebooks_prefix="",
                                                     thumbnail_width=200).rstrip("\n")}


#: Markers around the generated section of README.md.
_FINDINGS = ("<!-- findings:start (generated by tools/build_reports.py from figures/claims.csv) -->",
             "<!-- findings:end -->")


def readme_with_findings(text: str, claims: list[dict[str, str]],
                         ledger: list[dict[str, str]]) -> str:
    """``text`` (the README) with its findings section regenerated (ValueError without the
    markers)."""
    head, sep, rest = text.partition(_FINDINGS[0])
    _, sep2, tail = rest.partition(_FINDINGS[1])
    if not (sep and sep2):
        raise ValueError(f"the text has no markers {_FINDINGS[0]!r} ... {_FINDINGS[1]!r}")
    return f"{head}{_FINDINGS[0]}\n{findings_summary(claims, ledger)}{_FINDINGS[1]}{tail}"


def render(read: Callable[[str], str]) -> dict[str, dict[str, str]]:
    """What the builder writes, from the current files (``read(path)`` gives a file's text
    relative to the project root, ``""`` if it does not exist): ``"files"``, the new text of
    ``README.md``; ``"index"``, the generated cells of notebook 00 (cell id -> source)."""
    ledger, claims = rows(read(LEDGER_CSV)), rows(read(CLAIMS_CSV))
    return {"files": {"README.md": readme_with_findings(read("README.md"), claims, ledger)},
            "index": index_cells(ledger)}
