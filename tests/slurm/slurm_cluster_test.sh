#!/usr/bin/env bash
# Integration test on a real Slurm: starts a one-machine cluster (munge, slurmctld, slurmd with a private
# slurm.conf), submits a small experiment with experiments/slurm/submit.sh (a 3-shard job array and the dependent
# merge), waits, and checks that the merged database holds exactly the results of a single-process run. It stops
# every daemon it started. Needs root and Debian's slurm-wlm and munge (./setup.sh test installs them); exits 77
# (CTest: skipped), saying why, when they are missing.
#   tests/slurm/slurm_cluster_test.sh GRIPPERLAB_EXE SOURCE_DIR
set -euo pipefail
exe=$(realpath "$1") src=$(realpath "$2")
skip() { echo "SKIPPED: $*"; exit 77; }
[[ $(id -u) -eq 0 ]] || skip "needs root to start slurmctld, slurmd and munged"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is missing (Debian packages slurm-wlm and munge)"
done

tmp=$(mktemp -d /tmp/gripperlab-slurm.XXXXXX)
started_munge=0
cleanup() {
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid"; do
    [[ -f "$pidfile" ]] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  if ((started_munge)) && [[ -f /run/munge/munged.pid ]]; then kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true; fi
  sleep 1
  rm -rf "$tmp"
}
trap cleanup EXIT

# munge: the key and the run directory, owned by munge; start it unless one is already answering.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  [[ -f /etc/munge/munge.key ]] || mungekey -c
  chown munge: /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  mkdir -p /run/munge && chown munge: /run/munge
  munged --force 2>/dev/null
  started_munge=1
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi
munge -n | unmunge | grep -q "STATUS: *Success" || { echo "FAIL: munge does not answer"; exit 1; }

host=$(hostname)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=gripperlabtest
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/ctld.log
SlurmdLogFile=$tmp/d.log
SlurmUser=root
ReturnToService=2
NodeName=$host CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 120); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || { echo "FAIL: the node did not come up"; cat "$tmp/ctld.log" "$tmp/d.log"; exit 1; }

cp "$src/tests/data/small.yaml" "$tmp/small.yaml"  # the experiment tests/runner/batch_test.cpp runs
read -r array merge < <(GRIPPERLAB="$exe" "$src/experiments/slurm/submit.sh" "$tmp/small.yaml" "$tmp/out" 3 --cpus-per-task=1)
echo "submitted array $array and merge $merge"
for _ in $(seq 600); do
  [[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ]] && break
  sleep 1
done
[[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ]] || { echo "FAIL: jobs still queued after 10 minutes"; squeue; exit 1; }
cat "$tmp/out/logs/"*.out
for i in 0 1 2; do
  [[ -f "$tmp/out/shards/$i/results.sqlite" ]] || { echo "FAIL: shard $i wrote no database"; exit 1; }
done
[[ -f "$tmp/out/results.sqlite" && -f "$tmp/out/report.html" ]] || { echo "FAIL: the merge job wrote no database or report"; exit 1; }

"$exe" run "$tmp/small.yaml" --out "$tmp/single" --no-report >/dev/null 2>&1
merged=$("$exe" export "$tmp/out/results.sqlite" --digest)
single=$("$exe" export "$tmp/single" --digest)
echo "merged digest $merged, single-process digest $single"
[[ "$merged" == "$single" ]] || { echo "FAIL: the merged shards differ from a single-process run"; exit 1; }
echo "PASS: 3 shards on Slurm, merged, equal a single-process run"
