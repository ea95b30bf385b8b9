/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Look-up table of exact Young-Laplace bridges for one pair type (two spheres or a sphere and
// a plane), built once at set-up with YoungLaplaceBridge and interpolated at run time.
//
// Layout (reduced units, see liquid_young_laplace.h): nvolumes nodes uniform in ln(V/Ri^3) on
// [volume_min, volume_max]; at each volume nseparations nodes uniform in w, S/S_c(V) =
// (1 - cos(pi w)) / 2 (w = 0 at contact, w = 1 at rupture): nodes cluster at both ends, where
// the force varies fastest; F ~ F_c + a sqrt(1 - S/S_c) near rupture is smooth in w. Stored:
// ln F(V, w), or F(V, w) itself if F <= 0 at any node (poorly wetting surfaces: repulsive at
// contact for theta >~ 82 deg, attractive before rupture), ln S_c(V), neck fraction_i(V). Lookups are tensor-product cubic (4-point
// Lagrange) interpolation: O(1), no allocation.
//
// Out of range: V below volume_min returns VOLUME_BELOW_RANGE with the small-volume scalings
// S_c(V) = S_c(Vmin) (V/Vmin)^(1/3), F(V, S) = F(Vmin, min(S sqrt(Vmin/V), S_c(Vmin))) and
// fraction(Vmin): an estimate (about 5 % near contact, tens of % near rupture for V = Vmin/8);
// V above volume_max returns VOLUME_ABOVE_RANGE with force 0 (the caller must stop with an
// error); S >= S_c returns RUPTURED with force 0; S <= 0 is evaluated at contact.

#ifndef GRANLIQ_LIQUID_BRIDGE_TABLE_H
#define GRANLIQ_LIQUID_BRIDGE_TABLE_H

#include "liquid_young_laplace.h"

#include <functional>
#include <vector>

namespace GranularLiquid {

enum class TableStatus {
  OK,
  RUPTURED,              // S >= S_c(V): force 0
  VOLUME_BELOW_RANGE,    // V < volume_min: small-volume scaling used (still usable)
  VOLUME_ABOVE_RANGE     // V > volume_max: no value (force 0, S_c 0, fraction -1)
};

const char *table_status_name(TableStatus status);

class BridgeTable {
 public:
  static constexpr int DEFAULT_VOLUMES = 30;
  static constexpr int DEFAULT_SEPARATIONS = 20;

  // volumes in the cube of the radii's length unit, gamma in force / length;
  // throws std::invalid_argument on bad ranges and std::runtime_error if the exact solver
  // fails at a node (the message names the volume)
  BridgeTable(const YoungLaplaceBridge &bridge, double volume_min, double volume_max, double gamma,
              int nvolumes = DEFAULT_VOLUMES, int nseparations = DEFAULT_SEPARATIONS);

  // Who solves the rows (one volume each, independent of each other): distribute(nrows,
  // row_size, solve, rows) must leave solve(k, rows + k * row_size)'s result in every row k.
  // The default solves them all in turn; a parallel caller may solve a share on each process
  // and combine the rows (e.g. zero-filled and summed). A row is computed by the same code
  // whoever solves it, so the table does not depend on the distribution, bit for bit.
  using RowDistributor = std::function<void(
      int nrows, int row_size, const std::function<void(int, double *)> &solve, double *rows)>;
  BridgeTable(const YoungLaplaceBridge &bridge, double volume_min, double volume_max, double gamma,
              int nvolumes, int nseparations, const RowDistributor &distribute);

  // dimensional run-time lookups
  TableStatus force(double volume, double separation, double &force_out) const;
  TableStatus rupture_distance(double volume, double &separation_out) const;
  TableStatus neck_fraction_i(double volume, double &fraction_out) const;
  TableStatus neck_fraction_j(double volume, double &fraction_out) const;

  // the same in reduced units (V / Ri^3, S / Ri, F / (pi Ri gamma))
  TableStatus force_reduced(double volume, double separation, double &force_out) const;
  TableStatus rupture_distance_reduced(double volume, double &separation_out) const;
  TableStatus neck_fraction_i_reduced(double volume, double &fraction_out) const;

  const YoungLaplaceBridge &bridge() const { return yl; }
  int volumes() const { return nvol; }
  int separations() const { return nsep; }
  double volume_min() const { return vmin_reduced * length3; }
  double volume_max() const { return vmax_reduced * length3; }
  double build_seconds() const { return build_time; }
  // largest |F(contact line) - F(neck)| / F over the nodes (accuracy of the profiles)
  double max_force_mismatch() const { return mismatch; }
  // nodes whose rupture maximum lies at the end of the computable branch (S_c lower bound)
  int branch_end_nodes() const { return branch_end_count; }
  // true if the force is tabulated as F (F <= 0 at some node: contact angles near or above
  // 90 degrees), false if as ln F
  bool signed_forces() const { return signed_storage; }

 private:
  YoungLaplaceBridge yl;
  int nvol, nsep;
  double vmin_reduced, vmax_reduced, log_vmin, dlog_v;
  double length, length3, force_unit;    // Ri, Ri^3, pi Ri gamma
  double build_time, mismatch;
  int branch_end_count;
  bool signed_storage;
  std::vector<double> stored_force;    // ln F or F (signed_storage) [ivol * nsep + iw]
  std::vector<double> log_rupture;     // [ivol]
  std::vector<double> fraction;        // [ivol]

  double interpolate_volume(const std::vector<double> &column, double t) const;
  // S_c at grid coordinate t = (ln V - ln Vmin) / d ln V
  TableStatus rupture_at(double volume, double t, double &separation_out) const;
};

}    // namespace GranularLiquid

#endif
