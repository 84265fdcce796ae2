#!/usr/bin/env bash
# The dt-ensemble workflow's tiny configuration end to end (CI): 2 members at each of two dt-fractions of a
# small sheet, the comparison table and the members' CSV, in a temporary folder; a second invocation must
# have nothing to do. The physics of the comparison is checked by the scene's own test
# (SparIce.LoadsUpToTheFirstFailuresConvergeInTheTimeStep); here: the members' dt is the fraction's.
#
# usage: workflows/dt_ensemble/test_tiny.sh [ICEBOND]   (default: $ICEBOND, else build/icebond)
#   KEEP=1 keeps the folder, SNAKEMAKE=path (default: snakemake on PATH)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
source "$repo/workflows/test_common.sh" "$@"
work="$(mktemp -d)"
[ "${KEEP:-0}" = 1 ] && echo "kept: $work" || trap 'rm -rf "$work"' EXIT
run() { "$snakemake" -s "$here/Snakefile" -d "$work" --cores 2 --configfile "$here/config/tiny.yaml" \
          --config icebond="$icebond" "$@"; }
run -q > "$work/snakemake.log" 2>&1 || { tail -40 "$work/snakemake.log"; echo "FAIL: the workflow failed"; exit 1; }
for f in results/members.csv results/summary.md; do
  [ -s "$work/$f" ] || { echo "FAIL: $f missing or empty"; exit 1; }
done
rows=$(($(wc -l < "$work/results/members.csv") - 1))
[ "$rows" = 4 ] || { echo "FAIL: members.csv has $rows rows, expected 4"; exit 1; }
grep -q "0.25 vs 0.5: difference, t" "$work/results/summary.md" || { echo "FAIL: summary.md lacks the comparison"; exit 1; }
# the members' dt: at most the fraction of the limit, within one step per output interval of it
/usr/bin/python3 - "$work" <<'PY' || exit 1
import csv, re, sys
work = sys.argv[1]
for row in csv.DictReader(open(work + "/results/members.csv")):
    ini = open("%s/runs/f%g_m%s/scene.ini" % (work, float(row["fraction"]), row["member"])).read()
    limit = float(re.search(r"#\s*derived:\s*stability-limit\s*=\s*(\S+)", ini).group(1))
    ratio = float(row["dt_s"]) / limit
    f = float(row["fraction"])
    # dt = output-interval / n with n the smallest whole number that keeps dt <= f limit: then
    # f limit < output-interval / (n - 1), so dt / (f limit) > (n - 1) / n
    interval = float(re.search(r"(?m)^output-interval\s*=\s*(\S+)", ini).group(1))
    n = round(interval / float(row["dt_s"]))
    if not ((n - 1) / n * f <= ratio <= f * (1 + 1e-12)):
        print("FAIL: member %s of fraction %g runs at %.4f of the limit" % (row["member"], f, ratio)); sys.exit(1)
PY
out="$(run -n 2>&1)"
grep -q "Nothing to be done" <<<"$out" || { echo "$out" | tail -20; echo "FAIL: a second invocation has work to do"; exit 1; }
echo "PASS: 4 runs, members.csv, summary.md; dt within the fractions; nothing left to do"
