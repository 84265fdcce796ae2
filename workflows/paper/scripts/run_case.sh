#!/usr/bin/env bash
# One spar-ice case of the paper workflow (the Snakefile's run_case rule).
#
# usage: run_case.sh ICEBOND RUN_DIR DONE_FILE CALIBRATION_INI THREADS DURATION [icebond run arguments...]
#
# Reads bond_youngs_modulus_Pa, bond_strength_Pa and bond_shear_strength_Pa from the calibration, then runs
#   ICEBOND run spar-ice --out RUN_DIR --threads THREADS ARGS... --set bond-youngs-modulus=.. \
#                        --set bond-strength=.. --set bond-shear-strength=..
# If RUN_DIR holds a checkpoint of exactly this command (a run stopped by Ctrl-C or a Slurm time limit),
# it continues it with `ICEBOND resume RUN_DIR` instead; any other RUN_DIR is removed and run afresh.
# IceBond's output goes to RUN_DIR/icebond.log, appended across attempts (Snakemake empties its own log of
# a job before each attempt). On success it writes DONE_FILE (key = value: wall time summed over attempts,
# threads, attempts). A SIGTERM or SIGINT is passed on to IceBond, which writes a checkpoint and exits; the
# script waits for it and records the attempt with IceBond's exit status.
set -euo pipefail
if (($# < 6)); then
  sed -n '2,11p' "$0" >&2
  exit 2
fi
icebond="$1" dir="$2" done_file="$3" calibration="$4" threads="$5" duration="$6"
shift 6
[ -n "$dir" ] && [ "$dir" != "/" ] || { echo "run_case.sh: bad run directory '$dir'" >&2; exit 2; }
[ -x "$icebond" ] || { echo "run_case.sh: no IceBond binary at $icebond (build it, or set config icebond)" >&2; exit 2; }

ini_value() {  # last "key = value" of $2 in INI file $1 (comments and [sections] ignored)
  sed -n -E "s/^[[:space:]]*$2[[:space:]]*[=:][[:space:]]*([^#;[:space:]]+).*$/\1/p" "$1" | tail -n 1
}
bond_args=()
for pair in bond_youngs_modulus_Pa:bond-youngs-modulus bond_strength_Pa:bond-strength \
            bond_shear_strength_Pa:bond-shear-strength; do
  key="${pair%%:*}" param="${pair#*:}"
  value="$(ini_value "$calibration" "$key")"
  [ -n "$value" ] || { echo "run_case.sh: $calibration has no $key" >&2; exit 1; }
  bond_args+=(--set "$param=$value")
done

cmd=("$icebond" run spar-ice --out "$dir" --threads "$threads" "$@" "${bond_args[@]}")
printf -v cmd_text '%q ' "${cmd[@]}"
export OMP_NUM_THREADS="$threads"

has_checkpoint() { compgen -G "$dir/*checkpoint*" >/dev/null || compgen -G "$dir/*.ckpt" >/dev/null; }
mode=run
if [ -f "$dir/workflow_command.txt" ] && [ "$(cat "$dir/workflow_command.txt")" = "$cmd_text" ] && has_checkpoint; then
  mode=resume
else
  rm -rf -- "$dir"
  mkdir -p -- "$dir"
  printf '%s' "$cmd_text" >"$dir/workflow_command.txt"
  printf 'attempt,mode,start_utc,wall_s,exit_status\n' >"$dir/workflow_attempts.csv"
fi

attempt=$(($(wc -l <"$dir/workflow_attempts.csv")))
start_utc="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
t0="$(date +%s.%N)"
log="$dir/icebond.log"
echo "[run_case] attempt $attempt ($mode) at $start_utc: $cmd_text" | tee -a "$log"
echo "[run_case] IceBond's output: $log"
# IceBond runs in the background so that a SIGTERM or SIGINT sent to this script (Slurm's scancel or --time
# limit, which signal every process of the job; a kill of this script alone) does not end the script before
# IceBond has written its checkpoint: the signal is passed on, and the script waits for IceBond to exit and
# records the attempt.
forward() { echo "[run_case] SIG$1: IceBond writes a checkpoint and stops" >>"$log"; kill -s "$1" "$pid" 2>/dev/null || true; }
trap 'forward TERM' TERM
trap 'forward INT' INT
if [ "$mode" = resume ]; then
  "$icebond" resume "$dir" >>"$log" 2>&1 &
else
  "${cmd[@]}" >>"$log" 2>&1 &
fi
pid=$!
set +e
while :; do
  wait "$pid"
  rc=$?
  # a wait interrupted by a trapped signal returns > 128 while IceBond still runs: wait again
  if ((rc > 128)) && kill -0 "$pid" 2>/dev/null; then continue; fi
  break
done
set -e
trap - TERM INT
wall="$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')"
printf '%d,%s,%s,%s,%d\n' "$attempt" "$mode" "$start_utc" "$wall" "$rc" >>"$dir/workflow_attempts.csv"
if ((rc != 0)); then
  tail -n 20 "$log" >&2
  echo "[run_case] icebond exited with $rc after ${wall} s; outputs so far are in $dir" | tee -a "$log" >&2
  exit "$rc"
fi
total="$(awk -F, 'NR > 1 { s += $4 } END { printf "%.3f", s }' "$dir/workflow_attempts.csv")"
{
  echo "# spar-ice case run by workflows/paper (run_case.sh)"
  echo "run_dir = $dir"
  echo "duration_s = $duration"
  echo "threads = $threads"
  echo "attempts = $attempt"
  echo "wall_s = $total"
  echo "finished_utc = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host = $(hostname)"
} >"$done_file.tmp"
mv -f -- "$done_file.tmp" "$done_file"
echo "[run_case] done in ${total} s wall over $attempt attempt(s)" | tee -a "$log"
