/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(liquid/fraction,ComputeLiquidFraction);
// clang-format on
#else

#ifndef LMP_COMPUTE_LIQUID_FRACTION_H
#define LMP_COMPUTE_LIQUID_FRACTION_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeLiquidFraction : public Compute {
 public:
  ComputeLiquidFraction(class LAMMPS *, int, char **);
  ~ComputeLiquidFraction() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;
  double memory_usage() override;

 private:
  int attribution;    // LiquidHolder::Attribution of bridge liquid to the group
  double *result;     // y_w, liquid of the group, all liquid in the system
  int nmax;
  double *attributed;
};

}    // namespace LAMMPS_NS

#endif
#endif
