#!/usr/bin/env bash
# All set-up, build, then the main job on a generated sample: a Y bifurcation
# phantom (sample/y.stl), its centerlines written to sample/y-centerline/.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${BUILD_DIR:-$source_dir/build}"
"$source_dir/Scripts/build.sh"
tool="$build_dir/CommandLine/flowcenterline"
mkdir -p "$source_dir/sample"
endpoints=$("$tool" phantom y -o "$source_dir/sample/y.stl")
echo "flowcenterline extract sample/y.stl $endpoints -o sample/y-centerline"
# shellcheck disable=SC2086
"$tool" extract "$source_dir/sample/y.stl" $endpoints -o "$source_dir/sample/y-centerline" --summary-json
ls "$source_dir/sample/y-centerline" "$source_dir/sample/y-centerline/curves"
