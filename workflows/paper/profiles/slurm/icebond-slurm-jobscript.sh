#!/bin/bash
# properties = {properties}
# Snakemake's jobscript for the Slurm profile (config.yaml: jobscript; Snakemake fills in the two fields in
# braces, so every literal brace below is doubled). Slurm stops a job that is cancelled (scancel) or reaches
# its --time by sending SIGTERM to all of its processes, and kills whatever is left as soon as this script
# ends. The rule's shell dies at the SIGTERM and the job's snakemake then exits, while IceBond (waited for by
# scripts/run_case.sh) is still writing its checkpoint. So after a SIGTERM this script waits, on exit, until
# the other processes of its process group (the job's) are gone; Slurm's SIGKILL after KillWait still bounds
# it. The next submission resumes the run from that checkpoint.
stopping=0
trap 'stopping=1; echo "[icebond-slurm-jobscript] SIGTERM at $(date -u +%H:%M:%S): waiting for the job to stop" >&2' TERM
others_left() {{  # a live process other than this shell in this shell's process group (from /proc)
  local f line state ppid pgrp
  for f in /proc/[0-9]*/stat; do
    [ "$f" = "/proc/$$/stat" ] && continue
    read -r line 2>/dev/null <"$f" || continue
    read -r state ppid pgrp _ <<<"${{line##*) }}"
    [ "$pgrp" = "$$" ] && [ "$state" != Z ] && return 0
  done
  return 1
}}
wait_for_job() {{
  local i line state ppid pgrp
  ((stopping)) || return 0
  read -r line </proc/$$/stat && read -r state ppid pgrp _ <<<"${{line##*) }}"
  [ "$pgrp" = "$$" ] || return 0  # not a process group leader (not started by slurmstepd): nothing to tell
  for ((i = 0; i < 1200; i++)); do
    others_left || break
    sleep 0.5
  done
  echo "[icebond-slurm-jobscript] the job's processes stopped at $(date -u +%H:%M:%S)" >&2
}}
trap wait_for_job EXIT
{exec_job}
