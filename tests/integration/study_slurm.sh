#!/usr/bin/env bash
# A study as a Slurm job array on a one-node cluster started here (scripts/slurm/), checked
# against the same plan run locally; then a task killed mid-run and the study re-submitted:
# every trial counted exactly once. The cluster is stopped by PID whatever happens.
#   study_slurm.sh BUILD_DIR SOURCE_DIR
# Exit status: 0 pass, 1 fail, 77 skipped (the Slurm or munge packages are not installed, or
# not root: slurmd must be able to start jobs).
set -uo pipefail
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
cli="$build_dir/bin/docksight-cli"
compare="$build_dir/tests/study_results_equal"
plan="$source_dir/tests/fixtures/studies/slurm20.json"
slurm_scripts="$source_dir/scripts/slurm"
trial_count=20

export PATH="$PATH:/usr/sbin"
for program in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  if ! command -v "$program" >/dev/null 2>&1; then
    echo "SKIP: $program is not installed (Debian packages munge slurmctld slurmd slurm-client;" \
         "scripts/install-deps.sh installs them)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the local Slurm cluster runs its daemons as root (SlurmUser=root); run this test as root"
  exit 77
fi

work=$(mktemp -d /tmp/docksight-slurm-test.XXXXXX)
# munged's socket lies below: every directory above it must be searchable by all.
chmod 711 "$work"
cluster="$work/cluster"
local_pids=()
started_s=$SECONDS

cleanup() {
  local status=$?
  trap - EXIT INT TERM
  for pid in "${local_pids[@]}"; do kill -TERM "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; done
  "$slurm_scripts/stop-local-slurm.sh" "$cluster"
  if [ "$status" -eq 0 ]; then
    rm -rf "$work"
  else
    echo "study_slurm: FAILED; kept $work (cluster logs in $cluster/log, task logs in */slurm/)"
  fi
  echo "study_slurm: wall time $((SECONDS - started_s)) s"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() {
  echo "study_slurm: FAIL: $*" >&2
  exit 1
}
step() { echo "== [$((SECONDS - started_s)) s] $*"; }

# The first free pair of ports from 26817 on: a cluster someone runs on the defaults stays alone.
port=26817
while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || (exec 3<>"/dev/tcp/127.0.0.1/$((port + 1))") 2>/dev/null; do
  port=$((port + 10))
  [ "$port" -lt 27817 ] || fail "no free port pair between 26817 and 27817"
done
export DOCKSIGHT_SLURM_PORT=$port

step "starting the local cluster in $cluster"
"$slurm_scripts/start-local-slurm.sh" "$cluster" || fail "the local Slurm cluster did not start"
export SLURM_CONF="$cluster/slurm.conf"

merged_trials() {  # merges DIR and prints how many trials the merge counted
  local out
  out=$("$cli" study --merge "$1") || fail "study --merge $1 failed: $out"
  echo "$out" >&2
  sed -n 's/.*merged \([0-9][0-9]*\) trials.*/\1/p' <<<"$out"
}

# 1. The plan as a job array (7 tasks of 2 or 3 trials, at most 2 at once), waited for.
step "study --slurm --wait"
"$cli" study --plan "$plan" --out "$work/slurm" --slurm --shards 7 --array-max 2 --wait ||
  fail "study --slurm --wait failed"
[ -f "$work/slurm/slurm/study.sbatch" ] || fail "no batch script in $work/slurm/slurm"
grep -q -- "--array=0-6%2" "$work/slurm/slurm/study.sbatch" || fail "the batch script's array is not 0-6%2"
task_logs=$(find "$work/slurm/slurm" -name 'task-*-job-*.out' | wc -l)
[ "$task_logs" -eq 7 ] || fail "expected one log per array task (7), found $task_logs"

# 2. The same plan locally.
step "study locally"
"$cli" study --plan "$plan" --out "$work/local" || fail "the local study failed"

step "merging and comparing"
[ "$(merged_trials "$work/slurm")" = "$trial_count" ] || fail "the Slurm study's merge did not count $trial_count trials"
[ "$(merged_trials "$work/local")" = "$trial_count" ] || fail "the local study's merge did not count $trial_count trials"
"$compare" "$work/local" "$work/slurm" || fail "the Slurm study's results differ from the local run's"

# 3. A task cancelled mid-trial, then the study submitted again.
step "study --slurm, then one task cancelled mid-run"
submit_out=$("$cli" study --plan "$plan" --out "$work/killed" --slurm --shards 2 --array-max 2) ||
  fail "study --slurm (no wait) failed: $submit_out"
echo "$submit_out"
job=$(sed -n 's/.*submitted job array \([0-9][0-9]*\).*/\1/p' <<<"$submit_out")
[ -n "$job" ] || fail "no job id in study --slurm's output"
# Task 0 runs trials 0, 2, 4 ...: once its first summary is written it is inside its second trial.
first_summary="$work/killed/trials/$(basename "$(ls -d "$work"/local/trials/t0000-* | head -n 1)")/summary.json"
for _ in $(seq 1 600); do
  [ -f "$first_summary" ] && break
  sleep 0.2
done
[ -f "$first_summary" ] || fail "task 0 wrote no summary within 120 s"
scancel "${job}_0" || fail "scancel ${job}_0 failed"
for _ in $(seq 1 900); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || fail "job $job is still queued 180 s after the cancel"
done_after_kill=$(find "$work/killed/trials" -name summary.json | wc -l)
echo "trials with a summary after the cancel: $done_after_kill of $trial_count"
[ "$done_after_kill" -lt "$trial_count" ] || fail "the cancelled task finished all its trials: nothing was killed"
[ "$done_after_kill" -gt 0 ] || fail "no trial finished before the cancel"
interrupted=$(for d in "$work"/killed/trials/*/; do [ -f "$d/summary.json" ] || basename "$d"; done)
[ -n "$interrupted" ] || fail "the cancel interrupted no trial (no trial directory without a summary)"
echo "interrupted mid-trial: $interrupted"

summaries_before=$(find "$work/killed/trials" -name summary.json -printf '%i %p\n' | sort)

step "study --slurm --wait again: the unfinished trials only"
"$cli" study --plan "$plan" --out "$work/killed" --slurm --shards 2 --array-max 2 --wait ||
  fail "re-submitting the study failed"
# A finished trial is skipped, not run again: its summary is the same file as before.
while read -r inode path; do
  [ -n "$path" ] || continue
  [ "$(stat -c %i "$path")" = "$inode" ] || fail "the finished trial $path was run again"
done <<<"$summaries_before"
[ "$(merged_trials "$work/killed")" = "$trial_count" ] || fail "after the re-run the merge did not count $trial_count trials once each"
"$compare" "$work/local" "$work/killed" || fail "the re-run study's results differ from the local run's"

echo "study_slurm: PASS"
