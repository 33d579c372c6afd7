"""asbal.temperature: the deck's temperature computation from Python, against the rheology toolkit and a deck."""
import math

import pytest

import asbal
from asbal import rheology as rh
from asbal import temperature as tp
from conftest import SOURCE

SWEEP = str(SOURCE / "data" / "aab1_frequency_sweep.csv")
MODEL = str(SOURCE / "data" / "aab1_binder_model.json")


def test_isotherms_give_the_2pm_fit_as_burgers():
    b = tp.Binder.isotherms(SWEEP)
    sweep = rh.SweepData.read(SWEEP)
    om, st, lo = zip(*sweep.extensional(25.0))
    want = rh.to_burgers(rh.prony_to_two_parallel_maxwell(rh.fit_prony_exact2(om, st, lo), "pace"))
    got = b.burgers_at(25.0)
    assert (got.E1, got.eta1, got.E2, got.eta2) == (want.E1, want.eta1, want.E2, want.eta2)
    assert tp.dissertation_burgers(sweep, 25.0).eta2 == want.eta2
    assert math.isclose(got.E1, 8.72e8, rel_tol=0.01)  # Table 4.2
    with pytest.raises(ValueError, match="no isotherm at 20"):
        b.burgers_at(20.0)


def test_prony_times_shift_by_the_models_law():
    b = tp.Binder.model(MODEL)
    assert b.is_prony and b.reference_C == 25.0
    ref, at5 = b.prony_at(25.0).terms, b.prony_at(5.0).terms
    a = 10 ** b.log_shift(5.0)
    assert math.isclose(b.log_shift(5.0), 3.0307623951134315, rel_tol=1e-15)  # the file's free shift at 5 °C
    for (g0, t0), (g, t) in zip(ref, at5):
        assert g == g0 and math.isclose(t / t0, a, rel_tol=1e-12)
    b.mastic = 2.0
    assert b.prony_at(25.0).terms[0][0] == 2 * ref[0][0]
    p = tp.prony_binder(b.prony_at(25.0), 0.5)
    assert p["n"] == len(ref) and p["k"][3] == ref[3][0] and p["k_inf"] == 0.0
    with pytest.raises(ValueError, match="outside"):
        b.prony_at(40.0)


def test_cohesion_and_expansion_laws():
    c = tp.CohesionLaw(1e5, 25.0, 10.0)
    assert [c.at(t) for t in (5, 15, 25, 35)] == [1e7, 1e6, 1e5, 1e4]
    x = tp.ExpansionLaw(14.4e-6, 25.0)
    assert x.radius(10.0, 5.0) == 10.0 * (1 + 14.4e-6 * (5.0 - 25.0))
    assert tp.ExpansionLaw(14.4e-6, 25.0, 6).radius(10.0, 35.0) == 10.00144
    with pytest.raises(ValueError, match="alpha"):
        tp.ExpansionLaw(1.0, 25.0)
    with pytest.raises(ValueError, match="decade"):
        tp.CohesionLaw(1e5, 25.0, 0.1)


def _twelve_spheres(binder):
    """A 12-sphere deck's set-up with Burgers constants `binder` (E1 L1 E2 L2), as deck text and as an Engine."""
    b = " ".join(f"{v:G}" for v in binder)
    deck = (f"START 40 40 40 8 20 0\nt\nRAD 5 1\nGEN 12 1 1\nNO 2E8 1 1 {b}\nSH 1E8 1 1 {b}\n"
            "FRIC 0.5 1 1 0\nCOHE 0 1 1 1E5 0.4\nDAMP .5 .25 0 0\nDENS 1000 1\nFRAC 0.05\nGRID -2E-2 -2E-2 -2E-2 0 0 0\n")
    e = asbal.Engine(40, 40, 40, 8, 20)
    e.radius(5, 1)
    e.generate(12, 1, 1)
    e.normal(2e8, 1, 1, *binder)
    e.shear(1e8, 1, 1, *binder)
    e.friction(0.5, 1, 1, 0)
    e.cohesion(0, 1, 1, 1e5, 0.4)
    e.damping(0.5, 0.25, 0, 0)
    e.density(1000, 1)
    e.fraction(0.05)
    e.grid(-2e-2, -2e-2, -2e-2, 0, 0, 0)
    return deck, e


def test_set_burgers_on_an_engine_runs_as_the_deck(tmp_path):
    deck, e = _twelve_spheres((2e6, 2e5, 2e4, 2e2))
    from_deck = asbal.run_deck_text(deck + f"ISOTHERMS {SWEEP} 1 1 LN=1 LS=1\nTEMPERATURE 15\nC 200\n",
                                    out=tmp_path)
    tp.set_burgers(e, 2e8, 1e8, 1, 1, tp.Binder.isotherms(SWEEP), 15.0)
    e.cycle(200)
    assert e.measure()["s0"] == from_deck.final["s0"]


def test_set_prony_on_an_engine_runs_as_the_deck(tmp_path):
    deck, e = _twelve_spheres((0, 0, 0, 0))
    from_deck = asbal.run_deck_text(deck + f"BMODEL {MODEL} 1 1 LN=1E-3 LS=5E-4\nTEMPERATURE 15\nC 200\n",
                                    out=tmp_path)
    tp.set_prony(e, 1, 1, tp.Binder.model(MODEL), 15.0, ln=1e-3, ls=5e-4)
    e.cycle(200)
    m = e.measure()
    assert m["n_type2"] > 0 and m["s0"] != 0
    assert m["s0"] == from_deck.final["s0"]  # bitwise: the same element, set the same way
    with pytest.raises(ValueError, match="at most 32"):
        e.binder_prony(1, 1, {"k": [1.0] * 33, "tau": [1.0] * 33}, {})
    with pytest.raises(ValueError, match="PRONY"):
        e.binder_prony(1, 1, {"k": [-1.0], "tau": [1.0]}, {})
