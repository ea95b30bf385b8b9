/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Fibonacci lattice of N' = 2N+1 body-frame points on the unit sphere
// (Schmelzle et al. 2018, eqs. 3.1-3.3) and spherical-cap queries on it.
// LAMMPS-independent so that it can be unit tested on its own.

#ifndef GRANLIQ_LIQUID_LATTICE_H
#define GRANLIQ_LIQUID_LATTICE_H

#include <vector>

namespace GranularLiquid {

class FibonacciLattice {
 public:
  // largest lattice size the package supports (exchange buffers are sized for it)
  static constexpr int MAX_POINTS = 10001;

  // npoints must be odd and in [1, MAX_POINTS]; throws std::invalid_argument otherwise
  explicit FibonacciLattice(int npoints);

  int size() const { return npoints; }

  // unit vector of point idx (idx = k + N, k = -N..N); point idx = N is (1,0,0)
  const double *point(int idx) const { return &xyz[3 * idx]; }

  // append to out the indices of all points p with p.n >= cos_alpha (n a unit vector),
  // visiting only the latitude band that can hold such points: cost ~ points returned
  void cap(const double *n, double cos_alpha, std::vector<int> &out) const;

  // the same by scanning every point: reference for tests and benchmarks
  void cap_brute_force(const double *n, double cos_alpha, std::vector<int> &out) const;

  // index of the point closest to direction n (largest p.n); ties go to the lower index
  int nearest(const double *n) const;

 private:
  int npoints, nhalf;
  std::vector<double> xyz;
};

}    // namespace GranularLiquid

#endif
