"""Pictures are compared as pictures (``tools/pictures.py``): in nbval's comparison of the
PNG outputs (``conftest.py``) and when the report builder decides whether a figure changed.

A rounding-level change of the data (what another CPU's numeric kernels do) leaves the
picture the same; a moved curve or a changed label makes it another picture.
"""

from __future__ import annotations

import base64
import io
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import nbformat
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import build_reports  # noqa: E402
from pictures import TOLERANCE, png_outputs_differ, rms_difference, same_picture  # noqa: E402

W = np.logspace(0, 2, 400)
#: A lightly damped resonance at 5 rad/s, dB.
H = 20 * np.log10(np.abs(1 / (1 - (W / 5) ** 2 + 0.02j * W / 5)))


def draw(y=H, w=W, xlabel="Frequency (rad/s)", note="peak 28.0 dB", size=(13.2, 7.92)) -> bytes:
    """A Bode-like figure as large as the workbook's largest, as PNG bytes."""
    fig, ax = plt.subplots(figsize=size, layout="constrained")
    ax.semilogx(w, y, label="3BM")
    ax.semilogx(w, y - 10, linestyle="--", label="5BM")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Magnitude (dB re 1 m/N)")
    ax.annotate(note, (0.6, 0.8), xycoords="axes fraction")
    ax.legend(loc="lower left")
    ax.grid(True)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()


@pytest.fixture(scope="module")
def base() -> bytes:
    return draw()


#: The curve moved by a hundredth of a pixel: other anti-aliased pixels, the same picture.
SUBPIXEL = H + 1e-3


def test_a_rounding_change_of_the_data_is_the_same_picture(base):
    for y in (np.nextafter(H, np.inf), H * (1 + 1e-12), H + 1e-9):
        assert draw(y) == base                  # Agg draws at 1/256 px: the same bytes
    moved = draw(SUBPIXEL)
    assert moved != base and same_picture(base, moved)


@pytest.mark.parametrize("changed", [
    pytest.param(lambda: draw(H + 0.2), id="curve moved by 0.2 dB"),
    pytest.param(lambda: draw(w=W * 1.01), id="curve moved by 1 % in frequency"),
    pytest.param(lambda: draw(xlabel="Frequency (Hz)"), id="axis label changed"),
    pytest.param(lambda: draw(note="peak 28.1 dB"), id="one digit of an annotation changed"),
])
def test_a_moved_curve_or_a_changed_label_is_another_picture(base, changed):
    difference = rms_difference(base, changed())
    assert difference > TOLERANCE, difference


def test_pictures_of_other_sizes_or_not_pictures_differ(base):
    assert rms_difference(base, draw(size=(13.0, 7.92))) == float("inf")
    assert not same_picture(base, b"not a png")
    assert same_picture(b"not a png", b"not a png")


def _png_output(png: bytes) -> dict:
    return {"output_type": "display_data", "metadata": {},
            "data": {"image/png": base64.b64encode(png).decode("ascii"), "text/plain": "fig"}}


def test_nbval_passes_a_png_output_that_differs_only_by_anti_aliasing(base):
    assert png_outputs_differ([_png_output(draw(SUBPIXEL))], [_png_output(base)]) == ""


def test_nbval_fails_a_png_output_whose_curve_moved_or_a_missing_one(base):
    assert "another picture" in png_outputs_differ([_png_output(draw(H + 0.2))], [_png_output(base)])
    assert "drew 0 PNG outputs" in png_outputs_differ([], [_png_output(base)])


def test_the_builder_keeps_the_stored_bytes_of_the_same_picture(base):
    same, moved = draw(SUBPIXEL), draw(H + 0.2)
    assert same != base
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("a", id="a"),
                                         nbformat.v4.new_code_cell("b", id="b")])
    nb.cells[0].outputs = [nbformat.from_dict(_png_output(base))]
    nb.cells[1].outputs = [nbformat.from_dict(_png_output(base))]
    stored = build_reports._pictures(nb)
    nb.cells[0].outputs = [nbformat.from_dict(_png_output(same))]
    nb.cells[1].outputs = [nbformat.from_dict(_png_output(moved))]
    build_reports.keep_same_pictures(nb, stored, {})
    assert base64.b64decode(nb.cells[0].outputs[0].data["image/png"]) == base
    assert base64.b64decode(nb.cells[1].outputs[0].data["image/png"]) == moved


def test_a_saved_figure_keeps_its_bytes_only_together_with_its_file(tmp_path, monkeypatch, base):
    """The output of ``save_figure`` shows the file: both keep the old bytes, or neither."""
    monkeypatch.setattr(build_reports, "FIGURES", tmp_path)
    same = draw(SUBPIXEL)
    for kept in (True, False):
        figure = tmp_path / "ext1_01_x.png"
        figure.write_bytes(same)                         # as the notebook just saved it
        output = _png_output(base)
        output["data"]["text/plain"] = "figures/ext1_01_x.png"
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("a", id="a")])
        nb.cells[0].outputs = [nbformat.from_dict(output)]
        stored = build_reports._pictures(nb)
        nb.cells[0].outputs[0].data["image/png"] = base64.b64encode(same).decode("ascii")
        before = {figure: base} if kept else {}          # not kept: the file had been removed
        build_reports.keep_same_pictures(nb, stored, before)
        shown = base64.b64decode(nb.cells[0].outputs[0].data["image/png"])
        assert shown == figure.read_bytes() == (base if kept else same)


def test_the_builder_puts_back_a_figure_file_that_shows_the_same_picture(tmp_path, base):
    kept, changed = tmp_path / "kept.png", tmp_path / "changed.png"
    kept.write_bytes(draw(SUBPIXEL))
    changed.write_bytes(draw(H + 0.2))
    build_reports.keep_same_figures({kept: base, changed: base})
    assert kept.read_bytes() == base
    assert changed.read_bytes() != base
