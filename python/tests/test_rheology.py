"""The rheology toolkit from Python, against closed forms and the CLI."""
import json
import math
import subprocess

import numpy as np
import pytest

from asbal import rheology as rh
from conftest import CLI, SOURCE


def test_maxwell_frequency_sweep_is_the_closed_form():
    m = rh.Maxwell(E=2e6, eta=4e5)
    df = rh.frequency_sweep(m, [0.1, 1.0, 10.0])
    wt = df["omega_rad_s"] * 0.2  # ωτ, τ = η/E = 0.2 s
    np.testing.assert_allclose(df["storage_Pa"], 2e6 * wt**2 / (1 + wt**2), rtol=1e-14)
    np.testing.assert_allclose(df["loss_Pa"], 2e6 * wt / (1 + wt**2), rtol=1e-14)
    np.testing.assert_allclose(df["phase_deg"], np.degrees(np.arctan2(1, wt)), rtol=1e-13)


def test_burgers_and_two_maxwell_have_the_same_modulus():
    b = rh.Burgers(E1=2e6, eta1=2e5, E2=2e4, eta2=2e2)
    m = rh.to_two_parallel_maxwell(b)
    back = rh.to_burgers(m)
    for w in (0.01, 1.0, 100.0):
        assert abs(m.complex_modulus(w) - b.complex_modulus(w)) <= 1e-12 * abs(b.complex_modulus(w))
    assert math.isclose(back.E2, b.E2, rel_tol=1e-12) and math.isclose(back.eta2, b.eta2, rel_tol=1e-12)
    # creep compliance: 1/E1 + t/η1 + (1 − e^(−E2 t/η2))/E2
    t = 0.3
    assert math.isclose(b.creep_compliance(t), 1 / 2e6 + t / 2e5 + (1 - math.exp(-2e4 * t / 2e2)) / 2e4, rel_tol=1e-14)
    with pytest.raises(ValueError):
        rh.Burgers(E1=-1, eta1=1, E2=1, eta2=1).validate()


def test_master_curve_fit_is_the_clis():
    data = rh.SweepData.read(str(SOURCE / "data" / "aab1_frequency_sweep.csv"))
    fit = rh.fit_master_curve(data, rh.aab1.shift_law(), 25.0, "cam")
    cli = json.loads(subprocess.run([CLI, "rheology", "mastercurve", "--fit", "--model", "cam", "--json", "--data",
                                     SOURCE / "data" / "aab1_frequency_sweep.csv"], capture_output=True, text=True,
                                    check=True).stdout)
    assert fit["curve"].Gg_Pa == cli["fitted"]["Gg_Pa"] and fit["curve"].w == cli["fitted"]["w"]
    assert fit["rms_log10_G"] == cli["fitted_misfit"]["rms_log10_G"]
    df = rh.sweep_frame(data)
    assert list(df.columns) == ["temperature_C", "frequency_Hz", "G_star_Pa", "phase_deg"] and len(df) > 20
    assert rh.sweep_from_frame(df).rows() == data.rows()


def test_prony_fit_recovers_a_two_term_series():
    true = rh.PronySeries([(3e6, 1.0), (1e7, 0.01)])
    omegas = np.logspace(-1, 3, 9)
    pts = {"omega_rad_s": omegas, "storage_Pa": [true.complex_modulus(w).real for w in omegas],
           "loss_Pa": [true.complex_modulus(w).imag for w in omegas]}
    fit = rh.fit_prony(pts, 2)
    assert fit["rms_relative"] < 1e-6
    got = sorted(fit["series"].terms, key=lambda t: -t[1])
    for (g, tau), (g0, tau0) in zip(got, [(3e6, 1.0), (1e7, 0.01)]):
        assert math.isclose(g, g0, rel_tol=1e-4) and math.isclose(tau, tau0, rel_tol=1e-4)


def test_schedule_response_as_a_frame():
    df = rh.respond(rh.Maxwell(E=1e6, eta=1e6), dt=10.0)
    assert list(df.columns) == ["t_s", "strain", "rate_per_s", "stress_Pa"] and df["t_s"].iloc[-1] == 300
