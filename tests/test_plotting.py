"""Figure style, line conventions and deterministic figure files."""

import hashlib

import matplotlib.pyplot as plt
import numpy as np

from lg_avc.core import avc
from lg_avc.core import resolved as rs
from lg_avc.presentation import style as lp
from lg_avc.presentation.tables import Table


def test_thesis_line_conventions():
    assert lp.case_style("3BM")["linestyle"] == ":"
    assert lp.case_style("5BM")["linestyle"] == "--"
    assert lp.case_style("3BC")["linestyle"] == "-"
    merged = lp.case_style("3BC", merged=True)
    assert merged == lp.case_style("3BM", merged=True) and merged["linestyle"] == "-"


def _bode_figure():
    lp.use_style()
    fig, axes = lp.bode_axes()
    lp.plot_bode(axes, rs.resolved_response(avc.avc_state_space("3BM"), 1.0, 10.0, "z2", "F2"),
                 **lp.case_style("3BM"))
    axes[0].legend()
    return fig


def test_save_figure_is_byte_identical_and_displays_the_file(tmp_path):
    first = lp.save_figure(_bode_figure(), "ext0_01_test", directory=tmp_path)
    digest = hashlib.sha256(first.path.read_bytes()).hexdigest()
    second = lp.save_figure(_bode_figure(), "ext0_01_test", directory=tmp_path)
    assert hashlib.sha256(second.path.read_bytes()).hexdigest() == digest
    assert repr(second) == "ext0_01_test.png"
    assert second._repr_png_() == second.path.read_bytes()
    assert b"Software" not in second.path.read_bytes()[:200]
    assert plt.get_fignums() == []            # closed after saving: rendered once


def test_bode_axes_have_units():
    fig, (ax_mag, ax_phase) = lp.bode_axes("dB re 1 m/N")
    assert "dB" in ax_mag.get_ylabel() and "deg" in ax_phase.get_ylabel()
    assert "rad/s" in ax_phase.get_xlabel()
    plt.close(fig)


def test_table_renders_deterministically():
    t = Table(["a", "b", "c"], [["x", 1.23456, -0.0], ["y", float("inf"), None]],
              formats=["s", ".3f", ".2f"], title="T")
    assert t._repr_markdown_().splitlines()[2:] == ["| a | b | c |", "|---|---|---|",
                                                     "| x | 1.235 | 0.00 |", "| y | ∞ | — |"]
    assert repr(t).splitlines()[0] == "T"
    np.testing.assert_equal(len(repr(t).splitlines()), 5)
