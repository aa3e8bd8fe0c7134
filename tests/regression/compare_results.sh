#!/usr/bin/env bash
# Runs the same DockSight workloads with two builds and reports, column for column, whether
# their outputs agree: refactors must leave the results unchanged.
#
#   tests/regression/compare_results.sh BEFORE_DIR AFTER_DIR [WORK_DIR]
#
# BEFORE_DIR and AFTER_DIR each hold bin/docksight-cli and lib/ (with lib/docksight/plugins),
# e.g. a copy of an earlier build directory and the current build. Workloads: the closed-loop
# docking approach (seeds 1-3, then seed 2 at 20 m depth and seed 3 with the console's band
# controller), the 5 mA approach, and a barge matrix rendered once by BEFORE and processed by
# both with the tracker, plus eval --tracking on it. latency_us is wall time and is left out,
# as are eval's frames per second. Exit status 0 when every compared output is identical.
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BEFORE_DIR AFTER_DIR [WORK_DIR]" >&2
  exit 2
fi
before=$(cd "$1" && pwd)
after=$(cd "$2" && pwd)
work=${3:-$(mktemp -d)}
mkdir -p "$work"

cli() {  # cli BUILD_DIR args...: the build's own core library, not whichever its RUNPATH names
  local dir=$1
  shift
  LD_LIBRARY_PATH="$dir/lib" "$dir/bin/docksight-cli" "$@"
}

# The results CSV without latency_us, which measures the machine rather than the pipeline, and
# cut to the first $columns columns (a newer build may append columns; those are not compared).
columns=0
strip_latency() {
  awk -F, -v keep="$columns" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "latency_us") skip = i }
           { n = (keep > 0 && keep < NF) ? keep : NF; line = "";
             for (i = 1; i <= n; ++i) if (i != skip) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}

failures=0
compare_csv() {  # compare_csv NAME FILE_BEFORE FILE_AFTER
  if [ ! -s "$2" ] || [ ! -s "$3" ]; then
    echo "MISSING  $1"
    failures=$((failures + 1))
    return
  fi
  # Compare the columns both builds write: the older build's header is the shorter.
  local before_columns after_columns
  before_columns=$(head -n 1 "$2" | awk -F, '{print NF}')
  after_columns=$(head -n 1 "$3" | awk -F, '{print NF}')
  columns=$((before_columns < after_columns ? before_columns : after_columns))
  if diff -q <(strip_latency "$2") <(strip_latency "$3") >/dev/null; then
    echo "same     $1 ($(($(wc -l <"$2") - 1)) rows, $columns columns)"
  else
    echo "DIFFERS  $1"
    diff <(strip_latency "$2") <(strip_latency "$3") | head -n 6
    failures=$((failures + 1))
  fi
}

cat >"$work/depth20.json" <<'EOF'
{"parameters": {"simulator": {"depth_m": 20}}}
EOF
cat >"$work/band.json" <<'EOF'
{"parameters": {"tracker": {"exposure_controller": "band", "exposure_blob": "smallest"}}}
EOF

run_both() {  # run_both NAME process-args...
  local name=$1
  shift
  for side in before after; do
    local dir=$before
    [ "$side" = after ] && dir=$after
    cli "$dir" process "$@" --out "$work/$name.$side.csv" --truth-out "$work/$name.truth.$side.csv" \
      >"$work/$name.$side.log" 2>&1 || echo "($side: $name exited with $?)"
  done
  compare_csv "$name" "$work/$name.before.csv" "$work/$name.after.csv"
  compare_csv "$name truth" "$work/$name.truth.before.csv" "$work/$name.truth.after.csv"
}

for seed in 1 2 3; do
  run_both "docking-seed$seed" --source simulator --scenario docking --seed "$seed"
done
run_both "docking-seed2-depth20" --config "$work/depth20.json" --source simulator --scenario docking --seed 2
run_both "docking-seed3-band" --config "$work/band.json" --source simulator --scenario docking --seed 3
run_both "docking-5ma-seed1" --source simulator --scenario docking-5ma --seed 1

barge="$work/barge-seed23"
if [ ! -f "$barge/frames.csv" ]; then
  rm -rf "$barge"
  cli "$before" simulate --scenario barge --seed 23 --out "$barge" >"$work/barge-simulate.log" 2>&1
fi
for side in before after; do
  dir=$before
  [ "$side" = after ] && dir=$after
  cli "$dir" process --input "$barge" --out "$work/barge.$side.csv" >"$work/barge.$side.log" 2>&1
  cli "$dir" eval --input "$barge" --tracking --json "$work/barge-eval.$side.json" >"$work/barge-eval.$side.log" 2>&1
done
compare_csv "barge seed 23, process" "$work/barge.before.csv" "$work/barge.after.csv"
if diff -q <(grep -v frames_per_second "$work/barge-eval.before.json") \
           <(grep -v frames_per_second "$work/barge-eval.after.json") >/dev/null; then
  echo "same     barge seed 23, eval --tracking (JSON)"
else
  echo "DIFFERS  barge seed 23, eval --tracking (JSON)"
  failures=$((failures + 1))
fi

echo "compare_results: $failures difference(s); outputs in $work"
[ "$failures" -eq 0 ]
