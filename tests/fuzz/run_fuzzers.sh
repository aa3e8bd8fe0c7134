#!/usr/bin/env bash
# Runs every fuzz program of a DOCKSIGHT_FUZZ build for a bounded time each, starting from its
# seed corpus in tests/fuzz/corpus/<target>/ (copied: what the fuzzer adds stays in the build
# directory). A crash, leak, undefined behaviour, timeout or broken invariant fails the run; the
# input that found it is kept in <build>/fuzz-artifacts/<target>/ and named in the output, ready
# to be added to the corpus as a reproducer once the defect is fixed.
#
#   tests/fuzz/run_fuzzers.sh <fuzz build dir> [seconds per target, default 8]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:?usage: run_fuzzers.sh <fuzz build dir> [seconds per target]}
seconds=${2:-8}
status=0
ran=0
declare -A dictionary=(
  [camera_json]=json [uuv_json]=json [configuration]=json [plugin_metadata]=json
  [frames_csv]=csv [truth_csv]=csv [results_csv]=csv [frame_image]=png [pose_datagram]=json)

for program in "$build"/fuzz/fuzz_*; do
  [ -x "$program" ] || continue
  ran=$((ran + 1))
  target=$(basename "$program"); target=${target#fuzz_}
  seeds="$here/corpus/$target"
  if [ ! -d "$seeds" ]; then echo "run_fuzzers: no seed corpus for $target ($seeds)"; status=1; continue; fi
  work="$build/fuzz-corpus/$target"; artifacts="$build/fuzz-artifacts/$target"
  mkdir -p "$work" "$artifacts"
  dict_args=()
  if [ -n "${dictionary[$target]:-}" ]; then dict_args=(-dict="$here/dict/${dictionary[$target]}.dict"); fi
  log="$build/fuzz-artifacts/$target.log"
  # -timeout: one input taking this long is a hang; -rss_limit_mb: a parser must refuse a
  # header claiming a huge image rather than allocate it.
  if "$program" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "${dict_args[@]}" "$work" "$seeds" >"$log" 2>&1; then
    echo "run_fuzzers: $target: $(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$') runs, no defect"
  else
    echo "run_fuzzers: $target: DEFECT FOUND (log $log); inputs:"
    ls "$artifacts"
    tail -n 40 "$log"
    status=1
  fi
done
if [ "$ran" -eq 0 ]; then echo "run_fuzzers: no fuzz programs in $build/fuzz"; exit 1; fi
exit "$status"
