/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// Bridge formation and rupture events are found by the ranks that hold the contacts and
// applied by the owners of the particles, in atom-ID order, on every rank: this gathers the
// event records of all ranks, for the pair style and the wall fixes alike.

#ifndef LMP_GRANULAR_LIQUID_EVENTS_H
#define LMP_GRANULAR_LIQUID_EVENTS_H

#include <mpi.h>
#include <vector>

namespace LAMMPS_NS {

class EventGather {
 public:
  // all = the records of every rank, in rank order (collective; no MPI call on one rank)
  void gather(MPI_Comm world, int nprocs, const std::vector<double> &local,
              std::vector<double> &all);

 private:
  std::vector<int> recvcounts, displs;
};

}    // namespace LAMMPS_NS

#endif
