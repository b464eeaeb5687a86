"""Pictures compared as pictures.

Two PNG files show the same figure when their decoded pixels agree within
:data:`TOLERANCE`: the root-mean-square difference over the RGB channels on the
0-255 scale, the measure of matplotlib's own image tests
(``matplotlib.testing.compare.calculate_rms``). Pictures of different sizes
differ. The test suite (nbval's PNG outputs, ``conftest.py``) and the report
builder (which keeps the committed bytes of a picture that is the same) use it,
so that another CPU's numeric kernels, which move a curve by a rounding error and
change a few anti-aliased pixels, neither fail a test nor rewrite a file, while a
curve that moved or a changed label does both.

The tolerance sits between what the two sides measure. From one machine's numeric
kernels to another's (OpenBLAS Haswell, Prescott, SandyBridge, Nehalem, Core2; numpy
with and without AVX2) the workbook's figures differ by at most 0.002. On a figure as
large as the workbook's largest (1320 x 792 px, ``tests/test_pictures.py``) a curve moved
by a hundredth of a decibel differs by 0.26; one digit of an annotation changed by 1.25,
an axis label by 3.7, a curve moved by 0.2 dB or by 1 % in frequency by 6.6 to 8.9.
"""

from __future__ import annotations

import base64
import io
import math

import numpy as np
from PIL import Image

__all__ = ["TOLERANCE", "decode", "rms_difference", "same_picture", "png_outputs_differ"]

#: Largest root-mean-square pixel difference (0-255 scale) of two pictures of one figure.
TOLERANCE = 0.3


def decode(png: bytes) -> np.ndarray:
    """The RGB pixels of a PNG file, shape ``(height, width, 3)``, as floats 0-255."""
    with Image.open(io.BytesIO(png)) as image:
        return np.asarray(image.convert("RGB"), dtype=float)


def rms_difference(a: bytes, b: bytes) -> float:
    """Root-mean-square difference of the pixels of two PNG files (``inf`` for other sizes)."""
    if a == b:
        return 0.0
    A, B = decode(a), decode(b)
    if A.shape != B.shape:
        return math.inf
    return float(np.sqrt(np.mean((A - B) ** 2)))


def same_picture(a: bytes, b: bytes, tolerance: float = TOLERANCE) -> bool:
    """True if the PNG files ``a`` and ``b`` show the same picture within ``tolerance``."""
    try:
        return rms_difference(a, b) <= tolerance
    except (OSError, ValueError):      # not a PNG file: only identical bytes are the same
        return a == b


def _pngs(outputs) -> list[bytes]:
    return [base64.b64decode("".join(o["data"]["image/png"])) for o in outputs
            if "image/png" in o.get("data", {})]


def png_outputs_differ(drawn, stored, tolerance: float = TOLERANCE) -> str:
    """Why the PNG outputs of a cell just run (``drawn``, notebook output dicts) are not the
    pictures the notebook stores (``stored``); ``""`` if they are, one by one."""
    new, old = _pngs(drawn), _pngs(stored)
    if len(new) != len(old):
        return f"the cell drew {len(new)} PNG outputs, the notebook stores {len(old)}"
    for index, (a, b) in enumerate(zip(old, new)):
        difference = rms_difference(a, b)
        if difference > tolerance:
            return (f"PNG output {index} is another picture than the stored one: RMS pixel "
                    f"difference {difference:.3g} > {tolerance} (tools/pictures.py)")
    return ""
