/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(LIQUID_RESTART_GUARD,FixLiquidRestartGuard);
// clang-format on
#else

#ifndef LMP_FIX_LIQUID_RESTART_GUARD_H
#define LMP_FIX_LIQUID_RESTART_GUARD_H

#include "fix.h"

namespace LAMMPS_NS {

// Internal fix of pair_style granular/liquid, placed just before the pair's contact-history
// fix. The write_restart command migrates atoms and then lets the history fix gather its
// data from the neighbor list of the last run, which no longer matches the atoms: about 1-2 %
// of the contacts (and so of the bridge liquid) would be lost or misassigned. When
// write_restart is used between runs, this fix rebuilds the neighbor list and the per-pair
// history from the per-atom history first, so the restart file holds every bridge.
class FixLiquidRestartGuard : public Fix {
 public:
  FixLiquidRestartGuard(class LAMMPS *, int, char **);
  int setmask() override;
  void write_restart(FILE *) override;
  void restart(char *) override {}
};

}    // namespace LAMMPS_NS

#endif
#endif
