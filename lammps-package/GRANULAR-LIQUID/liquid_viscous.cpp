/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_viscous.h"

#include "liquid_bridge_laws.h"
#include "liquid_constants.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

using namespace GranularLiquid;

/* ---------------------------------------------------------------------- */

static std::string number(double x)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

void GranularLiquid::validate_viscosity(double mu)
{
  if (!(mu >= 0.0) || !std::isfinite(mu))
    throw std::invalid_argument("liquid viscosity mu must be finite and >= 0, got " + number(mu));
}

void GranularLiquid::validate_min_gap(double s0)
{
  if (!(s0 > 0.0) || !std::isfinite(s0))
    throw std::invalid_argument("viscous minimum gap min_gap must be finite and > 0, got " +
                                number(s0));
}

void GranularLiquid::validate_viscous_arguments(double mu, double s0, double ri, double rj)
{
  validate_viscosity(mu);
  validate_min_gap(s0);
  validate_radius(ri, "ri");
  validate_radius(rj, "rj");
}

void GranularLiquid::validate_viscous_wall_arguments(double mu, double s0, double r)
{
  validate_viscosity(mu);
  validate_min_gap(s0);
  validate_radius(r, "r");
}

/* ----------------------------------------------------------------------
   Pitois et al. 2000: Reynolds' pressure integrated over the wetted disc only (p = 0 at the
   contact line, where the local gap is H) gives the factor (1 - h/H)^2. 1 - h/H is evaluated
   as (H^2 - h^2) / (H (H + h)) = (V/(pi R*)) / (H (H + h)), free of cancellation for small V.
------------------------------------------------------------------------- */

static inline double finite_bridge_factor(double h, double volume, double rstar)
{
  if (!(volume > 0.0)) return 0.0;
  const double c = volume / (PI * rstar);
  const double H = std::sqrt(h * h + c);
  const double one_minus = c / (H * (H + h));
  return one_minus * one_minus;
}

double GranularLiquid::pitois_factor(double h_star, double v_star)
{
  return finite_bridge_factor(h_star, v_star, 1.0);
}

double GranularLiquid::normal_lubrication_fstar(double h_star, double v_star,
                                                ViscousBridgeVolume correction)
{
  const double f = correction == ViscousBridgeVolume::FINITE ? pitois_factor(h_star, v_star) : 1.0;
  return f / h_star;
}

double GranularLiquid::gcb_translation_fstar(double h_over_a)
{
  const double f = (8.0 / 15.0) * std::log(1.0 / h_over_a) + GCB_TRANSLATION_CONSTANT;
  return f > 0.0 ? f : 0.0;
}

double GranularLiquid::jeffrey_onishi_xa_g1(double l)
{
  return 2.0 * l * l / ((1.0 + l) * (1.0 + l) * (1.0 + l));
}

double GranularLiquid::jeffrey_onishi_ya_g2(double l)
{
  return (4.0 / 15.0) * l * (2.0 + l + 2.0 * l * l) / ((1.0 + l) * (1.0 + l) * (1.0 + l));
}

double GranularLiquid::jeffrey_onishi_yb_g2(double l)
{
  return 0.2 * l * (4.0 + l) / ((1.0 + l) * (1.0 + l));
}

double GranularLiquid::jeffrey_onishi_yc_g2(double l)
{
  return 0.4 * l / (1.0 + l);
}

/* ---------------------------------------------------------------------- */

double GranularLiquid::normal_lubrication_factor(ViscousBridgeVolume correction, double h,
                                                 double volume, double rstar)
{
  return correction == ViscousBridgeVolume::FINITE ? finite_bridge_factor(h, volume, rstar) : 1.0;
}

static inline double normal_force(ViscousBridgeVolume correction, double gap, double v_n,
                                  double volume, double mu, double min_gap, double rstar)
{
  if (mu == 0.0) return 0.0;
  const double h = viscous_gap(gap, min_gap);
  return normal_lubrication_force(normal_lubrication_factor(correction, h, volume, rstar), h, v_n,
                                  mu, rstar);
}

double GranularLiquid::viscous_normal_force(const ViscousOptions &opt, double gap, double v_n,
                                            double volume, double mu, double min_gap, double ri,
                                            double rj)
{
  return normal_force(opt.volume_correction, gap, v_n, volume, mu, min_gap, reduced_radius(ri, rj));
}

double GranularLiquid::viscous_normal_force_wall(const ViscousOptions &opt, double gap, double v_n,
                                                 double volume, double mu, double min_gap, double r)
{
  return normal_force(opt.volume_correction, gap, v_n, volume, mu, min_gap, r);
}

double GranularLiquid::viscous_tangential_coefficient(const ViscousOptions &opt, double gap,
                                                      double mu, double min_gap, double ri,
                                                      double rj)
{
  if (mu == 0.0) return 0.0;
  const double h = viscous_gap(gap, min_gap);
  const double rstar = reduced_radius(ri, rj);
  if (opt.tangential_law == ViscousTangentialLaw::JEFFREY_ONISHI) {
    // (4/15) l (2 + l + 2 l^2) / (1 + l)^3 Ri, symmetric: (4/15) R* (2 - 3 R*/(Ri + Rj))
    const double a_t = (4.0 / 15.0) * rstar * (2.0 - 3.0 * rstar / (ri + rj));
    const double f = std::log(rstar / h) + (15.0 / 8.0) * GCB_TRANSLATION_CONSTANT;
    return f > 0.0 ? 6.0 * PI * mu * a_t * f : 0.0;
  }
  return 6.0 * PI * mu * rstar * gcb_translation_fstar(h / rstar);
}

double GranularLiquid::viscous_tangential_coefficient_wall(double gap, double mu, double min_gap,
                                                           double r)
{
  if (mu == 0.0) return 0.0;
  const double h = viscous_gap(gap, min_gap);
  return 6.0 * PI * mu * r * gcb_translation_fstar(h / r);
}
