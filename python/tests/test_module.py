"""The module against the CLI and against itself: decks, the engine API, arrays, errors, the GIL."""
import subprocess
import threading

import numpy as np
import pytest

import asbal
from conftest import CLI, EXAMPLE1


def test_import_from_the_build_tree():
    assert asbal.Engine and asbal.run_deck and asbal.rheology.Burgers
    assert "vma" in asbal.units() and asbal.units()["s0"] == "Pa"


def test_example1_csv_byte_identical_to_asbal_run(tmp):
    subprocess.run([CLI, "run", EXAMPLE1, "--out", tmp / "cli", "-q"], check=True, capture_output=True)
    r = asbal.run_deck(EXAMPLE1, out=tmp / "py")
    cli_csv = (tmp / "cli" / "example1_150.csv").read_bytes()
    assert (tmp / "py" / "example1_150.csv").read_bytes() == cli_csv
    assert (tmp / "py" / "example1_150.out").read_bytes() == (tmp / "cli" / "example1_150.out").read_bytes()
    df = r.series()
    assert len(df) == r.csv_rows > 10
    # the final measurement is the CSV's last row, value for value
    last = df.iloc[-1]
    for k in ("cycle", "s0", "vma", "coord", "e11", "n_type2"):
        assert r.final[k] == last[k], k


def _example1_by_engine(threads=1):
    """Example 1's first lines (START .. the first CYCLE 200) through the Engine methods."""
    e = asbal.Engine(200, 200, 200, 27, 152)
    e.set_threads(threads)
    e.radius(10, 1)
    e.radius(15, 2)
    e.generate(50, 2, 1)
    e.generate(100, 1, 1)
    e.shear(1e8, 1, 1, 2e6, 2e5, 2e4, 2e2)
    e.normal(2e8, 1, 1, 2e6, 2e5, 2e4, 2e2)
    e.friction(1, 1, 1, 0)
    e.cohesion(0, 1, 1, 1e5, 0.4)
    e.damping(0.5, 0.25, 0, 0)
    e.density(1000, 1)
    e.density(1000, 2)
    e.fraction(0.05)
    e.grid(-2e-2, -2e-2, -2e-2, 0, 0, 0)
    e.cycle(200)
    return e


def test_engine_methods_give_the_deck_run(tmp):
    deck = EXAMPLE1.read_text().splitlines()
    # the same commands as a deck: Example 1 up to its first PRINT
    head = []
    for line in deck:
        head.append(line)
        if line.startswith("PR G I S"):
            break
    r = asbal.run_deck_text("\n".join(head) + "\nSTOP\n", "head.dat", out=tmp)
    m = _example1_by_engine().measure()
    first = r.series().iloc[0]
    assert first["cycle"] == 200
    for k in ("s11", "s22", "s33", "vma", "coord", "n_type1", "n_type2", "ke", "time"):
        assert m[k] == first[k], k  # bitwise: the same calls in the same order


def test_particle_arrays_views_and_copies():
    e = _example1_by_engine()
    p = e.particles()
    assert p["pos"].shape == (150, 3) and p["radius"].shape == (150,) and p["size_type"].dtype == np.int8
    assert not p["pos"].flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        p["pos"][0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        p["radius"][:] = 0
    before = p["pos"].copy()
    c = e.particles(copy=True)
    assert c["pos"].flags.writeable
    c["pos"][0, 0] = -1.0  # a copy: the engine does not see it
    e.cycle(50)
    assert not np.array_equal(p["pos"], before)          # the view is live
    assert np.array_equal(p["pos"], e.particles(copy=True)["pos"])
    assert c["pos"][0, 0] == -1.0 and e.particles()["pos"][0, 0] >= 0
    # radii as given: 50 of 15, 100 of 10; masses 4/3 π r³ ρ
    assert sorted(set(p["radius"])) == [10.0, 15.0] and (p["radius"] == 15).sum() == 50
    np.testing.assert_allclose(p["mass"], 1000 * 4 / 3 * np.pi * p["radius"] ** 3, rtol=1e-15)


def test_views_keep_the_engine_and_block_moves():
    e = asbal.Engine(100, 100, 100, 1, 20)
    e.radius(5, 1)
    e.density(1, 1)
    e.generate(5, 1, 1)
    v = e.particles()["pos"]
    with pytest.raises(RuntimeError, match="1 view"):
        e.generate(5, 1, 1)
    with pytest.raises(RuntimeError, match="view"):
        e.create(50, 50, 50, 1, 1)
    del e  # the view keeps the engine alive
    assert v.shape == (5, 3) and np.all((v >= 0) & (v < 100))
    e = asbal.Engine(100, 100, 100, 1, 20)
    e.radius(5, 1)
    e.generate(2, 1, 1)
    e.particles()  # views dropped at once
    e.generate(2, 1, 1)
    assert e.particle_count == 4


def test_contacts_and_frames():
    e = _example1_by_engine()
    c = e.contacts()
    n = e.contact_count
    assert n > 0 and c["a"].shape == (n,) and c["normal"].shape == (n, 3)
    assert np.all(c["a"] < c["b"])
    np.testing.assert_allclose(np.linalg.norm(c["normal"], axis=1), 1.0, rtol=1e-12)
    m = e.measure()
    assert (c["type"] == 1).sum() == m["n_type1"] and (c["type"] == 2).sum() == m["n_type2"]
    assert len(e.particle_frame()) == 150 and list(e.contact_frame().columns)[:2] == ["a", "b"]


def test_errors_carry_the_cli_messages(tmp):
    bad = tmp / "bad.dat"
    bad.write_text("START 100 100 100 1 10 0\ntitle\nRAD 5 7\nCYCLE -3\n")
    cli = subprocess.run([CLI, "run", bad, "--out", tmp], capture_output=True, text=True)
    assert cli.returncode != 0
    with pytest.raises(asbal.DeckError) as err:
        asbal.run_deck(bad, out=tmp)
    assert cli.stderr.strip() == f"asbal: error: {err.value}"
    assert [line for line, _ in err.value.errors] == [3, 4]
    e = asbal.Engine(100, 100, 100, 1, 10)
    with pytest.raises(ValueError, match=r"^RADIUS: argument 'isize': expected a size type 1-5, got '7'$"):
        e.radius(5, 7)
    with pytest.raises(ValueError, match="CYCLE: argument 'n'"):
        e.cycle(-1)
    with pytest.raises(ValueError, match="FIX: argument 'ix': expected 0 or 1"):
        e.fix(2, 0, 0, 0, 0, 0, "ALL")
    with pytest.raises(ValueError, match="BINDER: argument"):
        e.binder("implicit")
    with pytest.raises(RuntimeError, match="time step is undefined"):
        e.cycle(1)


def test_numerical_error_names_cycle_and_particle(tmp):
    e = asbal.Engine(100, 100, 100, 1, 2)
    e.radius(10, 1)
    e.density(1, 1)
    e.normal(1e8, 1, 1, 1, 1, 1, 1)
    e.create(50, 50, 50, 1, 1)
    e.create(69, 50, 50, 1, 1)
    e.set_velocity(0, (1e9, 0, 0), (0, 0, 0))
    with pytest.raises(asbal.NumericalError) as err:
        e.cycle(10)
    assert err.value.cycle >= 1 and err.value.particle in (0, 1)
    assert f"cycle {err.value.cycle}" in str(err.value)


def test_gil_released_while_cycles_run():
    e = _example1_by_engine()
    e.grid(0, 0, 0, 0, 0, 0)
    ticks = 0
    t = threading.Thread(target=e.cycle, args=(3000,))
    t.start()
    while t.is_alive():
        ticks += 1
    t.join()
    # held, the main thread would not run at all until cycle() returns
    assert ticks > 1000


def test_serialize_continues_bitwise():
    e = _example1_by_engine()
    f = asbal.Engine.deserialize(e.serialize())
    g = e.copy()
    for x in (e, f, g):
        x.cycle(100)
    assert e.measure() == f.measure() == g.measure()


def test_docs_reference_is_the_docstrings():
    import sys

    from conftest import SOURCE

    r = subprocess.run([sys.executable, SOURCE / "scripts" / "python_api_doc.py", "--check"], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
