/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/gran/liquid,FixWallGranLiquid);
// clang-format on
#else

#ifndef LMP_FIX_WALL_GRAN_LIQUID_H
#define LMP_FIX_WALL_GRAN_LIQUID_H

#include "fix_wall_gran.h"
#include "liquid_holder.h"
#include "wall_liquid_bridges.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallGranLiquid : public FixWallGran, public LiquidHolder {
 public:
  FixWallGranLiquid(class LAMMPS *, int, char **);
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
  int dry_history;    // history values of the dry model; the liquid slots follow
  // per owned atom (local index, valid until the next reneighboring): touching or bridged at
  // the end of the last step, so that the scan of apart atoms need not read their history
  std::vector<unsigned char> wall_active;
  // the owned atoms that can touch the wall or hold a bridge with it before the next neighbor
  // list build: found with wall_active (touching or bridged, or within the neighbor skin of
  // contact; atoms move less than half the skin in between), all atoms for a wiggling wall;
  // the group is tested in every step (dynamic groups)
  std::vector<int> near_wall;
  void update_wall_image(double wlo, double whi);
};

}    // namespace LAMMPS_NS

#endif
#endif
