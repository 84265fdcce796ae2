#!/usr/bin/python3
"""Plot columns of an IceBond timeseries.csv against time (Debian's python3-numpy, python3-matplotlib).

usage: tools/plot_timeseries.py RUN_DIR/timeseries.csv [COLUMN ...] [-o plot.png]
Without COLUMN names every column except time_s is plotted, one panel each.
"""
import argparse
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("columns", nargs="*")
    ap.add_argument("-o", "--output", default=None, help="PNG file (default: next to the CSV)")
    a = ap.parse_args()
    with open(a.csv) as f:
        header = next(csv.reader(f))
    data = np.genfromtxt(a.csv, delimiter=",", skip_header=1, ndmin=2)
    if "time_s" not in header:
        sys.exit("no time_s column in " + a.csv)
    t = data[:, header.index("time_s")]
    cols = a.columns or [c for c in header if c != "time_s"]
    missing = [c for c in cols if c not in header]
    if missing:
        sys.exit("unknown column(s): %s (have: %s)" % (", ".join(missing), ", ".join(header)))
    fig, axes = plt.subplots(len(cols), 1, figsize=(8, 2.2 * len(cols)), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], cols):
        ax.plot(t, data[:, header.index(c)], lw=1)
        ax.set_ylabel(c)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time_s")
    out = a.output or a.csv.rsplit(".", 1)[0] + ".png"
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
