"""AVCParameters, TABLE_4_1 and the shared validation: bad input fails clearly."""

import dataclasses
import math

import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.core.validation import ParameterError
from lg_avc.presentation import style as lp

GOOD = dict(parameters.TABLE_4_1["3BM"].__dict__)


def test_table_4_1_exactly_as_printed():
    t = parameters.TABLE_4_1
    assert list(t) == ["3BM", "5BM", "3BC"]
    assert (t["3BM"].k1, t["3BM"].k2, t["3BM"].k3, t["3BM"].c) == (101.17, 266.16, 165.29, 3.26)
    assert (t["5BM"].k1, t["5BM"].k2, t["5BM"].k3, t["5BM"].c) == (249.82, 657.98, 408.16, 5.113)
    assert t["3BC"] == t["3BM"].replace(F1=212.5, F2=212.5)
    assert [t[c].F2 for c in parameters.CASES] == [75.0, 87.5, 212.5]
    assert all(t[c].F1 == t[c].F2 for c in parameters.CASES)
    assert [t[c].cycle_time for c in parameters.CASES] == [0.22, 0.14, 0.22]
    assert all((t[c].M1, t[c].M2) == (10.0, 25.0) for c in parameters.CASES)


def test_table_is_read_only_and_frozen():
    with pytest.raises(TypeError):
        parameters.TABLE_4_1["3BM"] = parameters.TABLE_4_1["5BM"]  # type: ignore[index]
    with pytest.raises(dataclasses.FrozenInstanceError):
        parameters.TABLE_4_1["3BM"].M1 = 1.0  # type: ignore[misc]


def test_unknown_case_lists_valid_names():
    with pytest.raises(KeyError) as err:
        parameters.TABLE_4_1["4BM"]
    for name in ("3BM", "5BM", "3BC"):
        assert name in str(err.value)
    with pytest.raises(ParameterError, match="avc_state_space.p must be a Table 4.1 case name"):
        avc.avc_state_space("3bm")


def test_operating_frequency():
    assert math.isclose(parameters.TABLE_4_1["5BM"].operating_frequency, 2 * math.pi / 0.14)
    with pytest.raises(ParameterError, match="cycle_time"):
        parameters.TABLE_4_1["3BM"].replace(cycle_time=None).operating_frequency


@pytest.mark.parametrize(
    "field, value, words",
    [
        ("M1", -10.0, "> 0"),          # negative mass
        ("M2", 0.0, "> 0"),            # zero mass
        ("k1", 0, "> 0"),              # zero stiffness
        ("k3", -1.0, "> 0"),           # negative stiffness
        ("c", -0.1, ">= 0"),           # negative damping
        ("k2", math.nan, "finite"),    # NaN
        ("F2", math.inf, "finite"),    # infinite force
        ("M1", True, "bool"),          # bool is not a number here
        ("F1", "75", "str"),           # string
        ("c", None, "NoneType"),       # None where a number is required
        ("k2", 1 + 2j, "complex"),     # complex
        ("M2", np.array([25.0]), "ndarray"),  # array
        ("cycle_time", 0.0, "> 0"),    # zero cycle time
        ("cycle_time", -0.22, "> 0"),  # negative cycle time
    ],
)
def test_bad_parameters_raise_naming_the_field(field, value, words):
    with pytest.raises(ParameterError) as err:
        parameters.AVCParameters(**dict(GOOD, **{field: value}))
    message = str(err.value)
    assert f"AVCParameters.{field}" in message
    assert words in message
    assert isinstance(err.value, ValueError)


def test_replace_validates_too():
    with pytest.raises(ParameterError, match="AVCParameters.M1"):
        parameters.TABLE_4_1["3BM"].replace(M1=-1.0)


def test_numbers_are_normalised_to_float():
    p = parameters.AVCParameters(**dict(GOOD, M1=np.float32(10), k1=101))
    assert type(p.M1) is float and type(p.k1) is float
    assert p.c == 3.26 and p.F1 == 75.0


def test_c_zero_is_allowed():
    assert parameters.TABLE_4_1["3BM"].replace(c=0).c == 0.0


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: avc.avc_state_space("3BM", input_scaling="volts"), "input_scaling"),
        (lambda: modal.modal_state_space("3BM", zeta=-0.01), "zeta"),
        (lambda: modal.modal_state_space("3BM", zeta=math.nan), "zeta"),
        (lambda: fr.log_grid(10.0, 1.0), "w_min"),
        (lambda: fr.log_grid(0.0, 1.0), "w_min"),
        (lambda: fr.log_grid(1.0, 10.0, points_per_decade=0), "points_per_decade"),
        (lambda: avc.avc_transfer_matrix("3BM", "volts"), "input_scaling"),
        (lambda: avc.before_avc_state_space("4BM"), "before_avc_state_space.p"),
        (lambda: modal.complex_modes("3BM"), "complex_modes.sys"),
        (lambda: rs.resolved_response(avc.avc_state_space("3BM"), 10.0, 1.0), "w_max"),
        (lambda: rs.resolving_grid([1j], 0.0, 1.0), "w_min"),
        (lambda: parameters.get_case(3), "case"),
        (lambda: lp.case_style("4BM"), "4BM"),
        (lambda: lp.save_figure(None, "Figure 1"), "figure name"),
    ],
)
def test_bad_arguments_raise(call, words):
    with pytest.raises(ParameterError, match=words):
        call()
