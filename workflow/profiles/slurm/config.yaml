# Snakemake 7 profile for a SLURM cluster: snakemake --profile workflow/profiles/slurm
# Each job stays one process using TBB threads on one node (threads: from the rule).
slurm: true
jobs: 50                      # jobs queued at once
default-resources:
  - slurm_partition=compute   # set to your partition
  - runtime=240               # minutes per job (paper-scale hydrate runs take < 1 h on 2 cores)
  - mem_mb=4000
latency-wait: 60
rerun-incomplete: true        # a job killed by the scheduler is rerun (triaxial resumes from its checkpoint)
printshellcmds: true
# Snakemake 7 turns any rate above 1 into 0.03 checks/s for SLURM, so with many jobs queued
# a finished one is noticed only many minutes later (and, on a cluster without accounting,
# after scontrol has forgotten it); one check a second is light for any controller.
max-status-checks-per-second: 1
