#!/usr/bin/python3
"""Figures and results.csv of the paper's study (Jang & Kim 2021, Figs. 7-15 and Table 3) from IceBond
spar-ice runs. Debian's python3-numpy, python3-scipy and python3-matplotlib. Called by
workflows/paper/Snakefile; usable by hand on any spar-ice output folder.

usage:
  tools/paper_figures.py case RUN_DIR [--name NAME] [--transient S] [--out DIR]
      Fig. 7 (x and z ice force with surge over time) and Fig. 8 (six-DOF ice loads and motions).
  tools/paper_figures.py sweep CASES_CSV [--reference CSV] [--transient S] [--psd-segment S] [--out DIR]
      results.csv, table3_line08.csv and Figs. 9-15 from the cases listed in CASES_CSV (columns case,
      ice_speed_mps, ice_thickness_m, flexural_strength_MPa, run_dir, done_file, calibration_file; paths
      relative to the current folder).
  tools/paper_figures.py selftest [--out DIR]
      Fig. 10 of a synthetic short record: its natural-frequency labels do not overlap (exit 1 if they do).

Every statistic leaves out the first S seconds (the start-up transient); results.csv states the window
per case. Forces are the time series' output-interval means, so a maximum is the largest such mean.
Plots show what the runs produced; the only numbers from the paper are those in --reference.
"""
import argparse
import csv
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import signal  # noqa: E402

MN = 1e-6
DOF = [  # (force column, force label, motion column, motion label)
    ("ice_Fx_N", "surge force [MN]", "surge_m", "surge [m]"),
    ("ice_Fy_N", "sway force [MN]", "sway_m", "sway [m]"),
    ("ice_Fz_N", "heave force [MN]", "heave_m", "heave [m]"),
    ("ice_Mx_Nm", "roll moment [MN m]", "roll_deg", "roll [deg]"),
    ("ice_My_Nm", "pitch moment [MN m]", "pitch_deg", "pitch [deg]"),
    ("ice_Mz_Nm", "yaw moment [MN m]", "yaw_deg", "yaw [deg]"),
]
SERIES = [  # name, the parameter that varies, axis label, base values of the other two (the paper's)
    ("speed", "v", "ice speed [m/s]", {"h": 2.0, "sf": 0.75}),
    ("thickness", "h", "ice thickness [m]", {"v": 0.5, "sf": 0.75}),
    ("flexural_strength", "sf", "flexural strength [MPa]", {"v": 0.5, "h": 2.0}),
]
TABLE3 = [  # the paper's Table 3 columns, in its order
    ("speed", 0.1, 2.0, 0.75), ("speed", 0.3, 2.0, 0.75), ("speed", 0.5, 2.0, 0.75),
    ("thickness", 0.5, 2.0, 0.75), ("thickness", 0.5, 2.5, 0.75), ("thickness", 0.5, 3.0, 0.75),
    ("flexural_strength", 0.5, 2.0, 0.5), ("flexural_strength", 0.5, 2.0, 0.75), ("flexural_strength", 0.5, 2.0, 1.0),
]


def case_name(v, h, sf):
    return "v%g_h%g_sf%g" % (v, h, sf)


# --- reading --------------------------------------------------------------------------------------------
def read_ini(path):
    """key = value (or key=value) lines; '#' and ';' comments and [sections] ignored; missing file: {}."""
    values = {}
    if not path or not os.path.exists(path):
        return values
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0] in "#;[" or "=" not in line:
                continue
            k, v = line.split("=", 1)
            values[k.strip()] = v.split("#", 1)[0].strip()
    return values


def ini_float(values, key, default=float("nan")):
    try:
        return float(values[key])
    except (KeyError, ValueError):
        return default


def read_timeseries(path):
    """Columns of a timeseries.csv as float arrays. Rows that do not parse (a run killed mid-line) are skipped."""
    if not os.path.exists(path):
        sys.exit("paper_figures: no time series at %s" % path)
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header or "time_s" not in header:
            sys.exit("paper_figures: %s has no header with time_s" % path)
        rows = []
        for r in reader:
            if len(r) != len(header):
                continue
            try:
                rows.append([float(x) for x in r])
            except ValueError:
                continue
    data = np.array(rows, dtype=float).reshape(len(rows), len(header))
    return {name: data[:, k] for k, name in enumerate(header)}


def column(ts, name):
    return ts.get(name, np.full(len(ts["time_s"]), np.nan))


def stats_window(t, transient):
    """Samples after the transient (a sample at t is the mean over the interval ending at t). A record that
    ends before the transient is over gives its second half instead, and says so."""
    sel = t > transient + 1e-12
    note = ""
    if sel.sum() < 2 and len(t) >= 2:
        start = 0.5 * t[-1]
        sel = t > start
        note = "record (%.3g s) not longer than the transient (%.3g s): statistics over t > %.3g s" % (
            t[-1], transient, start)
    return sel, note


def summary_stats(x):
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return dict(min=np.nan, mean=np.nan, max=np.nan, std=np.nan)
    return dict(min=x.min(), mean=x.mean(), max=x.max(), std=x.std())


def welch(t, x, segment_s=None):
    """One-sided PSD against angular frequency: omega [rad/s], S [unit^2 s/rad], resolution d_omega, segments.
    The record is resampled onto its mean interval; without segment_s it is one Hann segment (the finest
    resolution, 2 pi / record length)."""
    good = np.isfinite(x)
    t, x = t[good], x[good]
    if len(t) < 8 or t[-1] <= t[0]:
        return None
    dt = (t[-1] - t[0]) / (len(t) - 1)
    tu = t[0] + dt * np.arange(len(t))
    xu = np.interp(tu, t, x)
    fs = 1.0 / dt
    n = len(xu)
    nper = n if not segment_s else int(min(n, max(8, round(segment_s * fs))))
    f, p = signal.welch(xu, fs=fs, window="hann", nperseg=nper, noverlap=nper // 2, detrend="constant",
                        scaling="density")
    segments = 1 + (n - nper) // (nper - nper // 2)
    return dict(omega=2 * math.pi * f, S=p / (2 * math.pi), d_omega=2 * math.pi * fs / nper, segments=segments,
                record_s=n * dt, nyquist=math.pi * fs)


def psd_peak(psd):
    if psd is None or len(psd["omega"]) < 2:
        return np.nan
    k = 1 + int(np.argmax(psd["S"][1:]))  # leave out omega = 0
    return psd["omega"][k]


def read_reference(path):
    ref = {}
    if not path:
        return ref
    with open(path, newline="") as f:
        lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    for r in csv.DictReader(lines):
        ref[(r["case"], r["quantity"])] = float(r["value"])
    return ref


# --- plotting helpers -----------------------------------------------------------------------------------
def shade_transient(ax, transient, t):
    if len(t) and transient > 0:
        ax.axvspan(0, min(transient, t[-1]), color="0.85", lw=0, zorder=0)


def no_data(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4", fontsize=9, wrap=True)


def save(fig, path):
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


# --- per case: Figs. 7 and 8 ----------------------------------------------------------------------------
def case_command(a):
    os.makedirs(a.out, exist_ok=True)
    name = a.name or os.path.basename(os.path.normpath(a.run_dir))
    ts = read_timeseries(os.path.join(a.run_dir, "timeseries.csv"))
    t = ts["time_s"]
    sub = "%s; shaded: the first %g s (start-up transient, left out of the statistics)" % (name, a.transient)

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, (col, label, scale, colour) in zip(axes, [
            ("ice_Fx_N", "ice force x [MN]", MN, "k"), ("ice_Fz_N", "ice force z [MN]", MN, "k"),
            ("surge_m", "surge [m]", 1.0, "r")]):
        shade_transient(ax, a.transient, t)
        ax.plot(t, column(ts, col) * scale, color=colour, lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if not len(t):
            no_data(ax, "no samples")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Fig. 7: ice force in x and z and surge motion\n" + sub, fontsize=9)
    fig.tight_layout()
    save(fig, os.path.join(a.out, "fig07_ice_force_surge.png"))

    fig, axes = plt.subplots(6, 1, figsize=(8, 12), sharex=True)
    for ax, (fcol, flabel, mcol, mlabel) in zip(axes, DOF):
        shade_transient(ax, a.transient, t)
        ax.plot(t, column(ts, fcol) * MN, color="k", lw=0.8)
        ax.set_ylabel(flabel)
        ax.grid(alpha=0.3)
        ax2 = ax.twinx()
        ax2.plot(t, column(ts, mcol), color="r", lw=0.8)
        ax2.set_ylabel(mlabel, color="r")
        ax2.tick_params(axis="y", colors="r")
        if not len(t):
            no_data(ax, "no samples")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Fig. 8: six-DOF ice loads (black) and platform motions (red)\n" + sub, fontsize=9)
    fig.tight_layout()
    save(fig, os.path.join(a.out, "fig08_six_dof.png"))


# --- the sweep: results.csv, Table 3, Figs. 9-15 ----------------------------------------------------------
def analyse_case(row, transient, psd_segment, ref):
    v, h, sf = float(row["ice_speed_mps"]), float(row["ice_thickness_m"]), float(row["flexural_strength_MPa"])
    name = row["case"]
    run_dir = row["run_dir"]
    ts = read_timeseries(os.path.join(run_dir, "timeseries.csv"))
    scene = read_ini(os.path.join(run_dir, "scene.ini"))
    done = read_ini(row.get("done_file"))
    calib = read_ini(row.get("calibration_file"))
    t = ts["time_s"]
    sel, note = stats_window(t, transient)
    tw = t[sel]
    r = dict(case=name, ice_speed_mps=v, ice_thickness_m=h, flexural_strength_MPa=sf)
    r["bond_youngs_modulus_Pa"] = ini_float(calib, "bond_youngs_modulus_Pa")
    r["bond_strength_Pa"] = ini_float(calib, "bond_strength_Pa")
    r["bond_shear_strength_Pa"] = ini_float(calib, "bond_shear_strength_Pa")
    r["paper_bond_strength_Pa"] = ref.get((name, "bond_strength"), np.nan) * 1e6
    r["simulated_s"] = t[-1] if len(t) else np.nan
    r["wall_s"] = ini_float(done, "wall_s")
    r["threads"] = ini_float(done, "threads")
    r["attempts"] = ini_float(done, "attempts")
    r["output_interval_s"] = ini_float(scene, "output-interval")
    r["transient_s"] = transient
    r["stats_from_s"] = tw[0] - r["output_interval_s"] if len(tw) and np.isfinite(r["output_interval_s"]) else (
        tw[0] if len(tw) else np.nan)
    r["stats_to_s"] = tw[-1] if len(tw) else np.nan
    r["stats_samples"] = int(sel.sum())
    for col, key in (("ice_Fx_N", "Fx"), ("ice_Fz_N", "Fz")):
        s = summary_stats(column(ts, col)[sel] * MN)
        r["mean_%s_MN" % key], r["max_%s_MN" % key], r["std_%s_MN" % key] = s["mean"], s["max"], s["std"]
    r["paper_max_ice_force_MN"] = ref.get((name, "max_ice_force"), np.nan)
    s = summary_stats(column(ts, "tension_line08_N")[sel] * MN)
    r["line08_min_MN"], r["line08_mean_MN"], r["line08_max_MN"] = s["min"], s["mean"], s["max"]
    for q in ("min", "mean", "max"):
        r["paper_line08_%s_MN" % q] = ref.get((name, "line08_" + q), np.nan)
    for col, key, unit in (("surge_m", "surge", "m"), ("heave_m", "heave", "m"), ("yaw_deg", "yaw", "deg")):
        s = summary_stats(column(ts, col)[sel])
        for q in ("min", "mean", "max", "std"):
            r["%s_%s_%s" % (key, q, unit)] = s[q]
    r["paper_yaw_range_deg"] = ref.get((name, "yaw_range"), np.nan)
    force_psd = welch(tw, column(ts, "ice_Fx_N")[sel] * MN, psd_segment)
    surge_psd = welch(tw, column(ts, "surge_m")[sel], psd_segment)
    r["psd_resolution_rad_s"] = force_psd["d_omega"] if force_psd else np.nan
    r["psd_segments"] = force_psd["segments"] if force_psd else 0
    r["surge_force_psd_peak_rad_s"] = psd_peak(force_psd)
    r["surge_psd_peak_rad_s"] = psd_peak(surge_psd)
    wn = ref.get(("*", "surge_natural_frequency"), np.nan)
    r["paper_surge_natural_frequency_rad_s"] = wn
    # a peak at omega_n can be told from its neighbours once omega_n is at least the third bin
    r["psd_resolves_surge_natural_frequency"] = int(bool(force_psd) and force_psd["d_omega"] <= wn / 3)
    last = lambda col: column(ts, col)[-1] if len(t) and col in ts else np.nan  # noqa: E731
    r["broken_bonds"] = last("broken_bonds")
    r["active_particles_mean"] = np.nanmean(column(ts, "active_particles")[sel]) if "active_particles" in ts and len(
        tw) else np.nan
    r["fed_particles"] = last("fed_particles")
    r["removed_particles"] = last("removed_particles")
    # IceBond's own window statistics (summary.ini: MSER-5 window per quantity, standard error from the
    # autocorrelation time, the stationarity verdict) and the hull's start
    summary = read_ini(os.path.join(run_dir, "summary.ini"))
    for q in WINDOW_QUANTITIES:
        for k in WINDOW_KEYS:
            r["%s_%s" % (q, k)] = summary.get("%s_%s" % (q, k), "") if k == "stationary" else ini_float(
                summary, "%s_%s" % (q, k))
    r["stationary_all"] = ("yes" if all(r["%s_stationary" % q] == "yes" for q in WINDOW_QUANTITIES) else
                           "no" if any(r["%s_stationary" % q] for q in WINDOW_QUANTITIES) else "")
    r["initial_offset"] = summary.get("initial_offset", "")
    for k in ("hull_start_surge", "offset_load_Fx", "offset_load_Fz", "offset_load_My", "offset_source_simulated_s"):
        r[k] = ini_float(summary, k)
    if not force_psd:
        note = (note + "; " if note else "") + "too few samples for a spectrum"
    r["note"] = note
    series = dict(v=v, h=h, sf=sf)
    members = [s for s, key, _, base in SERIES if all(math.isclose(series[k], b) for k, b in base.items())]
    return r, dict(params=series, series=members, force_psd=force_psd, surge_psd=surge_psd)


RESULT_COLUMNS = [
    "case", "ice_speed_mps", "ice_thickness_m", "flexural_strength_MPa",
    "bond_youngs_modulus_Pa", "bond_strength_Pa", "bond_shear_strength_Pa", "paper_bond_strength_Pa",
    "simulated_s", "wall_s", "threads", "attempts", "output_interval_s",
    "transient_s", "stats_from_s", "stats_to_s", "stats_samples",
    "mean_Fx_MN", "max_Fx_MN", "std_Fx_MN", "mean_Fz_MN", "max_Fz_MN", "std_Fz_MN", "paper_max_ice_force_MN",
    "line08_min_MN", "line08_mean_MN", "line08_max_MN",
    "paper_line08_min_MN", "paper_line08_mean_MN", "paper_line08_max_MN",
    "surge_min_m", "surge_mean_m", "surge_max_m", "surge_std_m",
    "heave_min_m", "heave_mean_m", "heave_max_m", "heave_std_m",
    "yaw_min_deg", "yaw_mean_deg", "yaw_max_deg", "yaw_std_deg", "paper_yaw_range_deg",
    "psd_resolution_rad_s", "psd_segments", "surge_force_psd_peak_rad_s", "surge_psd_peak_rad_s",
    "paper_surge_natural_frequency_rad_s", "psd_resolves_surge_natural_frequency",
    "broken_bonds", "active_particles_mean", "fed_particles", "removed_particles", "note",
]
# the quantities and keys of IceBond's window statistics (runtime/window_statistics.h)
WINDOW_QUANTITIES = ["ice_Fx_N", "ice_Fz_N", "ice_My_Nm", "surge_m", "heave_m", "pitch_deg", "tension_line08_N"]
WINDOW_KEYS = ["from_s", "to_s", "samples", "mean", "sem", "min", "max", "max_0.1s", "autocorrelation_s", "stationary"]
RESULT_COLUMNS += ["%s_%s" % (q, k) for q in WINDOW_QUANTITIES for k in WINDOW_KEYS]
RESULT_COLUMNS += ["stationary_all", "initial_offset", "hull_start_surge", "offset_load_Fx", "offset_load_Fz",
                   "offset_load_My", "offset_source_simulated_s"]


def fmt(x):
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    if isinstance(x, (int, np.integer)) or (isinstance(x, float) and x.is_integer() and abs(x) < 1e15):
        return str(int(x))
    return "%.6g" % x


def write_results(path, results):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(RESULT_COLUMNS)
        for r in results:
            w.writerow([fmt(r.get(c, np.nan)) for c in RESULT_COLUMNS])
    print("wrote", path)


def write_table3(path, results, ref):
    by_case = {r["case"]: r for r in results}
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "ice_speed_mps", "ice_thickness_m", "flexural_strength_MPa", "case",
                    "icebond_max_MN", "paper_max_MN", "icebond_mean_MN", "paper_mean_MN", "icebond_min_MN",
                    "paper_min_MN", "stats_from_s", "stats_to_s"])
        for series, v, h, sf in TABLE3:
            name = case_name(v, h, sf)
            r = by_case.get(name, {})
            w.writerow([series, fmt(v), fmt(h), fmt(sf), name] + [
                fmt(x) for q in ("max", "mean", "min")
                for x in (r.get("line08_%s_MN" % q, np.nan), ref.get((name, "line08_" + q), np.nan))
            ] + [fmt(r.get("stats_from_s", np.nan)), fmt(r.get("stats_to_s", np.nan))])
    print("wrote", path)


def series_rows(results, info, series):
    key = {s: k for s, k, _, _ in SERIES}[series]
    rows = [(info[r["case"]]["params"][key], r) for r in results if series in info[r["case"]]["series"]]
    return sorted(rows, key=lambda p: p[0])


def window_text(results):
    spans = sorted(set((fmt(r["stats_from_s"]), fmt(r["stats_to_s"])) for r in results))
    return "statistics over t = %s s" % ", ".join("%s..%s" % s for s in spans[:3]) + (" ..." if len(spans) > 3 else "")


def force_figure(path, fig_title, series, results, info, ref):
    label = {s: lab for s, _, lab, _ in SERIES}[series]
    rows = series_rows(results, info, series)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, title in ((axes[0], "Fx", "x (surge) ice force"), (axes[1], "Fz", "z (heave) ice force")):
        if rows:
            x = [p for p, _ in rows]
            ax.plot(x, [r["mean_%s_MN" % key] for _, r in rows], "o-", color="k", label="IceBond mean")
            ax.plot(x, [r["max_%s_MN" % key] for _, r in rows], "s-", color="tab:red", label="IceBond max")
            if key == "Fx":
                paper = [(p, r["paper_max_ice_force_MN"]) for p, r in rows if np.isfinite(r["paper_max_ice_force_MN"])]
                if paper:
                    ax.plot(*zip(*paper), "s", mfc="none", mec="tab:red", ms=10,
                            label="paper max (text; x or z not stated)")
            ax.set_xticks(x)
            ax.legend(fontsize=8)
        else:
            no_data(ax, "no case of this series was run")
        ax.set_xlabel(label)
        ax.set_ylabel("ice force [MN]")
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    fig.suptitle("%s\n%s; max: the largest output-interval mean" % (fig_title, window_text(results)), fontsize=9)
    fig.tight_layout()
    save(fig, path)


def statistics_figure(path, fig_title, prefix, unit_label, scale, results, info, ref=None):
    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    for ax, (series, _, label, _) in zip(axes, SERIES):
        rows = series_rows(results, info, series)
        if rows:
            x = np.array([p for p, _ in rows])
            lo = np.array([r[prefix + "_min"] for _, r in rows]) * scale
            mean = np.array([r[prefix + "_mean"] for _, r in rows]) * scale
            hi = np.array([r[prefix + "_max"] for _, r in rows]) * scale
            dx = 0.04 * (x.max() - x.min()) if len(x) > 1 else 0.02 * max(abs(x[0]), 1e-3)
            ax.errorbar(x - (dx if ref else 0), mean, yerr=np.clip([mean - lo, hi - mean], 0, None), fmt="o", color="k", capsize=4,
                        label="IceBond mean, min-max")
            if ref:
                paper = [(p, ref.get((r["case"], "line08_min"), np.nan), ref.get((r["case"], "line08_mean"), np.nan),
                          ref.get((r["case"], "line08_max"), np.nan)) for p, r in rows]
                paper = [q for q in paper if np.isfinite(q[2])]
                if paper:
                    px, plo, pm, phi = (np.array(c) for c in zip(*paper))
                    ax.errorbar(px + dx, pm, yerr=np.clip([pm - plo, phi - pm], 0, None), fmt="s", mfc="none", color="tab:blue",
                                capsize=4, label="paper, Table 3")
            ax.set_xticks(x)
            ax.legend(fontsize=8)
        else:
            no_data(ax, "no case of this series was run")
        ax.set_xlabel(label)
        ax.set_ylabel(unit_label)
        ax.grid(alpha=0.3)
    fig.suptitle("%s\n%s" % (fig_title, window_text(results)), fontsize=9)
    fig.tight_layout()
    save(fig, path)


MARK_STYLE = {"surge": "--", "heave": ":", "pitch": "-."}  # line style of each natural frequency


def boxes_overlap(a, b, pad=0.0):
    """Whether two display-coordinate Bboxes overlap (or come closer than pad pixels)."""
    return a.x0 < b.x1 + pad and b.x0 < a.x1 + pad and a.y0 < b.y1 + pad and b.y0 < a.y1 + pad


def mark_frequencies(ax, marks, stagger=True):
    """The paper's natural frequencies [(omega, name)] as vertical lines, each labelled beside its line from
    the top of the axes down. Call it once the figure's layout is final: it works in display coordinates. A
    label that would overlap one already placed (lines closer together than a label is wide: with a short
    record the axis runs to ~7.7 rad/s and 0.0231, 0.1571 and 0.2513 rad/s lie within 15 pixels) goes below
    it instead; one that no longer fits in the axes is named in the legend. Returns the labels (Text)."""
    renderer = ax.figure.canvas.get_renderer()
    to_axes = ax.transAxes.inverted()
    bottom = ax.get_window_extent(renderer).y0
    lo, hi = ax.get_xlim()
    pad = 3.0  # pixels between labels
    placed = []
    for w, q in sorted((m for m in marks if m[0] and lo <= m[0] <= hi), key=lambda m: m[0]):
        line = ax.axvline(w, color="0.4", ls=MARK_STYLE.get(q, ":"), lw=1)
        top = 1.0
        while True:
            t = ax.text(w, top, " %s %.4g" % (q, w), rotation=90, va="top", ha="left", fontsize=7, color="0.3",
                        transform=ax.get_xaxis_transform(), zorder=5,  # over the lines of its neighbours
                        bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.85))
            box = t.get_window_extent(renderer)
            clash = [p.get_window_extent(renderer) for p in placed] if stagger else []
            clash = [b for b in clash if boxes_overlap(box, b, pad)]
            if not clash or box.y0 < bottom:
                break
            t.remove()  # below the lowest label it meets, and try again
            top = to_axes.transform((0, min(b.y0 for b in clash) - pad))[1]
        if box.y0 < bottom:
            t.remove()
            line.set_label("%s natural frequency %.4g rad/s" % (q, w))
        else:
            placed.append(t)
    return placed


def place_legend(ax, avoid):
    """The legend where matplotlib finds the least data, unless it covers one of the Text artists in avoid
    (matplotlib 3.6's "best" does not look at texts): then the first corner or side that covers none."""
    renderer = ax.figure.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in avoid]
    for loc in ("best", "upper right", "lower right", "lower left", "center right", "lower center", "upper center",
                "center", "center left", "upper left"):
        leg = ax.legend(fontsize=8, loc=loc)
        box = leg.get_window_extent(renderer)
        if not any(boxes_overlap(box, b) for b in boxes):
            return leg
    return ax.legend(fontsize=8)


def psd_figure(path, results, info, ref, stagger=True):
    """Fig. 10. Returns the frequency labels of each panel (lists of Text; their boxes are those of the saved
    figure up to its dpi) and the panels' legends."""
    rows = series_rows(results, info, "speed")
    which = "the speed series (h = 2 m, sigma_f = 0.75 MPa)"
    if not rows:
        rows = [(info[r["case"]]["params"]["v"], r) for r in results]
        which = "every case (no case of the speed series was run)"
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    marks = [(ref.get(("*", q + "_natural_frequency")), q) for q in ("surge", "heave", "pitch")]
    texts, drawn = [], []
    for ax, key, ylabel, title in ((axes[0], "force_psd", "S [MN^2 s/rad]", "(a) surge ice force"),
                                   (axes[1], "surge_psd", "S [m^2 s/rad]", "(b) surge motion")):
        xmax, plotted, positive = 0.0, False, True
        for _, r in rows:
            p = info[r["case"]][key]
            if p is None:
                continue
            ax.plot(p["omega"], p["S"], lw=1, label=r["case"])
            positive &= bool(np.all(p["S"][1:] > 0))
            xmax = max(xmax, min(p["nyquist"], max(0.6, 6 * p["d_omega"])))
            plotted = True
            if key == "force_psd":
                texts.append("%s: %.4g s in %d segment(s), d_omega = %.3g rad/s" % (
                    r["case"], p["record_s"], p["segments"], p["d_omega"]))
        if plotted:
            if positive:
                ax.set_yscale("log")
            ax.set_xlim(0, xmax)
            drawn.append(ax)
        else:
            no_data(ax, "records too short for a spectrum (fewer than 8 samples after the transient)")
        ax.set_xlabel("angular frequency [rad/s]")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    wn = ref.get(("*", "surge_natural_frequency"))
    res = ("Welch PSD, Hann window; %s. Lines: the paper's natural frequencies (Table 2; surge %.4g rad/s needs "
           "d_omega <= %.3g rad/s, a record of >= %.0f s, to be resolved)" % (which, wn, wn / 3, 6 * math.pi / wn)
           if wn else "Welch PSD, Hann window; %s" % which)
    fig.suptitle("Fig. 10: power spectral density of surge ice force and surge motion\n" + textwrap.fill(res, 150),
                 fontsize=8)
    fig.text(0.01, 0.01, "\n".join(texts), fontsize=7, va="bottom")
    fig.tight_layout(rect=(0, 0.04 + 0.025 * len(texts), 1, 1))
    # the labels and legends last, in the final layout's display coordinates
    labels, legends = [], []
    for ax in drawn:
        labels.append(mark_frequencies(ax, marks, stagger))
        legends.append(place_legend(ax, labels[-1]))
    save(fig, path)
    return labels, legends


def self_test(out_dir):
    """Fig. 10 of a short record (4.9 s at 0.01 s: the axis runs to 7.7 rad/s, so the three natural
    frequencies lie within 15 pixels): no two frequency labels overlap, none leaves its axes, no legend
    covers a label, and without staggering they would overlap (the check sees the problem it guards against).
    Returns the number of failures."""
    import matplotlib.transforms as mtransforms
    ref = {("*", "surge_natural_frequency"): 0.0231, ("*", "heave_natural_frequency"): 0.2513,
           ("*", "pitch_natural_frequency"): 0.1571}
    t = np.arange(0, 4.9, 0.01)
    results, info = [], {}
    for k, v in enumerate((0.1, 0.3, 0.5)):
        name = case_name(v, 2.0, 0.75)
        x = np.sin(2 * math.pi * (1 + k) * t / 4.9) + 0.1 * np.cos(37 * t)
        results.append(dict(case=name))
        info[name] = dict(params=dict(v=v, h=2.0, sf=0.75), series=["speed"], force_psd=welch(t, x),
                          surge_psd=welch(t, 0.01 * x))
    failures = 0

    def check(ok, what):
        nonlocal failures
        print(("ok   " if ok else "FAIL ") + what)
        failures += 0 if ok else 1

    os.makedirs(out_dir, exist_ok=True)
    for stagger in (True, False):
        labels, legends = psd_figure(os.path.join(out_dir, "fig10_%s.png" % ("staggered" if stagger else "naive")),
                                     results, info, ref, stagger)
        check(len(labels) == 2 and all(len(p) == 3 for p in labels), "%s: 3 labels on each of 2 panels" % (
            "staggered" if stagger else "naive"))
        clashes = []
        for panel, (texts, leg) in enumerate(zip(labels, legends)):
            r = texts[0].figure.canvas.get_renderer() if texts else None
            boxes = [(tx.get_text().strip(), tx.get_window_extent(r)) for tx in texts]
            clashes += ["panel %d: '%s' and '%s'" % (panel, a[0], b[0])
                        for i, a in enumerate(boxes) for b in boxes[i + 1:] if boxes_overlap(a[1], b[1])]
            if stagger:
                axbox = texts[0].axes.get_window_extent(r)
                inside = all(mtransforms.Bbox.intersection(axbox, b) is not None and b.y0 >= axbox.y0 - 0.5
                             and b.y1 <= axbox.y1 + 0.5 for _, b in boxes)
                check(inside, "panel %d: every label inside its axes" % panel)
                lb = leg.get_window_extent(r)
                check(not any(boxes_overlap(lb, b) for _, b in boxes), "panel %d: the legend covers no label" % panel)
                xs = ", ".join("%s at x = %.0f px" % (n, b.x0) for n, b in boxes)
                print("     panel %d (x axis 0..%.2f rad/s): %s" % (panel, texts[0].axes.get_xlim()[1], xs))
        if stagger:
            check(not clashes, "staggered labels: no two overlap" + (" (%s)" % "; ".join(clashes) if clashes else ""))
        else:
            check(bool(clashes), "unstaggered labels would overlap (%d pair(s)): the check can fail" % len(clashes))
    return failures


def sweep_command(a):
    os.makedirs(a.out, exist_ok=True)
    ref = read_reference(a.reference)
    with open(a.cases, newline="") as f:
        manifest = list(csv.DictReader(f))
    if not manifest:
        sys.exit("paper_figures: no cases in %s" % a.cases)
    results, info = [], {}
    for row in manifest:
        r, extra = analyse_case(row, a.transient, a.psd_segment, ref)
        results.append(r)
        info[r["case"]] = extra
    write_results(os.path.join(a.out, "results.csv"), results)
    write_table3(os.path.join(a.out, "table3_line08.csv"), results, ref)
    force_figure(os.path.join(a.out, "fig09_ice_force_vs_speed.png"),
                 "Fig. 9: mean and maximum ice force against ice speed (h = 2 m, sigma_f = 0.75 MPa)",
                 "speed", results, info, ref)
    psd_figure(os.path.join(a.out, "fig10_psd_surge.png"), results, info, ref)
    force_figure(os.path.join(a.out, "fig11_ice_force_vs_thickness.png"),
                 "Fig. 11: mean and maximum ice force against ice thickness (v = 0.5 m/s, sigma_f = 0.75 MPa)",
                 "thickness", results, info, ref)
    force_figure(os.path.join(a.out, "fig12_ice_force_vs_flexural_strength.png"),
                 "Fig. 12: mean and maximum ice force against flexural strength (v = 0.5 m/s, h = 2 m)",
                 "flexural_strength", results, info, ref)
    statistics_figure(os.path.join(a.out, "fig13_line08_tension.png"),
                      "Fig. 13 / Table 3: line-8 top tension, mean with min-max", "line08", "line-8 tension [MN]",
                      1.0, [dict(r, line08_min=r["line08_min_MN"], line08_mean=r["line08_mean_MN"],
                                 line08_max=r["line08_max_MN"]) for r in results], info, ref)
    statistics_figure(os.path.join(a.out, "fig14_surge_statistics.png"),
                      "Fig. 14: surge motion, mean with min-max", "surge", "surge [m]", 1.0,
                      [dict(r, surge_min=r["surge_min_m"], surge_mean=r["surge_mean_m"], surge_max=r["surge_max_m"])
                       for r in results], info)
    statistics_figure(os.path.join(a.out, "fig15_heave_statistics.png"),
                      "Fig. 15: heave motion, mean with min-max", "heave", "heave [m]", 1.0,
                      [dict(r, heave_min=r["heave_min_m"], heave_mean=r["heave_mean_m"], heave_max=r["heave_max_m"])
                       for r in results], info)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("case", help="Figs. 7 and 8 of one run")
    c.add_argument("run_dir")
    c.add_argument("--name", default=None)
    c.add_argument("--transient", type=float, default=0.0, help="start-up transient shaded in the plots [s]")
    c.add_argument("--out", default=None, help="folder for the PNGs (default: RUN_DIR)")
    s = sub.add_parser("sweep", help="results.csv, table3_line08.csv and Figs. 9-15 of several runs")
    s.add_argument("cases", help="CSV: case, ice_speed_mps, ice_thickness_m, flexural_strength_MPa, run_dir, ...")
    s.add_argument("--reference", default=None, help="the paper's values (workflows/paper/data/jang_kim_2021.csv)")
    s.add_argument("--transient", type=float, default=0.0, help="start-up transient left out [s]")
    s.add_argument("--psd-segment", type=float, default=None, help="Welch segment length [s] (default: the record)")
    s.add_argument("--out", default="results")
    t = sub.add_parser("selftest", help="check that Fig. 10's frequency labels do not overlap for a short record")
    t.add_argument("--out", default=None, help="folder for its two PNGs (default: a temporary folder)")
    a = ap.parse_args()
    if a.command == "selftest":
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            failures = self_test(a.out or tmp)
        print("selftest: %s" % ("PASS" if not failures else "%d FAILED" % failures))
        sys.exit(1 if failures else 0)
    if a.command == "case":
        a.out = a.out or a.run_dir
        if a.transient < 0:
            ap.error("--transient must be >= 0")
        case_command(a)
    else:
        if a.transient < 0 or (a.psd_segment is not None and a.psd_segment <= 0):
            ap.error("--transient must be >= 0 and --psd-segment > 0")
        sweep_command(a)


if __name__ == "__main__":
    main()
