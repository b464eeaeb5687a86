"""The catalogue, figures/, the notebooks and the README front page agree."""

from pathlib import Path

import nbformat
import pytest

from lg_avc.audit.ledger import ledger
from lg_avc.presentation import catalog

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
NAMED = [name for entry in catalog.CATALOG for name in entry.files]


def test_every_named_file_exists():
    missing = [name for name in NAMED if not (FIGURES / name).is_file()]
    assert not missing, f"named in lg_avc.catalog but not in figures/: {missing}"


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
        assert entry.notebook in sources, entry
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
    return ledger()


def test_readme_results_section_is_generated_from_the_catalog(rows):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert catalog.readme_with_results(readme, rows) == readme, \
        "README results section is stale: run `make reports`"
    for name in NAMED:
        assert f"figures/{name}" in readme


def test_results_table_has_one_row_per_entry(rows):
    lines = catalog.results_markdown(rows).splitlines()
    assert len(lines) == 2 + len(catalog.CATALOG)
    assert all(line.count(" | ") >= 3 for line in lines[2:])


def test_readme_markers_are_required():
    with pytest.raises(ValueError, match="markers"):
        catalog.readme_with_results("no markers here")


def test_every_committed_artifact_is_what_the_package_renders():
    from lg_avc.presentation.catalog import render

    root = Path(__file__).resolve().parents[1]
    read = lambda rel: (root / rel).read_text(encoding="utf-8") if (root / rel).exists() else ""  # noqa: E731
    for relative, text in render(read).items():
        assert read(relative) == text, f"{relative} is stale: run the report command"
