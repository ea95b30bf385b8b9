/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(liquid/atom,ComputeLiquidAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_LIQUID_ATOM_H
#define LMP_COMPUTE_LIQUID_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeLiquidAtom : public Compute {
 public:
  ComputeLiquidAtom(class LAMMPS *, int, char **);
  ~ComputeLiquidAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  int per_point;       // 1 = one column per lattice point, 0 = summary columns
  double density;      // liquid density, for the loading X_w
  double threshold;    // a point is wetted if it holds more than threshold * V_particle
  double **values;
};

}    // namespace LAMMPS_NS

#endif
#endif
