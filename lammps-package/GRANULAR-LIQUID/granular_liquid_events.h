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

#include <algorithm>
#include <numeric>
#include <vector>

namespace LAMMPS_NS {

class EventGather {
 public:
  // all = the records of every rank, in rank order (collective; no MPI call on one rank)
  void gather(MPI_Comm world, int nprocs, const std::vector<double> &local,
              std::vector<double> &all);

  // indices of the records of all (event_size numbers each), sorted by key(index): every rank
  // applies the events in the same order, whatever rank found them
  template <class Key>
  static std::vector<int> sorted_order(const std::vector<double> &all, int event_size, Key key)
  {
    std::vector<int> order(all.size() / event_size);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&key](int a, int b) {
      return key(a) < key(b);
    });
    return order;
  }

 private:
  std::vector<int> recvcounts, displs;
};

}    // namespace LAMMPS_NS

#endif
