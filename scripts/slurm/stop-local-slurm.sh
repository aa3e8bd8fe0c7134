#!/usr/bin/env bash
# Stops the local test cluster that start-local-slurm.sh started in STATE_DIR: cancels its jobs,
# then ends slurmd, slurmctld and munged by the PIDs they wrote under STATE_DIR and waits for
# each. Safe to run when nothing is running, twice, or after a crash. Logs stay in STATE_DIR/log.
#   scripts/slurm/stop-local-slurm.sh STATE_DIR
set -uo pipefail
if [ $# -ne 1 ] || [ "$1" = -h ] || [ "$1" = --help ]; then
  echo "usage: $0 STATE_DIR" >&2
  exit 2
fi
if [ ! -d "$1" ]; then
  echo "stop-local-slurm: no state directory '$1': nothing to stop"
  exit 0
fi
# shellcheck source=local-slurm-layout.sh
source "$(dirname "$0")/local-slurm-layout.sh"
local_slurm_layout "$1"
export SLURM_CONF="$SLURM_CONF_FILE"
# Run inside a job of another cluster, this script must not look like one of this cluster's jobs.
unset SLURM_JOB_ID

# This script and the shells that called it: never candidates, whatever their environment.
declare -A ancestors=()
pid=$$
while [ -n "$pid" ] && [ "$pid" -gt 1 ]; do
  ancestors[$pid]=1
  stat=""
  { read -r stat < "/proc/$pid/stat"; } 2>/dev/null || break
  stat=${stat##*) }
  read -r _ pid _ <<<"$stat"
done

# Processes the cluster started that wrote no pid file: job steps (slurmstepd detaches from
# slurmd and keeps its log open under STATE_DIR) and the programs of jobs (their environment
# names this cluster's slurm.conf and a job id).
cluster_job_processes() {
  local dir pid comm fd joined
  local -a environ
  for dir in /proc/[0-9]*; do
    pid=${dir#/proc/}
    [ -n "${ancestors[$pid]:-}" ] && continue
    comm=""
    { read -r comm < "$dir/comm"; } 2>/dev/null || continue
    if [ "$comm" = slurmstepd ]; then
      for fd in "$dir"/fd/*; do
        if [[ "$(readlink "$fd" 2>/dev/null)" == "$STATE_DIR"/* ]]; then
          local_slurm_is_alive "$pid" && echo "$pid"
          break
        fi
      done
    else
      environ=()
      { mapfile -d '' -t environ < "$dir/environ"; } 2>/dev/null || continue
      [ ${#environ[@]} -gt 0 ] || continue
      printf -v joined '\n%s' "${environ[@]}"
      joined+=$'\n'
      if [[ "$joined" == *$'\n'"SLURM_CONF=$SLURM_CONF_FILE"$'\n'* && "$joined" == *$'\n'SLURM_JOB_ID=* ]] &&
         local_slurm_is_alive "$pid"; then
        echo "$pid"
      fi
    fi
  done
}

slurmctld_pid=$(local_slurm_live_pid "$SLURMCTLD_PID_FILE")
slurmd_pid=$(local_slurm_live_pid "$SLURMD_PID_FILE")
munged_pid=$(local_slurm_live_pid "$MUNGED_PID_FILE")

# Jobs first, while the daemons can still end them cleanly.
if [ -n "$slurmctld_pid" ] && [ -n "$munged_pid" ]; then
  jobs=$(timeout 10 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ')
  if [ -n "${jobs// /}" ]; then
    echo "stop-local-slurm: cancelling jobs $jobs"
    # shellcheck disable=SC2086
    timeout 10 scancel --full $jobs 2>/dev/null || true
    for _ in $(seq 1 100); do
      [ -z "$(timeout 5 squeue -h -o %A 2>/dev/null)" ] && [ -z "$(cluster_job_processes)" ] && break
      sleep 0.2
    done
  fi
fi

# slurmctld's helper (slurmscriptd) is its child: end it with its parent.
slurmctld_children=""
if [ -n "$slurmctld_pid" ]; then
  slurmctld_children=$(awk -v parent="$slurmctld_pid" '$4 == parent {print $1}' /proc/[0-9]*/stat 2>/dev/null)
fi

stopped=()
if [ -n "$slurmd_pid" ]; then local_slurm_end_process "$slurmd_pid" slurmd; stopped+=("slurmd $slurmd_pid"); fi
if [ -n "$slurmctld_pid" ]; then
  local_slurm_end_process "$slurmctld_pid" slurmctld
  stopped+=("slurmctld $slurmctld_pid")
  for child in $slurmctld_children; do
    local_slurm_is_alive "$child" && local_slurm_end_process "$child" "slurmctld helper" 5
  done
fi
for leftover in $(cluster_job_processes); do
  echo "stop-local-slurm: ending job process $leftover ($(cat "/proc/$leftover/comm" 2>/dev/null))"
  local_slurm_end_process "$leftover" "job process" 2
done
if [ -n "$munged_pid" ]; then local_slurm_end_process "$munged_pid" munged; stopped+=("munged $munged_pid"); fi

rm -f "$SLURMCTLD_PID_FILE" "$SLURMD_PID_FILE" "$MUNGED_PID_FILE" "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"
if [ ${#stopped[@]} -eq 0 ]; then
  echo "stop-local-slurm: nothing was running in $STATE_DIR"
else
  echo "stop-local-slurm: stopped ${stopped[*]}"
fi
exit 0
