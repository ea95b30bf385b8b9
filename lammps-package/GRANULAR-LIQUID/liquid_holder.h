/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// Interface of every style that holds liquid outside the particles' lattice points:
// the bridges of pair_style granular/liquid, the bridges and reservoirs of the liquid wall
// fixes. The liquid computes find them with dynamic_cast on force->pair and on every fix,
// so that the budget particles + bridges + walls is complete without knowing the styles.

#ifndef LMP_LIQUID_HOLDER_H
#define LMP_LIQUID_HOLDER_H

namespace LAMMPS_NS {

class LiquidHolder {
 public:
  // how bridge liquid is attributed to the particles it connects
  enum Attribution {
    ATTRIBUTE_HALF,            // V/2 to each partner (wall bridges: V to the particle)
    ATTRIBUTE_CONTRIBUTION,    // to each partner what it gave when the bridge formed
    ATTRIBUTE_NONE             // not attributed (reservoirs, e.g. liquid kept by a wall)
  };

  // total liquid held by this style, summed over all MPI ranks (collective call)
  virtual double liquid_held() = 0;

  // add to per_atom[i], for every owned atom i, the liquid of this style attributed to it;
  // liquid that is not attributable (a wall reservoir) is left out; not collective
  virtual void attribute_liquid(double *per_atom, Attribution how) = 0;

  // the liquid of this style that leaves the system with owned atom i when the atom is
  // deleted or lost: its own shares of its bridges (the partners keep theirs, see the pair
  // style); not collective, no side effects
  virtual double departing_liquid(int i) = 0;

  // drying (fix liquid/evaporate bridges yes): the bridges of this style with a particle of
  // the group (groupbit) lose min(V, rate A dt) by their free surface A; returns the volume
  // removed on this rank, each bridge counted once; not collective
  virtual double evaporate_bridges(int /*groupbit*/, double /*rate*/, double /*dt*/) { return 0.0; }

 protected:
  // holders are LAMMPS styles, deleted as such, never through this interface
  ~LiquidHolder() = default;
};

}    // namespace LAMMPS_NS

#endif
