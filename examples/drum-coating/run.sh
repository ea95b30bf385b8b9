#!/usr/bin/env bash
# Spray coating in a rotating drum: builds LAMMPS with GRANULAR-LIQUID (first time only), runs
# the film model (N' = 1) and the lattice (N' = 151) on 2 MPI ranks one after the other and
# draws the plots. Results go to examples/drum-coating/out/.
# Extra arguments are passed to both LAMMPS runs, e.g.  -var tspray 0.5
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build="${GRANLIQ_BUILD_DIR:-$top/build}"
nprocs="${GRANLIQ_NPROCS:-2}"

bash "$top/.ci/build.sh"

out="$here/out"
mkdir -p "$out"
cd "$out"
rm -f film.* lattice.*
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun --oversubscribe -np "$nprocs" "$build/lmp" -in "$here/in.coating" -var npoints 1 \
  -var out film -log log.film -screen none "$@"
mpirun --oversubscribe -np "$nprocs" "$build/lmp" -in "$here/in.coating" -var npoints 151 \
  -var out lattice -log log.lattice -screen none "$@"
/usr/bin/python3 "$here/plot_coating.py" film.history.txt lattice.history.txt \
  lattice.final.dump coating
echo "drum-coating: logs, pictures and plots in $out:"
ls -1 "$out"
