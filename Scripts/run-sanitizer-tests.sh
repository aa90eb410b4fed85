#!/usr/bin/env bash
# Builds the project with AddressSanitizer + UndefinedBehaviorSanitizer in
# ${SANITIZER_BUILD_DIR:-build-asan} and runs the whole CTest suite under them.
# Any report fails the run: ASan aborts on the first error, UBSan is built
# with -fno-sanitize-recover, LeakSanitizer reports at exit.
# FLOWCENTERLINE_SANITIZER_BUILD=1 is set for tests that want to know they run
# 3-5x slower (none reads it yet); no test may weaken an assertion for it.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${SANITIZER_BUILD_DIR:-$source_dir/build-asan}"
# The Qt viewer is left out: its GUI toolkit is not what the sanitizers check here.
BUILD_DIR="$build_dir" "$source_dir/Scripts/build.sh" -DFLOWCENTERLINE_ENABLE_SANITIZERS=ON -DCMAKE_DISABLE_FIND_PACKAGE_Qt5=ON
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$source_dir/Scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export FLOWCENTERLINE_SANITIZER_BUILD=1
cd "$build_dir"
ctest -j "$(nproc)" --output-on-failure --timeout 1800
