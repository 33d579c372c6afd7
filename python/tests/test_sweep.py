"""Sweeps: the results against direct runs of the same decks, the table and figures, bad specs."""
import json
import string
import subprocess

import pytest

import asbal
from asbal.sweep import SpecError, load_spec, run_sweep
from conftest import CLI, SWEEP_DECK, sweep_cli, write_spec


def test_sweep_results_are_the_runs_of_its_decks(tmp):
    spec = write_spec(tmp, rates=[-2e-2, -1e-2], seeds=[1, 2], cycles=300)
    df = run_sweep(spec, workers=2, progress=False)
    assert len(df) == 4 and df["error"].isna().all()
    assert sorted(zip(df["rate"], df["seed"])) == [(-2e-2, 1), (-2e-2, 2), (-1e-2, 1), (-1e-2, 2)]
    # each row: the final measurement of the substituted deck run here, directly
    for _, row in df.iterrows():
        text = string.Template(SWEEP_DECK).substitute(rate=row["rate"], seed=row["seed"], cycles=300)
        m = asbal.run_deck_text(text, "base.dat", out=tmp / "direct").final
        for k in ("s0", "vma", "coord", "cycle"):
            assert row[k] == m[k], k
    assert (df["cycle"] == 300).all()
    results = tmp / "results"
    assert (results / "sweep.csv").exists()
    for q in ("s0", "vma", "coord", "cycle"):
        assert (results / "figures" / f"{q}.png").read_bytes()[:4] == b"\x89PNG"
    # a rerun runs nothing and gives the same table
    first = {p.name: p.stat().st_mtime_ns for p in results.glob("*.json")}
    again = run_sweep(spec, workers=2, progress=False)
    assert again.equals(df)
    assert {p.name: p.stat().st_mtime_ns for p in results.glob("*.json")} == first


@pytest.mark.parametrize("body, key, what", [
    ('[parameters]\nrate = [-1e-2]\ntemperature = [5, 25]\n', "parameters.temperature", "unknown parameter"),
    ('[parameters]\nrate = []\n', "parameters.rate", "non-empty list"),
    ('[parameters]\nrate = "fast"\n', "parameters.rate", "non-empty list"),
    ('[parameters]\nrate = [-1e-2, "fast"]\n', "parameters.rate", "numbers or strings"),
    ('[parameters]\nrate = [true]\n', "parameters.rate", "numbers or strings"),
    ('seeds = [1.5]\n[parameters]\nrate = [-1e-2]\n', "seeds", "integers >= 0"),
    ('collect = ["vma", "stiffness"]\n[parameters]\nrate = [-1e-2]\n', "collect", "unknown measurement"),
    ('workers = 3\n[parameters]\nrate = [-1e-2]\n', "workers", "unknown key"),
    ('[parameters]\nrate = [-1e-2]\ncycles = [-5]\n', "parameters", "does not parse"),
])
def test_bad_spec_named_before_any_task(tmp, body, key, what):
    (tmp / "base.dat").write_text(SWEEP_DECK.replace("${cycles}", "${cycles}"))
    head = 'deck = "base.dat"\nresults = "results"\n'
    if "seeds" not in body:
        head += "seeds = [1]\n"
    if "cycles" not in body:
        body = body.replace("[parameters]\n", "[parameters]\ncycles = [10]\n")
    spec = tmp / "bad.toml"
    spec.write_text(head + body)
    with pytest.raises(SpecError) as err:
        run_sweep(spec, workers=1, progress=False)
    msg = str(err.value)
    assert msg.startswith(f"{spec}: {key}:") and what in msg, msg
    assert not (tmp / "results").exists()  # nothing started
    p = sweep_cli(spec, "--workers", "1")
    out, errs = p.communicate(timeout=60)
    assert p.returncode == 2 and errs.strip() == f"asbal sweep: error: {msg}"
    cli = subprocess.run([CLI, "sweep", spec, "--check"], capture_output=True, text=True, timeout=60)
    assert cli.returncode == 2 and cli.stderr.strip() == f"asbal sweep: error: {msg}"


def test_json_spec_and_missing_placeholder(tmp):
    (tmp / "base.dat").write_text(SWEEP_DECK)
    spec = tmp / "s.json"
    spec.write_text(json.dumps({"deck": "base.dat", "parameters": {"rate": [-1e-2], "cycles": [10]}}))
    with pytest.raises(SpecError, match=r"s\.json: parameters: .*base\.dat:4 uses \$\{seed\}, which has no values"):
        load_spec(spec)
    spec.write_text("{\"deck\": \"base.dat\",")
    with pytest.raises(SpecError, match=r"s\.json: not valid JSON"):
        load_spec(spec)
    spec.write_text(json.dumps({"deck": "nothere.dat"}))
    with pytest.raises(SpecError, match=r"s\.json: deck: cannot read"):
        load_spec(spec)
    spec.write_text(json.dumps({"deck": "base.dat", "seeds": [3], "parameters": {"rate": [-1e-2], "cycles": [10]}}))
    s = load_spec(spec)
    assert len(s.tasks) == 1 and s.tasks[0].params == {"rate": -1e-2, "cycles": 10, "seed": 3}
