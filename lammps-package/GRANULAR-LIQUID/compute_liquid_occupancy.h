/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(liquid/occupancy,ComputeLiquidOccupancy);
// clang-format on
#else

#ifndef LMP_COMPUTE_LIQUID_OCCUPANCY_H
#define LMP_COMPUTE_LIQUID_OCCUPANCY_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeLiquidOccupancy : public Compute {
 public:
  ComputeLiquidOccupancy(class LAMMPS *, int, char **);
  ~ComputeLiquidOccupancy() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  double threshold;    // a point is occupied if it holds more than threshold * V_particle
  double *summary;     // a_j, number of particles, fraction of particles with a wet point
  int nmax;
  double *occupancy;

  int occupied_points(int i, const double *const *liquid, int npoints) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
