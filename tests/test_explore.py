"""The explorer's update logic (a pure function from parameters to figure data)."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

import lg_avc as la
from lg_avc.presentation import explore as ex


@pytest.mark.parametrize("case", la.CASES)
def test_explorer_data_is_the_model(case):
    p = la.TABLE_4_1[case]
    data = ex.explorer_data(p)
    np.testing.assert_allclose(np.sort_complex(data.poles), np.sort_complex(la.avc_state_space(p).poles()))
    np.testing.assert_allclose(np.sort_complex(data.zeros),
                               np.sort_complex(np.roots([p.M1, p.c, p.k1 + p.k2])), rtol=1e-9)
    H = la.frequency_response(la.avc_state_space(p), data.omega, "z2", "F2")
    np.testing.assert_allclose(data.magnitude_db, la.magnitude_db(H))
    # the step response starts at rest and oscillates about the static deflection
    z_static = la.static_displacement(p)[:, 1]
    assert data.z1[0] == 0 and data.z2[0] == 0
    assert abs(np.mean(data.z2) - z_static[1]) < 0.1 * abs(z_static[1])


def test_update_returns_the_validation_message_not_a_traceback():
    values = dict(la.TABLE_4_1["3BM"].__dict__)
    assert isinstance(ex.explorer_update(values), ex.ExplorerData)
    for field in ("M1", "M2", "k1", "k2", "k3"):
        message = ex.explorer_update(dict(values, **{field: 0.0}))
        assert isinstance(message, str) and f"AVCParameters.{field}" in message and "> 0" in message
    assert "AVCParameters.c" in ex.explorer_update(dict(values, c=-1.0))
    assert "M1" in ex.explorer_update({k: v for k, v in values.items() if k != "M1"})


def test_figure_axes_are_fixed_whatever_the_parameters():
    limits = ex.ExplorerLimits()
    for p in (la.TABLE_4_1["3BM"], la.TABLE_4_1["5BM"].replace(c=20.0, F2=10.0)):
        fig = ex.explorer_figure(ex.explorer_data(p, limits), limits)
        ax_pz, ax_mag, ax_t = fig.axes[:3]
        assert ax_pz.get_xlim() == limits.real and ax_pz.get_ylim() == limits.imag
        assert ax_mag.get_ylim() == limits.magnitude and ax_t.get_ylim() == limits.displacement
        plt.close(fig)


def test_sliders_cover_every_parameter_and_start_from_table_4_1():
    ui = ex.build_explorer(case="5BM")
    controls = ui.children[0].children
    assert controls[0].value == "5BM"
    sliders = {w.description: w for w in controls[1:1 + len(ex.FIELDS)]}
    assert tuple(sliders) == ex.FIELDS
    for name in ex.FIELDS:
        assert sliders[name].value == getattr(la.TABLE_4_1["5BM"], name)
    sliders["M1"].value = 0.0                      # an invalid value shows a message
    assert "AVCParameters.M1" in controls[-1].value
    sliders["M1"].value = 10.0
    assert controls[-1].value == ""
    controls[0].value = "3BC"                      # the case selector loads a row
    assert sliders["F2"].value == 212.5
    plt.close("all")
