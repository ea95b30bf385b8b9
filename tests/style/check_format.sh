#!/usr/bin/env bash
# The package's C++ sources must be formatted with LAMMPS' own .clang-format (LAMMPS checks
# its sources the same way). Usage: check_format.sh <lammps source dir> <package dir>
set -euo pipefail
style="$1/src/.clang-format"
pkg="$2"
[ -f "$style" ] || { echo "check_format: no $style"; exit 1; }
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed"; exit 1; }
bad=0
for f in "$pkg"/*.cpp "$pkg"/*.h; do
  if ! clang-format --dry-run --Werror --style="file:$style" "$f" 2>/dev/null; then
    echo "not formatted: $f (fix: clang-format -i --style=file:$style $f)"
    bad=$((bad + 1))
  fi
done
count=$(ls "$pkg"/*.cpp "$pkg"/*.h | wc -l)
echo "check_format: $((count - bad)) of $count files formatted"
[ "$bad" -eq 0 ]
