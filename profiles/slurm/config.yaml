# SLURM cluster: snakemake --workflow-profile none --profile profiles/slurm [--configfile ...] [target]
# Needs snakemake-executor-plugin-slurm (pip install -e '.[slurm]'); see README.md here.
executor: slurm
jobs: 100                  # jobs queued at once
scheduler: greedy
rerun-incomplete: true
printshellcmds: false      # every rule runs a script or a one-line cp: the shell command would print "None"
keep-going: false
show-failed-logs: true
latency-wait: 60           # shared file systems may show outputs late
# Job states from squeue, not sacct: on a cluster without accounting (no slurmdbd) sacct fails and
# the plugin waits forever for finished jobs.  squeue lists a job until MinJobAge after it ends
# (default 300 s, longer than the plugin's longest poll interval, 180 s); where MinJobAge is below
# 3x the first poll interval (120 s) the plugin falls back to sacct by itself.  See README.md.
slurm-status-command: squeue
default-resources:
  slurm_partition: "main"  # change to your cluster's partition
  # slurm_account: "..."   # uncomment if your cluster requires an account
  mem_mb: 2000
  cpus_per_task: 1
  runtime: 15              # minutes; `simulate` and `trace` set their own
