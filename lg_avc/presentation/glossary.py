"""The glossary: one sentence per term the notebooks use, in one place.

:data:`GLOSSARY` maps each term to its definition; ``notebooks/00_index.ipynb``
renders it (:func:`glossary_markdown`) under the heading "Glossary", and every
notebook links there. A test checks that every term of :data:`GLOSSARY` a notebook
uses is defined and that every notebook links to the glossary.
"""

from __future__ import annotations

__all__ = ["GLOSSARY", "glossary_markdown", "GLOSSARY_LINK"]

#: The anchor every notebook links to.
GLOSSARY_LINK = "00_index.ipynb#Glossary"

#: Term -> one sentence, in alphabetical order.
GLOSSARY: dict[str, str] = {
    "affine in c": "A quantity that is a constant plus c times another, such as the characteristic"
                   " polynomial Den(s; c) = Den(s; 0) + c N(s); its roots over c are then exactly "
                   "a root locus with gain c.",
    "air spring": "The gas trapped in a cylinder acting as a nonlinear spring on the piston (eq. "
                  "3.1-3.4); it reverses the PRA near each dead centre.",
    "anti-phase mode": "The natural mode in which the LM and the LG move in opposite directions; "
                       "it stretches the damper c and is the better damped of the two.",
    "anti-resonance": "A frequency where a response has a deep minimum because a pair of zeros "
                      "lies close to the imaginary axis; for z22 it is sqrt((k1 + k2)/M1), where "
                      "the LM branch acts as a tuned absorber for the LG.",
    "Bode plot": "Magnitude (in dB) and phase of a frequency response against a logarithmic "
                 "frequency axis.",
    "Bode's sensitivity integral": "For a stable loop whose transfer falls off with relative "
                                   "degree two or more, the integral of log|S(jω)| over frequency "
                                   "is zero: attenuation in one band is paid for by amplification "
                                   "in another.",
    "body bounce": "The low-frequency mode of a quarter car in which the sprung mass moves on the "
                   "suspension spring (about 1 Hz for a car).",
    "collocated": "Said of an actuator that pushes on the same mass whose motion is to be "
                  "controlled (here a counter-force on the engine block itself).",
    "complex mode": "An eigenvector of the first-order state matrix; with non-proportional damping"
                    " its displacement entries have different phases, so the masses do not reach "
                    "their extremes together.",
    "Cramer's rule": "Solving a linear system by ratios of determinants; applied to eq. 4.7 it "
                     "gives every entry of the transfer matrix over the common denominator det(Ms²"
                     " + Cs + K).",
    "cycle rate": "The engine's operating frequency 2π/T, T the time of one piston-rod cycle (0.22"
                  " s for 3BM and 3BC, 0.14 s for 5BM).",
    "damping ratio": "For a pole pair -ζω ± jω sqrt(1 - ζ²), the number ζ: the fraction of "
                     "critical damping; the half-power bandwidth of the resonance is about 2ζω.",
    "data tip": "The marker MATLAB shows on a plotted point with its coordinates, to four "
                "significant digits by default.",
    "dB re 1 m per unit input": "20 log10 of a displacement amplitude in metres per unit input; "
                                "with the thesis's scaling a unit input is the Table 4.1 force, so"
                                " the value of a curve depends on that force.",
    "Den Hartog's optimum": "The damping and tuning of a vibration absorber that make the two "
                            "invariant points of the main mass's response equally high, the "
                            "classic minimax design.",
    "erratum": "A printed equation, matrix or number that differs from what the thesis's own "
               "equations give, recorded with how it was checked and what it changes.",
    "exosystem": "An undamped linear system whose output generates a disturbance (here sinusoids "
                 "at the harmonics of the cycle rate), used to simulate a periodic steady state.",
    "feedforward": "A counter-force computed from the known disturbance (its amplitude and phase "
                   "at each harmonic) rather than from a measured response.",
    "filtered-x LMS": "An adaptive canceller (FXLMS) that adjusts the amplitude and phase of a "
                      "synchronised counter-force by least-mean-squares steps, filtering its "
                      "reference through a model of the secondary path.",
    "forcer": "The moving part of the linear motor (2.9 kg of the LM's 10 kg, section 4.1.4) whose"
              " acceleration produces the counter-force.",
    "H-infinity norm": "The largest gain of a system over frequency, sup |G(jω)|; H-infinity "
                       "design keeps a weighted version of it below a bound γ.",
    "H2 norm": "The root-mean-square output for a unit white-noise input over all frequencies, "
               "sqrt((1/2π) ∫ |G(jω)|² dω); a lightly damped mode dominates it (it grows like "
               "ζ^-1/2).",
    "half-power bandwidth": "The width of a resonance peak where the response is 3 dB below the "
                            "peak, about 2ζω for a lightly damped mode.",
    "in-phase mode": "The natural mode in which the LM and the LG move together; it barely "
                     "stretches the damper c, so its damping ratio is about 1.4e-4 here.",
    "input scaling": "Whether a unit input of the model is 1 N (\"newton\") or the Table 4.1 force "
                     "(\"thesis\", eq. 4.13); it shifts every dB value by 20 log10 F and changes "
                     "nothing else.",
    "internal-model principle": "A feedback loop rejects a persistent disturbance exactly when the"
                                " controller contains a model of the disturbance's generator (here"
                                " an undamped oscillator at the cycle rate).",
    "invariant point": "A frequency at which a response is the same whatever the value of a "
                       "parameter (a damping rate or a feedback gain), so no choice of it can "
                       "change the response there.",
    "Kalman's guaranteed margins": "The margins every LQR loop broken at the plant input has: gain"
                                   " margin from 1/2 to infinity and phase margin of at least 60 "
                                   "degrees.",
    "LQR": "Linear-quadratic regulator: the state feedback that minimises the integral of a "
           "weighted sum of squared states and inputs, from the algebraic Riccati equation.",
    "mass line": "The part of a receptance above every resonance, where it falls like 1/(mω²) and "
                 "the structure responds as a free mass.",
    "mass-normalised mode": "An undamped mode shape φ scaled so that φᵀMφ = 1; then φᵀKφ = ω².",
    "MATLAB grid": "The frequency vector logspace(0, 2, 200) on which every frequency printed in "
                   "Tables 6.1 and 6.2 lies; the tables were read off a plot drawn on it.",
    "modal damping ratio": "The damping ratio a damping matrix gives an undamped mode, "
                           "diag(ΦᵀCΦ)/(2ω) with mass-normalised modes Φ.",
    "modulus margin": "The smallest distance of the loop transfer L(jω) from the critical point "
                      "-1, min |1 + L(jω)|: how far the loop is from instability in any direction.",
    "natural frequency": "The magnitude |λ| of a pole: the undamped frequency of a mode, what "
                         "MATLAB's damp reports.",
    "non-proportional damping": "A damping matrix that the undamped modes do not diagonalise; the "
                                "modes are then complex and the modal equations stay coupled.",
    "phasor": "A complex amplitude X standing for the signal Re(X exp(jωt)).",
    "pole": "A root of a transfer function's denominator; each lightly damped pole pair is a "
            "resonance at its natural frequency |λ|.",
    "proportional damping": "A damping matrix that the undamped modes diagonalise (for example αM "
                            "+ βK), so each mode gets its own damping ratio and stays a real mode.",
    "quasi-static": "Slow enough that inertia does not matter: a response equal to its static "
                    "(zero-frequency) value.",
    "receptance": "Displacement per unit force as a function of frequency, in m/N.",
    "relative degree": "The number of poles minus the number of zeros of a transfer function: how "
                       "fast its gain falls at high frequency.",
    "reproduction ledger": "The table of every number the thesis prints, beside the value the "
                           "model gives and a computed status.",
    "Riccati equation": "The algebraic matrix equation A'S + SA - SBR^-1B'S + Q = 0 whose positive"
                        " solution S gives the LQR gain K = R^-1B'S.",
    "root locus": "The paths of a system's poles as one parameter (a gain, or here the damping "
                  "rate c) varies.",
    "Routh-Hurwitz": "The test that counts right-half-plane roots of a polynomial from its "
                     "coefficients, without solving for the roots.",
    "secondary path": "The dynamics from the canceller's command to the error sensor (LM force to "
                      "z2 here); an adaptive canceller needs its model to within 90 degrees of "
                      "phase.",
    "settling time": "The time after which a response stays within a band (here 2 % of its peak) "
                     "around its final value.",
    "shooting": "Finding the initial state of a periodic steady state by requiring the state after"
                " one period to equal the state at the start.",
    "sprung mass": "The part of a vehicle carried by the suspension (body); the unsprung mass is "
                   "the wheel and axle below it.",
    "state space": "The first-order form x' = Ax + Bu, y = Cx + Du of a linear system; the same "
                   "model as its transfer matrix C(sI - A)^-1 B + D.",
    "suspension travel": "The relative displacement of the sprung and unsprung masses, zs - zu.",
    "TDC": "Top dead centre: the piston position of smallest cylinder volume, where the PRA "
           "reverses.",
    "transmissibility": "The ratio of the force on the base to the force that drives the machine, "
                        "as a function of frequency.",
    "transmitted force": "The force the mounts pass to the base, F_T = k1 z1 + k3 z2 in the model "
                         "of Figure 4.1 (only k1 and k3 touch the base).",
    "tuned vibration absorber": "A small mass on a spring tuned to the excitation frequency, whose"
                                " motion holds the main mass still at that frequency.",
    "tyre deflection": "The compression of the tyre spring, zu - zr (wheel against road).",
    "wheel hop": "The high-frequency mode of a quarter car in which the unsprung mass bounces on "
                 "the tyre (about 10 Hz for a car).",
    "Youla parametrisation": "The description of every controller that stabilises a plant through "
                             "one free stable transfer function Q(s), which makes the closed loop "
                             "affine in Q.",
    "zero": "A root of a transfer function's numerator; a lightly damped zero pair is an "
            "anti-resonance.",
    "zero-order hold": "A digital-to-analogue model that holds each sample constant over the "
                       "sampling interval.",
}


def glossary_markdown() -> str:
    """The glossary as a Markdown list, terms in bold, alphabetical."""
    return "".join(f"- **{term}**: {text}\n"
                   for term, text in sorted(GLOSSARY.items(), key=lambda kv: kv[0].lower()))
