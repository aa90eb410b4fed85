#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (plus ASan/UBSan) in
# ${FUZZ_BUILD_DIR:-build-fuzz} and fuzzes each for FLOWCENTERLINE_FUZZ_SECONDS
# (default 20) from its committed corpus (Testing/Fuzz/corpus/). Skipped with a
# message when clang is not installed.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${FUZZ_BUILD_DIR:-$source_dir/build-fuzz}"
seconds="${FLOWCENTERLINE_FUZZ_SECONDS:-20}"
if ! command -v clang++ > /dev/null; then
  echo "run-fuzzers: clang++ is not installed; skipping the libFuzzer runs"
  exit 0
fi
"$source_dir/Scripts/install-dependencies.sh"
mkdir -p "$build_dir"
CC=clang CXX=clang++ cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DFLOWCENTERLINE_ENABLE_SANITIZERS=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
  -DFLOWCENTERLINE_FUZZ_SECONDS="$seconds" > "$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log"; exit 1; }
cmake --build "$build_dir" -j "$(nproc)" --target FuzzJson FuzzPointList FuzzCsv FuzzSegmentationHeader
cd "$build_dir"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
ctest -L Fuzz -j "$(nproc)" --output-on-failure
