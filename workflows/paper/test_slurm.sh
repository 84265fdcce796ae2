#!/usr/bin/env bash
# The paper workflow's Slurm profile against a real Slurm (issue 28 item 23). Starts a private Slurm on this
# machine (Debian's slurm-wlm and munge: munged, slurmctld and one slurmd node "localhost" with the machine's
# CPUs and memory, on free ports, all state in a temporary folder), runs the tiny study (config/tiny.yaml)
# through `sbatch` with profiles/slurm, cancels one case's run with `scancel` while it runs (after its first
# checkpoint) and lets the profile resubmit it, which resumes it from its checkpoint. Tears the cluster down
# at the end, also on failure or Ctrl-C.
#
# Checks: every expected output of the study (as test_tiny.sh), every job ran through Slurm (the controller's
# records), the cancelled job's state is CANCELLED and its log says so, the run had a checkpoint and had not
# finished when it was cancelled, its attempts are a run stopped by SIGTERM and a resume, and its final
# timeseries.csv and broken_bonds.csv are byte-identical to an uninterrupted run of the same command; a
# second invocation has nothing to do.
#
# usage: workflows/paper/test_slurm.sh [ICEBOND]     (default: $ICEBOND, else build/icebond)
#   KEEP=1 keeps the folder; CASE=name picks the cancelled case (default v0.5_h2_sf0.75); SNAKEMAKE_ARGS:
#   further arguments of the workflow's snakemake (e.g. --jobscript FILE to try another jobscript)
# Needs root (slurmd runs jobs, and missing Debian packages are installed with apt-get: slurm-wlm munge
# snakemake python3-numpy python3-scipy python3-matplotlib). Takes 2-3 minutes on 2 cores.
# exit 0: pass; 1: fail; 77: skipped (not root with packages missing, or ICEBOND lacks the CLI the workflow
# is written to).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
t_start=$(date +%s)
target="${CASE:-v0.5_h2_sf0.75}"

# --- what it needs, from Debian's archive ------------------------------------------------------------------
installed() { [ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" = "install ok installed" ]; }
need=()
for p in slurm-wlm munge snakemake python3-numpy python3-scipy python3-matplotlib; do
  installed "$p" || need+=("$p")
done
if ((${#need[@]})); then
  if [ "$(id -u)" != 0 ]; then
    echo "SKIP: missing Debian packages: ${need[*]} (run as root to install them)"
    exit 77
  fi
  echo "installing: ${need[*]}"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y --no-install-recommends "${need[@]}" >/tmp/icebond-test-slurm-apt.log 2>&1; then
    apt-get update >>/tmp/icebond-test-slurm-apt.log 2>&1
    apt-get install -y --no-install-recommends "${need[@]}" >>/tmp/icebond-test-slurm-apt.log 2>&1 ||
      { tail -n 20 /tmp/icebond-test-slurm-apt.log; echo "FAIL: apt-get install ${need[*]}"; exit 1; }
  fi
fi
if [ "$(id -u)" != 0 ]; then
  echo "SKIP: needs root (slurmd starts the jobs)"
  exit 77
fi
source "$repo/workflows/test_common.sh" "$@"
run_help="$("$icebond" run spar-ice --help 2>&1 || true)"
if ! grep -q -- '--checkpoint-every' <<<"$run_help" || ! "$icebond" --help 2>&1 | grep -q resume; then
  echo "SKIP: $icebond lacks run --checkpoint-every or icebond resume"
  exit 77
fi

# --- a private Slurm ----------------------------------------------------------------------------------------
work="$(mktemp -d "${TMPDIR:-/tmp}/icebond-paper-slurm.XXXXXX")"
chmod 755 "$work"
sl="$work/slurm" study="$work/study"
mkdir -p "$sl/munge" "$sl/state" "$sl/spool" "$study"
export SLURM_CONF="$sl/slurm.conf"
munged_pid="" ctld_pid="" slurmd_pid="" smk_pid=""
failed=1
stop() {  # stop process $1 (started here) with SIGTERM, then SIGKILL after $2 s
  local pid="$1" i
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < $2 * 10; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}
teardown() {
  local rc=$? i
  trap - EXIT INT TERM
  stop "$smk_pid" 30
  if [ -n "$ctld_pid" ] && kill -0 "$ctld_pid" 2>/dev/null; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for ((i = 0; i < 600; i++)); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  stop "$slurmd_pid" 10
  stop "$ctld_pid" 10
  stop "$munged_pid" 10
  if ((failed)) || [ "${KEEP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
  echo "test_slurm.sh: $(($(date +%s) - t_start)) s wall"
  exit "$rc"
}
trap teardown EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
fail() { echo "FAIL: $*"; for f in "$sl"/*.log; do echo "--- $f"; tail -n 5 "$f"; done; exit 1; }

read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s:
    x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
# the node as slurmd sees this machine (CPUs, sockets, cores, threads, memory), named localhost
node="$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+/NodeName=localhost NodeAddr=127.0.0.1/')"
cat >"$SLURM_CONF" <<EOF
# written by workflows/paper/test_slurm.sh
ClusterName=icebondtest
SlurmctldHost=localhost
SlurmUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sl/munge/munge.socket
StateSaveLocation=$sl/state
SlurmdSpoolDir=$sl/spool
SlurmctldPidFile=$sl/slurmctld.pid
SlurmdPidFile=$sl/slurmd.pid
SlurmctldLogFile=$sl/slurmctld.log
SlurmdLogFile=$sl/slurmd.log
# pgid finds every process of a job, as the cgroup plugin of a cluster does (linuxproc loses those whose
# parent has exited, which would hide what the profile's jobscript is for)
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$sl/jobcomp.log
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
MinJobAge=3600
KillWait=30
InactiveLimit=0
$node State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
mungekey --create --keyfile="$sl/munge/munge.key" >/dev/null 2>&1 || fail "mungekey"
munged --foreground --socket="$sl/munge/munge.socket" --key-file="$sl/munge/munge.key" \
  --pid-file="$sl/munge/munged.pid" --seed-file="$sl/munge/munged.seed" --log-file="$sl/munged.log" \
  >"$sl/munged.out" 2>&1 &
munged_pid=$!
for ((i = 0; i < 100; i++)); do [ -S "$sl/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$sl/munge/munge.socket" ] || { cat "$sl/munged.out"; fail "munged did not start"; }
slurmctld -D -i -f "$SLURM_CONF" >"$sl/slurmctld.out" 2>&1 &
ctld_pid=$!
slurmd -D -N localhost -f "$SLURM_CONF" >"$sl/slurmd.out" 2>&1 &
slurmd_pid=$!
for ((i = 0; i < 600; i++)); do
  [ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ] && break
  kill -0 "$ctld_pid" 2>/dev/null && kill -0 "$slurmd_pid" 2>/dev/null || break
  sleep 0.1
done
[ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ] || fail "the node did not come up idle: $(sinfo -N 2>&1 | tail -n 1)"
echo "slurm: $(sinfo -h -N -o '%N %t, %c CPUs, %m MB') (ports $ctld_port/$slurmd_port), up after $(($(date +%s) - t_start)) s"

# --- the profile's jobscript against Snakemake's own, on a job whose shell dies at SIGTERM while its child
# takes 2 s to write a file (as the rule's shell and IceBond writing its checkpoint): Slurm kills what is left
# of a job as soon as its jobscript ends
mech="$work/jobscript_check"
mkdir -p "$mech"
cat >"$mech/job.sh" <<'EOF'
#!/bin/bash
bash -c 'trap "sleep 2; echo written >\"\$0\"; exit 143" TERM; touch "$0.started"; sleep 60 & wait' "$1" &
wait
EOF
chmod +x "$mech/job.sh"
default_jobscript="$(/usr/bin/python3 -c 'import os, snakemake.executors as e; print(os.path.join(os.path.dirname(e.__file__), "jobscript.sh"))')"
mech_ids=()
for which in profile snakemake; do
  template="$here/profiles/slurm/icebond-slurm-jobscript.sh"
  [ "$which" = snakemake ] && template="$default_jobscript"
  /usr/bin/python3 - "$template" "$mech/$which.sh" "cd '$mech' && ./job.sh '$mech/$which.ckpt' && exit 0 || exit 1" <<'PY'
import sys
with open(sys.argv[2], "w") as f:
    f.write(open(sys.argv[1]).read().format(properties="{}", exec_job=sys.argv[3]))
PY
  mech_ids+=("$(sbatch --parsable -c 1 --mem=100 -t 5 -o "$mech/$which-%j.out" "$mech/$which.sh")")
done
for ((i = 0; i < 300; i++)); do
  [ -f "$mech/profile.ckpt.started" ] && [ -f "$mech/snakemake.ckpt.started" ] && break
  sleep 0.1
done
scancel "${mech_ids[@]}"
for ((i = 0; i < 300; i++)); do [ -z "$(squeue -h)" ] && break; sleep 0.1; done
[ -f "$mech/profile.ckpt" ] || fail "icebond-slurm-jobscript.sh: the cancelled job's child was killed before it wrote its file"
echo "ok: the profile's jobscript kept a cancelled job alive until its child had written its file (Snakemake's own: $([ -f "$mech/snakemake.ckpt" ] && echo "written too" || echo "killed first"))"

# --- the tiny study through sbatch, with the repository's profile ------------------------------------------
# Only what a 2-core node can hold is overridden: one thread per job, 1 GB, 10 min. Status checks every 0.1 s
# (the profile's 1/s would only make the test slower).
t0=$(date +%s)
"$snakemake" -s "$here/Snakefile" -d "$study" --profile "$here/profiles/slurm" \
  --configfile "$here/config/tiny.yaml" --config icebond="$icebond" \
  --set-threads run_case=1 pilot_case=1 calibrate=1 \
  --default-resources mem_mb=1000 runtime=10 \
  --set-resources run_case:mem_mb=1000 run_case:runtime=10 pilot_case:mem_mb=1000 pilot_case:runtime=10 \
                  calibrate:mem_mb=1000 calibrate:runtime=10 \
  --max-status-checks-per-second 10 --latency-wait 5 ${SNAKEMAKE_ARGS:-} >"$work/snakemake.log" 2>&1 &
smk_pid=$!

# cancel the target's run once it has written its first checkpoint and before it ends
run="$study/runs/$target"
cancel_jid="" at_cancel=""
deadline=$(($(date +%s) + 900))
while kill -0 "$smk_pid" 2>/dev/null; do
  (($(date +%s) < deadline)) || fail "the workflow took over 15 minutes"
  if [ -z "$cancel_jid" ] && [ -f "$run/checkpoint.bin" ]; then
    log="$(grep -l "case=$target" "$study"/logs/slurm/run_case-*.out 2>/dev/null | head -n 1 || true)"
    if [ -n "$log" ]; then
      cancel_jid="${log##*-}" cancel_jid="${cancel_jid%.out}"
      last_t="$(tail -n 1 "$run/timeseries.csv" | cut -d, -f1)"
      state="$(squeue -h -j "$cancel_jid" -o %T 2>/dev/null || true)"
      scancel "$cancel_jid"
      at_cancel="job $cancel_jid ($state) cancelled with checkpoint.bin present, timeseries.csv at t = $last_t s of 0.4 s"
      echo "scancel: $at_cancel"
    fi
  fi
  sleep 0.1
done
set +e
wait "$smk_pid"
smk_rc=$?
set -e
smk_pid=""
if ((smk_rc != 0)); then
  tail -n 40 "$work/snakemake.log"
  fail "the workflow exited with $smk_rc"
fi
echo "workflow through Slurm: $(($(date +%s) - t0)) s"
[ -n "$cancel_jid" ] || fail "never saw $target's run with a checkpoint: nothing was cancelled"

# --- checks -------------------------------------------------------------------------------------------------
bad=0
check() {  # check DESCRIPTION COMMAND...: prints ok/FAIL and the description
  local what="$1"
  shift
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; bad=1; fi
}
cases=(v0.1_h2_sf0.75 v0.3_h2_sf0.75 v0.5_h2_sf0.75 v0.5_h2.5_sf0.75 v0.5_h3_sf0.75 v0.5_h2_sf0.5 v0.5_h2_sf1)
expected=(results/results.csv results/table3_line08.csv results/cases.csv
          results/fig09_ice_force_vs_speed.png results/fig10_psd_surge.png results/fig11_ice_force_vs_thickness.png
          results/fig12_ice_force_vs_flexural_strength.png results/fig13_line08_tension.png
          results/fig14_surge_statistics.png results/fig15_heave_statistics.png
          calibration/h2_sf0.5.ini calibration/h2_sf0.75.ini calibration/h2_sf1.ini calibration/h2.5_sf0.75.ini
          calibration/h3_sf0.75.ini)
for c in "${cases[@]}"; do
  expected+=("pilots/$c.done" "pilots/$c/summary.ini" "runs/$c.done" "runs/$c/timeseries.csv" "runs/$c/summary.ini"
             "runs/$c/scene.ini" "results/cases/$c/fig07_ice_force_surge.png" "results/cases/$c/fig08_six_dof.png")
done
missing=()
for f in "${expected[@]}"; do [ -s "$study/$f" ] || missing+=("$f"); done
check "${#expected[@]} expected outputs of ${#cases[@]} cases exist${missing:+ (missing: ${missing[*]})}" \
  test ${#missing[@]} = 0
rows=$(($(wc -l <"$study/results/results.csv") - 1))
check "results.csv has $rows rows (7 cases)" test "$rows" = 7

# every job ran through Slurm: the controller's completion records (jobcomp/filetxt)
count() { grep "Name=icebond-" "$sl/jobcomp.log" | grep -c "$1" || true; }
n_jobs=$(count "JobId=")
n_done=$(count "JobState=COMPLETED")
n_cancelled=$(count "JobState=CANCELLED")
n_run=$(count "Name=icebond-run_case ")
n_target_logs=$(grep -l "case=$target" "$study"/logs/slurm/run_case-*.out | wc -l)
# 5 calibrations, 7 pilots, 7 runs + 1 resubmission, 7 case figures, the sweep; all and manifest are local
check "Slurm ran $n_jobs jobs: $n_done COMPLETED, $n_cancelled CANCELLED, $n_run of them run_case (expect 28: 27, 1, 8)" \
  test "$n_jobs/$n_done/$n_cancelled/$n_run" = 28/27/1/8
check "$target's run was submitted $n_target_logs times (cancelled, then resubmitted)" test "$n_target_logs" = 2

# the cancelled job
state="$(scontrol show job -o "$cancel_jid" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
check "scontrol: job $cancel_jid JobState=$state" test "$state" = CANCELLED
line="$(grep -m 1 "CANCELLED AT" "$study/logs/slurm/run_case-$cancel_jid.out" || true)"
check "the job's log: ${line:-(no CANCELLED line)}" test -n "$line"
check "at the cancel: $at_cancel" awk -v t="$last_t" 'BEGIN { exit !(t + 0 < 0.4) }'
attempts="$(tail -n +2 "$run/workflow_attempts.csv" | cut -d, -f1,2,5 | tr '\n' ' ')"
check "$target's attempts (attempt,mode,exit_status): $attempts" \
  test "$(tail -n +2 "$run/workflow_attempts.csv" | cut -d, -f2,5 | tr '\n' ' ')" = "run,143 resume,0 "
# IceBond wrote a checkpoint at the SIGTERM (the jobscript kept the job alive for it) and the resubmission
# resumed from that one, not from the last periodic checkpoint
term="$(grep -m 1 "terminated (SIGTERM)" "$run/icebond.log" || true)"
resumed="$(grep -m 1 "resumed at t = " "$run/icebond.log" || true)"
t_term="$(sed -n 's/.* at t = \([^ ]*\) s.*/\1/p' <<<"$term")"
t_resumed="$(sed -n 's/.*resumed at t = \([^ ]*\) s.*/\1/p' <<<"$resumed")"
check "icebond.log: ${term:-(no SIGTERM line)}" awk -v t="${t_term:-nan}" 'BEGIN { exit !(t > 0 && t < 0.4) }'
check "icebond.log: ${resumed:-(no resume line)}" test -n "$t_resumed" -a "$t_resumed" = "$t_term"
line="$(grep -m 1 "icebond-slurm-jobscript.*waiting" "$study/logs/slurm/run_case-$cancel_jid.out" || true)"
check "the job's log: ${line:-(no line of icebond-slurm-jobscript.sh)}" test -n "$line"
check "runs/$target.done: $(grep attempts "$study/runs/$target.done")" grep -qx "attempts = 2" "$study/runs/$target.done"

# the same command, uninterrupted, outside Slurm
eval "cmd=($(cat "$run/workflow_command.txt"))"
for ((i = 0; i < ${#cmd[@]}; i++)); do [ "${cmd[i]}" = --out ] && cmd[i + 1]="$work/reference"; done
(cd "$study" && OMP_NUM_THREADS=1 "${cmd[@]}" >"$work/reference.log" 2>&1) || fail "the uninterrupted run failed"
for f in timeseries.csv broken_bonds.csv; do
  check "$f of the cancelled-and-resumed run equals the uninterrupted run's ($(wc -c <"$run/$f") bytes)" \
    cmp -s "$run/$f" "$work/reference/$f"
done
if "$snakemake" -s "$here/Snakefile" -d "$study" --cores 1 --configfile "$here/config/tiny.yaml" \
    --config icebond="$icebond" -n 2>&1 | grep -q "Nothing to be done"; then
  echo "ok: a second invocation has nothing to do"
else
  echo "FAIL: a second invocation would rerun jobs"; bad=1
fi
if ((bad)); then exit 1; fi
failed=0
echo "PASS: the tiny study through Slurm ($n_jobs sbatch jobs), $target cancelled mid-run and resumed bitwise"
