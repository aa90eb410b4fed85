#!/usr/bin/env bash
# All set-up, build, and the CTest suite. Real-data tests read ../shared/data
# beside the repository and are reported as skipped when it is absent.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${BUILD_DIR:-$source_dir/build}"
"$source_dir/Scripts/build.sh"
cd "$build_dir"
ctest -j "$(nproc)" --output-on-failure --timeout 900
