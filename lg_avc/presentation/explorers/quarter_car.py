"""Explorer of the three quarter cars of Chapter V ([44], [45], [46]).

A model selector picks the smart suspension of [44] (constant extra damping
``v1`` and stiffness ``v2``, eq. 5.10-5.12), the LQR active suspension of
[45] (weights ``Q = diag(q1..q4)``, ``R = r``, section 5.2.2, with the printed
designs A-E as presets) or the active suspension of [46] (the H2 stand-in
with its weights and the tyre damping ``ct``). Panels: suspension travel per
road displacement against frequency (Hz), the travel after a unit step of
road displacement, and the poles; the passive car of the same table is drawn
dotted in each.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping

import numpy as np

from lg_avc.assumptions import EXPLORER_RANGES
from lg_avc.core.frequency import log_grid, magnitude_db
from lg_avc.core.validation import ParameterError, checked, integer, mapping, text
from lg_avc.presentation.explorers.mechanism import Choice, ExplorerSpec, Invalid, Slider
from lg_avc.studies.quarter_car.model_44 import passive_44, smart_44
from lg_avc.studies.quarter_car.model_45 import closed_loop_45, lqr_design_45, passive_45
from lg_avc.studies.quarter_car.model_46 import closed_loop_46, h2_design_46, passive_46
from lg_avc.studies.quarter_car.parameters import (
    DEFAULT_H2_WEIGHTS,
    LQR_WEIGHTS,
    REPRESENTATIVE_ELEMENTS,
    TABLE_5_1,
    TABLE_5_2,
    TABLE_5_3,
    H2Weights,
    SuspensionLQRWeights,
)
from lg_avc.studies.quarter_car.responses import road_frequency_response, road_step_response

__all__ = ["QUARTER_CAR_MODELS", "QuarterCarState", "quarter_car_state", "QUARTER_CAR"]


#: Model key -> label.
QUARTER_CAR_MODELS = {"44": "[44] smart suspension", "45": "[45] LQR active suspension",
                      "46": "[46] active suspension (H2)"}


_TABLES = {"44": TABLE_5_1, "45": TABLE_5_2, "46": TABLE_5_3}
_HZ = (0.1, 100.0)
_TIME = (0.0, 3.0)


@dataclasses.dataclass(frozen=True)
class QuarterCarState:
    """What the quarter-car panels draw.

    Attributes
    ----------
    hz : ndarray
        Frequency, Hz.
    passive_db, active_db : ndarray
        ``|travel / road displacement|``, dB re 1 m/m.
    t, passive_step, active_step : ndarray
        Travel after a unit road-displacement step, m per m.
    passive_poles, active_poles : ndarray
        rad/s.
    peak_hz, peak_db : float
        Highest peak of the controlled travel response.
    notes : tuple of str
    """

    hz: np.ndarray
    passive_db: np.ndarray
    active_db: np.ndarray
    t: np.ndarray
    passive_step: np.ndarray
    active_step: np.ndarray
    passive_poles: np.ndarray
    active_poles: np.ndarray
    peak_hz: float
    peak_db: float
    notes: tuple[str, ...] = ()


def _models(v: Mapping[str, object]):
    model = v["model"]
    if model == "44":
        p = TABLE_5_1.replace(ms=v["ms"], mu=v["mu"])
        return passive_44(p), smart_44(p, v["v1"], v["v2"])
    if model == "45":
        p = TABLE_5_2.replace(ms=v["ms"], mu=v["mu"])
        weights = SuspensionLQRWeights(v["q1"], v["q2"], v["q3"], v["q4"], v["r"])
        return passive_45(p), closed_loop_45(lqr_design_45(weights, p), p)
    if model == "46":
        p = TABLE_5_3.replace(ms=v["ms"], mu=v["mu"], ct=v["ct"])
        weights = H2Weights(v["rho_travel"], v["rho_tyre"])
        return passive_46(p), closed_loop_46(h2_design_46(weights, p), p)
    raise ParameterError(f"model must be one of {tuple(QUARTER_CAR_MODELS)}; got {model!r}")


@checked(values=mapping(text()), points=integer(ge=3))
def quarter_car_state(values: Mapping[str, object], points: int = 400) -> QuarterCarState:
    """Travel responses and poles of the selected model and its passive car.

    ``values`` are the explorer's control values (``model`` and the parameters of that
    model; the parameter tables check them); ``points`` sample the frequency axis (>= 3).
    """
    passive, active = _models(values)
    hz = log_grid(*_HZ, points_per_decade=points // 3)
    omega = 2.0 * math.pi * hz
    t = np.linspace(*_TIME, 600)
    db = {}
    steps = {}
    for name, sys in (("passive", passive), ("active", active)):
        db[name] = magnitude_db(road_frequency_response(sys, omega, "travel", "displacement"))
        steps[name] = road_step_response(sys, t, "travel", "displacement").y
    k = int(np.argmax(db["active"]))
    notes = []
    if values["model"] == "44" and values["v1"] == 0 and values["v2"] == 0:
        notes.append("v1 = v2 = 0: the smart suspension adds no damping and no stiffness, so it "
                     "is the passive car (the two curves coincide).")
    return QuarterCarState(hz, db["passive"], db["active"], t, steps["passive"], steps["active"],
                           passive.poles(), active.poles(), float(hz[k]), float(db["active"][k]),
                           tuple(notes))


def _compute(values: Mapping[str, object]):
    try:
        return quarter_car_state(values)
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    fr = fig.add_subplot(grid[0, 0])
    step = fig.add_subplot(grid[1, 0])
    pz = fig.add_subplot(grid[:, 1])
    fr.set(xscale="log", xlim=_HZ, ylim=(-70.0, 30.0), xlabel="Frequency (Hz)",
           ylabel="|travel / road| (dB re 1 m/m)", title="Suspension travel per road displacement")
    step.set(xlim=_TIME, ylim=(-2.0, 2.5), xlabel="Time (s)", ylabel="Travel (m per m of step)",
             title="Travel after a unit road-displacement step")
    pz.set(xlim=(-160.0, 5.0), ylim=(-90.0, 90.0), xlabel="Real axis (1/s)",
           ylabel="Imaginary axis (rad/s)", title="Poles")
    pz.axhline(0, color="0.5", linewidth=0.8)
    pz.axvline(0, color="0.5", linewidth=0.8)
    return {"frequency": fr, "step": step, "poles": pz}


def _draw(canvas, d: QuarterCarState) -> None:
    grey = {"color": "0.45", "linestyle": ":"}
    canvas.line("fr_passive", "frequency", d.hz, d.passive_db, label="passive", **grey)
    canvas.line("fr_active", "frequency", d.hz, d.active_db, color="#d62728", label="controlled")
    canvas.line("fr_peak", "frequency", [d.peak_hz], [d.peak_db], linestyle="none", marker="v",
                color="#d62728", label="highest peak")
    canvas.legend("frequency", ["fr_passive", "fr_active", "fr_peak"], loc="lower left")
    canvas.line("step_passive", "step", d.t, d.passive_step, label="passive", **grey)
    canvas.line("step_active", "step", d.t, d.active_step, color="#d62728", label="controlled")
    canvas.legend("step", ["step_passive", "step_active"], loc="upper right")
    canvas.line("poles_passive", "poles", d.passive_poles.real, d.passive_poles.imag,
                linestyle="none", marker="x", markersize=9, color="0.45", label="passive")
    canvas.line("poles_active", "poles", d.active_poles.real, d.active_poles.imag,
                linestyle="none", marker="*", markersize=11, color="#d62728", label="controlled")
    canvas.legend("poles", ["poles_passive", "poles_active"], loc="upper left")
    outside = int(np.sum(d.active_poles.real < -160.0))
    canvas.text("readout", "poles", 0.97, 0.03,
                f"highest peak: {d.peak_db:+.1f} dB at {d.peak_hz:.3g} Hz"
                + (f"\n{outside} pole(s) left of the axis" if outside else ""),
                ha="right", va="bottom", fontsize=8.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"})


_R = EXPLORER_RANGES["quarter_car"]


def _log(name: str, label: str, when: str) -> Slider:
    return Slider(name, label, *_R[name], log=True, fmt=".3g", when=("model", (when,)))


_LQR = {k: {"q1": w.q1, "q2": w.q2, "q3": w.q3, "q4": w.q4, "r": w.r} for k, w in LQR_WEIGHTS.items()}


#: The quarter-car explorer (Chapter V).
QUARTER_CAR = ExplorerSpec(
    key="quarter_car",
    title="The quarter cars of Chapter V",
    controls=(
        Choice("model", "model", tuple(QUARTER_CAR_MODELS.items()),
               {m: {"ms": t.ms, "mu": t.mu} for m, t in _TABLES.items()}),
        Slider("ms", "ms (kg)", *_R["ms"]),
        Slider("mu", "mu (kg)", *_R["mu"]),
        Slider("v1", "v1 (N s/m)", *_R["v1"], when=("model", ("44",))),
        Slider("v2", "v2 (N/m)", *_R["v2"], when=("model", ("44",))),
        Choice("lqr", "preset", tuple((k, f"LQR {k} (section 5.2.2)") for k in LQR_WEIGHTS),
               _LQR, when=("model", ("45",))),
        _log("q1", "q1", "45"), _log("q2", "q2", "45"), _log("q3", "q3", "45"),
        _log("q4", "q4", "45"), _log("r", "r", "45"),
        _log("rho_travel", "rho travel", "46"), _log("rho_tyre", "rho tyre", "46"),
        Slider("ct", "ct (N s/m)", *_R["ct"], when=("model", ("46",))),
    ),
    defaults={"model": "45", "ms": TABLE_5_2.ms, "mu": TABLE_5_2.mu,
              "v1": REPRESENTATIVE_ELEMENTS.v1, "v2": REPRESENTATIVE_ELEMENTS.v2,
              "lqr": "C", **_LQR["C"], "rho_travel": DEFAULT_H2_WEIGHTS.rho_travel,
              "rho_tyre": DEFAULT_H2_WEIGHTS.rho_tyre, "ct": TABLE_5_3.ct},
    panels=_panels, compute=_compute, draw=_draw)
