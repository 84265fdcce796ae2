#!/usr/bin/env bash
# Snakemake's --cluster-status command of the Slurm profile (config.yaml: cluster-status): prints one word,
# running, success or failed, for the Slurm job id $1. Without it Snakemake 7 waits for a marker file that
# the job writes on its last line, which a job killed by Slurm (scancel, --time, a node failure, memory)
# never writes: the workflow would wait forever instead of resubmitting the job.
#
# The state comes from scontrol (the controller's own view, kept MinJobAge seconds after the job ends, 300
# by default), else from sacct (accounting, for a job the controller has forgotten). scontrol first because
# it shows a cancelled or timed-out job as COMPLETING until its processes are gone (sacct says CANCELLED at
# once): reporting "failed" then would resubmit the run while the old job still writes its checkpoint. A
# controller that does not answer gives "running" (the next check asks again).
set -uo pipefail
id="${1%%;*}"  # sbatch --parsable prints "jobid[;cluster]"
state=""
for try in 1 2 3; do
  if out="$(scontrol show job -o "$id" 2>&1)"; then
    state="$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<<"$out" | head -n 1)"
  fi
  if [ -z "$state" ]; then
    state="$(sacct -j "$id" -X -n -P -o State 2>/dev/null | head -n 1)"
    state="${state%% *}"  # "CANCELLED by 0"
  fi
  [ -n "$state" ] && break
  if grep -q "Invalid job id" <<<"$out"; then
    # unknown to the controller and (if there is one) to accounting: ended long ago, or never existed
    echo "icebond-slurm-status: job $id is unknown to scontrol and sacct" >&2
    echo failed
    exit 0
  fi
  sleep "$try"
done
case "$state" in
  COMPLETED) echo success ;;
  PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | REQUEUE_FED | REQUEUE_HOLD | RESIZING | \
    RESV_DEL_HOLD | SIGNALING | STAGE_OUT | STOPPED | POWER_UP_NODE | "") echo running ;;
  *) echo failed ;;  # FAILED, CANCELLED, TIMEOUT, NODE_FAIL, OUT_OF_MEMORY, PREEMPTED, BOOT_FAIL, DEADLINE, ...
esac
