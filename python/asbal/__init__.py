"""asbal: discrete-element simulation of hot mix asphalt, from Python.

The compiled library (asbal._core) with a thin Python layer:

- run_deck / run_deck_text: run an ASBAL deck exactly as ``asbal run`` does (the same files, byte for
  byte); the result's ``series()`` is the run's CSV as a pandas DataFrame.
- Engine: the discrete-element engine; the deck's commands are its methods (same names, arguments
  in the deck's order, same checks). ``particles()`` gives numpy views (read-only) or copies,
  ``contacts()`` numpy copies, ``measure()`` a dict; ``particle_frame()`` / ``contact_frame()`` the
  same as DataFrames.
- asbal.rheology: viscoelastic elements, shift laws, master curves, Prony / two-Maxwell / Burgers.
- asbal.sweep: parameter sweeps on Dask (``python3 -m asbal.sweep SPEC``).

Errors are Python exceptions carrying the messages of the CLI: DeckError (a ValueError) for a
malformed deck, NumericalError (a RuntimeError) from the engine's guards, ValueError for a bad
argument, RuntimeError for a failed run. See docs/python.md.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

from ._core import (  # noqa: F401  (re-exported)
    DEFAULT_SEED,
    DeckError,
    Engine,
    NumericalError,
    check_deck,
    check_deck_text,
    csv_columns,
)
from . import _core
from . import rheology  # noqa: F401

__all__ = [
    "DEFAULT_SEED", "DeckError", "Engine", "NumericalError", "RunResult", "check_deck", "check_deck_text",
    "csv_columns", "read_csv", "rheology", "run_deck", "run_deck_text", "units",
]


@dataclass
class RunResult:
    """What a deck run wrote: ``final`` (the last measurement as a dict, None without START), ``csv``
    (the path of NAME.csv), ``files`` (every output), ``csv_rows``, ``plot_pages``, ``vtk_snapshots``,
    ``seconds`` (wall clock)."""

    final: dict | None
    csv: str
    files: list = field(default_factory=list)
    csv_rows: int = 0
    plot_pages: int = 0
    vtk_snapshots: int = 0
    seconds: float = 0.0

    def series(self):
        """The run's time series (NAME.csv) as a pandas DataFrame; units in ``asbal.units()``."""
        return read_csv(self.csv)


def run_deck(path: str | os.PathLike, out: str | os.PathLike = ".", name: str = "", threads: int = 0) -> RunResult:
    """Run a deck file as ``asbal run PATH --out OUT``: the same outputs, byte for byte.

    name: NAME of the outputs (default: the deck's file stem); threads: engine threads (0: the
    engine's default; results do not depend on it). Raises DeckError / RuntimeError with the CLI's
    messages. The GIL is released while the deck runs."""
    return RunResult(**_core.run_deck(os.fspath(path), os.fspath(out), name, threads))


def run_deck_text(text: str, file_name: str = "deck.dat", out: str | os.PathLike = ".", name: str = "",
                  threads: int = 0) -> RunResult:
    """Run a deck given as text; ``file_name`` is what messages name and the default NAME."""
    return RunResult(**_core.run_deck_text(text, file_name, os.fspath(out), name, threads))


def units() -> dict:
    """The unit of every CSV column / measurement key (the dissertation decks' units: mm, s, Pa)."""
    u = {name: unit for name, unit, _ in csv_columns()}
    u["shear_step"] = "mm"
    return u


def read_csv(path: str | os.PathLike):
    """A run's NAME.csv as a pandas DataFrame."""
    import pandas as pd

    return pd.read_csv(path, float_precision="round_trip")  # every value exactly as written


def _particle_frame(self: Engine):
    """The particles as a pandas DataFrame (a copy): x y z, vx vy vz, wx wy wz, fx fy fz, radius,
    mass, size_type, surf_type, fixed; one row per particle (index = particle index, 0-based)."""
    import pandas as pd

    p = self.particles(copy=True)
    cols = {}
    for key, names in (("pos", "xyz"), ("vel", ("vx", "vy", "vz")), ("spin", ("wx", "wy", "wz")),
                       ("force", ("fx", "fy", "fz"))):
        for k, n in enumerate(names):
            cols[n] = p[key][:, k]
    for key in ("radius", "mass", "size_type", "surf_type", "fixed"):
        cols[key] = p[key]
    return pd.DataFrame(cols)


def _contact_frame(self: Engine):
    """The contacts as a pandas DataFrame: a, b, nx ny nz, gap, fn, fsx fsy fsz, type (0 none,
    1 Type I, 2 Type II), sliding."""
    import pandas as pd

    c = self.contacts()
    cols = {"a": c["a"], "b": c["b"]}
    for k, n in enumerate(("nx", "ny", "nz")):
        cols[n] = c["normal"][:, k]
    cols["gap"], cols["fn"] = c["gap"], c["fn"]
    for k, n in enumerate(("fsx", "fsy", "fsz")):
        cols[n] = c["fs"][:, k]
    cols["type"], cols["sliding"] = c["type"], c["sliding"]
    return pd.DataFrame(cols)


Engine.particle_frame = _particle_frame
Engine.contact_frame = _contact_frame
