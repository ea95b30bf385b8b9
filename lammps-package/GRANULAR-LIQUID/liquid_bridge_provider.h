/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The bridge laws of one surface pair, as the pair style and every liquid wall fix ask them:
// capillary force, rupture distance and split of the liquid at rupture, each from the exact
// Young-Laplace table where one is configured and covers the volume, else from the closed-form
// laws. One BridgeLawProvider per type pair (two spheres) or per particle type and wall
// (sphere-plane); the tables come from a BridgeTableCache, so that every style needing the
// same table (same geometry, angles, surface tension and range) shares one copy, built once.
// No LAMMPS header: unit-tested on its own.

#ifndef GRANLIQ_LIQUID_BRIDGE_PROVIDER_H
#define GRANLIQ_LIQUID_BRIDGE_PROVIDER_H

#include "liquid_bridge_laws.h"
#include "liquid_bridge_table.h"
#include "liquid_transfer.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace GranularLiquid {

enum class BridgeGeometry { SPHERES, SPHERE_PLANE };

// everything a table depends on; equal keys give identical tables
struct BridgeTableKey {
  BridgeGeometry geometry = BridgeGeometry::SPHERES;
  double ri = 0.0, rj = 0.0;              // radii (rj unused for a plane)
  double theta_i = 0.0, theta_j = 0.0;    // contact angles of sphere i and of j or the plane
  double surface_tension = 0.0;
  double volume_min = 0.0, volume_max = 0.0;
  int nvolumes = BridgeTable::DEFAULT_VOLUMES;
  int nseparations = BridgeTable::DEFAULT_SEPARATIONS;

  bool operator<(const BridgeTableKey &other) const;
  bool operator==(const BridgeTableKey &other) const;
};

// the tables of one simulation; a table stays while some provider holds it or until prune()
class BridgeTableCache {
 public:
  struct Entry {
    std::shared_ptr<const BridgeTable> table;    // null if the exact solver failed
    std::string error;                           // its message then
    bool built_now = false;                      // true for the caller that built it
  };

  // the table of key, built on the first request (its rows solved by distribute, see
  // BridgeTable); a failed build is remembered (with its message) and not tried again for
  // the same key
  Entry acquire(const BridgeTableKey &key, const BridgeTable::RowDistributor &distribute = nullptr);
  // drops the tables no provider holds any more; returns how many
  int prune();
  int size() const { return static_cast<int>(entries.size()); }
  int builds() const { return nbuilds; }

 private:
  std::map<BridgeTableKey, Entry> entries;
  int nbuilds = 0;
};

class BridgeLawProvider {
 public:
  // the laws (table_force: F from the table; table_rupture: S_c; neck_split: the split at the
  // neck of the exact profile, with radius_cubed outside the table) and the surfaces;
  // swapped: the table was built for (j, i), i.e. for the other order of the pair
  void configure(BridgeGeometry geometry, const BridgeLawOptions &options, bool table_force,
                 bool table_rupture, bool neck_split, TransferRule rule, double theta_i,
                 double theta_j, double surface_tension);
  void set_table(std::shared_ptr<const BridgeTable> table, bool swapped = false);
  void clear_table() { set_table(nullptr); }

  bool wants_table() const { return table_force || table_rupture || neck_split; }
  const BridgeTable *table() const { return exact.get(); }

  // capillary force at gap (<= 0: at contact) of a bridge of volume; outside is set to true
  // if a table was configured for the force but did not cover the volume (the closed form
  // answered); rj is not used by a sphere-plane provider
  double force(double gap, double volume, double ri, double rj, bool &outside) const;
  double rupture_distance(double volume, double ri, double rj) const;
  // volumes of a ruptured bridge for sphere i and sphere j (ci, cj: what each contributed,
  // for the rules that use it); sphere pairs only
  void split(double volume, double ri, double rj, double ci, double cj, double &vi,
             double &vj) const;

 private:
  BridgeGeometry geometry = BridgeGeometry::SPHERES;
  BridgeLawOptions options;
  bool table_force = false, table_rupture = false, neck_split = false;
  TransferRule rule = TransferRule::RADIUS_CUBED;
  double theta_i = 0.0, theta_j = 0.0, gamma = 0.0;
  std::shared_ptr<const BridgeTable> exact;
  bool swapped = false;
};

}    // namespace GranularLiquid

#endif
