"""The binder, its cohesion and the radii at a temperature (docs/model.md §10): what the deck's BMODEL,
ISOTHERMS, COHLAW, EXPANSION and TEMPERATURE compute (docs/deck.md, "Temperature"), for scripts that
set an Engine themselves. Pa, Pa·s, s, °C.

Binder.model(path) / Binder.isotherms(path): burgers_at(T), prony_at(T), log_shift(T);
dissertation_burgers(sweep, T); prony_binder(series, factor); CohesionLaw(acoh, Tref, decade).at(T);
ExpansionLaw(alpha, Tref).radius(r, T); set_burgers / set_prony: a binder at T on an Engine's pair.
"""
from __future__ import annotations

from ._core import temperature as _t

Binder = _t.Binder
CohesionLaw = _t.CohesionLaw
ExpansionLaw = _t.ExpansionLaw
dissertation_burgers = _t.dissertation_burgers
prony_binder = _t.prony_binder
min_C = _t.min_C
max_C = _t.max_C


def set_burgers(engine, kn: float, ks: float, isurf: int, jsurf: int, binder, T_C: float, ln: float = 1.0,
                ls: float = 1.0) -> None:
    """NORMAL kn and SHEAR ks of the pair with `binder`'s Burgers element at T as the binder: what TEMPERATURE
    sets in CONSTANTS AS-GIVEN with LN=ln LS=ls (contact constant = modulus × length)."""
    b = binder.burgers_at(T_C)
    engine.normal(kn, isurf, jsurf, b.E1 * ln, b.eta1 * ln, b.E2 * ln, b.eta2 * ln)
    engine.shear(ks, isurf, jsurf, b.E1 * ls, b.eta1 * ls, b.E2 * ls, b.eta2 * ls)


def set_prony(engine, isurf: int, jsurf: int, binder, T_C: float, ln: float = 1.0, ls: float = 1.0) -> None:
    """The pair's binder as `binder`'s Prony series at T (times x a(T)), what TEMPERATURE sets from a Prony
    BMODEL: with CONSTANTS FILM leave ln = ls = 1 (the engine scales the moduli by A_pap/Lmin, /3 in shear);
    in CONSTANTS AS-GIVEN the contact constants are modulus x ln (normal), x ls (shear)."""
    series = binder.prony_at(T_C)
    engine.binder_prony(isurf, jsurf, prony_binder(series, ln), prony_binder(series, ls))
