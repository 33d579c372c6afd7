"""Sweeps under faults, on loopback: a worker process killed mid-task, a sweep interrupted and run again."""
import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

from conftest import python_env, sweep_cli, write_spec

CYCLES = 8000  # about a second a task on this machine


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait(cond, timeout, what):
    t0 = time.monotonic()
    while not cond():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def _results(folder):
    return sorted(p for p in folder.glob("*.json"))


@pytest.fixture
def cluster():
    """A Dask scheduler and two worker processes (no nanny: a killed worker stays dead) on 127.0.0.1."""
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = python_env()
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                               "--port", str(port), "--no-dashboard", "--no-show"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        from distributed import Client

        workers = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", addr, "--nthreads", "1",
                                     "--no-nanny", "--no-dashboard", "--host", "127.0.0.1"], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for _ in range(2)]
        procs += workers
        with Client(addr, timeout=30) as c:
            c.wait_for_workers(2, timeout=60)
        yield addr, workers
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()


def test_worker_killed_mid_sweep_loses_only_its_task(tmp, cluster):
    addr, (victim, survivor) = cluster
    spec = write_spec(tmp, rates=[-1e-3, -2e-3, -3e-3], seeds=[1, 2], cycles=CYCLES)
    driver = sweep_cli(spec, "--scheduler", addr)
    runs = tmp / "results" / "runs"
    # kill the victim while it runs a task (its scratch folder, named with its pid, exists)
    mark = f".tmp-{socket.gethostname()}-{victim.pid}"
    _wait(lambda: runs.is_dir() and any(p.name.endswith(mark) for p in runs.iterdir()), 60, "the victim's task")
    killed_task = next(p.name[: -len(mark)] for p in runs.iterdir() if p.name.endswith(mark))
    victim.send_signal(signal.SIGKILL)
    victim.wait(timeout=10)
    out, err = driver.communicate(timeout=120)
    assert driver.returncode == 0, err
    files = _results(tmp / "results")
    assert len(files) == 6 and len({f.name for f in files}) == 6
    assert sorted(p.name for p in runs.iterdir()) == sorted(f.stem for f in files)  # no scratch left, none twice
    assert not [p for p in (tmp / "results").iterdir() if ".tmp-" in p.name]
    done = {f.stem: json.loads(f.read_text()) for f in files}
    assert done[killed_task]["pid"] == survivor.pid and done[killed_task]["error"] is None
    assert all(r["values"]["cycle"] == CYCLES for r in done.values())


def test_interrupted_sweep_restarts_without_rerunning(tmp):
    spec = write_spec(tmp, rates=[-1e-3, -2e-3, -3e-3, -4e-3], seeds=[1, 2], cycles=CYCLES)
    results = tmp / "results"
    driver = sweep_cli(spec, "--workers", "2")
    _wait(lambda: len(_results(results)) >= 2, 120, "two finished tasks")
    driver.send_signal(signal.SIGINT)
    driver.communicate(timeout=60)
    assert driver.returncode != 0
    before = {f.name: (f.stat().st_ino, f.stat().st_mtime_ns, f.read_bytes()) for f in _results(results)}
    assert 2 <= len(before) < 8, "the sweep was to be interrupted before its end"
    again = sweep_cli(spec, "--workers", "2")
    out, err = again.communicate(timeout=120)
    assert again.returncode == 0, err
    assert f"8 tasks, {len(before)} done before, {8 - len(before)} to run" in err
    after = _results(results)
    assert len(after) == 8
    for f in after:
        if f.name in before:
            assert (f.stat().st_ino, f.stat().st_mtime_ns, f.read_bytes()) == before[f.name]
    assert not [p for p in results.rglob("*") if ".tmp-" in p.name]
    assert os.path.exists(results / "sweep.csv")
