# Sourced: a one-machine Slurm cluster from Debian's packages (slurm-wlm, munge) in a scratch
# folder, for the study tests and the study benchmark (docs/studies.md, "On Slurm";
# /work/shared/design/dependency-facts.md, "Slurm"): munged, slurmctld and slurmd as root, on the
# loopback address, with their own ports, sockets, spool and state folders and pid files, no
# systemd, no cgroups, no accounting. Stopped by their pids (slurm_cluster_stop, also from a trap).
#
# slurm_cluster_start DIR: 0 when the node is idle (about 5 s), 1 with the reason in
# $slurm_cluster_why otherwise. After it, sbatch and squeue reach the cluster through SLURM_CONF.

slurm_cluster_pids=()
slurm_cluster_why=

slurm_cluster_stop() {
  local pid
  for pid in "${slurm_cluster_pids[@]}"; do
    kill "$pid" 2>/dev/null || true
  done
  for pid in "${slurm_cluster_pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  slurm_cluster_pids=()
}

# A free TCP port on the loopback address.
slurm_cluster_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

slurm_cluster_start() {
  local dir=$1 cpus=${2:-2}
  local missing=
  for program in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$program" >/dev/null || missing="$missing $program"
  done
  if [ -n "$missing" ]; then slurm_cluster_why="not installed:$missing (apt-get install slurm-wlm munge)"; return 1; fi
  if [ "$(id -u)" != 0 ]; then slurm_cluster_why="the one-machine cluster's daemons run as root, and this is uid $(id -u)"; return 1; fi
  if [ ! -r /etc/munge/munge.key ]; then slurm_cluster_why="no munge key (/etc/munge/munge.key; munge's package makes it)"; return 1; fi
  mkdir -p "$dir/munge" "$dir/spool" "$dir/state" "$dir/log"
  chmod 700 "$dir/munge"
  munged --force --socket="$dir/munge/socket" --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/seed" \
    --log-file="$dir/log/munged.log" --key-file=/etc/munge/munge.key >"$dir/log/munged.out" 2>&1 || {
    slurm_cluster_why="munged did not start: $(tail -1 "$dir/log/munged.out")"; return 1; }
  for _ in $(seq 50); do [ -s "$dir/munge/munged.pid" ] && break; sleep 0.1; done
  slurm_cluster_pids+=("$(cat "$dir/munge/munged.pid")")
  local controller_port node_port
  controller_port=$(slurm_cluster_port)
  node_port=$(slurm_cluster_port)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=rubicon-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SchedulerType=sched/backfill
MpiDefault=none
SchedulerParameters=sched_interval=1
MinJobAge=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=4000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$dir/slurm.conf" -i >"$dir/log/slurmctld.out" 2>&1 || {
    slurm_cluster_why="slurmctld did not start: $(tail -2 "$dir/log/slurmctld.log" "$dir/log/slurmctld.out" 2>/dev/null | tr '\n' ' ')"; return 1; }
  for _ in $(seq 50); do [ -s "$dir/slurmctld.pid" ] && break; sleep 0.1; done
  [ -s "$dir/slurmctld.pid" ] && slurm_cluster_pids+=("$(cat "$dir/slurmctld.pid")")
  slurmd -f "$dir/slurm.conf" >"$dir/log/slurmd.out" 2>&1 || {
    slurm_cluster_why="slurmd did not start: $(tail -2 "$dir/log/slurmd.log" "$dir/log/slurmd.out" 2>/dev/null | tr '\n' ' ')"; return 1; }
  for _ in $(seq 50); do [ -s "$dir/slurmd.pid" ] && break; sleep 0.1; done
  [ -s "$dir/slurmd.pid" ] && slurm_cluster_pids+=("$(cat "$dir/slurmd.pid")")
  for _ in $(seq 300); do
    if sinfo -h -o %t 2>/dev/null | grep -qx idle; then return 0; fi
    sleep 0.1
  done
  slurm_cluster_why="the node did not become idle in 30 s: $(sinfo -h 2>&1 | head -1); $(tail -2 "$dir/log/slurmctld.log" | tr '\n' ' ')"
  return 1
}
