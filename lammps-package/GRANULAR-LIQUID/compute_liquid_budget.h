/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(liquid/budget,ComputeLiquidBudget);
// clang-format on
#else

#ifndef LMP_COMPUTE_LIQUID_BUDGET_H
#define LMP_COMPUTE_LIQUID_BUDGET_H

#include "compute.h"

namespace LAMMPS_NS {

class LiquidHolder;

class ComputeLiquidBudget : public Compute {
 public:
  // one style that holds liquid outside the particles
  struct Holder {
    std::string name;    // "pair <style>" or "fix <ID>"
    LiquidHolder *holder;
    bool is_pair;
  };
  // every LiquidHolder of this LAMMPS instance: the pair style first, then the fixes in the
  // order they were defined (used by compute liquid/fraction and compute rsd too)
  static std::vector<Holder> find_holders(class LAMMPS *);

  ComputeLiquidBudget(class LAMMPS *, int, char **);
  ~ComputeLiquidBudget() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

 private:
  std::vector<Holder> holders;
  double *budget;
  double **per_holder;
  int nholders_alloc;

  void update_holders();
};

}    // namespace LAMMPS_NS

#endif
#endif
