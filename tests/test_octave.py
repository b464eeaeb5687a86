"""The thesis's MATLAB computation, reconstructed in matlab/, run with GNU Octave.

Every hypothesis of the register that names a script is run in one Octave
process (about 0.3 s with Octave's start-up and the control package);
each line it prints, ``<ledger key> <value>``, is compared with the value the
ledger computes under the same hypothesis, and the cells the hypothesis
explains must round to the printed values. Skips, saying why, where Octave or
its control package is missing (the Debian packages ``octave`` and
``octave-control``, listed in ``.ci/apt-packages`` for CI).
"""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import pytest

from lg_avc.audit.ledger import ledger
from lg_avc.audit.hypotheses import HYPOTHESIS_REGISTER

ROOT = Path(__file__).resolve().parents[1]
SCRIPTED = [h for h in HYPOTHESIS_REGISTER if h.script]
OCTAVE = shutil.which("octave-cli") or shutil.which("octave")
MARK = "### hypothesis "


def test_every_script_named_by_the_register_exists_and_ci_installs_octave():
    assert SCRIPTED, "no hypothesis names a MATLAB script"
    for h in SCRIPTED:
        assert (ROOT / h.script).is_file(), h.script
    packages = (ROOT / ".ci" / "apt-packages").read_text(encoding="utf-8").split()
    assert {"octave", "octave-control"} <= set(packages)


@pytest.fixture(scope="module")
def octave_values() -> dict[str, dict[str, float]]:
    if OCTAVE is None:
        pytest.skip("GNU Octave is not on PATH: install the Debian packages octave and "
                    "octave-control (.ci/install-system-packages does, from .ci/apt-packages)")
    runs = " ".join(f"disp('{MARK}{h.id}'); run('{h.script}');" for h in SCRIPTED)
    code = f"try, pkg load control; catch err, disp(['NO CONTROL: ' err.message]); exit(3); end; {runs}"
    proc = subprocess.run([OCTAVE, "--no-gui", "--quiet", "--no-window-system", "--norc",
                           "--eval", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    if proc.returncode == 3 or "NO CONTROL" in proc.stdout:
        pytest.skip("GNU Octave has no control package (Debian package octave-control): "
                    + proc.stdout.strip().splitlines()[-1])
    assert proc.returncode == 0, proc.stderr
    values: dict[str, dict[str, float]] = {}
    current = None
    for line in proc.stdout.splitlines():
        if line.startswith(MARK):
            current = values.setdefault(line[len(MARK):].strip(), {})
        elif line.strip():
            key, value = line.split()
            current[key] = float(value)
    return values


@pytest.fixture(scope="module")
def rows():
    return {r.key: r for r in ledger()}


def test_octave_prints_every_cell_of_tables_6_1_and_6_2(octave_values, rows):
    assert set(octave_values) == {h.id for h in SCRIPTED}
    printed = set().union(*(set(v) for v in octave_values.values()))
    assert printed == {k for k in rows if k.startswith(("table_6_1.", "table_6_2."))}


def test_octave_gives_the_ledger_values_under_each_hypothesis(octave_values, rows):
    compared = 0
    for hypothesis_id, values in octave_values.items():
        for key, value in values.items():
            row = rows[key]
            python = dict(row.tried).get(hypothesis_id)
            if python is None:
                continue                       # a cell the ledger does not try it on
            assert value == pytest.approx(python, rel=1e-9, abs=1e-9), (hypothesis_id, key)
            if row.hypothesis == hypothesis_id:
                assert value == pytest.approx(row.explained, rel=1e-9, abs=1e-9)
            compared += 1
    assert compared >= 24


def test_what_each_script_explains_rounds_to_the_printed_value(octave_values, rows):
    for hypothesis_id, values in octave_values.items():
        explained = [k for k, r in rows.items() if r.hypothesis == hypothesis_id and k in values]
        assert explained, hypothesis_id
        for key in explained:
            r = rows[key]
            assert abs(values[key] - r.printed) <= r.tolerance, (hypothesis_id, key)
        for key, value in values.items():         # and nothing it prints beyond that rounds
            r = rows[key]                         # to the printed value by accident of a
            if r.status == "not reproducible":    # wrong hypothesis
                assert abs(value - r.printed) > r.tolerance or not math.isfinite(value)
