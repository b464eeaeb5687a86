"""Every committed ``figures/*.png`` is byte-for-byte the image its notebook shows.

A notebook saves a figure with ``lp.save_figure``, whose output shows the saved PNG
(``image/png``) under the text ``figures/<name>.png``. Here the stored output of every
committed notebook is compared, in memory, with the committed file; nbval compares the
stored output with what the notebook draws now (``conftest.py`` makes it compare PNGs and
write them to a temporary folder). So a committed PNG that is truncated, deleted, edited or
stale fails a test, and the test run writes nothing into ``figures/``. The explorers'
pictures are not embedded in their outputs (the output links to the file, shown without a
kernel): each is drawn again from its explorer's default state and compared with the file
as a picture (``tools/pictures.py``).
"""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path

import pytest
from catalog import CATALOG   # tools/ (on the path from conftest.py)
from notebook_explorers import load_explorers   # the explorers of notebook 09
from pictures import TOLERANCE, rms_difference

from lg_avc.presentation import explorers as ex

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
EXPLORERS = load_explorers()
SAVED = re.compile(r"^'?figures/([a-z0-9_A-Z]+\.png)'?$")


def saved_outputs() -> dict[str, list[tuple[str, int, bytes]]]:
    """PNG file name -> [(notebook, cell index, the image bytes the stored output shows)]."""
    out: dict[str, list[tuple[str, int, bytes]]] = {}
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for index, cell in enumerate(cells):
            for output in cell.get("outputs", []):
                data = output.get("data", {})
                text = "".join(data.get("text/plain", ""))
                match = SAVED.match(text.strip())
                if match and "image/png" in data:
                    png = base64.b64decode("".join(data["image/png"]))
                    out.setdefault(match[1], []).append((path.name, index, png))
    return out


OUTPUTS = saved_outputs()
COMMITTED = sorted(p.name for p in FIGURES.glob("*.png"))
#: The explorers' default pictures: file name -> explorer key (from the catalogue's order).
EXPLORER_PICTURES = {
    f"{figure}.png": key for key, figure in zip(
        EXPLORERS, sorted(f[:-4] for e in CATALOG if e.notebook == "09_explore.ipynb"
                          for f in e.files if f.endswith(".png")))}


def test_the_notebooks_show_saved_figures():
    assert len(OUTPUTS) >= 30


@pytest.mark.parametrize("name", [n for n in COMMITTED if n not in EXPLORER_PICTURES])
def test_a_committed_png_is_the_image_its_notebook_shows(name):
    shown = OUTPUTS.get(name)
    assert shown, f"figures/{name} is shown by no notebook output (saved by no notebook?)"
    assert len(shown) == 1, f"figures/{name} is saved by several cells: {[s[:2] for s in shown]}"
    notebook, cell, png = shown[0]
    committed = (FIGURES / name).read_bytes()
    assert committed[:8] == b"\x89PNG\r\n\x1a\n", f"figures/{name} is not a PNG file"
    assert committed == png, (f"figures/{name} ({len(committed)} bytes) differs from the image "
                              f"{notebook} cell {cell} shows ({len(png)} bytes): run the report "
                              "command")


def test_every_figure_a_notebook_shows_is_committed():
    missing = sorted(set(OUTPUTS) - set(COMMITTED))
    assert not missing, f"shown by a notebook but not in figures/: {missing}"


def test_no_temporary_file_is_left_in_figures():
    leftovers = sorted(p.name for p in FIGURES.iterdir() if p.name.startswith("."))
    assert not leftovers, leftovers


@pytest.mark.parametrize("name", sorted(EXPLORER_PICTURES))
def test_an_explorer_picture_is_its_default_state(name):
    spec = EXPLORERS[EXPLORER_PICTURES[name]]
    fresh = ex.ExplorerView(spec, name[:-4]).save_default_figure().path   # the tests' folder
    assert fresh.resolve() != (FIGURES / name).resolve(), "the tests must not write figures/"
    difference = rms_difference((FIGURES / name).read_bytes(), fresh.read_bytes())
    assert difference <= TOLERANCE, (
        f"figures/{name} is not the default state of the {spec.key} explorer (RMS pixel "
        f"difference {difference:.3g} > {TOLERANCE}): run the report command")
