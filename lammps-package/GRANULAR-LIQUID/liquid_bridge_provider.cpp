/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_bridge_provider.h"

#include <algorithm>
#include <exception>
#include <tuple>

namespace GranularLiquid {

static auto key_tuple(const BridgeTableKey &k)
{
  return std::make_tuple(static_cast<int>(k.geometry), k.ri, k.rj, k.theta_i, k.theta_j,
                         k.surface_tension, k.volume_min, k.volume_max, k.nvolumes, k.nseparations);
}

bool BridgeTableKey::operator<(const BridgeTableKey &other) const
{
  return key_tuple(*this) < key_tuple(other);
}

bool BridgeTableKey::operator==(const BridgeTableKey &other) const
{
  return key_tuple(*this) == key_tuple(other);
}

/* ---------------------------------------------------------------------- */

BridgeTableCache::Entry BridgeTableCache::acquire(const BridgeTableKey &key,
                                                  const BridgeTable::RowDistributor &distribute)
{
  auto found = entries.find(key);
  if (found != entries.end()) {
    Entry entry = found->second;
    entry.built_now = false;
    return entry;
  }
  Entry entry;
  try {
    const YoungLaplaceBridge bridge = (key.geometry == BridgeGeometry::SPHERE_PLANE)
        ? YoungLaplaceBridge::sphere_plane(key.ri, key.theta_i, key.theta_j)
        : YoungLaplaceBridge(key.ri, key.rj, key.theta_i, key.theta_j);
    entry.table = std::make_shared<const BridgeTable>(bridge, key.volume_min, key.volume_max,
                                                      key.surface_tension, key.nvolumes,
                                                      key.nseparations, distribute);
  } catch (std::exception &e) {
    entry.table.reset();
    entry.error = e.what();
  }
  ++nbuilds;
  entries[key] = entry;
  entry.built_now = true;
  return entry;
}

int BridgeTableCache::prune()
{
  int dropped = 0;
  for (auto it = entries.begin(); it != entries.end();) {
    // failed builds hold no table: keep them, they are what stops a retry
    if (it->second.table && it->second.table.use_count() == 1) {
      it = entries.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

/* ---------------------------------------------------------------------- */

void BridgeLawProvider::configure(BridgeGeometry geometry_in, const BridgeLawOptions &options_in,
                                  bool table_force_in, bool table_rupture_in, bool neck_split_in,
                                  TransferRule rule_in, double theta_i_in, double theta_j_in,
                                  double surface_tension)
{
  geometry = geometry_in;
  options = options_in;
  table_force = table_force_in;
  table_rupture = table_rupture_in;
  neck_split = neck_split_in;
  rule = rule_in;
  theta_i = theta_i_in;
  theta_j = theta_j_in;
  gamma = surface_tension;
}

void BridgeLawProvider::set_table(std::shared_ptr<const BridgeTable> table, bool swapped_in)
{
  exact = std::move(table);
  swapped = swapped_in;
}

/* ---------------------------------------------------------------------- */

double BridgeLawProvider::force(double gap, double volume, double ri, double rj,
                                bool &outside) const
{
  if (table_force) {
    if (exact) {
      double value;
      const TableStatus status = exact->force(volume, std::max(gap, 0.0), value);
      if (status == TableStatus::OK || status == TableStatus::VOLUME_BELOW_RANGE) return value;
      if (status == TableStatus::RUPTURED) return 0.0;
    }
    outside = true;
  }
  if (geometry == BridgeGeometry::SPHERE_PLANE)
    return capillary_force_wall(options, gap, volume, ri, theta_i, theta_j, gamma);
  return capillary_force(options, gap, volume, ri, rj, theta_i, theta_j, gamma);
}

double BridgeLawProvider::rupture_distance(double volume, double ri, double rj) const
{
  if (table_rupture && exact) {
    double value;
    const TableStatus status = exact->rupture_distance(volume, value);
    if (status == TableStatus::OK || status == TableStatus::VOLUME_BELOW_RANGE) return value;
  }
  if (geometry == BridgeGeometry::SPHERE_PLANE)
    return rupture_distance_wall(options.rupture_law, volume, ri, theta_i, theta_j);
  return GranularLiquid::rupture_distance(options.rupture_law, volume, ri, rj, theta_i, theta_j);
}

void BridgeLawProvider::split(double volume, double ri, double rj, double ci, double cj, double &vi,
                              double &vj) const
{
  TransferInput in;
  in.ri = ri;
  in.rj = rj;
  in.contribution_i = ci;
  in.contribution_j = cj;
  TransferRule used = rule;
  if (neck_split) {
    // outside the exact table the split by particle volume takes over
    used = TransferRule::RADIUS_CUBED;
    if (exact) {
      double fraction;
      const TableStatus status = swapped ? exact->neck_fraction_j(volume, fraction)
                                         : exact->neck_fraction_i(volume, fraction);
      if (status == TableStatus::OK || status == TableStatus::VOLUME_BELOW_RANGE) {
        used = TransferRule::NECK_SPLIT;
        in.neck_fraction_i = fraction;
      }
    }
  }
  split_bridge(used, in, volume, vi, vj);
}

}    // namespace GranularLiquid
