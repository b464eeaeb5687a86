"""Explorer of the design study's absorber and mount (notebook 10).

The LG sits on its mount (frequency ``f_m = sqrt(k3/M2)/2 pi``, damping ratio
``zeta_3``) and carries the LM retuned as a vibration absorber (``k1 = 0``,
``k2 = M1 (nu omega_0)^2`` with tuning ``nu`` and damping ratio ``zeta``;
:func:`lg_avc.studies.design.tuned_absorber`). The impact force's fundamental
is the one that moves the 5 kg PRA through its fixed travel, so it grows as
``omega^2`` when the cycle rate drifts. Panels: the force on the base over the
impact force, ``|FT/F2|`` in dB, for the mount alone, the passive absorber and
the adaptive absorber (retuned to every rate), against frequency, with the
cycle rate, the drift band and the target; and the absorber's stroke
``|z1 - z2|`` in mm against the actuator's stroke limit. The worst values over
the band are computed on a grid through every resonance inside it, so an
undamped resonance in the band reads as unbounded.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping

import numpy as np

from lg_avc.assumptions import EXPLORER_RANGES, MOUNT_DAMPING, MOUNT_SWEEP, PRA_TRAVEL
from lg_avc.core.parameters import CASES, TABLE_4_1
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    checked,
    choice,
    integer,
    real,
)
from lg_avc.presentation.explorers.mechanism import Choice, ExplorerSpec, Invalid, Slider
from lg_avc.studies.cancellation.actuator import InertialActuator
from lg_avc.studies.cancellation.impact import impact_profile
from lg_avc.studies.design.absorber import (
    absorber_response,
    adaptive_absorber_response,
    mount_alone_response,
    tuned_absorber,
)
from lg_avc.studies.design.chart import DesignTarget
from lg_avc.studies.design.dynamics import model_arrays, two_mass_poles
from lg_avc.studies.design.excitation import consistent_profile
from lg_avc.studies.design.mounts import mount_frequency, static_deflection, with_mount
from lg_avc.studies.methodology import pra_mass

__all__ = ["DesignState", "design_state", "DESIGN"]

#: Frequency axis of the panels, Hz (both cycle rates of Table 4.1 inside).
_F_AXIS = (2.0, 10.0)
_DB_AXIS = (-80.0, 20.0)
_STROKE_AXIS = (0.1, 1000.0)
_CURVES = ("mount", "passive", "adaptive")


@dataclasses.dataclass(frozen=True)
class DesignState:
    """What the design panels draw.

    Attributes
    ----------
    frequency : ndarray
        Frequency axis, Hz.
    ft_db : mapping of str to ndarray
        ``|FT/F2|`` in dB for ``"mount"``, ``"passive"`` and ``"adaptive"``
        (clipped to the panel; ``inf`` at an undamped resonance).
    stroke_mm : mapping of str to ndarray
        Absorber stroke ``|z1 - z2|`` at the fixed-travel force, mm, for
        ``"passive"`` and ``"adaptive"``.
    cycle_rate : float
        ``1/T``, Hz.
    band : (float, float)
        The drift band, Hz.
    worst_db : mapping of str to float
        Largest ``|FT/F2|`` over the band, dB, on a grid through every
        resonance inside it (``inf``: an undamped resonance in the band).
    worst_stroke_mm : mapping of str to float
        Largest absorber stroke over the band, mm.
    static_sag : float
        Sag of the LG on its mount under gravity, m.
    target_db : float
        ``-DesignTarget.reduction_db``.
    stroke_limit_mm : float
    notes : tuple of str
    """

    frequency: np.ndarray
    ft_db: Mapping[str, np.ndarray]
    stroke_mm: Mapping[str, np.ndarray]
    cycle_rate: float
    band: tuple[float, float]
    worst_db: Mapping[str, float]
    worst_stroke_mm: Mapping[str, float]
    static_sag: float
    target_db: float
    stroke_limit_mm: float
    notes: tuple[str, ...] = ()


@functools.lru_cache(maxsize=4)
def _force_per_omega2(case: str) -> float:
    """``|A_1| / omega^2`` of the impact force that moves the PRA its fixed travel, N s^2."""
    p = TABLE_4_1[case]
    profile = consistent_profile(impact_profile(p), pra_mass(p.M2), PRA_TRAVEL.value)
    return abs(profile.phasors()[0]) / p.operating_frequency ** 2


@functools.lru_cache(maxsize=2)
def _axis(points: int) -> np.ndarray:
    w = 2.0 * np.pi * np.linspace(*_F_AXIS, points)
    w.setflags(write=False)
    return w


def _db(ft) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(ft))


@checked(case=choice(CASES), mount_frequency_hz=POSITIVE, mount_damping=NONNEGATIVE,
         tuning=POSITIVE, absorber_damping=NONNEGATIVE, drift=real(ge=0, lt=1),
         points=integer(ge=2))
def design_state(case: str, mount_frequency_hz: float, mount_damping: float, tuning: float,
                 absorber_damping: float, drift: float, points: int = 801) -> DesignState:
    """The absorber and mount of one design, over the frequency axis and the drift band.

    Parameters
    ----------
    case : str
        Table 4.1 case: the masses, the LM damper and the cycle time.
    mount_frequency_hz : float
        ``sqrt(k3/M2)/2 pi``, Hz (> 0).
    mount_damping : float
        ``zeta_3`` (>= 0).
    tuning : float
        Absorber frequency over the cycle rate (> 0).
    absorber_damping : float
        Absorber damping ratio ``c/(2 sqrt(k M1))`` (>= 0).
    drift : float
        Half-width of the band of cycle rates, a fraction of ``omega_0`` (>= 0, < 1).
    points : int
        Points of the frequency axis (>= 2).

    Raises
    ------
    ParameterError
        For an unknown case or a value outside its range (the message names it).
    """
    fm, zm, nu, za = mount_frequency_hz, mount_damping, tuning, absorber_damping
    p = with_mount(TABLE_4_1[case], 2.0 * np.pi * fm, zm)
    w0 = p.operating_frequency
    absorber = tuned_absorber(p, tuning=nu, damping_ratio=za)
    a1 = _force_per_omega2(case)
    target = DesignTarget()

    model = dict(model_arrays(p), M1=absorber.mass, k1=0.0, k2=absorber.stiffness,
                 c=absorber.damping)
    lo, hi = (1.0 - drift) * w0, (1.0 + drift) * w0
    # the band grid passes through every resonance inside it: the coupled system's natural
    # frequencies (passive absorber) and the mount's own (the mount alone)
    natural = np.concatenate([np.abs(two_mass_poles(**model)), [math.sqrt(p.k3 / p.M2)]])
    band = np.unique(np.concatenate([np.linspace(lo, hi, 201),
                                     natural[(natural >= lo) & (natural <= hi)]]))
    w = _axis(points)
    curves, strokes, worst, worst_stroke = {}, {}, {}, {}
    for grid, store_ft, store_stroke in ((w, curves, strokes), (band, worst, worst_stroke)):
        F = a1 * grid ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            _, ft_alone = mount_alone_response(p, grid, F)
            passive = absorber_response(p, absorber, grid, F)
            adaptive = adaptive_absorber_response(p, absorber, grid, F).response
            ft = {"mount": ft_alone / F, "passive": passive.FT / F, "adaptive": adaptive.FT / F}
            stroke = {"passive": 1e3 * np.abs(passive.stroke), "adaptive": 1e3 * np.abs(adaptive.stroke)}
        for key, value in ft.items():
            db = _db(value)
            store_ft[key] = np.where(np.isnan(db), np.inf, db)      # nan: 0/0 at a resonance
        for key, value in stroke.items():
            store_stroke[key] = np.where(np.isnan(value), np.inf, value)
    worst = {k: float(np.max(v)) for k, v in worst.items()}
    worst_stroke = {k: float(np.max(v)) for k, v in worst_stroke.items()}
    notes = []
    if drift == 0.0:
        notes.append("The drift is zero: the band is the cycle rate alone.")
    if za == 0.0 and zm == 0.0:
        notes.append("Absorber and mount are undamped: their resonances are unbounded (drawn "
                     "clipped).")
    clip = lambda y, lim: np.clip(y, lim[0] - 10.0, lim[1] + 10.0)   # noqa: E731
    return DesignState(
        w / (2.0 * np.pi), {k: clip(v, _DB_AXIS) for k, v in curves.items()},
        {k: np.clip(v, _STROKE_AXIS[0] / 2, _STROKE_AXIS[1] * 2) for k, v in strokes.items()},
        w0 / (2.0 * np.pi), (lo / (2.0 * np.pi), hi / (2.0 * np.pi)), worst, worst_stroke,
        static_deflection(p)[0], -target.reduction_db, 1e3 * InertialActuator().stroke_limit,
        tuple(notes))


def _compute(values: Mapping[str, object]):
    try:
        return design_state(values["case"], values["mount_frequency"], values["mount_damping"],
                            values["tuning"], values["absorber_damping"], values["drift"])
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels(fig) -> dict:
    ft, stroke = fig.subplots(1, 2, gridspec_kw={"width_ratios": (1.35, 1.0)})
    ft.set(xlim=_F_AXIS, ylim=_DB_AXIS, xlabel="Frequency (Hz)",
           ylabel="$|F_T/F_2|$ (dB)", title="Force on the base per impact force")
    stroke.set(xlim=_F_AXIS, ylim=_STROKE_AXIS, yscale="log", xlabel="Frequency (Hz)",
               ylabel="Absorber stroke $|z_1 - z_2|$ (mm)",
               title="Stroke at the force of the fixed PRA travel")
    return {"ft": ft, "stroke": stroke}


def _fmt(db: float) -> str:
    return "unbounded" if math.isinf(db) else f"{db:+.1f}"


_COLORS = {"mount": "0.35", "passive": "#1f77b4", "adaptive": "#2ca02c"}
_LABELS = {"mount": "mount alone", "passive": "absorber, fixed tuning",
           "adaptive": "absorber retuned to each rate"}
_SHORT = {"mount": "mount", "passive": "fixed", "adaptive": "retuned"}


def _draw(canvas, d: DesignState) -> None:
    for key in _CURVES:
        canvas.line(f"ft_{key}", "ft", d.frequency, d.ft_db[key], color=_COLORS[key],
                    linestyle=":" if key == "mount" else "-", label=_LABELS[key])
    for key in ("passive", "adaptive"):
        canvas.line(f"stroke_{key}", "stroke", d.frequency, d.stroke_mm[key], color=_COLORS[key],
                    label=_LABELS[key])
    lo, hi = d.band
    for panel, ylim in (("ft", _DB_AXIS), ("stroke", _STROKE_AXIS)):
        canvas.line(f"{panel}_w0", panel, [d.cycle_rate] * 2, ylim, color="0.5", linewidth=0.8,
                    label="cycle rate 1/T")
        canvas.line(f"{panel}_band", panel, [lo, lo, np.nan, hi, hi], [*ylim, np.nan, *ylim],
                    color="0.5", linestyle="--", linewidth=0.8, label="drift band")
    canvas.line("target", "ft", _F_AXIS, [d.target_db] * 2, color="#d62728", linestyle="-.",
                linewidth=1.0, label=f"target {d.target_db:g} dB")
    canvas.line("limit", "stroke", _F_AXIS, [d.stroke_limit_mm] * 2, color="#d62728",
                linestyle="-.", linewidth=1.0, label=f"stroke limit {d.stroke_limit_mm:g} mm")
    canvas.legend("ft", [f"ft_{k}" for k in _CURVES] + ["target", "ft_band"], loc="lower left",
                  fontsize=7)
    canvas.legend("stroke", ["stroke_passive", "stroke_adaptive", "limit", "stroke_w0"],
                  loc="upper right", fontsize=7)
    worst = ", ".join(f"{_SHORT[k]} {_fmt(d.worst_db[k])}" for k in _CURVES)
    stroke = ", ".join(f"{_SHORT[k]} {d.worst_stroke_mm[k]:.3g}" for k in ("passive", "adaptive"))
    canvas.text("readout", "ft", 0.98, 0.98,          # plain text, short: glyphs cost per update
                f"band {lo:.2f}-{hi:.2f} Hz, sag {1e3 * d.static_sag:.3g} mm\n"
                f"worst |FT/F2| (dB): {worst}\nworst stroke (mm): {stroke}",
                ha="right", va="top", fontsize=7.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"})


_R = EXPLORER_RANGES["design"]

#: The design explorer (notebook 10).
DESIGN = ExplorerSpec(
    key="design",
    title="Absorber and mount (design study)",
    controls=(
        Choice("case", "case", tuple((c, f"{c} (Table 4.1)") for c in CASES),
               {c: {"mount_frequency": mount_frequency(TABLE_4_1[c]) / (2.0 * np.pi)} for c in CASES}),
        Slider("mount_frequency", "mount (Hz)", *_R["mount_frequency"], fmt=".2f"),
        Slider("mount_damping", "mount ζ3", *_R["mount_damping"], fmt=".3f"),
        Slider("tuning", "tuning ν", *_R["tuning"], fmt=".2f"),
        Slider("absorber_damping", "absorber ζ", *_R["absorber_damping"], fmt=".3f"),
        Slider("drift", "drift ±", *_R["drift"], fmt=".0%"),
    ),
    # notebook 10's summary design: its damped mount, the LM retuned with Table 4.1's damper
    defaults={"case": "3BM", "mount_frequency": MOUNT_SWEEP["summary_frequency"],
              "mount_damping": MOUNT_DAMPING["design"], "tuning": 1.0,
              "absorber_damping": round(tuned_absorber(TABLE_4_1["3BM"]).damping_ratio, 3),
              "drift": DesignTarget().drift},
    panels=_panels, compute=_compute, draw=_draw, figsize=(9.0, 4.6))
