/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(LIQUID_BRIDGE_EVENTS,FixLiquidBridgeEvents);
// clang-format on
#else

#ifndef LMP_FIX_LIQUID_BRIDGE_EVENTS_H
#define LMP_FIX_LIQUID_BRIDGE_EVENTS_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// Internal fix of pair_style granular/liquid that moves the records of bridge events between
// the ranks that hold the two particles, through LAMMPS's ghost communication only (the
// neighbor ranks of the communication pattern, no collective):
// - to_owners(): records attached to ghost atoms go to the owners of those atoms (a reverse
//   communication, relayed through the swaps like forces);
// - rank_of(i): the rank that owns local atom i (a ghost's owner travels with the ghost in
//   LAMMPS's border communication), for messages straight to a partner's owner.
// The messages hold only the records (one number when there are none); the buffers allow
// MAX_RECORDS_PER_ATOM records per communicated atom on average.
// Records have a fixed size per call; the pair style attaches them to local (owned or ghost)
// atom indices and reads them back per atom.
class FixLiquidBridgeEvents : public Fix {
 public:
  static constexpr int MAX_RECORD_SIZE = 12;
  static constexpr int MAX_RECORDS_PER_ATOM = 3;

  FixLiquidBridgeEvents(class LAMMPS *, int, char **);
  ~FixLiquidBridgeEvents() override;
  int setmask() override { return 0; }

  // forget all records; record_size doubles per record until the next clear
  void clear(int record_size);
  void attach(int atom, const double *record);
  void to_owners();
  int rank_of(int i) const;
  // records of atom i: record(k) for k = first(i); k >= 0; k = next(k)
  int first(int i) const { return (i < (int) head.size()) ? head[i] : -1; }
  int next(int k) const { return link[k]; }
  const double *record(int k) const { return &data[(size_t) k * size]; }
  int atom_of(int k) const { return owner[k]; }
  // the atoms that have records, in the order they got their first one
  const std::vector<int> &atoms_with_records() const { return touched; }

  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_border(int, int *, double *) override;
  int unpack_border(int, int, double *) override;

 private:
  int size;
  std::vector<int> head, link, owner, touched;
  std::vector<double> data;
  std::vector<int> ghost_rank;    // owner rank per ghost atom (index - nlocal)
  int nrecords_of(int i) const;
  int pack_atoms(int n, const int *index, int first, double *buf) const;
  void unpack_atoms(int n, const int *index, int first, const double *buf);
  // doubles of the message for n atoms (index[p], or first + p without an index)
  int message_size(int n, const int *index, int first) const;
  void check_capacity(int total, int n, int per_atom) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
