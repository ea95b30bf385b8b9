/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_bridge_table.h"

#include "liquid_constants.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace GranularLiquid;

static constexpr int MIN_NODES = 4;    // the cubic stencil needs four nodes per direction
static constexpr int MAX_NODES = 4096;
// round-off allowance at the upper volume edge (a node volume looked up again is in range)
static constexpr double RANGE_SLACK = 1e-9;

namespace {

// 4-point Lagrange weights at grid coordinate t (node k at t = k), stencil first node i0
inline void cubic_weights(double t, int n, int &i0, double *w)
{
  int base = static_cast<int>(std::floor(t)) - 1;
  if (base < 0) base = 0;
  if (base > n - 4) base = n - 4;
  i0 = base;
  const double x = t - base;
  const double x1 = x - 1.0, x2 = x - 2.0, x3 = x - 3.0;
  w[0] = -x1 * x2 * x3 / 6.0;
  w[1] = 0.5 * x * x2 * x3;
  w[2] = -0.5 * x * x1 * x3;
  w[3] = x * x1 * x2 / 6.0;
}

}    // namespace

const char *GranularLiquid::table_status_name(TableStatus status)
{
  switch (status) {
    case TableStatus::OK:
      return "ok";
    case TableStatus::RUPTURED:
      return "ruptured";
    case TableStatus::VOLUME_BELOW_RANGE:
      return "volume below table range";
    case TableStatus::VOLUME_ABOVE_RANGE:
      return "volume above table range";
  }
  return "unknown";
}

/* ---------------------------------------------------------------------- */

BridgeTable::BridgeTable(const YoungLaplaceBridge &bridge, double volume_min, double volume_max,
                         double gamma, int nvolumes, int nseparations) :
    BridgeTable(bridge, volume_min, volume_max, gamma, nvolumes, nseparations, nullptr)
{
}

// a solved row: status (1 = solved), at_branch_end, ln S_c, neck fraction, largest force
// mismatch, then the forces at the nsep separations
static constexpr int ROW_HEADER = 5;

BridgeTable::BridgeTable(const YoungLaplaceBridge &bridge, double volume_min, double volume_max,
                         double gamma, int nvolumes, int nseparations,
                         const RowDistributor &distribute) :
    yl(bridge),
    nvol(nvolumes), nsep(nseparations), build_time(0.0), mismatch(0.0), branch_end_count(0),
    signed_storage(false)
{
  if (!(volume_min > 0.0) || !std::isfinite(volume_min))
    throw std::invalid_argument("bridge table volume_min must be finite and > 0, got " +
                                std::to_string(volume_min));
  if (!(volume_max > volume_min) || !std::isfinite(volume_max))
    throw std::invalid_argument("bridge table volume_max must be finite and > volume_min, got " +
                                std::to_string(volume_max));
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    throw std::invalid_argument("bridge table surface tension gamma must be > 0, got " +
                                std::to_string(gamma));
  if (nvol < MIN_NODES || nvol > MAX_NODES)
    throw std::invalid_argument("bridge table nvolumes must be in [4, 4096], got " +
                                std::to_string(nvol));
  if (nsep < MIN_NODES || nsep > MAX_NODES)
    throw std::invalid_argument("bridge table nseparations must be in [4, 4096], got " +
                                std::to_string(nsep));

  const auto start = std::chrono::steady_clock::now();
  length = yl.radius_i();
  length3 = length * length * length;
  force_unit = PI * length * gamma;
  vmin_reduced = volume_min / length3;
  vmax_reduced = volume_max / length3;
  log_vmin = std::log(vmin_reduced);
  dlog_v = (std::log(vmax_reduced) - log_vmin) / (nvol - 1);

  stored_force.resize(static_cast<size_t>(nvol) * nsep);
  log_rupture.resize(nvol);
  fraction.resize(nvol);
  std::vector<double> fractions(nsep);
  for (int m = 0; m < nsep; ++m) {
    const double w = static_cast<double>(m) / (nsep - 1);
    fractions[m] = (m == 0) ? 0.0 : (m == nsep - 1) ? 1.0 : 0.5 * (1.0 - std::cos(PI * w));
  }
  auto volume_of = [&](int k) {
    return (k == nvol - 1) ? vmax_reduced : std::exp(log_vmin + k * dlog_v);
  };
  const int row_size = ROW_HEADER + nsep;
  auto solve = [&](int k, double *row) {
    std::vector<YoungLaplaceState> states(nsep);
    const YoungLaplaceRupture rup =
        yl.solve_branch_reduced(volume_of(k), nsep, fractions.data(), states.data());
    std::fill(row, row + row_size, 0.0);
    if (rup.status != BridgeStatus::OK) return;    // status 0: reported below, by every caller
    row[0] = 1.0;
    row[1] = rup.at_branch_end ? 1.0 : 0.0;
    row[2] = std::log(rup.separation);
    row[3] = rup.state.neck_fraction_i;
    for (int m = 0; m < nsep; ++m) {
      row[ROW_HEADER + m] = states[m].force;
      row[4] = std::max(row[4], states[m].force_mismatch);
    }
  };
  std::vector<double> rows(static_cast<size_t>(nvol) * row_size, 0.0);
  if (distribute)
    distribute(nvol, row_size, solve, rows.data());
  else
    for (int k = 0; k < nvol; ++k) solve(k, rows.data() + static_cast<size_t>(k) * row_size);

  for (int k = 0; k < nvol; ++k) {
    const double *row = rows.data() + static_cast<size_t>(k) * row_size;
    if (row[0] != 1.0) {
      std::ostringstream msg;
      msg << "bridge table: the Young-Laplace solver found no "
          << (yl.is_plane() ? "sphere-plane" : "sphere-sphere")
          << " bridge at V/Ri^3 = " << volume_of(k) << " (Rj/Ri = " << yl.radius_ratio()
          << ", theta_i = " << yl.theta_i() << " rad, theta_j = " << yl.theta_j()
          << " rad); narrow the volume range";
      throw std::runtime_error(msg.str());
    }
    if (row[1] != 0.0) ++branch_end_count;
    log_rupture[k] = row[2];
    fraction[k] = row[3];
    mismatch = std::max(mismatch, row[4]);
    for (int m = 0; m < nsep; ++m) {
      const double force = row[ROW_HEADER + m];
      stored_force[static_cast<size_t>(k) * nsep + m] = force;
      // ln F (accurate where F falls by orders of magnitude towards rupture) needs F > 0;
      // poorly wetting surfaces (F < 0 at contact for theta > 90 deg) store F itself
      if (!(force > 0.0)) signed_storage = true;
    }
  }
  if (!signed_storage)
    for (double &f : stored_force) f = std::log(f);
  build_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/* ---------------------------------------------------------------------- */

double BridgeTable::interpolate_volume(const std::vector<double> &column, double t) const
{
  int i0;
  double w[4];
  cubic_weights(t, nvol, i0, w);
  return w[0] * column[i0] + w[1] * column[i0 + 1] + w[2] * column[i0 + 2] + w[3] * column[i0 + 3];
}

TableStatus BridgeTable::rupture_distance_reduced(double volume, double &separation_out) const
{
  separation_out = 0.0;
  if (!(volume > 0.0)) return TableStatus::VOLUME_BELOW_RANGE;
  return rupture_at(volume, (std::log(volume) - log_vmin) / dlog_v, separation_out);
}

TableStatus BridgeTable::rupture_at(double volume, double t, double &separation_out) const
{
  if (t > nvol - 1 + RANGE_SLACK) return TableStatus::VOLUME_ABOVE_RANGE;
  if (t < 0.0) {
    // small-volume scaling S_c ~ V^(1/3) from the first node
    separation_out = std::exp(log_rupture[0]) * std::cbrt(volume / vmin_reduced);
    return TableStatus::VOLUME_BELOW_RANGE;
  }
  separation_out = std::exp(interpolate_volume(log_rupture, t));
  return TableStatus::OK;
}

TableStatus BridgeTable::force_reduced(double volume, double separation, double &force_out) const
{
  force_out = 0.0;
  if (!(volume > 0.0)) return TableStatus::VOLUME_BELOW_RANGE;
  double tv = (std::log(volume) - log_vmin) / dlog_v;
  double sc = 0.0;
  const TableStatus range = rupture_at(volume, tv, sc);
  if (range == TableStatus::VOLUME_ABOVE_RANGE || !(sc > 0.0)) return range;
  if (separation >= sc) return TableStatus::RUPTURED;
  double s = (separation > 0.0) ? separation / sc : 0.0;
  if (tv < 0.0) {
    // small volumes: near contact the force depends on S sqrt(R/V) (Derjaguin regime), so
    // evaluate the first node at S sqrt(Vmin/V), capped at its rupture point
    tv = 0.0;
    const double sc_min = std::exp(log_rupture[0]);
    s = std::min(1.0, std::max(0.0, separation) * std::sqrt(vmin_reduced / volume) / sc_min);
  }
  const double tu = std::acos(1.0 - 2.0 * s) * (nsep - 1) / PI;

  int iv, iu;
  double wv[4], wu[4];
  cubic_weights(tv, nvol, iv, wv);
  cubic_weights(tu, nsep, iu, wu);
  double sum = 0.0;
  for (int a = 0; a < 4; ++a) {
    const double *row = &stored_force[static_cast<size_t>(iv + a) * nsep + iu];
    sum += wv[a] * (wu[0] * row[0] + wu[1] * row[1] + wu[2] * row[2] + wu[3] * row[3]);
  }
  force_out = signed_storage ? sum : std::exp(sum);
  return range;
}

TableStatus BridgeTable::neck_fraction_i_reduced(double volume, double &fraction_out) const
{
  fraction_out = -1.0;
  if (!(volume > 0.0)) return TableStatus::VOLUME_BELOW_RANGE;
  const double t = (std::log(volume) - log_vmin) / dlog_v;
  if (t > nvol - 1 + RANGE_SLACK) return TableStatus::VOLUME_ABOVE_RANGE;
  if (t < 0.0) {
    fraction_out = fraction[0];
    return TableStatus::VOLUME_BELOW_RANGE;
  }
  fraction_out = interpolate_volume(fraction, t);
  return TableStatus::OK;
}

/* ---------------------------------------------------------------------- */

TableStatus BridgeTable::force(double volume, double separation, double &force_out) const
{
  const TableStatus status = force_reduced(volume / length3, separation / length, force_out);
  force_out *= force_unit;
  return status;
}

TableStatus BridgeTable::rupture_distance(double volume, double &separation_out) const
{
  const TableStatus status = rupture_distance_reduced(volume / length3, separation_out);
  separation_out *= length;
  return status;
}

TableStatus BridgeTable::neck_fraction_i(double volume, double &fraction_out) const
{
  return neck_fraction_i_reduced(volume / length3, fraction_out);
}

TableStatus BridgeTable::neck_fraction_j(double volume, double &fraction_out) const
{
  const TableStatus status = neck_fraction_i_reduced(volume / length3, fraction_out);
  if (fraction_out >= 0.0) fraction_out = 1.0 - fraction_out;
  return status;
}
