#!/usr/bin/env bash
# Starts a one-node Slurm on this machine (as root; Debian's slurmctld, slurmd, slurm-client and
# munge installed — `.ci/debian-packages-tests`), as tests/study_slurm.rs does, for the
# benchmarks that run the Slurm example (benches/sobol_study.py --slurm):
#
#     eval "$(bash benches/slurm_up.sh /tmp/slurm)"    # exports SLURM_CONF
#     python benches/sobol_study.py --slurm
#     bash benches/slurm_up.sh /tmp/slurm stop
set -euo pipefail
dir=${1:?usage: slurm_up.sh DIR [stop]}
if [ "${2:-}" = stop ]; then
  for p in "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munged.pid; do
    [ -f "$p" ] && kill "$(cat "$p")" 2>/dev/null || true
  done
  exit 0
fi
mkdir -p "$dir"/state "$dir"/spool
host=$(hostname -s)
cpus=$(nproc)
cat > "$dir/slurm.conf" <<CONF
ClusterName=acmbench
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerParameters=sched_interval=1
NodeName=$host CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
if ! munge -n >/dev/null 2>&1; then
  [ -f /etc/munge/munge.key ] || mungekey --create
  mkdir -p /run/munge
  chown munge:munge /run/munge /etc/munge/munge.key 2>/dev/null || true
  munged --force --pid-file="$dir/munged.pid"
fi
slurmctld -f "$dir/slurm.conf"
slurmd -f "$dir/slurm.conf"
for _ in $(seq 60); do
  [ "$(SLURM_CONF="$dir/slurm.conf" sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 1
done
echo "export SLURM_CONF=$dir/slurm.conf"
