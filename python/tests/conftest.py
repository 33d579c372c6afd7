"""Shared fixtures of the Python tests: where the build, the CLI and the sources are (CTest sets the
environment; see python/CMakeLists.txt), and small decks."""
import os
import pathlib
import subprocess
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("ASBAL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD = pathlib.Path(os.environ.get("ASBAL_BUILD_DIR", SOURCE / "build" / "release"))
CLI = pathlib.Path(os.environ.get("ASBAL_CLI", BUILD / "asbal"))
EXAMPLE1 = SOURCE / "examples" / "example1_150.dat"

# A 150-sphere deck (Example 1's particles and constants) compressed at ${rate} for ${cycles} cycles;
# about 0.1 ms a cycle on this machine.
SWEEP_DECK = """\
* sweep test deck: Example 1's 150 spheres compressed at a rate
START 200 200 200 27 152 0
sweep test
SEED ${seed}
RAD 10 1
RAD 15 2
GEN 50 2 1
GEN 100 1 1
SHE 1E8 1 1 2E6 2E5 2E4 2E2
NO 2E8 1 1 2E6 2E5 2E4 2E2
FRIC 1 1 1 0
COHE 0 1 1 1E5 0.4
DAMP .5 .25 0 0
DENS 1000 1
DENS 1000 2
FRAC 0.05
GRID ${rate} ${rate} ${rate} 0 0 0
C ${cycles}
PR G I S
"""


def write_spec(folder: pathlib.Path, rates, seeds, cycles, name="spec.toml", extra=""):
    (folder / "base.dat").write_text(SWEEP_DECK)
    spec = folder / name
    spec.write_text(f'deck = "base.dat"\nresults = "results"\nseeds = {list(seeds)}\n'
                    f'collect = ["s0", "vma", "coord", "cycle"]\n{extra}\n'
                    f'[parameters]\nrate = {list(rates)}\ncycles = [{cycles}]\n')
    return spec


def python_env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.environ.get("PYTHONPATH", str(BUILD / "python"))
    return env


def sweep_cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "asbal.sweep", *map(str, args)], env=python_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
