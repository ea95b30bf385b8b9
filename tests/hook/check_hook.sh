#!/usr/bin/env bash
# The hook for users' own LAMMPS builds: configuring an unmodified LAMMPS tree with
# -D CMAKE_PROJECT_lammps_INCLUDE=.../GranularLiquid.cmake registers the package's styles and
# adds its sources to the lammps target. Usage: check_hook.sh LAMMPS_DIR PACKAGE_CMAKE_FILE
set -euo pipefail
lammps_dir=$1
hook=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$lammps_dir/cmake" -B "$work" -G Ninja -D PKG_GRANULAR=on -D BUILD_MPI=off \
  -D CMAKE_PROJECT_lammps_INCLUDE="$hook" > "$work/configure.log" 2>&1 || {
  cat "$work/configure.log"; exit 1; }
fail=0
for pair in "style_atom.h:atom_vec_sphere_liquid.h" "style_command.h:set_liquid.h" \
            "style_compute.h:compute_liquid_atom.h"; do
  header=${pair%%:*}
  style=${pair#*:}
  if grep -q "$style" "$work/styles/$header"; then
    echo "ok: $style registered in $header"
  else
    echo "FAIL: $style missing from $header"; fail=1
  fi
done
# BPM is switched on by the hook (fix nve/bpm/sphere integrates the orientation)
grep -q "fix_nve_bpm_sphere.h" "$work/styles/style_fix.h" && echo "ok: BPM enabled" || { echo "FAIL: BPM not enabled"; fail=1; }
targets=$(ninja -C "$work" -t targets all)
for src in atom_vec_sphere_liquid set_liquid compute_liquid_atom liquid_lattice; do
  if grep -q "GRANULAR-LIQUID/$src.cpp.o" <<< "$targets"; then
    echo "ok: $src.cpp compiled into lammps"
  else
    echo "FAIL: $src.cpp not in the lammps target"; fail=1
  fi
done
exit $fail
