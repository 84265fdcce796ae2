# Snakemake 7 profile (Debian 12's snakemake 7.21) that submits every job of workflows/paper to Slurm.
#
#   snakemake -s workflows/paper/Snakefile -d /scratch/$USER/icebond-paper \
#             --profile workflows/paper/profiles/slurm [--configfile my.yaml] [--config duration=300]
#
# Run it on a login node (in tmux or screen: Snakemake waits for the jobs). Edit the sbatch line for
# your site (--account, --partition, --qos). Each spar-ice run writes a checkpoint every
# `checkpoint_every` simulated seconds; when a job hits its --time limit Slurm sends SIGTERM, IceBond
# writes a checkpoint and exits non-zero, and `restart-times` resubmits the job, which resumes the run
# (scripts/run_case.sh). So `runtime` below may be shorter than a whole case.
# Snakemake >= 8 removed `cluster:`; there, use `executor: slurm` (snakemake-executor-plugin-slurm) with the
# same resources, or `executor: cluster-generic` with this sbatch line as `cluster-generic-submit-cmd`.
#
# Tested against a real Slurm (22.05, Debian 12's slurm-wlm) by workflows/paper/test_slurm.sh, which starts
# a controller and a node on the machine and cancels one run mid-way. The two scripts beside this file are
# what that needs: icebond-slurm-status.sh tells Snakemake a job's state from sacct/scontrol (a job killed by
# Slurm writes no marker file, so without it Snakemake would wait forever instead of resubmitting), and
# icebond-slurm-jobscript.sh keeps the job alive after Slurm's SIGTERM until IceBond has written its
# checkpoint (Snakemake's own jobscript ends at once, and Slurm then kills the run mid-write).
cluster: >-
  mkdir -p logs/slurm &&
  sbatch --parsable
  --job-name=icebond-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=logs/slurm/{rule}-%j.out
cluster-cancel: scancel
cluster-status: icebond-slurm-status.sh     # found beside this file (Snakemake looks in the profile)
jobscript: icebond-slurm-jobscript.sh
max-status-checks-per-second: 1             # sacct/scontrol calls, spread over the queued jobs
jobs: 20                      # jobs queued at once (there are 7 runs and 5 calibrations)
max-jobs-per-second: 2
latency-wait: 120             # shared file systems show a job's outputs late
restart-times: 3              # resubmit a failed job (a run resumes from its checkpoint)
rerun-incomplete: true
keep-going: true              # one failed case does not stop the others
printshellcmds: true
local-cores: 1                # the manifest rule runs on the login node
default-resources:
  - mem_mb=4000
  - runtime=60                # minutes
set-threads:
  - run_case=16               # OpenMP threads of one spar-ice run (IceBond's --threads)
  - pilot_case=16             # the pilot of each case (initial_offset: pilot), pilot_duration simulated s
  - calibrate=4
set-resources:
  - run_case:runtime=1440     # 24 h per submission; the run resumes across submissions
  - run_case:mem_mb=16000
  - pilot_case:runtime=240
  - pilot_case:mem_mb=16000
  - calibrate:runtime=120
