#!/usr/bin/env bash
# Installs what is missing, builds DockSight three times and tests each build:
#  1. the normal build with the console: every CTest test;
#  2. an ASan + UBSan build of everything, console included, with the pixel kernels built for
#     the x86-64 baseline only (so that both kernel variants are tested): every CTest test, the
#     GUI tests under Xvfb;
#  3. a libFuzzer build of core's parsers (clang): each fuzz program runs for a bounded time
#     from its seed corpus (DOCKSIGHT_FUZZ_SECONDS per target, default 8).
# Prints each stage's summary and exits non-zero on any failure.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

"$root/scripts/install-deps.sh" || { echo "test.sh: installing dependencies failed"; exit 1; }

jobs=$(nproc)
# ccache shares objects between checkouts (a CI clone, a worktree): paths under the checkout are
# hashed relative to it.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
build_dir="${DOCKSIGHT_BUILD_DIR:-$root/build}"
sanitize_dir="${DOCKSIGHT_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
fuzz_dir="${DOCKSIGHT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
fuzz_seconds="${DOCKSIGHT_FUZZ_SECONDS:-8}"
# Line tables only (-g1): sanitizer reports and backtraces still name file and line, and a cold
# build of the three takes about a quarter less compile time than with full debug info (-g).
# DOCKSIGHT_TEST_CXX_FLAGS overrides it (e.g. "-O2 -g -DNDEBUG" for full debug info).
test_flags="${DOCKSIGHT_TEST_CXX_FLAGS:--O2 -g1 -DNDEBUG}"

# Tests that need OpenGL (the 3-D view, screenshots) run on a virtual X server when there is
# no display; the rest use QT_QPA_PLATFORM=offscreen (set per test in CMake).
run_ctest() {
  local dir="$1"
  if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    (cd "$dir" && xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j"$jobs")
  else
    (cd "$dir" && ctest --output-on-failure -j"$jobs")
  fi
}

status=0

echo "== normal build ($build_dir)"
if cmake -G Ninja -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$test_flags" &&
   cmake --build "$build_dir" -j"$jobs"; then
  run_ctest "$build_dir" || status=1
else
  echo "test.sh: the normal build failed"
  status=1
fi

echo "== sanitizer build ($sanitize_dir)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_odr_violation=0"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if cmake -G Ninja -S "$root" -B "$sanitize_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$test_flags" \
     -DDOCKSIGHT_SANITIZE=ON -DDOCKSIGHT_UI=ON -DDOCKSIGHT_BENCHMARKS=OFF -DDOCKSIGHT_CPU_DISPATCH=OFF &&
   cmake --build "$sanitize_dir" -j"$jobs"; then
  run_ctest "$sanitize_dir" || status=1
else
  echo "test.sh: the sanitizer build failed"
  status=1
fi

echo "== fuzz build ($fuzz_dir), $fuzz_seconds s per target"
# Its own compiler and flags: the sanitizer variables above apply (libFuzzer reads ASAN_OPTIONS).
if cmake -G Ninja -S "$root" -B "$fuzz_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$test_flags" \
     -DCMAKE_CXX_COMPILER=clang++-14 -DDOCKSIGHT_FUZZ=ON &&
   cmake --build "$fuzz_dir" -j"$jobs"; then
  "$root/tests/fuzz/run_fuzzers.sh" "$fuzz_dir" "$fuzz_seconds" || status=1
else
  echo "test.sh: the fuzz build failed"
  status=1
fi

if [ "$status" -eq 0 ]; then echo "test.sh: all tests passed in every build"; else echo "test.sh: FAILURES (see above)"; fi
exit "$status"
