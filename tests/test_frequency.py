"""The vectorised frequency response equals python-control's own evaluation."""

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.core import validation

W = np.array([0.3, 1.0, 2.7475, 6.0, 25.0, 80.0])


@pytest.mark.parametrize("case", parameters.CASES)
def test_state_space_and_transfer_function_match_python_control(case):
    for sys in (avc.avc_state_space(case), avc.avc_transfer_matrix(case, "newton"),
                modal.modal_state_space(case), avc.before_avc_state_space(case),
                avc.before_avc_transfer_function(case)):
        expected = np.asarray(sys(1j * W, squeeze=False))
        np.testing.assert_allclose(fr.frequency_response(sys, W), expected, rtol=1e-10)
        np.testing.assert_allclose(fr.frequency_response(sys, W, 0, 0), expected[0, 0], rtol=1e-10)


def test_channels_by_name_and_index():
    sys = avc.avc_state_space("5BM")
    full = fr.frequency_response(sys, W)
    assert full.shape == (2, 2, W.size)
    np.testing.assert_array_equal(fr.frequency_response(sys, W, "z2", "F1"), full[1, 0])
    np.testing.assert_array_equal(fr.frequency_response(sys, W, 1, 1), full[1, 1])
    np.testing.assert_array_equal(fr.frequency_response(sys, W, output="z1"), full[0, 0])
    # a static gain (no states) and a scalar frequency
    gain = ct.ss([], [], [], [[2.0]], name="gain")
    np.testing.assert_array_equal(fr.frequency_response(gain, 3.0), [[[2.0 + 0j]]])


@pytest.mark.parametrize("output, input, words", [("z3", "F1", "no output 'z3'"),
                                                   ("z1", "F9", "no input 'F9'"),
                                                   (5, None, "index 0..1")])
def test_unknown_channels_raise(output, input, words):
    with pytest.raises(validation.ParameterError, match=words):
        fr.frequency_response(avc.avc_state_space("3BM"), W, output, input)
