/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// The liquid on the particles' surfaces as bridges take and return it: a uniform film or the
// points of the body-frame Fibonacci lattice, per particle type. Owned by pair_style
// granular/liquid (whose per-type settings say film or lattice and the drop shape); the pair
// style's events, the liquid wall fixes and fix liquid/spray move liquid only through it.

#ifndef LMP_GRANULAR_LIQUID_SURFACE_H
#define LMP_GRANULAR_LIQUID_SURFACE_H

#include "pointers.h"

#include <memory>
#include <vector>

namespace GranularLiquid {
class FibonacciLattice;
}    // namespace GranularLiquid

namespace LAMMPS_NS {

class AtomVecSphereLiquid;
class PairGranularLiquid;

class SurfaceLiquid : protected Pointers {
 public:
  // pair: the per-type wetting (film or lattice) and drop shape come from its settings
  SurfaceLiquid(LAMMPS *lmp, const PairGranularLiquid &pair);
  ~SurfaceLiquid();

  // at the pair style's init: the atom style's lattice of npoints points per particle
  void init(AtomVecSphereLiquid *avec);
  int lattice_points() const { return npoints; }
  // the particles of this type keep their liquid on the lattice (not as a uniform film)
  bool uses_lattice(int type) const;

  // the operations on owned atom i (n_world: unit vector in world coordinates)
  // take the liquid of the cap of half angle alpha (cos_alpha) around n (lattice) or the
  // cap's share (1 - cos alpha)/2 of every point (film); return it
  double take_cap(int i, const double *n_world, double cos_alpha);
  // the liquid i gives to a new bridge with a partner of radius r_partner in direction n:
  // take_cap() of the Shi-McCarthy cap
  double cap_contribution(int i, const double *n_world, double r_partner);
  // add volume as a drop of contact angle theta around n (lattice, theta > 0) or spread it
  // evenly over the surface
  void deposit(int i, const double *n_world, double volume, double theta);

 private:
  const PairGranularLiquid &pair;
  AtomVecSphereLiquid *avec_liquid;    // set at init: the events use it often
  int npoints;                         // lattice points per particle
  std::unique_ptr<GranularLiquid::FibonacciLattice> lattice;
  std::vector<int> scratch_indices;
  std::vector<double> scratch_weights;
};

}    // namespace LAMMPS_NS

#endif
