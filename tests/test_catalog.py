"""The catalogue (tools/catalog.py), figures/, the notebooks, notebook 00 and the README agree;
the CSV tables notebook 08 saves are what the package computes."""

from pathlib import Path

import catalog   # tools/ (on the path from conftest.py)
import nbformat
import pytest

from lg_avc.audit import claims, ledger as ldg, reproduction

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
NAMED = [name for entry in catalog.CATALOG for name in entry.files]


def read(relative: str) -> str:
    path = ROOT / relative
    return path.read_text(encoding="utf-8") if path.exists() else ""


def test_every_named_file_exists():
    missing = [name for name in NAMED if not (FIGURES / name).is_file()]
    assert not missing, f"named in tools/catalog.py but not in figures/: {missing}"


def test_every_figure_file_is_named_once():
    on_disk = sorted(p.name for p in FIGURES.iterdir() if p.suffix in (".png", ".csv"))
    unnamed = [name for name in on_disk if name not in NAMED]
    assert not unnamed, f"in figures/ but named by no catalog entry: {unnamed}"
    pngs = [name for name in NAMED if name.endswith(".png")]
    assert len(pngs) == len(set(pngs)), "a figure is named by two entries"


def test_notebooks_listed_exist_and_make_their_figures():
    listed = [name for name, _, _ in catalog.NOTEBOOKS]
    on_disk = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))
    assert sorted(listed) == on_disk
    sources = {name: "\n".join(c.source for c in nbformat.read(ROOT / "notebooks" / name, 4).cells
                               if c.cell_type == "code") for name in on_disk}
    for entry in catalog.CATALOG:
        for name in entry.files:
            if name.endswith(".png"):
                assert f'"{name[:-4]}"' in sources[entry.notebook], \
                    f"{entry.notebook} does not save {name}"


def test_figure_names_carry_the_thesis_number():
    for entry in catalog.CATALOG:
        for name in entry.files:
            if not name.endswith(".png"):
                continue
            if entry.item.startswith("Figure "):
                chapter, number = entry.item.split()[1].split(".")
                assert name.startswith(f"fig{chapter}_{int(number):02d}_"), (entry.item, name)
            else:
                assert name.startswith("ext"), (entry.item, name)


@pytest.fixture(scope="module")
def rows():
    return catalog.rows(read(catalog.LEDGER_CSV))


def test_the_results_table_has_one_row_per_entry(rows):
    lines = catalog.results_markdown(rows).splitlines()
    assert len(lines) == 2 + len(catalog.CATALOG)
    assert all(line.count(" | ") >= 3 for line in lines[2:])


def test_the_readme_findings_count_and_list_the_claims(rows):
    verdicts = catalog.rows(read(catalog.CLAIMS_CSV))
    summary = catalog.findings_summary(verdicts, rows)
    assert f"**{len(verdicts)} claim sentences**" in summary and f"**{len(rows)} values" in summary
    failing = [v for v in verdicts if v["verdict"] == "does not hold"]
    assert summary.count("\n- **") == len(failing)
    with pytest.raises(ValueError, match="markers"):
        catalog.readme_with_findings("no markers here", verdicts, rows)


def test_the_counting_order_is_the_package_vocabulary():
    assert catalog.STATUSES == tuple(reproduction.STATUSES)
    assert catalog.VERDICTS == tuple(claims.VERDICTS)


def test_the_readme_and_notebook_00_are_what_the_catalogue_renders_from_the_tables():
    out = catalog.render(read)
    for relative, text in out["files"].items():
        assert read(relative) == text, f"{relative} is stale: run the report command"
    cells = {c.get("id"): c.source for c in nbformat.read(ROOT / catalog.INDEX, 4).cells}
    for key, source in out["index"].items():
        assert cells.get(key) == source, f"{catalog.INDEX}: cell {key!r} is stale: run the " \
                                         "report command"
    assert all(c.cell_type == "markdown" for c in nbformat.read(ROOT / catalog.INDEX, 4).cells)


def test_the_committed_tables_are_what_the_package_computes():
    """Notebook 08 writes them; here they are recomputed (the ledger, its hypotheses, the
    claims) and compared with the committed files."""
    rows = ldg.ledger()
    assert read(catalog.LEDGER_CSV) == ldg.ledger_csv(rows), "run the report command"
    assert read("figures/hypotheses.csv") == ldg.hypotheses_csv(ldg.hypothesis_entries(rows))
    assert read(catalog.CLAIMS_CSV) == claims.claims_csv()


def test_the_presentation_layer_knows_no_notebook_file_and_no_readme_marker():
    for path in (ROOT / "lg_avc" / "presentation").rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert "results:start" not in text and "findings:start" not in text, path
        for name, _, _ in catalog.NOTEBOOKS:
            assert name not in text, f"{path.relative_to(ROOT)} names {name}"
