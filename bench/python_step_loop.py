#!/usr/bin/env python3
"""The Python step loop against the C++ one on the default spar-ice domain (issue 27 item 5).

C++: icebond.run("spar-ice") in this process, i.e. runSteppedScene's loop (its wall time from the
run's own "done: ... in X s wall" line). Python: icebond.Scene with one step(n) call and one
record() per output sample, timed around that loop. Both one thread, the same scene, the same
samples (their files are byte-identical); the two alternate run by run and the medians are
compared. A timing, never a test.

    PYTHONPATH=build/python python3 bench/python_step_loop.py [--duration 0.5] [--repeats 3]
"""
import argparse
import re
import statistics
import tempfile
import time
from pathlib import Path

import icebond


def cpp_loop(out, duration):
    lines = []
    icebond.run("spar-ice", out, threads=1, duration=duration, progress=lines.append)
    done = next(l for l in lines if "] done: t = " in l)
    return float(re.search(r"in ([0-9.eE+-]+) s wall", done).group(1))


def python_loop(out, duration):
    sc = icebond.Scene("spar-ice", out, threads=1, duration=duration, progress=lambda line: None)
    start = time.perf_counter()
    while not sc.done:
        sc.step(min(sc.steps_per_sample, sc.total_steps - sc.step_count))
        sc.record()
    wall = time.perf_counter() - start
    sc.finish()
    return wall, sc.total_steps, sc.steps_per_sample


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=0.5, help="simulated seconds per run")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    cpp, py = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.repeats):
            cpp.append(cpp_loop(Path(tmp) / f"cpp{k}", a.duration))
            wall, steps, per = python_loop(Path(tmp) / f"py{k}", a.duration)
            py.append(wall)
            same = all((Path(tmp) / f"cpp{k}" / f).read_bytes() == (Path(tmp) / f"py{k}" / f).read_bytes()
                       for f in ("timeseries.csv", "broken_bonds.csv"))
            print(f"run {k + 1}: C++ loop {cpp[-1]:.3f} s, Python loop {py[-1]:.3f} s "
                  f"({steps} steps, {steps // per} step(n) calls of {per}); outputs identical: {same}", flush=True)
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"median: C++ {c:.3f} s, Python {p:.3f} s: the Python loop takes {100 * (p / c - 1):+.2f} % "
          f"(runs: C++ {', '.join(f'{x:.3f}' for x in cpp)}; Python {', '.join(f'{x:.3f}' for x in py)})")


if __name__ == "__main__":
    main()
