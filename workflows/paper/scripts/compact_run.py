#!/usr/bin/python3
"""The compact record of a spar-ice run, for committing (issue 25: results rows and a time series
down-sampled to 0.1 s; never checkpoints).

usage: compact_run.py RUN_DIR OUT_DIR [--interval 0.1]

Writes OUT_DIR/timeseries_0.1s.csv (each column averaged over whole 0.1-s blocks of output intervals,
which keeps the ice loads' interval means means; the time is the block's end), and copies scene.ini and
summary.ini (and statistics.ini where present). Only Debian's python3-numpy is needed.
"""
import argparse
import os
import shutil
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("out_dir")
    ap.add_argument("--interval", type=float, default=0.1, help="block length [s] (a whole number of output intervals)")
    a = ap.parse_args()
    csv = os.path.join(a.run_dir, "timeseries.csv")
    if not os.path.isfile(csv):
        sys.exit("compact_run.py: no timeseries.csv in %s" % a.run_dir)
    with open(csv) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    t = data[:, 0]
    rows = data[1:] if len(t) > 1 and t[0] == 0.0 else data  # the t = 0 row has no interval behind it
    step = np.median(np.diff(rows[:, 0])) if len(rows) > 1 else a.interval
    block = max(1, int(round(a.interval / step)))
    n = len(rows) // block
    means = rows[: n * block].reshape(n, block, -1).mean(axis=1)
    means[:, 0] = rows[block - 1 : n * block : block, 0]  # the block's end time
    os.makedirs(a.out_dir, exist_ok=True)
    out = os.path.join(a.out_dir, "timeseries_%gs.csv" % a.interval)
    np.savetxt(out, means, delimiter=",", header=",".join(header), comments="", fmt="%.7g")
    for name in ("scene.ini", "summary.ini", "statistics.ini"):
        src = os.path.join(a.run_dir, name)
        if os.path.isfile(src):
            shutil.copy(src, os.path.join(a.out_dir, name))
    print("wrote %s (%d rows of %d output intervals each, %.1f s)" % (out, n, block, n * block * step))


if __name__ == "__main__":
    main()
