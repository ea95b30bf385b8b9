#!/usr/bin/env bash
# The main job: builds LAMMPS with GRANULAR-LIQUID (first time only), runs the short rotating
# drum on 2 MPI ranks and draws its plots. Results go to examples/drum/out/.
# Extra arguments are passed to LAMMPS, e.g.  -var trot 0.5 -var npoints 151
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build="${GRANLIQ_BUILD_DIR:-$top/build}"
nprocs="${GRANLIQ_NPROCS:-2}"

bash "$top/.ci/build.sh"

out="$here/out"
mkdir -p "$out"
cd "$out"
rm -f drum.*.png drum.history.txt
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun --oversubscribe -np "$nprocs" "$build/lmp" -in "$here/in.drum" -log log.drum "$@"
/usr/bin/python3 "$here/plot_drum.py" drum.history.txt drum.history.png
echo "drum: log, pictures and plots in $out:"
ls -1 "$out"
