"""The rheology toolkit (SI: Pa, Pa·s, s, Hz, rad/s, °C), with tabular results as DataFrames.

Elements: Maxwell(E, eta), Kelvin(E, eta), Burgers(E1, eta1, E2, eta2) with creep_compliance,
relaxation_modulus, complex_modulus, stress_at. Binder characterisation: ShiftLaw (WLF/Arrhenius),
MasterCurve (Christensen–Anderson, CAM), SweepData, fit_master_curve, fit_prony, fit_prony_exact2,
TwoParallelMaxwell, to_burgers, to_two_parallel_maxwell; aab1 (the dissertation's binder).
"""
from __future__ import annotations

import math

from ._core import rheology as _r

Maxwell = _r.Maxwell
Kelvin = _r.Kelvin
Burgers = _r.Burgers
ShiftLaw = _r.ShiftLaw
MasterCurve = _r.MasterCurve
SweepData = _r.SweepData
PronySeries = _r.PronySeries
TwoParallelMaxwell = _r.TwoParallelMaxwell
dynamic_modulus = _r.dynamic_modulus
fit_master_curve = _r.fit_master_curve
fit_prony_exact2 = _r.fit_prony_exact2
to_burgers = _r.to_burgers
to_two_parallel_maxwell = _r.to_two_parallel_maxwell
prony_to_two_parallel_maxwell = _r.prony_to_two_parallel_maxwell
aab1 = _r.aab1


def frequency_sweep(element, frequencies_Hz):
    """An element's E* over frequencies (Hz) as a DataFrame: frequency_Hz, omega_rad_s, storage_Pa,
    loss_Pa, magnitude_Pa, phase_deg. ``element``: anything with complex_modulus(omega)."""
    import pandas as pd

    rows = []
    for f in frequencies_Hz:
        w = 2 * math.pi * f
        d = dynamic_modulus(element.complex_modulus(w))
        rows.append((f, w, d["storage"], d["loss"], d["magnitude"], d["phase_deg"]))
    return pd.DataFrame(rows, columns=["frequency_Hz", "omega_rad_s", "storage_Pa", "loss_Pa", "magnitude_Pa",
                                       "phase_deg"])


def respond(element, dt=1.0, how="closed-form", schedule=None, sigma0=0.0):
    """The element under a strain-rate schedule (a CSV file; default the dissertation's 300 s one) as a
    DataFrame: t_s, strain, rate_per_s, stress_Pa. how: closed-form | stepping | dissertation."""
    import pandas as pd

    return pd.DataFrame(_r.respond(element, dt, how, schedule, sigma0), columns=["t_s", "strain", "rate_per_s",
                                                                                 "stress_Pa"])


def sweep_frame(data):
    """A SweepData as a DataFrame: temperature_C, frequency_Hz, G_star_Pa, phase_deg."""
    import pandas as pd

    return pd.DataFrame(data.rows(), columns=["temperature_C", "frequency_Hz", "G_star_Pa", "phase_deg"])


def sweep_from_frame(df, source="DataFrame"):
    """A SweepData from a DataFrame with columns temperature_C, frequency_Hz, G_star_Pa, phase_deg."""
    cols = ["temperature_C", "frequency_Hz", "G_star_Pa", "phase_deg"]
    return SweepData.from_rows([tuple(map(float, r)) for r in df[cols].itertuples(index=False)], source)


def read_sweep(path):
    """Read a frequency-sweep CSV (data/aab1_frequency_sweep.csv's layout) as a DataFrame."""
    return sweep_frame(SweepData.read(str(path)))


def master_curve_points(data, law, Tref_C):
    """Every point of a sweep shifted to Tref as a DataFrame: temperature_C, frequency_Hz,
    reduced_omega_rad_s, G_star_Pa, phase_deg."""
    import pandas as pd

    return pd.DataFrame(_r.build_master_curve(data, law, Tref_C),
                        columns=["temperature_C", "frequency_Hz", "reduced_omega_rad_s", "G_star_Pa", "phase_deg"])


def extensional(data, T_C):
    """E', E'' (E* = 3 G*) of a sweep's isotherm at T as a DataFrame: omega_rad_s, storage_Pa, loss_Pa."""
    import pandas as pd

    return pd.DataFrame(data.extensional(T_C), columns=["omega_rad_s", "storage_Pa", "loss_Pa"])


def fit_prony(points, n_terms=2):
    """Least-squares Prony fit to a DataFrame with omega_rad_s, storage_Pa, loss_Pa (e.g. extensional()):
    a dict with series (PronySeries), rms_relative, evaluations."""
    return _r.fit_prony(list(map(float, points["omega_rad_s"])), list(map(float, points["storage_Pa"])),
                        list(map(float, points["loss_Pa"])), n_terms)
