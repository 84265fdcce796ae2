#!/usr/bin/python3
"""Statistics of a dt ensemble (workflows/dt_ensemble): per run, the mean and maximum ice force over a window
and the broken bonds at its end; per dt-fraction, the members' mean, standard deviation and coefficient of
variation; against the first fraction, the difference of the means and t = difference / standard error
(Welch). Runs are folders runs/f{fraction}_m{member} holding spar-ice's timeseries.csv and scene.ini.

usage: compare.py --window T0 T1 --out-csv FILE --out-md FILE RUN_DIR...
"""
import argparse
import csv
import math
import os
import re
import statistics
import sys

QUANTITIES = [("mean_Fx_MN", "mean Fx [MN]"), ("max_Fx_MN", "max Fx [MN]"), ("mean_Fz_MN", "mean Fz [MN]"),
              ("max_Fz_MN", "max Fz [MN]"), ("broken_bonds", "broken bonds at the window's end")]


def fail(message):
    print("compare.py: " + message, file=sys.stderr)
    sys.exit(2)


def derived_dt(scene_ini):
    with open(scene_ini) as f:
        for line in f:
            m = re.match(r"#\s*derived:\s*dt\s*=\s*([^\s#]+)", line)
            if m:
                return float(m.group(1))
    fail("%s: no derived dt (runs must use dt = 0 and dt-fraction)" % scene_ini)


def run_statistics(folder, t0, t1):
    path = os.path.join(folder, "timeseries.csv")
    if not os.path.isfile(path):
        fail("%s: no timeseries.csv" % folder)
    with open(path) as f:
        rows = [(float(r["time_s"]), float(r["ice_Fx_N"]), float(r["ice_Fz_N"]), float(r["broken_bonds"]))
                for r in csv.DictReader(f)]
    if not rows or rows[-1][0] < t1 - 1e-9:
        fail("%s ends at %g s, before the window's end %g s" % (folder, rows[-1][0] if rows else 0.0, t1))
    w = [r for r in rows if t0 < r[0] <= t1 + 1e-9]
    if len(w) < 2:
        fail("%s: fewer than two samples in the window (%g, %g] s" % (folder, t0, t1))
    return {"mean_Fx_MN": sum(r[1] for r in w) / len(w) / 1e6, "max_Fx_MN": max(r[1] for r in w) / 1e6,
            "mean_Fz_MN": sum(r[2] for r in w) / len(w) / 1e6, "max_Fz_MN": max(r[2] for r in w) / 1e6,
            "broken_bonds": w[-1][3], "samples": len(w)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--window", nargs=2, type=float, required=True, metavar=("T0", "T1"))
    ap.add_argument("--out-csv", required=True)
    ap.add_argument("--out-md", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    t0, t1 = a.window
    if not (0 <= t0 < t1):
        fail("--window %g %g: need 0 <= T0 < T1" % (t0, t1))
    groups, members = {}, []
    for folder in a.runs:
        m = re.match(r"^f([0-9.eE+-]+)_m(\d+)$", os.path.basename(os.path.normpath(folder)))
        if not m:
            fail("%s: not a run folder named f{fraction}_m{member}" % folder)
        s = run_statistics(folder, t0, t1)
        s.update(fraction=float(m.group(1)), member=int(m.group(2)), dt_s=derived_dt(os.path.join(folder, "scene.ini")))
        members.append(s)
        groups.setdefault(s["fraction"], []).append(s)
    if len(groups) < 2 or any(len(g) < 2 for g in groups.values()):
        fail("need at least two dt-fractions with at least two members each")
    os.makedirs(os.path.dirname(os.path.abspath(a.out_csv)), exist_ok=True)
    keys = ["fraction", "member", "dt_s", "samples"] + [k for k, _ in QUANTITIES]
    with open(a.out_csv, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=keys)
        wr.writeheader()
        for s in members:
            wr.writerow({k: s[k] for k in keys})
    fractions = list(groups)  # in the order given
    base = groups[fractions[0]]
    lines = ["# dt ensemble: window %g-%g s" % (t0, t1), "",
             "Members per fraction: " + ", ".join("%g: %d (dt %.6g s)" % (f, len(groups[f]), groups[f][0]["dt_s"])
                                                  for f in fractions) + ".",
             "Mean +- standard deviation over the members (CV: sd / mean); t = (difference of the means) / (its "
             "standard error, Welch).", "",
             "| quantity | " + " | ".join("fraction %g" % f for f in fractions) + " | " +
             " | ".join("%g vs %g: difference, t" % (f, fractions[0]) for f in fractions[1:]) + " |",
             "|---" * (1 + 2 * len(fractions) - 1) + "|"]
    for key, label in QUANTITIES:
        cells = []
        for f in fractions:
            v = [s[key] for s in groups[f]]
            mean, sd = statistics.mean(v), statistics.stdev(v)
            cells.append("%.4g +- %.3g (CV %.0f %%)" % (mean, sd, 100 * sd / mean if mean else float("nan")))
        for f in fractions[1:]:
            a0 = [s[key] for s in base]
            b0 = [s[key] for s in groups[f]]
            se = math.sqrt(statistics.variance(a0) / len(a0) + statistics.variance(b0) / len(b0))
            diff = statistics.mean(b0) - statistics.mean(a0)
            rel = diff / statistics.mean(a0) if statistics.mean(a0) else float("nan")
            cells.append("%+.1f %%, t = %+.2f" % (100 * rel, diff / se if se > 0 else float("nan")))
        lines.append("| %s | %s |" % (label, " | ".join(cells)))
    with open(a.out_md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
