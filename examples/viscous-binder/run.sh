#!/usr/bin/env bash
# Wet restitution against the viscous Stokes number: builds LAMMPS with GRANULAR-LIQUID (first
# time only), runs in.viscous_binder (112 beads hitting a wet wall, one rank, a few seconds)
# and draws e_wet/e_dry against St. Results go to examples/viscous-binder/out/.
# Extra arguments are passed to LAMMPS, e.g.  -var s0 2e-6
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build="${GRANLIQ_BUILD_DIR:-$top/build}"

bash "$top/.ci/build.sh"

out="$here/out"
mkdir -p "$out"
cd "$out"
rm -f viscous_binder.dump restitution.png restitution.txt
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun --oversubscribe -np 1 "$build/lmp" -in "$here/in.viscous_binder" -log log.viscous_binder \
  -screen none "$@"
/usr/bin/python3 "$here/plot_restitution.py" log.viscous_binder viscous_binder.dump \
  restitution.png --table restitution.txt
echo "viscous-binder: log, dump, table and plot in $out:"
ls -1 "$out"
