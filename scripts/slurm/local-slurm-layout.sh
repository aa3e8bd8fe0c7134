# Sourced by start-local-slurm.sh and stop-local-slurm.sh: where a local test cluster keeps its
# files under STATE_DIR, and how its daemons are found again by the PIDs they wrote there.
# Nothing here touches /etc, /run or systemd: every path is under STATE_DIR.

local_slurm_layout() {
  local state_dir="$1"
  mkdir -p "$state_dir"
  STATE_DIR=$(cd "$state_dir" && pwd -P)
  SLURM_CONF_FILE="$STATE_DIR/slurm.conf"
  # munged insists that its key directory is private and its socket directory traversable by all.
  MUNGE_KEY_DIR="$STATE_DIR/munge"
  RUN_DIR="$STATE_DIR/run"
  MUNGE_KEY="$MUNGE_KEY_DIR/munge.key"
  MUNGE_SOCKET="$RUN_DIR/munge.socket"
  MUNGED_PID_FILE="$RUN_DIR/munged.pid"
  SLURMCTLD_PID_FILE="$RUN_DIR/slurmctld.pid"
  SLURMD_PID_FILE="$RUN_DIR/slurmd.pid"
  LOG_DIR="$STATE_DIR/log"
  SLURMCTLD_STATE_DIR="$STATE_DIR/ctld-state"
  SLURMD_SPOOL_DIR="$STATE_DIR/spool"
}

# Whether PID is a live process (a zombie waiting for its reaper is not). Shell built-ins only:
# the stop script asks this of every process on the machine.
local_slurm_is_alive() {
  local stat="" state
  { read -r stat < "/proc/$1/stat"; } 2>/dev/null || return 1
  state=${stat##*) }
  state=${state%% *}
  [ -n "$state" ] && [ "$state" != Z ] && [ "$state" != X ]
}

# The PID in a pid file if that process is alive and its command line names STATE_DIR (so a PID
# reused by an unrelated process is never signalled). Prints nothing otherwise.
local_slurm_live_pid() {
  local pid_file="$1" pid="" cmdline
  { read -r pid < "$pid_file"; } 2>/dev/null || true
  [[ "$pid" =~ ^[0-9]+$ ]] || return 0
  local_slurm_is_alive "$pid" || return 0
  cmdline=$( { tr '\0' ' ' < "/proc/$pid/cmdline"; } 2>/dev/null) || return 0
  [[ "$cmdline" == *"$STATE_DIR"* ]] || return 0
  echo "$pid"
}

# Sends SIGTERM to PID, waits up to TIMEOUT_S seconds for it to end, then sends SIGKILL.
local_slurm_end_process() {
  local pid="$1" name="$2" timeout_s="${3:-15}" waited_ds=0
  kill -TERM "$pid" 2>/dev/null || return 0
  while local_slurm_is_alive "$pid"; do
    if [ "$waited_ds" -ge $((timeout_s * 10)) ]; then
      echo "local-slurm: $name (PID $pid) still running ${timeout_s} s after SIGTERM: sending SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
      sleep 0.2
      return 0
    fi
    sleep 0.1
    waited_ds=$((waited_ds + 1))
  done
}
