/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_evaporation.h"

#include "liquid_constants.h"
#include "liquid_sum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace GranularLiquid;

/* ----------------------------------------------------------------------
   cap area 2 pi r^2 (1 - cos beta) = 4 pi r^2 sin^2(beta/2) (no cancellation for small beta)
------------------------------------------------------------------------- */

double GranularLiquid::point_wetted_area(double volume, double radius, int npoints, double theta,
                                         DropShapeMode mode)
{
  if (!(volume > 0.0) || npoints <= 0) return 0.0;
  const double share = 4.0 * PI * radius * radius / npoints;
  if (npoints == 1 || !(theta > 0.0)) return share;
  const double particle_volume = 4.0 / 3.0 * PI * radius * radius * radius;
  const double beta = drop_cap_angle(volume / particle_volume, theta, mode);
  const double s = std::sin(0.5 * beta);
  return std::min(share, 4.0 * PI * radius * radius * s * s);
}

/* ---------------------------------------------------------------------- */

double GranularLiquid::evaporate_points(double *liquid, int npoints, double radius, double theta,
                                        DropShapeMode mode, double rate, double dt)
{
  if (!(rate > 0.0) || !(dt > 0.0)) return 0.0;
  CompensatedSum removed;
  for (int k = 0; k < npoints; ++k) {
    const double old = liquid[k];
    if (!(old > 0.0)) continue;
    const double loss = rate * point_wetted_area(old, radius, npoints, theta, mode) * dt;
    const double left = (loss >= old) ? 0.0 : old - loss;
    liquid[k] = left;
    removed.add(old - left);
  }
  return removed.value();
}

/* ----------------------------------------------------------------------
   the meridian is a circle arc through the two contact lines (radius a = sin beta at
   height +-h, h = 1 - cos beta), meeting the spheres at angle theta; phi0 = pi/2 - beta -
   theta is the arc's half angle (< 0: convex). With u in [-1, 1] along the arc,
     z(u) = h sin(u phi0) / sin(phi0),
     rho(u) = a - 2 h sin(phi0 (1 + u) / 2) sin(phi0 (1 - u) / 2) / sin(phi0),
   both without cancellation as phi0 -> 0 (the arc becomes the cylinder rho = a). The volume
   is the solid of revolution between the contact lines less the two sphere caps inside it,
   V = pi int rho^2 dz - 2 pi h^2 (3 - h) / 3, the area A = 2 pi int rho ds with
   ds = h phi0 / sin(phi0) du; both by 20-point Gauss-Legendre quadrature in u (the
   integrands are smooth trigonometric functions of u: exact to round-off)
------------------------------------------------------------------------- */

namespace {
constexpr int NGAUSS = 20;
// nodes (positive half) and weights of the 20-point Gauss-Legendre rule on [-1, 1]
constexpr double GAUSS_X[NGAUSS / 2] = {0.0765265211334973337546404, 0.2277858511416450780804962,
                                        0.3737060887154195606725482, 0.5108670019508270980043641,
                                        0.6360536807265150254528367, 0.7463319064601507926143051,
                                        0.8391169718222188233945291, 0.9122344282513259058677524,
                                        0.9639719272779137912676661, 0.9931285991850949247861224};
constexpr double GAUSS_W[NGAUSS / 2] = {0.1527533871307258506980843, 0.1491729864726037467878287,
                                        0.1420961093183820513292983, 0.1316886384491766268984945,
                                        0.1181945319615184173123774, 0.1019301198172404350367501,
                                        0.0832767415767047487247581, 0.0626720483341090635695065,
                                        0.0406014298003869413310400, 0.0176140071391521183118620};
}    // namespace

ToroidalBridge GranularLiquid::toroidal_bridge_at_contact(double beta, double theta)
{
  const double a = std::sin(beta);
  const double s_half = std::sin(0.5 * beta);
  const double h = 2.0 * s_half * s_half;    // 1 - cos(beta)
  const double phi0 = HALF_PI - beta - theta;
  const double s0 = std::sin(phi0);
  const bool cylinder = std::fabs(phi0) < 1.0e-12;
  // arc length per unit u, h phi0 / sin(phi0) (-> h for the cylinder)
  const double ds = cylinder ? h : h * phi0 / s0;
  double vrev = 0.0, area = 0.0;
  for (int k = 0; k < NGAUSS; ++k) {
    const double u = (k < NGAUSS / 2) ? -GAUSS_X[k] : GAUSS_X[k - NGAUSS / 2];
    const double w = (k < NGAUSS / 2) ? GAUSS_W[k] : GAUSS_W[k - NGAUSS / 2];
    double rho, dz;
    if (cylinder) {
      rho = a;
      dz = h;
    } else {
      rho = a - 2.0 * h * std::sin(0.5 * phi0 * (1.0 + u)) * std::sin(0.5 * phi0 * (1.0 - u)) / s0;
      dz = h * phi0 * std::cos(u * phi0) / s0;
    }
    vrev += w * rho * rho * dz;
    area += w * rho * ds;
  }
  const double caps = 2.0 * PI * h * h * (3.0 - h) / 3.0;
  return {PI * vrev - caps, TWO_PI * area};
}

/* ---------------------------------------------------------------------- */

double GranularLiquid::bridge_equivalent_radius(double r1, double r2)
{
  if (!(r2 > 0.0)) return 2.0 * r1;
  return 2.0 * r1 * r2 / (r1 + r2);
}

/* ----------------------------------------------------------------------
   nodes at filling angles spaced evenly in ln(beta) from BETA_MIN to pi/2; V(beta) grows
   monotonically there for every contact angle in [0, 180) degrees (checked at build)
------------------------------------------------------------------------- */

BridgeSurfaceTable::BridgeSurfaceTable(double theta_in) : theta(theta_in)
{
  log_volume.resize(NODES);
  log_area.resize(NODES);
  const double ratio = std::log(HALF_PI / BETA_MIN);
  for (int k = 0; k < NODES; ++k) {
    const double beta = BETA_MIN * std::exp(ratio * k / (NODES - 1));
    const ToroidalBridge b = toroidal_bridge_at_contact(beta, theta);
    log_volume[k] = std::log(b.volume);
    log_area[k] = std::log(b.free_area);
    if (!(b.volume > 0.0) || (k > 0 && !(log_volume[k] > log_volume[k - 1])))
      throw std::domain_error("toroidal bridge volume does not grow with the filling angle");
  }
}

/* ---------------------------------------------------------------------- */

const BridgeSurfaceTable &BridgeSurfaceTable::of_angle(std::unique_ptr<BridgeSurfaceTable> &slot,
                                                       double theta)
{
  if (!slot || slot->contact_angle() != theta) slot = std::make_unique<BridgeSurfaceTable>(theta);
  return *slot;
}

/* ---------------------------------------------------------------------- */

double BridgeSurfaceTable::free_area(double volume, double r_eq) const
{
  if (!(volume > 0.0) || !(r_eq > 0.0)) return 0.0;
  const double x = std::log(volume / (r_eq * r_eq * r_eq));
  double y;
  if (x <= log_volume.front()) {
    y = log_area.front() + 0.75 * (x - log_volume.front());
  } else if (x >= log_volume.back()) {
    y = log_area.back() + (2.0 / 3.0) * (x - log_volume.back());
  } else {
    const auto it = std::upper_bound(log_volume.begin(), log_volume.end(), x);
    const size_t k = it - log_volume.begin();
    const double t = (x - log_volume[k - 1]) / (log_volume[k] - log_volume[k - 1]);
    y = log_area[k - 1] + t * (log_area[k] - log_area[k - 1]);
  }
  return r_eq * r_eq * std::exp(y);
}

/* ---------------------------------------------------------------------- */

double GranularLiquid::bridge_evaporation_loss(double volume, double area, double rate, double dt)
{
  if (!(volume > 0.0) || !(rate > 0.0) || !(dt > 0.0) || !(area > 0.0)) return 0.0;
  return std::min(volume, rate * area * dt);
}
