#!/usr/bin/env bash
# Installs what the standalone build needs on Debian 12, from Debian's packages.
# Runs apt-get as root (or through sudo when not root).
set -euo pipefail
packages=(
  build-essential cmake ninja-build
  libvtk9-dev libinsighttoolkit5-dev libtet1.5-dev libeigen3-dev
  # the viewer and its tests (Qt5 with VTK's Qt widget), off-screen rendering
  qtbase5-dev libvtk9-qt-dev xvfb xauth
  # the Slicer CLI description check (xmllint)
  libxml2-utils
  # libFuzzer targets (Scripts/run-fuzzers.sh)
  clang libclang-rt-14-dev
  # the cohort workflow (Workflow/) and its single-node Slurm test
  snakemake slurm-wlm munge
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
