/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/gran/region/liquid,FixWallGranRegionLiquid);
// clang-format on
#else

#ifndef LMP_FIX_WALL_GRAN_REGION_LIQUID_H
#define LMP_FIX_WALL_GRAN_REGION_LIQUID_H

#include "fix_wall_gran_region.h"
#include "granular_liquid_region_map.h"
#include "liquid_holder.h"
#include "region.h"
#include "wall_liquid_bridges.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallGranRegionLiquid : public FixWallGranRegion, public LiquidHolder {
 public:
  FixWallGranRegionLiquid(class LAMMPS *, int, char **);
  void init() override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void unpack_restart(int, int) override;

  double liquid_held() override;
  void attribute_liquid(double *, Attribution) override;
  double departing_liquid(int) override;
  double evaporate_bridges(int groupbit, double rate, double dt) override;

 protected:
  WallLiquidBridges liquid;
  int dry_history;                  // history values of the dry model; the liquid slots follow
  std::vector<int> contact_slot;    // region contact -> history slot of the current atom
  double nclipped;                  // bridges ruptured because their wall vanished
  // the region contacts found by the event pass of this step, reused by the force pass:
  // atom i's are entries step_start[i] .. step_start[i + 1] - 1, with their history slots
  std::vector<Region::Contact> step_contacts;
  std::vector<int> step_slots, step_start;
  RegionMotionMap region_map;    // the region's rotation in this step, for find_contacts()

  int find_contacts(int i, bool find_events);
  void remove_slot(int i, int slot);
};

}    // namespace LAMMPS_NS

#endif
#endif
