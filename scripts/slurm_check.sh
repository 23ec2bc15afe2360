#!/usr/bin/env bash
# Real-SLURM check of profiles/slurm: start a one-node SLURM on this machine, run a small
# target of config/ci.yaml through the profile in a scratch copy of the tracked files, and compare
# its results with the committed full run's, row by row (runs are deterministic, so they must be
# equal; scripts/same_as_committed.py).  The cluster's key, state and logs live in a temporary
# directory, its configuration in /etc/slurm/slurm.conf while it runs.  Needs root and apt-get
# (Debian/Ubuntu); skips otherwise.  Uses .venv (scripts/setup.sh) with the `slurm` extra.
set -euo pipefail
cd "$(dirname "$0")/.."
[ "$(id -u)" = 0 ] || { echo "slurm check: skipped (needs root to install and run SLURM)"; exit 0; }
command -v apt-get >/dev/null || { echo "slurm check: skipped (no apt-get)"; exit 0; }
export PATH="$PWD/.venv/bin:$PATH"   # one BLAS thread per job: arhc.numerics
# The intercept aggregate's committed copy on one seed: 4 simulations and their aggregate through
# SLURM, the copy on this host (a local rule).  Few jobs, as each SLURM job parses the workflow
# again and waits for the plugin's next status poll.
target=report/data/intercept/legs.csv

packages=(munge slurmctld slurmd slurm-client)
if [ "$(dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null | grep -c ' installed$')" != "${#packages[@]}" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi
EXTRAS=test,slurm bash scripts/setup.sh

# The default path: the jobstep plugin drops SLURM_CONF from the environment of the job's srun.
conf=/etc/slurm/slurm.conf
marker="# written by scripts/slurm_check.sh"
[ ! -e "$conf" ] || grep -qx "$marker" "$conf" || { echo "slurm check: $conf exists, not overwriting it"; exit 1; }
tmp=$(mktemp -d)
chmod 755 "$tmp"   # munged wants its socket's directories searchable by all
pids=()
cleanup() {
  local status=$? i
  if [ "$status" != 0 ]; then
    tail -n 20 "$tmp"/*.log 2>/dev/null || true
    find "$tmp"/slurm/output/ci/.snakemake/slurm_logs "$tmp"/slurm/output/ci/logs -name "*.log" -print -exec head -n 40 {} \; 2>/dev/null | head -n 120 || true
    if timeout 10 scancel --user=root 2>/dev/null; then sleep 2; fi   # slurmd ends the jobs' processes
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do   # slurmd, slurmctld, then munged
    kill "${pids[i]}" 2>/dev/null || true
    wait "${pids[i]}" 2>/dev/null || true
  done
  rm -rf "$tmp" "$conf"
  echo "slurm check: $([ "$status" = 0 ] && echo OK || echo FAILED) (${SECONDS}s wall)"
}
trap cleanup EXIT
trap 'exit 1' INT TERM   # an interrupted check has failed
# Daemons in the foreground ($! is the daemon) of their own session, so ^C or a signal to the
# script's process group reaches snakemake (which cancels its jobs) but not them; quiet, they log
# to $tmp/*.log, shown on failure.
daemon() {
  setsid "$@" >/dev/null 2>&1 &
  pids+=($!)
}

# A private munge daemon (own key and socket) so a system munged, if any, is left alone.
mungekey -c -k "$tmp/munge.key"
daemon munged -F --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" \
  --seed-file="$tmp/munge.seed" --log-file="$tmp/munged.log"
timeout 10 bash -c "until [ -S '$tmp/munge.sock' ]; do sleep 0.2; done"

partition=$(python -c 'import yaml; print(yaml.safe_load(open("profiles/slurm/config.yaml"))["default-resources"]["slurm_partition"])')
memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
mkdir "$tmp/ctld" "$tmp/d"
# No accounting (no slurmdbd): what the profile must cope with.  proctrack/linuxproc and
# task/none need no cgroups, which containers often lack.
cat >"$conf" <<EOF
$marker
ClusterName=ci
SlurmctldHost=localhost
SlurmUser=root
AuthInfo=socket=$tmp/munge.sock
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/d
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=$memory State=UNKNOWN
PartitionName=$partition Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
daemon slurmctld -D
daemon slurmd -D -N localhost
timeout 60 bash -c 'until sinfo -h -o %t 2>/dev/null | grep -qx idle; do sleep 1; done'

# The target in a fresh copy of the tracked files.  A hung run fails after 300 s (-k: on SIGTERM
# snakemake still waits for the jobs it submitted); --foreground keeps snakemake in the script's
# process group.  The first status poll after 5 s instead of 40 s: only for this test, the profile
# keeps the default.
mkdir "$tmp/slurm"
git ls-files -z | xargs -0 cp --parents -t "$tmp/slurm"
echo "seeds: {first: 0, count: 1}" >"$tmp/one-seed.yaml"
(cd "$tmp/slurm" && timeout --foreground -k 10 300 snakemake --workflow-profile none --profile profiles/slurm "$target" \
  --slurm-init-seconds-before-status-checks=5 --configfile config/ci.yaml "$tmp/one-seed.yaml")
jobs=$(squeue -h -t COMPLETED -o %i | wc -l)   # finished jobs stay listed for MinJobAge (300 s)
[ "$jobs" = 5 ] || { echo "$jobs jobs ran through SLURM, not the 4 simulations and their aggregate"; exit 1; }
echo "SLURM: $jobs jobs completed"
python -B scripts/same_as_committed.py "$tmp/slurm/output/ci/report/data" report/data
