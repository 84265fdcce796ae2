#!/usr/bin/env bash
# The paper workflow's tiny configuration end to end (CI): calibrations, the seven runs, every figure and
# results.csv, in a temporary folder. Checks that every expected file exists and is non-empty, that the
# PNGs are PNGs, that results.csv has one row per case (7), each started from its pilot's offset with window
# statistics, that a second invocation has nothing to do, and tools/paper_figures.py selftest (Fig. 10's
# frequency labels do not overlap).
#
# usage: workflows/paper/test_tiny.sh [ICEBOND]     (default: $ICEBOND, else build/icebond)
#   CORES=N (default: nproc), KEEP=1 keeps the folder, SNAKEMAKE=path (default: snakemake on PATH)
# exit 0: pass; 1: fail; 77: skipped because ICEBOND lacks part of the CLI the workflow is written to
# (ctest: SKIP_RETURN_CODE 77).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
source "$repo/workflows/test_common.sh" "$@"

# the CLI contract the Snakefile is written to
missing=()
calibrate_help="$("$icebond" calibrate --help 2>&1 || true)"
run_help="$("$icebond" run spar-ice --help 2>&1 || true)"
main_help="$("$icebond" --help 2>&1 || true)"
grep -q -- '--elastic-modulus' <<<"$calibrate_help" || missing+=("calibrate --elastic-modulus")
grep -q 'bond-youngs-modulus' <<<"$run_help" || missing+=("spar-ice key bond-youngs-modulus")
grep -q 'domain-width' <<<"$run_help" || missing+=("spar-ice key domain-width")
grep -q -- '--checkpoint-every' <<<"$run_help" || missing+=("run --checkpoint-every")
grep -q 'resume' <<<"$main_help" || missing+=("icebond resume")
if ((${#missing[@]})); then
  printf 'SKIP: %s lacks: %s\n' "$icebond" "$(IFS=,; echo "${missing[*]}" | sed 's/,/, /g')"
  exit 77
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/icebond-paper-tiny.XXXXXX")"
cleanup() { if [ "${KEEP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi; }
trap cleanup EXIT
cores="${CORES:-$(nproc)}"
t0=$(date +%s)
if ! "$snakemake" -s "$here/Snakefile" -d "$work" --cores "$cores" --configfile "$here/config/tiny.yaml" \
    --config icebond="$icebond" >"$work/snakemake.log" 2>&1; then
  tail -n 40 "$work/snakemake.log"
  for f in "$work"/logs/*/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done
  echo "FAIL: the workflow did not finish"
  KEEP=1
  exit 1
fi
echo "workflow: $(($(date +%s) - t0)) s on $cores cores"

cases=(v0.1_h2_sf0.75 v0.3_h2_sf0.75 v0.5_h2_sf0.75 v0.5_h2.5_sf0.75 v0.5_h3_sf0.75 v0.5_h2_sf0.5 v0.5_h2_sf1)
expected=(results/results.csv results/table3_line08.csv results/cases.csv
          results/fig09_ice_force_vs_speed.png results/fig10_psd_surge.png results/fig11_ice_force_vs_thickness.png
          results/fig12_ice_force_vs_flexural_strength.png results/fig13_line08_tension.png
          results/fig14_surge_statistics.png results/fig15_heave_statistics.png
          calibration/h2_sf0.5.ini calibration/h2_sf0.75.ini calibration/h2_sf1.ini calibration/h2.5_sf0.75.ini
          calibration/h3_sf0.75.ini)
for c in "${cases[@]}"; do
  expected+=("pilots/$c.done" "pilots/$c/summary.ini" "runs/$c.done" "runs/$c/timeseries.csv" "runs/$c/summary.ini" "runs/$c/scene.ini"
             "results/cases/$c/fig07_ice_force_surge.png" "results/cases/$c/fig08_six_dof.png")
done
fail=0
for f in "${expected[@]}"; do
  if [ ! -s "$work/$f" ]; then echo "missing or empty: $f"; fail=1
  elif [[ $f == *.png ]] && [ "$(head -c 4 "$work/$f" | tail -c 3)" != PNG ]; then echo "not a PNG: $f"; fail=1
  fi
done
/usr/bin/python3 - "$work/results/results.csv" "${cases[@]}" <<'PY' || fail=1
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
want = sys.argv[2:]
ok = True
if [r["case"] for r in rows] != want:
    print("results.csv cases %s, expected %s" % ([r["case"] for r in rows], want)); ok = False
for r in rows:
    for k in ("simulated_s", "mean_Fx_MN", "max_Fx_MN", "line08_mean_MN", "surge_mean_m", "bond_strength_Pa"):
        try:
            v = float(r[k])
        except ValueError:
            v = float("nan")
        if not math.isfinite(v):
            print("results.csv %s: %s = %r" % (r["case"], k, r[k])); ok = False
    # every case started at the static equilibrium under its pilot's (0.3 s) window mean ice load, and carries
    # IceBond's window statistics with a verdict per quantity
    if r["initial_offset"] != "mean-load" or r["offset_source_simulated_s"] != "0.3":
        print("results.csv %s: initial_offset %r from %r s" % (r["case"], r["initial_offset"],
                                                               r["offset_source_simulated_s"])); ok = False
    for q in ("ice_Fx_N", "surge_m", "tension_line08_N"):
        if r[q + "_stationary"] not in ("yes", "no") or not math.isfinite(float(r[q + "_mean"] or "nan")):
            print("results.csv %s: %s statistics missing" % (r["case"], q)); ok = False
    if abs(float(r["simulated_s"]) - 0.4) > 1e-6 or r["transient_s"] != "0.1":
        print("results.csv %s: simulated_s %s, transient_s %s" % (r["case"], r["simulated_s"], r["transient_s"])); ok = False
print("results.csv: %d rows" % len(rows))
sys.exit(0 if ok else 1)
PY
if ! "$snakemake" -s "$here/Snakefile" -d "$work" --cores 1 --configfile "$here/config/tiny.yaml" \
    --config icebond="$icebond" -n 2>&1 | grep -q "Nothing to be done"; then
  echo "a second invocation would rerun jobs"; fail=1
fi
# Fig. 10's natural-frequency labels do not overlap for a short record (issue 28 item 24)
if ! /usr/bin/python3 "$repo/tools/paper_figures.py" selftest >"$work/selftest.log" 2>&1; then
  cat "$work/selftest.log"; echo "tools/paper_figures.py selftest failed"; fail=1
fi
if ((fail)); then KEEP=1; echo "FAIL"; exit 1; fi
echo "PASS: ${#expected[@]} files, results.csv with ${#cases[@]} rows"
