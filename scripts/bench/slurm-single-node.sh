#!/bin/bash
# Runs COMMAND against a private single-node Slurm cluster on this machine:
#   scripts/bench/slurm-single-node.sh DIR COMMAND [ARGS...]
# Starts munged (own key and socket), slurmctld and slurmd (root, proctrack/linuxproc, no
# cgroups) with their configuration, state and logs under DIR, exports SLURM_CONF, waits
# until the node is idle, runs COMMAND, then stops the daemons it started (by pid).
# Needs Debian's slurmctld, slurmd, slurm-client and munge. Exit status: COMMAND's; 77 when
# the cluster could not be started (the reason is printed).
set -uo pipefail
dir=$(mkdir -p "$1" && cd "$1" && pwd); shift
host=$(hostname)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
port=${CORVID_SLURM_PORT:-$(( 20000 + RANDOM % 20000 ))}
mkdir -p "$dir"/{state,spool,log,munge}
pids=()
stop() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
}
trap stop EXIT
give_up() { echo "slurm-single-node: $*" >&2; tail -n 5 "$dir"/log/*.log >&2 2>/dev/null; exit 77; }

for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || give_up "$tool is not installed"
done
PATH=$PATH:/usr/sbin
head -c 1024 /dev/urandom > "$dir/munge/munge.key" && chmod 600 "$dir/munge/munge.key"
chmod 700 "$dir/munge"
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.sock" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/munged.seed" || give_up "munged did not start"
for _ in $(seq 1 50); do [ -s "$dir/munge/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$dir/munge/munged.pid")")

cat > "$dir/slurm.conf" <<CONF
ClusterName=corvid
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i || give_up "slurmctld did not start"
for _ in $(seq 1 50); do [ -s "$dir/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$dir/slurmctld.pid")")
slurmd -f "$SLURM_CONF" || give_up "slurmd did not start"
for _ in $(seq 1 50); do [ -s "$dir/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$dir/slurmd.pid")")
for _ in $(seq 1 300); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.1
done
sinfo -h -o %T 2>/dev/null | grep -q idle || give_up "the node did not become idle"
"$@"
