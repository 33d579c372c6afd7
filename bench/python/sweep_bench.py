"""Benchmark: a sweep of 8 runs on a local Dask cluster of 2 workers against the same 8 runs one after
another in one process (each run single-threaded in both), wall clock, cluster start included.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/sweep_bench.py [--hold N] [--repeats R]

The runs: sweep_base.dat (150 spheres) at 2 compression rates x 4 seeds, held for --hold cycles.
Prints both times, their ratio and the load average around them (figures in docs/performance.md).
"""
import argparse
import os
import shutil
import tempfile
import time

import asbal
from asbal.sweep import load_spec, run_sweep

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hold", type=int, default=200000, help="cycles each run holds the cell (default 200000)")
    ap.add_argument("--repeats", type=int, default=1, help="serial / sweep pairs, alternating (default 1)")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="asbal-sweep-bench-")
    try:
        shutil.copy(os.path.join(HERE, "sweep_base.dat"), work)
        spec = os.path.join(work, "bench.toml")
        with open(spec, "w") as f:
            f.write('deck = "sweep_base.dat"\nseeds = [1, 2, 3, 4]\ncollect = ["s0", "coord", "cycle"]\n'
                    f'[parameters]\nrate = [-2e-2, -1e-2]\nhold = [{a.hold}]\n')
        tasks = load_spec(spec).tasks
        print(f"{len(tasks)} runs of {1000 + a.hold} cycles, 150 spheres; load average before: "
              f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
        ratios = []
        for rep in range(a.repeats):
            t0 = time.perf_counter()
            serial = {}
            for t in tasks:
                r = asbal.run_deck_text(t.deck_text, t.deck_name, os.path.join(work, "serial"), threads=1)
                serial[t.id] = r.final
            t_serial = time.perf_counter() - t0
            results = os.path.join(work, f"results-{rep}")
            t0 = time.perf_counter()
            df = run_sweep(spec, workers=a.workers, results=results, progress=False, plots=False)
            t_sweep = time.perf_counter() - t0
            for _, row in df.iterrows():  # the same runs: the same numbers
                assert all(row[k] == serial[row["task"]][k] for k in ("s0", "coord", "cycle")), row["task"]
            busy = df["seconds"].sum()
            ratios.append(t_sweep / t_serial)
            print(f"  one after another: {t_serial:7.2f} s   sweep, {a.workers} workers: {t_sweep:7.2f} s "
                  f"(tasks {busy:.2f} s of work)   ratio {t_sweep / t_serial:.3f}")
        print(f"ratio sweep / one after another: best {min(ratios):.3f}, worst {max(ratios):.3f}; load average after: "
              f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
