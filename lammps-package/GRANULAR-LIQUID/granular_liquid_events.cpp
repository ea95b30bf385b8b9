/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "granular_liquid_events.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void EventGather::gather(MPI_Comm world, int nprocs, const std::vector<double> &local,
                         std::vector<double> &all)
{
  if (nprocs == 1) {
    all = local;
    return;
  }
  int nmine = static_cast<int>(local.size());
  recvcounts.resize(nprocs);
  displs.resize(nprocs);
  MPI_Allgather(&nmine, 1, MPI_INT, recvcounts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int p = 0; p < nprocs; ++p) {
    displs[p] = total;
    total += recvcounts[p];
  }
  all.resize(total);
  if (total > 0)
    MPI_Allgatherv(local.data(), nmine, MPI_DOUBLE, all.data(), recvcounts.data(), displs.data(),
                   MPI_DOUBLE, world);
}
