"""Parameter sweeps on Dask distributed: ``python3 -m asbal.sweep SPEC [--scheduler tcp://HOST:PORT]``.

Every combination of the spec's parameters (asbal.sweep_spec) is a task. Tasks run on a local
cluster (one worker process per core) or on an existing Dask scheduler. Each task writes its result
as its own file, RESULTS/ID.json, and the run's outputs as RESULTS/runs/ID/ (temporary names, then
rename), so a rerun skips what is done and a worker lost mid-sweep loses only its running task,
which Dask runs again elsewhere. At the end: RESULTS/sweep.csv (one row per task), the same table as
a DataFrame (run_sweep's value) and RESULTS/figures/*.png.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import socket
import sys
import time

from .sweep_spec import Sweep, SpecError, Task, load_spec

__all__ = ["SpecError", "load_spec", "run_sweep", "run_task", "table", "figures", "main"]


def _result_path(results: str, task_id: str) -> str:
    return os.path.join(results, task_id + ".json")


def _temp_suffix() -> str:
    return f".tmp-{socket.gethostname()}-{os.getpid()}"


def run_task(task: Task, results: str) -> dict:
    """Run one task (on a worker): its deck into RESULTS/runs/ID/, its result into RESULTS/ID.json."""
    from . import run_deck_text

    final_path = _result_path(results, task.id)
    if os.path.exists(final_path):  # done already (by an earlier sweep, or a copy of this task)
        with open(final_path, encoding="utf-8") as f:
            return json.load(f)
    runs = os.path.join(results, "runs")
    os.makedirs(runs, exist_ok=True)
    scratch = os.path.join(runs, task.id + _temp_suffix())
    shutil.rmtree(scratch, ignore_errors=True)
    t0 = time.perf_counter()
    result = {"task": task.id, "params": task.params, "host": socket.gethostname(), "pid": os.getpid()}
    try:
        r = run_deck_text(task.deck_text, task.deck_name, scratch, os.path.splitext(task.deck_name)[0], task.threads)
        result["values"] = {k: r.final[k] for k in task.collect} if r.final else {}
        result["error"] = None
    except (RuntimeError, ValueError) as e:  # the run failed: recorded, the sweep goes on
        result["values"] = {}
        result["error"] = str(e)
    result["seconds"] = time.perf_counter() - t0
    done = os.path.join(runs, task.id)
    shutil.rmtree(done, ignore_errors=True)  # left by an attempt lost between its two renames
    if os.path.isdir(scratch):
        try:
            os.replace(scratch, done)
        except OSError:  # a copy of this task (Dask may run one twice) got there first: the same run
            shutil.rmtree(scratch, ignore_errors=True)
    tmp = final_path + _temp_suffix()
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=1)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, final_path)
    return result


class _Progress:
    """A progress bar on stderr (one line per task when stderr is not a terminal)."""

    def __init__(self, total: int, skipped: int, enabled: bool):
        self.total, self.skipped, self.done, self.enabled = total, skipped, 0, enabled
        self.tty = sys.stderr.isatty()
        self.t0 = time.perf_counter()

    def update(self, result: dict) -> None:
        self.done += 1
        if not self.enabled:
            return
        n = self.skipped + self.done
        secs = time.perf_counter() - self.t0
        left = secs / self.done * (self.total - n) if self.done else 0
        fail = "  FAILED" if result.get("error") else ""
        if self.tty:
            width = 30
            bar = "#" * (width * n // max(self.total, 1))
            sys.stderr.write(f"\r  [{bar:<{width}}] {n}/{self.total} tasks  {secs:.0f} s, about {left:.0f} s left ")
            if n == self.total:
                sys.stderr.write("\n")
        else:
            sys.stderr.write(f"  [{n}/{self.total}] {result['task']}  {result['seconds']:.1f} s{fail}\n")
        sys.stderr.flush()


def _client(scheduler: str | None, workers: int | None):
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    import logging

    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _clean_temporaries(results: str) -> None:
    for d in (results, os.path.join(results, "runs")):
        if not os.path.isdir(d):
            continue
        for n in os.listdir(d):
            if ".tmp-" in n:
                p = os.path.join(d, n)
                shutil.rmtree(p, ignore_errors=True) if os.path.isdir(p) else os.remove(p)


def table(sweep: Sweep):
    """The sweep's results as a DataFrame, one row per finished task in task order: task, the
    parameters (and seed), the collected measurements, seconds, error."""
    import pandas as pd

    rows = []
    for t in sweep.tasks:
        p = _result_path(sweep.results, t.id)
        if not os.path.exists(p):
            continue
        with open(p, encoding="utf-8") as f:
            r = json.load(f)
        rows.append({"task": t.id, **t.params, **{k: r["values"].get(k) for k in sweep.collect},
                     "seconds": r["seconds"], "error": r["error"]})
    columns = ["task", *sweep.parameters, *(["seed"] if sweep.seeds else []), *sweep.collect, "seconds", "error"]
    return pd.DataFrame(rows, columns=columns)


def figures(sweep: Sweep, df) -> list:
    """One PNG per collected measurement against the first parameter (one line per combination of the
    others, the mean over seeds; each seed a point). Returns the files written."""
    from matplotlib.figure import Figure  # no pyplot: the caller's backend stays as it is (Agg draws the PNGs)

    from . import units

    params = list(sweep.parameters) or (["seed"] if sweep.seeds else [])
    if not params or df.empty:
        return []
    x, others = params[0], params[1:]
    u = units()
    out = os.path.join(sweep.results, "figures")
    os.makedirs(out, exist_ok=True)
    ok = df[df["error"].isna()]
    files = []
    for q in sweep.collect:
        fig = Figure(figsize=(6, 4))
        ax = fig.subplots()
        groups = ok.groupby(others if len(others) > 1 else others[0], sort=False) if others else [((), ok)]
        for key, g in groups:
            key = key if isinstance(key, tuple) else (key,)
            label = ", ".join(f"{k}={v}" for k, v in zip(others, key)) or None
            mean = g.groupby(x, sort=True)[q].mean()
            (line,) = ax.plot(mean.index, mean.values, marker="o", label=label)
            if sweep.seeds and x != "seed":
                ax.plot(g[x], g[q], ".", color=line.get_color(), alpha=0.5)
        ax.set_xlabel(x)
        ax.set_ylabel(f"{q} ({u.get(q, '-')})")
        ax.set_title(f"{sweep.name}: {q} at the end of each run")
        if others:
            ax.legend(fontsize="small")
        fig.tight_layout()
        path = os.path.join(out, f"{q}.png")
        tmp = path + _temp_suffix() + ".png"
        fig.savefig(tmp, dpi=100)
        os.replace(tmp, path)
        files.append(path)
    return files


def run_sweep(spec: str | os.PathLike, scheduler: str | None = None, workers: int | None = None,
              results: str | None = None, progress: bool = True, retry_failed: bool = False, plots: bool = True):
    """Run a sweep; returns its table as a DataFrame (also written to RESULTS/sweep.csv).

    scheduler: "tcp://HOST:PORT" of a running Dask scheduler (default: a local cluster of ``workers``
    processes, one per core). Finished tasks (RESULTS/ID.json) are not run again; failed ones are
    run again only with retry_failed. The spec is checked whole first (SpecError)."""
    sweep = load_spec(spec, results)
    os.makedirs(sweep.results, exist_ok=True)
    todo = []
    for t in sweep.tasks:
        p = _result_path(sweep.results, t.id)
        if os.path.exists(p):
            if not retry_failed:
                continue
            with open(p, encoding="utf-8") as f:
                if json.load(f).get("error") is None:
                    continue
            os.remove(p)
        todo.append(t)
    skipped = len(sweep.tasks) - len(todo)
    if progress:
        where = scheduler or f"a local cluster of {workers or os.cpu_count()} workers"
        print(f"sweep {sweep.name}: {len(sweep.tasks)} tasks, {skipped} done before, {len(todo)} to run on {where}",
              file=sys.stderr)
    if todo:
        from distributed import as_completed

        client, cluster = _client(scheduler, workers)
        try:
            bar = _Progress(len(sweep.tasks), skipped, progress)
            futures = [client.submit(run_task, t, sweep.results, key=f"asbal-{sweep.name}-{t.id}", pure=False)
                       for t in todo]
            for f in as_completed(futures):
                bar.update(f.result())
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    _clean_temporaries(sweep.results)
    df = table(sweep)
    csv = os.path.join(sweep.results, "sweep.csv")
    df.to_csv(csv + _temp_suffix(), index=False)
    os.replace(csv + _temp_suffix(), csv)
    if plots:
        figures(sweep, df)
    failed = int(df["error"].notna().sum())
    if progress:
        print(f"sweep {sweep.name}: {len(df)} results in {csv}" + (f", {failed} FAILED" if failed else ""),
              file=sys.stderr)
    return df


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m asbal.sweep", description=__doc__.split("\n\n")[0])
    ap.add_argument("spec", help="the sweep spec (.toml or .json)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler, tcp://HOST:PORT (default: a local "
                                        "cluster)")
    ap.add_argument("--workers", type=int, help="worker processes of the local cluster (default: one per core)")
    ap.add_argument("--results", help="the results folder (default: the spec's)")
    ap.add_argument("--check", action="store_true", help="check the spec and list the tasks; run nothing")
    ap.add_argument("--retry-failed", action="store_true", help="run failed tasks again")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    if a.workers is not None and not 1 <= a.workers <= 1024:
        ap.error("--workers: expected 1..1024")
    try:
        if a.check:
            s = load_spec(a.spec, a.results)
            for t in s.tasks:
                print(t.id)
            print(f"{a.spec}: {len(s.tasks)} tasks, results in {s.results}", file=sys.stderr)
            return 0
        df = run_sweep(a.spec, a.scheduler, a.workers, a.results, progress=not a.quiet, retry_failed=a.retry_failed)
    except SpecError as e:
        print(f"asbal sweep: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("\nasbal sweep: interrupted; the finished tasks' results are kept, and running the sweep again "
              "runs only the others", file=sys.stderr)
        return 130
    return 1 if df["error"].notna().any() else 0


if __name__ == "__main__":
    sys.exit(main())
