/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "fix_liquid_restart_guard.h"

#include "comm.h"
#include "force.h"
#include "input.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixLiquidRestartGuard::FixLiquidRestartGuard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg)
{
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixLiquidRestartGuard::setmask()
{
  return 0;
}

/* ----------------------------------------------------------------------
   called on all ranks by write_restart before the history fix packs its data
------------------------------------------------------------------------- */

void FixLiquidRestartGuard::write_restart(FILE *fp)
{
  // only the write_restart command between runs moves atoms first; periodic restart files
  // are written during a run, from a consistent neighbor list
  const char *cmd = input ? input->command : nullptr;
  const bool between_runs = update->whichflag == 0 && cmd && strcmp(cmd, "write_restart") == 0;
  auto *pair = dynamic_cast<PairGranularLiquid *>(force->pair);
  if (between_runs && pair) pair->rebuild_history_after_migration();

  // no data of its own
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
