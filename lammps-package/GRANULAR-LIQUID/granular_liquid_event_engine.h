/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// The bridge event engine of pair_style granular/liquid: applies the formation and rupture
// events that the pair style's force pass found (liquid taken from and returned to the
// particles, the bridge values written into every copy of the pair's history), and releases
// the bridges whose partner is gone or out of reach. It works on the pair style's neighbor
// list, history and internal fixes, so it holds a reference to the pair style.

#ifndef LMP_GRANULAR_LIQUID_EVENT_ENGINE_H
#define LMP_GRANULAR_LIQUID_EVENT_ENGINE_H

#include "pointers.h"

#include <map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class PairGranularLiquid;

class BridgeEventEngine : protected Pointers {
 public:
  // event records exchanged between ranks: kind, tag_lo, tag_hi, n (lo -> hi, world), a, b,
  // type_lo, type_hi; a, b = radii of lo and hi (formation) or their shares (rupture). Atom
  // IDs travel as the bits of a tagint (ubuf), exact for any ID size
  static constexpr int EVENT_SIZE = 10;
  static constexpr int CONTRIBUTION_SIZE = 3;      // tag of the giver, tag of its partner, volume
  static constexpr int CONTRIBUTION_TAG = 7243;    // MPI tag of their point-to-point messages
  static constexpr double RUPTURE = 0.0;           // ruptures are processed before formations
  static constexpr double FORMATION = 1.0;         // (a clipped rupture is RUPTURE + 2)

  BridgeEventEngine(LAMMPS *lmp, PairGranularLiquid &pair);

  // the events found by the master copies of the pairs (attached to the pair style's event
  // fix): to the owners, applied there; the contributions to new bridges between the owners
  void process_events();
  // set the bridge liquid in every copy of pair (lo, hi) held by this rank; zero_all: the
  // bridge ruptured, clear the whole history and the touch flag. Returns the number of
  // master copies that got or lost a bridge by it (0 or 1)
  int set_bridge(tagint lo, tagint hi, double c_lo, double c_hi, bool zero_all);

  // see PairGranularLiquid::release_unreachable_bridges(), release_bridge_side() and
  // swap_bridge_sides(), which forward here
  void release_unreachable_bridges();
  void release_bridge_side(int i, tagint partner_tag, double *values, bool i_is_lo);
  void swap_bridge_sides(double *values) const;
  // bridge sides released because the partner left or was out of reach (this rank)
  double released() const { return nreleased; }

  double memory_usage() const;

 private:
  PairGranularLiquid &pair;

  double nreleased;
  struct Release {
    tagint self, partner;
    int i;
    double volume, n[3];
  };
  std::vector<Release> releases;

  // the events of the owned atoms in the order they are applied, and the contributions of
  // owned atoms to new bridges (CONTRIBUTION_SIZE values each)
  std::vector<std::pair<std::pair<int, tagint>, int>> owned_events;
  std::vector<double> contributions;

  // the contributions of the partners of this rank's new bridges, by (giver, receiver) tag
  void exchange_contributions();
  std::map<std::pair<tagint, tagint>, double> partner_contributions;
  std::map<int, std::vector<double>> outgoing;    // per partner rank
  std::vector<std::vector<double>> incoming;
  std::vector<MPI_Request> requests;
  std::vector<MPI_Status> statuses;
};

}    // namespace LAMMPS_NS

#endif
