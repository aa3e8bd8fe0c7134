#!/usr/bin/env bash
# Starts a one-node Slurm cluster on 127.0.0.1 from Debian's packages (munge, slurmctld, slurmd,
# slurm-client) for testing DockSight's Slurm studies: everything (munge key and socket, slurm.conf,
# state, spool, logs, PIDs) lives in STATE_DIR; nothing under /etc, /run or systemd is used, and
# the ports are not Slurm's defaults, so an installed cluster is not touched. Runs as root (as CI
# does) or as any user who can write STATE_DIR.
#   scripts/slurm/start-local-slurm.sh STATE_DIR
#   export SLURM_CONF=STATE_DIR/slurm.conf      # then sinfo, sbatch, squeue ... use this cluster
#   scripts/slurm/stop-local-slurm.sh STATE_DIR
# Re-running it while the cluster answers does nothing; after a crash it ends what is left (by
# PID), and starts afresh. Exit status: 0 running, 1 failed to start (the logs' tails are
# printed), 2 bad usage, 3 the Slurm or munge programs are not installed.
# Environment: DOCKSIGHT_SLURM_PORT (slurmctld's port, slurmd uses the next; default 26817),
# DOCKSIGHT_SLURM_START_TIMEOUT_S (how long to wait for the node to be idle; default 60).
set -uo pipefail
if [ $# -ne 1 ] || [ "$1" = -h ] || [ "$1" = --help ]; then
  echo "usage: $0 STATE_DIR" >&2
  exit 2
fi
script_dir=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=local-slurm-layout.sh
source "$script_dir/local-slurm-layout.sh"

missing=()
for program in munged mungekey munge slurmctld slurmd sinfo sbatch squeue scancel; do
  command -v "$program" >/dev/null 2>&1 || [ -x "/usr/sbin/$program" ] || missing+=("$program")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "start-local-slurm: not installed: ${missing[*]} (Debian packages munge slurmctld slurmd slurm-client;" \
       "scripts/install-deps.sh installs them)" >&2
  exit 3
fi
export PATH="$PATH:/usr/sbin"

local_slurm_layout "$1"
export SLURM_CONF="$SLURM_CONF_FILE"
ctld_port="${DOCKSIGHT_SLURM_PORT:-26817}"
slurmd_port=$((ctld_port + 1))
timeout_s="${DOCKSIGHT_SLURM_START_TIMEOUT_S:-60}"

node_state() { timeout 10 sinfo -h -n localhost -o %T 2>/dev/null | head -n 1; }

print_log_tails() {
  local log
  for log in "$MUNGE_KEY_DIR/munged.log" "$LOG_DIR/slurmctld.log" "$LOG_DIR/slurmd.log"; do
    [ -f "$log" ] || continue
    echo "---- last lines of $log" >&2
    tail -n 15 "$log" >&2
  done
}

fail() {
  echo "start-local-slurm: $*" >&2
  print_log_tails
  "$script_dir/stop-local-slurm.sh" "$STATE_DIR" >&2
  exit 1
}

# Already up: nothing to do.
if [ -n "$(local_slurm_live_pid "$MUNGED_PID_FILE")" ] && [ -n "$(local_slurm_live_pid "$SLURMCTLD_PID_FILE")" ] &&
   [ -n "$(local_slurm_live_pid "$SLURMD_PID_FILE")" ] && [ "$(node_state)" = idle ]; then
  echo "start-local-slurm: already running in $STATE_DIR"
  echo "export SLURM_CONF=$SLURM_CONF_FILE"
  exit 0
fi
# Whatever a crashed or half-started run left: ended by PID, then a clean start.
"$script_dir/stop-local-slurm.sh" "$STATE_DIR" >/dev/null

# A Unix socket path is limited to 107 bytes.
if [ ${#MUNGE_SOCKET} -gt 100 ]; then
  echo "start-local-slurm: STATE_DIR '$STATE_DIR' is too long for munge's socket path; choose a shorter one" >&2
  exit 2
fi
# munged refuses a socket in a directory that not everyone may enter; STATE_DIR itself is made
# so below, the directories above it are the caller's.
ancestor=$(dirname "$STATE_DIR")
while [ "$ancestor" != / ]; do
  if [ "$(( 0$(stat -c %a "$ancestor") & 1 ))" -eq 0 ]; then
    echo "start-local-slurm: munged needs every directory above its socket to be searchable by all, and" \
         "'$ancestor' is not (chmod o+x '$ancestor', or choose another STATE_DIR)" >&2
    exit 2
  fi
  ancestor=$(dirname "$ancestor")
done
for port in "$ctld_port" "$slurmd_port"; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
    echo "start-local-slurm: port $port on 127.0.0.1 is in use; set DOCKSIGHT_SLURM_PORT to another port" >&2
    exit 1
  fi
done

chmod 755 "$STATE_DIR"
mkdir -p "$MUNGE_KEY_DIR" "$RUN_DIR" "$LOG_DIR" "$SLURMCTLD_STATE_DIR" "$SLURMD_SPOOL_DIR"
chmod 700 "$MUNGE_KEY_DIR"
chmod 755 "$RUN_DIR"
rm -rf "${SLURMCTLD_STATE_DIR:?}"/* "${SLURMD_SPOOL_DIR:?}"/*
if [ ! -s "$MUNGE_KEY" ]; then
  mungekey --create --keyfile="$MUNGE_KEY" || fail "could not create the munge key $MUNGE_KEY"
fi
chmod 600 "$MUNGE_KEY"

cpus=$(nproc)
# Half the machine's memory: a node that claims more than it has is drained by slurmctld.
memory_mb=$(awk '/^MemTotal:/ {print int($2 / 1024 / 2)}' /proc/meminfo)
cat > "$SLURM_CONF_FILE" <<CONF
# DockSight's local test cluster, written by scripts/slurm/start-local-slurm.sh.
ClusterName=docksight-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET
StateSaveLocation=$SLURMCTLD_STATE_DIR
SlurmdSpoolDir=$SLURMD_SPOOL_DIR
SlurmctldPidFile=$SLURMCTLD_PID_FILE
SlurmdPidFile=$SLURMD_PID_FILE
SlurmctldLogFile=$LOG_DIR/slurmctld.log
SlurmdLogFile=$LOG_DIR/slurmd.log
# No cgroups and no systemd: processes are tracked through /proc.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
# Cores are the consumable resource, so array tasks of one core each run side by side.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

munged --socket="$MUNGE_SOCKET" --key-file="$MUNGE_KEY" --pid-file="$MUNGED_PID_FILE" \
  --log-file="$MUNGE_KEY_DIR/munged.log" --seed-file="$MUNGE_KEY_DIR/munged.seed" ||
  fail "munged did not start"
munge_ok=""
for _ in $(seq 1 50); do
  if munge -n -S "$MUNGE_SOCKET" 2>/dev/null | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1; then munge_ok=1; break; fi
  sleep 0.1
done
[ -n "$munge_ok" ] || fail "munged does not answer on $MUNGE_SOCKET"

# -c: no job state from an earlier run.
slurmctld -f "$SLURM_CONF_FILE" -c || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF_FILE" -N localhost || fail "slurmd did not start"

state=""
for _ in $(seq 1 $((timeout_s * 2))); do
  state=$(node_state)
  [ "$state" = idle ] && break
  sleep 0.5
done
if [ "$state" != idle ]; then
  fail "node 'localhost' is not idle after ${timeout_s} s (sinfo says '${state:-nothing}')"
fi
echo "start-local-slurm: running in $STATE_DIR (munged $(cat "$MUNGED_PID_FILE"), slurmctld" \
     "$(cat "$SLURMCTLD_PID_FILE"), slurmd $(cat "$SLURMD_PID_FILE"); ports $ctld_port, $slurmd_port;" \
     "$cpus CPUs in partition 'local')"
echo "export SLURM_CONF=$SLURM_CONF_FILE"
