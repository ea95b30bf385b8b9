#!/usr/bin/env bash
# The superbuild with -DLAMMPS_SOURCE_DIR uses a user's LAMMPS tree as it is: configuring
# registers the package, downloads nothing and writes nothing into the tree.
# Usage: check_source_dir.sh REPO_DIR LAMMPS_DIR
set -euo pipefail
repo=$1
lammps_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
touch "$work/stamp"
sleep 1
cmake -S "$repo" -B "$work/build" -G Ninja -DLAMMPS_SOURCE_DIR="$lammps_dir" \
  -DGRANLIQ_ENABLE_TESTS=OFF -DGRANLIQ_ENABLE_BENCH=OFF -DGRANLIQ_CACHE_DIR="$work/no-cache" \
  > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
fail=0
grep -q "LAMMPS source in $lammps_dir" "$work/configure.log" && echo "ok: uses $lammps_dir" ||
  { echo "FAIL: did not use $lammps_dir"; fail=1; }
[ ! -e "$work/no-cache" ] && echo "ok: no download cache created" ||
  { echo "FAIL: fetched into the cache although a tree was given"; fail=1; }
changed=$(find "$lammps_dir" -newer "$work/stamp" | head -5)
[ -z "$changed" ] && echo "ok: LAMMPS tree unchanged" ||
  { echo "FAIL: configure wrote into the LAMMPS tree: $changed"; fail=1; }
grep -q "pair_granular_liquid.h" "$work/build/lammps/styles/style_pair.h" &&
  echo "ok: pair style registered" || { echo "FAIL: pair style not registered"; fail=1; }
exit $fail
