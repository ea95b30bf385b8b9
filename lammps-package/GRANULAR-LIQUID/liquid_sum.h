/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Compensated (Neumaier) summation: the liquid budget adds up to 10^6 lattice values of very
// different size; plain summation would make round-off of the sum itself look like liquid
// gained or lost (~1e-12 relative and more). Header-only, LAMMPS-independent.

#ifndef GRANLIQ_LIQUID_SUM_H
#define GRANLIQ_LIQUID_SUM_H

#include <cmath>

namespace GranularLiquid {

class CompensatedSum {
 public:
  void add(double x)
  {
    const double t = sum + x;
    if (std::fabs(sum) >= std::fabs(x))
      compensation += (sum - t) + x;
    else
      compensation += (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + compensation; }
  // the two parts, to be summed over MPI ranks and added afterwards
  double sum = 0.0, compensation = 0.0;
};

}    // namespace GranularLiquid

#endif
