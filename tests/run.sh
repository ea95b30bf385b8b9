#!/usr/bin/env bash
# Runs every test of the project: installs the system dependencies, builds LAMMPS with
# GRANULAR-LIQUID plus the tests (first time only, then incrementally), runs ctest.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build="${GRANLIQ_BUILD_DIR:-$top/build}"

bash "$top/.ci/build.sh"
cd "$build"
ctest --output-on-failure --timeout 3600 "$@"
