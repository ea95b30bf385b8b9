#!/usr/bin/env bash
# Installs the system dependencies, then configures (once) and builds LAMMPS with the
# GRANULAR-LIQUID package, the tests and the benchmarks in build/ (or $GRANLIQ_BUILD_DIR).
# Extra CMake arguments may be given, e.g. -DLAMMPS_SOURCE_DIR=/path/to/lammps.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build="${GRANLIQ_BUILD_DIR:-$top/build}"

bash "$top/.ci/setup-machine.sh"

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/granular-liquid/ccache}"
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
# the LAMMPS tree sits at the same path on every run, so ccache hits across fresh clones
export CCACHE_BASEDIR="$top"
export CCACHE_NOHASHDIR=1

if [ ! -f "$build/build.ninja" ] || [ "$#" -gt 0 ]; then
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
fi
ninja -C "$build"
