/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(liquid/evaporate,FixLiquidEvaporate);
// clang-format on
#else

#ifndef LMP_FIX_LIQUID_EVAPORATE_H
#define LMP_FIX_LIQUID_EVAPORATE_H

#include "fix.h"
#include "granular_liquid_variable.h"

#include <vector>

namespace LAMMPS_NS {

// Drying: every N steps the liquid on each lattice point of the group's particles loses
// k A_wet N dt (kernel liquid_evaporation.h), at most what it holds, and with bridges yes
// every bridge with a particle of the group (pair style and liquid walls) loses k A_free N dt;
// booked per rank in the liquid ledger (account EVAPORATED). No communication.
class FixLiquidEvaporate : public Fix {
 public:
  FixLiquidEvaporate(class LAMMPS *, int, char **);
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;

 private:
  LiquidFixParameter rate;
  double theta_own;    // contact angle without pair_style granular/liquid (radians)
  int drop_mode;
  bool dry_bridges;    // bridges yes
  // by this fix on this rank since it was defined: from the lattice points, from bridges
  double evaporated_local[2];
  class FixLiquidLedger *ledger;
  class PairGranularLiquid *pair;
  class AtomVecSphereLiquid *avec;
  std::vector<class LiquidHolder *> holders;    // with bridges yes: the styles with bridges
};

}    // namespace LAMMPS_NS

#endif
#endif
