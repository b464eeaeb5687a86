"""Every modelling choice the workbook makes where the thesis is silent, once, with its reason.

Each entry records what the thesis says, what is chosen here and why, the
value the code uses, and the parts of the workbook whose choices table lists it (a thesis
chapter, ``"III"`` to ``"VII"``, or ``"audit"``, ``"explorers"``, ``"design"``). Modules and
notebooks read the values from here (``DAMPING_RATIO.value``); no other place types them.
An entry the package reads has a name here; one that carries no number (how a printed word
is read) or that a notebook alone reads is an entry of :data:`REGISTER` without a name of
its own, read there by key (``assumption("road_inputs")``). Display choices (axis ranges, time spans,
slider ranges) are not modelling choices: they live in the notebook or the explorer that
draws them.

This module imports nothing from :mod:`lg_avc`: every layer may read it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any


@dataclasses.dataclass(frozen=True)
class _Assumption:
    """One choice made where the thesis is silent.

    Attributes
    ----------
    key : str
        Stable identifier (``snake_case``).
    topic, thesis, choice, reason : str
        What is chosen, what the thesis says about it, what is chosen here and why
        (Markdown; the columns of a choices table).
    value : object
        The value the code uses (a number, a string or a read-only mapping of named
        values); ``None`` for a reading that has no number.
    unit : str
    parts : tuple of str
        The parts of the workbook whose choices table lists the entry.
    """

    key: str
    topic: str
    thesis: str
    choice: str
    reason: str
    value: Any
    unit: str
    parts: tuple[str, ...]

    def __getitem__(self, name: str) -> Any:
        """``value[name]`` for an assumption that bundles named values."""
        return self.value[name]


#: Every entry, in the order of the workbook.
_ENTRIES: list[_Assumption] = []


def _a(key, topic, thesis, choice, reason="", value=None, unit="", parts=()):
    if isinstance(value, Mapping):
        value = MappingProxyType(dict(value))
    entry = _Assumption(key, topic, thesis, choice, reason, value, unit, tuple(parts))
    _ENTRIES.append(entry)
    return entry


_NB03, _NB04, _NB05, _NB06, _NB07 = "III", "IV", "V", "VI", "VII"
_NB08, _NB09, _NB10 = "audit", "explorers", "design"

# --- Chapter III and the parameters --------------------------------------------------

#: The damping ratio of the thesis, used wherever it needs one.
DAMPING_RATIO = _a(
    "damping_ratio", "damping ratio ζ",
    "ζ = 2 % (Table 4.1 footnote; section 2.8 quotes 0.02032 measured); section 4.4.6 "
    "\"assumed 2 % or 0.02\"",
    "ζ = 0.02: the design ratio of the Table 4.1 rule, the modal damping of both elastic "
    "modes (section 4.4) and of Appendix A's modal form",
    "the thesis's own value; the damper really gives other ratios (computed with Chapter III)",
    0.02, "1", (_NB03, _NB04, _NB06, _NB08, _NB10))

#: The mass ratios of section 4.1.4, read as masses.
MASS_SPLIT = _a(
    "mass_split", "masses behind the ratios",
    "PRA/LG block = 1/4, forcer/LM block = 2.9/7.1 (section 4.1.4)",
    "$M_2$ = PRA + block (5 + 20 kg), $M_1$ = forcer + block (2.9 + 7.1 kg)",
    "the 5 kg PRA is Table A.1's \"moving mass ≈ 5 kg\"",
    {"lg_block_over_pra": 4.0, "lm_block_over_forcer": 7.1 / 2.9}, "1", (_NB03, _NB10))

#: The factor of the recovered Table 4.1 rule ``k = 2 r / T^2``.
TABLE_4_1_RULE = _a(
    "table_4_1_rule", "Table 4.1 rule",
    "\"based on the mass ratio, damping ratio and time for a complete single full cycle\"",
    "$k=2r/T^2$, $k_2=k_1+k_3$, $c=2\\zeta\\sqrt{k_2M_2}$",
    "the constant-acceleration relation $x = aT^2/2$; it reproduces 8 of the 12 printed "
    "entries to the last digit (recovered with Chapter III)",
    2.0, "1", (_NB03,))

#: The PRA travel of eq. 3.6.
PRA_TRAVEL = _a(
    "pra_travel", "PRA motion for eq. 3.6", "\"120 mm of stroke\"",
    "the PRA travels 60 mm, harmonic at $2\\pi/T$",
    "120 mm counted over both cylinders, as Chapter VI's 138 mm = 2 × 69 mm (Table A.1)",
    0.060, "m", (_NB03, _NB09, _NB10))

#: The charge of the air spring of eq. 3.1: where it is trapped, at what pressure, its exponent.
AIR_SPRING_CHARGE = _a(
    "air_spring_charge", "charge of the air spring (eq. 3.1)",
    "trapped \"just before the exhaust port is closed\", at atmospheric pressure $P_{atm}$; "
    "$k$ the \"adiabatic constant\"",
    "trapped 40 mm from TDC at 101 325 Pa; $k$ = 1.4 (air), 1.3 shown for comparison",
    "exhaust port 5.5–34.5 mm \"from origin\" (Table A.1), the origin read as mid-stroke",
    {"trapped_length": 0.040, "pressure": 101325.0, "polytropic_index": 1.4}, "m, Pa, 1",
    (_NB03,))

#: The crevice length of eq. 3.2.
_a(
    "crevice_length", "crevice length $l$ of eq. 3.2", "\"equivalent crevice length\"",
    "$l$ = stroke/(CR − 1) with Table A.1's maximum compression ratio 14",
    "the clearance volume over the bore area", None, "", (_NB03,))

# --- Chapter IV ------------------------------------------------------------------------

#: The grid of every Bode figure and every reported peak or dip.
RESOLVED_GRID = _a(
    "resolved_grid", "frequency grid of the Bode figures",
    "not stated; the data tips of Tables 6.1, 6.2 lie on MATLAB's `logspace(0, 2, 200)`",
    "a resolving grid (`lg_avc.core.resolved.resolved_response`): 100 points per decade and, "
    "around every oscillatory pole and zero $r$, offsets from $\\mathrm{Im}\\,r$ growing "
    "geometrically (6 per octave) from 0.05 $|\\mathrm{Re}\\,r|$ to 3 grid steps, plus $\\mathrm{Im}\\,r$, "
    "$|r|$ and every extremum refined to a relative $10^{-10}$; an undamped root is approached to "
    "$10^{-7}|r|$; `logspace(0, 2, 200)` only where the thesis's data tips are reproduced, "
    "labelled as such",
    "the in-phase mode's half-power bandwidth, about 8e-4 rad/s, is far below any grid step: "
    "on a plain grid the drawn peak is an accident of the grid",
    {"points_per_decade": 100, "finest": 0.05, "points_per_octave": 6, "reach": 3.0,
     "undamped_offset": 1e-7}, "", (_NB03, _NB04, _NB05, _NB06))

#: The one phase convention of the Bode figures.
_a(
    "phase_convention", "phase of the Bode figures",
    "\"from 0 deg to 180 deg\" (section 4.2.5), \"from 0 deg to −180 deg\" (sections 4.3.5, 6.2)",
    "one convention in every panel: continuous in frequency, a step of exactly 180° (an undamped "
    "root, where the response is real and changes sign) taken as a lag, the whole curve shifted by "
    "whole turns to start in (−270°, 90°] (`lg_avc.core.frequency.lag_phase_deg`)",
    "±180° are the same angle; a damped pole always lags, so the undamped limit is drawn the same way",
    None, "deg", (_NB04, _NB06))

#: The frequency axis of the Chapter IV figures.
CHAPTER_4_AXIS = _a(
    "chapter_4_axis", "frequency axis", "rad/s, range not stated",
    "1–100 rad/s, the axis of Chapter VI (the same state-space plots: \"Figures 4.12 and 4.13 "
    "show Bode plots for all functions\", section 6)",
    "the axis of the thesis's figures, so that ours compare with them; it holds both "
    "resonances and the anti-resonance of every case (the figures are drawn on resolving grids; "
    "the ledger's peak count starts from 500 points per decade on this axis)",
    {"w_min": 1.0, "w_max": 100.0, "points_per_decade": 500}, "rad/s", (_NB04,))

#: The input of each approach of Chapter IV.
INPUT_SCALING = _a(
    "input_scaling", "input of the transfer-function and of the state-space approaches",
    "transfer functions: \"does not consider the magnitude of the forces\", 3BM and 3BC overlap "
    "(Figures 4.6–4.8); state space: $B$ holds $-F_1/M_1$ and $F_2/M_2$ (eq. 4.13)",
    "transfer functions with 1 N at each input (`input_scaling=\"newton\"`, dB re 1 m/N); the "
    "state-space and modal approaches with a unit input = the Table 4.1 force "
    "(`input_scaling=\"thesis\"`, dB re 1 m per unit input)",
    "only inputs in newtons make 3BM and 3BC overlap, as the thesis says; eq. 4.13 as printed",
    {"transfer_function": "newton", "state_space": "thesis"}, "", (_NB04, _NB06))

# --- Chapter V -------------------------------------------------------------------------

#: The plausible unsprung mass of [44].
_a(
    "unsprung_mass_44", "unsprung mass of [44]", "Table 5.1: $m_u$ = 360 kg",
    "printed value (the reproduction), with 36 kg side by side",
    "36 kg is the value of [46] for the same springs; 360 kg gives a 3.5 Hz wheel hop",
    36.0, "kg", (_NB05,))

#: Constant values of the controlled elements of [44].
VARIABLE_ELEMENTS_44 = _a(
    "variable_elements_44", "semi-active damper $v$, smart damper $v_1$ and spring $v_2$ of [44]",
    "time-varying, \"$0<v(t)<v_{max}$\", not given",
    "constants $v=v_1=b_s$ = 1000 N s/m, $v_2=k_s/2$ = 8000 N/m; swept in `ext5_01`",
    "each element at mid-range of a device that at most doubles the passive one",
    {"v": 1000.0, "v1": 1000.0, "v2": 8000.0}, "N s/m, N/m", (_NB05,))

#: The road inputs of Chapter V.
_a(
    "road_inputs", "road input and step of Figures 5.5, 5.11",
    "$\\dot z_r$, $\\dot w$: road **velocity** (eq. 5.7, 5.21); \"step response\", size not stated",
    "velocity as printed; unit steps (MATLAB's `step`): 1 m/s of road velocity for [44], "
    "1 m of road displacement for [45] (eq. 5.17 takes $Z_t$)",
    "a road **displacement** step is the impulse of the velocity input",
    {"velocity_step": 1.0, "displacement_step": 1.0}, "m/s, m", (_NB05,))

#: The output of [45].
_a(
    "output_45", "output of [45]",
    "\"suspension displacement\" (section 5.2.2); \"sprung mass acceleration\" (section 5.2.1)",
    "suspension travel $Z_s-Z_u$", "", "travel", "", (_NB05,))

#: The physical formulation of [45].
_a(
    "physical_weights_45", "[45] in physical coordinates",
    "eq. 5.17 regulates the absolute displacements $(\\dot Z_s, Z_s, \\dot Z_u, Z_u)$; LQR A–E "
    "weight them with Q = diag[…] (section 5.2.2)",
    "the same car with states relative to the road, $(\\dot Z_s, Z_s-Z_u, \\dot Z_u, Z_u-Z_t)$, "
    "and the same Q and R, the weights of $Z_s$ and $Z_u$ moved to the travel and the tyre deflection",
    "a raised road leaves the car at rest at $Z_s=Z_u=Z_t$: only relative states can be regulated "
    "to zero; every Chapter V verdict is still judged on the thesis's formulation", None, "",
    (_NB05,))

#: The state ordering of eq. 5.17.
_a(
    "state_order_45", "state ordering of eq. 5.17", "not stated",
    "$(\\dot Z_s, Z_s, \\dot Z_u, Z_u)$", "forced by rows 2 and 4 of the printed $A$ and by Appendix E",
    None, "", (_NB05,))

#: The tyre damping of [46].
_a(
    "tyre_damping_46", "tyre damping of [46]",
    "Table 5.3: $c_t$ = 980 N s/m, while the text says the table holds every value \"except "
    "$c_t$\" and the paper's figure is \"without tire damping\"",
    "printed value for the \"state-space approach\"; $c_t = 0$ for the paper's figure (5.16)",
    "", 0.0, "N s/m", (_NB05,))

#: The weights of the H2 stand-in for [46]'s controllers.
H2_WEIGHTS_46 = _a(
    "h2_weights_46", "active controller of [46]",
    "the paper's Youla / coprime-factorisation designs, not given",
    "a full-state H2 (LQR) design, cost $E[\\ddot z_s^2+\\rho_1 (z_s-z_u)^2+\\rho_2 (z_u-w)^2]$, "
    "$\\rho_1=10^4$, $\\rho_2=10^5$ s$^{-4}$ — a stand-in, not the paper's controller",
    "each term of the cost comparable for the passive car (peak acceleration ~20 (m/s²)/(m/s), "
    "travel ~0.3 s, tyre deflection ~0.03 s)",
    {"rho_travel": 1e4, "rho_tyre": 1e5}, "1/s^4", (_NB05,))

#: The settling band of the time-response claims.
SETTLING_BAND = _a(
    "settling_band", "settling time", "\"settling time\", criterion not stated",
    "2 % of the peak |y| around the final value", "the usual 2 % criterion, referred to the "
    "peak so that it applies to responses that return to zero", 0.02, "1", (_NB05,))

# --- Chapter VI ------------------------------------------------------------------------

#: The parameters of the case study.
_a(
    "printed_parameters", "parameters", "Table 4.1",
    "Table 4.1 as printed; corrections appear only as stated hypotheses", "", None, "", (_NB06,))

#: The grid of Figures 6.1 and 6.2.
_a(
    "figure_6_grid", "frequency grid of Figures 6.1, 6.2", "not stated",
    "`logspace(0, 2, 200)`, the grid on which every printed frequency lies (found in section "
    "6.3): the left column of the figures, labelled as such; the right column is resolved", "",
    None, "", (_NB06,))

#: How a pole or zero's frequency and magnitude are read.
_a(
    "feature_readings", "\"frequency\" and \"magnitude\" of a pole or zero", "not stated",
    "(a) $\\lvert\\lambda\\rvert$ or $\\lvert z\\rvert$ from the roots, as MATLAB's `damp` reports; "
    "(b) the model at the printed frequency, (c) the true peak or dip, and the plotted value "
    "on the MATLAB grid", "", None, "", (_NB06,))

#: The tolerance of the ledger's Table 6 rows.
TABLE_TOLERANCE = _a(
    "table_tolerance", "tolerance of the ledger", "—",
    "half a unit in the 4th significant digit of the printed cell",
    "every cell has 4 (2.583, 6.080, 10.84, −1.144), the precision of a MATLAB data tip",
    4, "digits", (_NB06,))

#: Ties in the ranking of the driven forces.
RANKING_TIE = _a(
    "ranking_tie", "ties in the ranking", "—", "two cases within 0.05 dB tie",
    "below anything a reader of a Bode plot can see, above the effect of Table 4.1's rounding",
    0.05, "dB", (_NB06,))

# --- Chapter VII -------------------------------------------------------------------------

#: The impact-force profile.
IMPACT_PROFILE = _a(
    "impact_profile", "impact-force profile",
    "\"the forces acting on one side of the engine block\" are 75, 87.5, 212.5 N over a cycle "
    "of 0.22 or 0.14 s (section 3.3, Figures 3.3–3.5)",
    "two half-sine impacts per cycle, one at each stroke end, of opposite sign, peak = the "
    "Table 4.1 force, each lasting 1/8 of the cycle; harmonics up to 15",
    "the gas springs reverse the PRA near each dead centre, so its acceleration comes in two "
    "short impacts", {"impact_width": 0.125, "max_order": 15}, "cycle, 1", (_NB07, _NB10))

#: The force read as a sinusoid.
_a(
    "sinusoidal_reading", "the force as a sinusoid",
    "Bode analysis with the Table 4.1 force as input amplitude",
    "the same profile with `impact_width=0.5`, which is exactly $F\\sin\\omega_0 t$",
    "the reading under which the thesis's Bode plots apply", 0.5, "cycle", (_NB07,))

#: The thesis's counter-force, read in time.
_a(
    "thesis_counter_force", "the thesis's counter-force",
    "\"$F_1$ is counter force from LM which is anti-phase to the impact force $F_2$\", $F_1 = F_2$",
    "$F_1(t) = F_2(t)$ fed to the $F_1$ input, which pushes the LM with $-F_2(t)$ (eq. 4.1)",
    "", None, "", (_NB07, _NB10))

#: The collocated counter-force.
_a(
    "collocated_force", "collocated counter-force", "not considered",
    "a force $F_c$ on the engine block $M_2$ (an inertial actuator), same masses, springs and "
    "damper", "the thesis's \"anti-phase momentum\" put where the impact force acts", None, "",
    (_NB07, _NB10))

#: The force on the base.
_a(
    "transmitted_force", "force transmitted to the base", "not considered",
    "$F_T = k_1z_1 + k_3z_2$; the LM's own reaction is excluded (printed separately)",
    "only $k_1$ and $k_3$ touch the base; $k_2$ and $c$ are internal", None, "", (_NB07, _NB10))

#: The parameter errors of the robustness studies.
_a(
    "model_error", "model errors", "not considered",
    "±20 % in $k_1$, $k_2$, $k_3$, $c$, one at a time", "", 0.2, "1", (_NB07,))

#: The filtered-x LMS canceller.
FXLMS_SETTINGS = _a(
    "fxlms_settings", "FXLMS canceller", "not considered",
    "64 samples per cycle, zero-order hold, harmonic reference at $\\omega_0$, normalised step "
    "0.2 per cycle, 60 cycles, LM velocity loop 80 N s/m, 4th-order Butterworth high-pass on "
    "the error at $0.7\\,\\omega_0$",
    "without the velocity loop and the high-pass the canceller diverges (section 7.5)",
    {"samples_per_cycle": 64, "cycles": 60, "step": 0.2, "damping_gain": 80.0,
     "highpass_order": 4, "highpass_fraction": 0.7}, "", (_NB07, _NB10))

#: The LQR weights.
LQR_WEIGHTS_AVC = _a(
    "lqr_weights_avc", "LQR", "\"optimal control law\" (section 7.4)",
    "Bryson scales 0.1 mm on $z_2$, 1 N on $F_1$; with an internal model of $\\omega_0$ "
    "(scale $10^{-6}$ m s)", "",
    {"z2_scale": 1e-4, "force_scale": 1.0, "internal_model_scale": 1e-6}, "m, N, m s", (_NB07, _NB10))

#: The H-infinity weights.
HINF_WEIGHTS = _a(
    "hinf_weights", "H-infinity", "\"robust control theory\" (section 7.4)",
    "$z_2$ measured; performance weight with a band-pass peak of 30 at $\\omega_0$ over a floor "
    "of 0.03, effort weight 0.5, sensor noise 0.01 (normalised units), central controller at "
    "1.1 times the optimal $\\gamma$",
    "SLICOT's near-optimal controller comes from nearly singular Riccati equations",
    {"floor": 0.03, "peak": 30.0, "bandwidth": 0.05, "effort": 0.5, "noise": 0.01,
     "gamma_factor": 1.1}, "", (_NB07, _NB10))

#: The actuator a counter-force needs, and the limits it is judged against.
ACTUATOR_LIMITS = _a(
    "actuator_limits", "actuator of a counter-force",
    "\"LM is assumed to be efficiently providing counter forces\" (section 1.2); "
    "\"'forcer'/LM block = 2.9/7.1\" (section 4.1.4); generator output 5 kW (Table A.1)",
    "an inertial actuator: a 2.9 kg forcer ($M_1$ = 10 kg split 2.9/7.1) driven against the "
    "body it pushes, its stroke $F/(m_f\\omega^2)$ relative to that body; feasible if its "
    "travel stays within ±30 mm (half the 60 mm PRA travel) and its peak power within 5 kW",
    "the LM is a linear machine like the generator: its stator cannot be longer than the "
    "engine's, nor its rating higher",
    {"stroke_limit": 0.5 * PRA_TRAVEL.value, "power_limit": 5000.0}, "m, W", (_NB07, _NB10))

# --- the design study --------------------------------------------------------------------

#: The mount of the design study.
MOUNT_DAMPING = _a(
    "mount_damping", "mount damping", "none: the LG rests on $k_3$ alone (eq. 4.2, A.1)",
    "off ($c_3 = 0$) wherever the thesis's model is reproduced; in the design study an "
    "elastomer-like damping ratio $\\zeta_3 = c_3/(2\\sqrt{k_3M_2})$ of 5 %, with 0 and 20 % "
    "beside it",
    "real mounts dissipate; 5 % is a common order for rubber, and the sweep shows what it changes",
    {"design": 0.05, "sweep": (0.0, 0.05, 0.2)}, "1", (_NB09, _NB10))

#: The sweep of the mount frequency.
MOUNT_SWEEP = _a(
    "mount_sweep", "mount frequencies studied", "$k_3$ of Table 4.1 only (0.41 Hz for 3BM)",
    "$\\sqrt{k_3/M_2}/2\\pi$ from 0.1 to 30 Hz, 40 points per decade, the LM branch "
    "($k_1$, $k_2$, $c$) kept; the summary table also at a 3 Hz mount (28 mm of sag)",
    "from the thesis's soft mount past the cycle rate to a stiff bolted-down engine; 3 Hz is "
    "a mount soft enough to be usual, too stiff to isolate a 4.5 Hz engine alone",
    {"f_min": 0.1, "f_max": 30.0, "points_per_decade": 40, "summary_frequency": 3.0}, "Hz",
    (_NB09, _NB10))

#: Run-up, shut-down and misfire.
_a(
    "transient_scenarios", "run-up, shut-down, misfire",
    "not considered: every result is a steady state or a free response",
    "cycle rate ramped linearly from rest to $\\omega_0$ (and back to rest) in 10 s, the force "
    "growing as $\\omega^2$ (fixed travel); one impact missing at the 20th cycle; 40 s "
    "simulated, 128 samples per cycle",
    "a run-up of a few tens of cycles, as a motored start; the ringing it leaves is then "
    "compared over ramp times of 1–30 s",
    {"ramp_time": 10.0, "ramp_times": (1.0, 3.0, 10.0, 30.0), "misfire_cycle": 20,
     "duration": 40.0, "samples_per_cycle": 128}, "s, cycle", (_NB10,))

#: Cycle-rate drift and noise.
_a(
    "drift_scenario", "cycle-rate drift and noise", "not considered (one cycle time per case)",
    "the cycle rate drifting sinusoidally by ±5 % with a 20 s period, plus 0.5 % RMS "
    "cycle-to-cycle jitter, 40 s; sensor noise 1 % of the uncontrolled $z_2$ (RMS) on the "
    "canceller's error; seed 7",
    "a slow change of operating point with combustion variability on top",
    {"amplitude": 0.05, "period": 20.0, "jitter": 0.005, "duration": 40.0, "noise": 0.01,
     "seed": 7}, "1, s", (_NB10,))

#: The designer's target and chart.
DESIGN_TARGET = _a(
    "design_target", "the designer's target",
    "\"reduce LG vibration level\" (section 7.2), no number",
    "base force at the cycle rate at least 20 dB below the impact force's fundamental "
    "($|F_T/F_2| \\le -20$ dB, what a rigid base would see) for every cycle rate within "
    "±5 %; cycle times 0.10–0.30 s, mount frequencies 0.1–30 Hz",
    "a round isolation target under a realistic spread of operating point",
    {"reduction_db": 20.0, "drift": 0.05, "drift_points": 11, "T_min": 0.10, "T_max": 0.30,
     "cycle_times": 31, "f_min": 0.1, "f_max": 30.0, "mount_frequencies": 41}, "dB, 1, s, Hz",
    (_NB10,))

# --- the audit and the explorer --------------------------------------------------------------

#: Every assumption, in the order of the workbook.
REGISTER: tuple[_Assumption, ...] = tuple(_ENTRIES)

#: The parts of the workbook that list choices: the thesis chapters, the audit, the
#: explorers and the design study.
PARTS = (_NB03, _NB04, _NB05, _NB06, _NB07, _NB08, _NB09, _NB10)


def assumption(key: str) -> _Assumption:
    """The entry of :data:`REGISTER` with this key.

    Raises
    ------
    KeyError
        For an unknown key, in the message format of ``lg_avc.core.validation`` (this module
        imports nothing of ``lg_avc``): the function, the argument and the known keys.
    """
    for a in REGISTER:
        if a.key == key:
            return a
    raise KeyError(f"assumption.key must be one of {', '.join(a.key for a in REGISTER)}; "
                   f"got {key!r}")


__all__ = ["REGISTER", "PARTS", "assumption",
           *(name for name, value in globals().items() if isinstance(value, _Assumption))]
