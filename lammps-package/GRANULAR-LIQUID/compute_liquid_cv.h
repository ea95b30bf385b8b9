/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(liquid/cv,ComputeLiquidCV);
// clang-format on
#else

#ifndef LMP_COMPUTE_LIQUID_CV_H
#define LMP_COMPUTE_LIQUID_CV_H

#include "compute.h"

namespace LAMMPS_NS {

// Inter-particle coefficient of variation of the liquid loading (coating uniformity):
// CV = s / m over the particles of the group, with m the mean and s the (population)
// standard deviation of the per-particle loading x_i (liquid volume, per mass or per
// surface area; lattice sum, optionally plus the particle's attributed bridge liquid).
// Global scalar CV and vector (CV, m, s, number of particles); reduced only when asked.
class ComputeLiquidCV : public Compute {
 public:
  ComputeLiquidCV(class LAMMPS *, int, char **);
  ~ComputeLiquidCV() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  enum { BASIS_VOLUME, BASIS_MASS, BASIS_AREA };
  int basis;
  int attribution;    // LiquidHolder::Attribution, or -1 for lattice liquid only
  int nmax;
  double *per_atom;
  double result[4];
};

}    // namespace LAMMPS_NS

#endif
#endif
