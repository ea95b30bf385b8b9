/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Viscous (lubrication) force of a pendular liquid bridge between two spheres and between a
// sphere and a flat wall. LAMMPS-independent so that it can be unit tested; the formulas, their
// sources, signs and validity are stated in docs/liquid_bridge_models.rst, section "Viscous
// force of a bridge".
//
// Conventions:
//  * h = full surface-to-surface gap; h_eff = max(h, s0) with the minimum gap s0 > 0 (roughness
//    scale): also while the particles overlap (h <= 0) the film is held at s0
//  * one radius: the reduced radius R* = Ri Rj / (Ri + Rj) (sphere-sphere; half the harmonic
//    radius Rh of the capillary laws), R* = R for a sphere and a flat wall (Rj -> infinity)
//  * v_n = dh/dt, the rate of change of the gap (> 0 separating, < 0 approaching)
//  * the returned normal force is the ATTRACTION along the centre line, as for the capillary
//    laws: positive while separating, negative (repulsive) while approaching, i.e. it always
//    opposes the relative normal motion
//  * tangential: F_i = -c_t v_t with v_t the tangential velocity of i's surface relative to j's
//    surface at the contact point (rotation included); torque on i: R_i n x F_i, on j:
//    R_j n x F_i (n the unit vector from i to j)
//  * mu = 0 gives exactly 0, and so does V = 0 for the normal force with the finite-bridge
//    correction; the caller skips the viscous part altogether when no viscosity is given,
//    which keeps results bit-identical to before
//  * the hot-path functions do not allocate, do not throw and do not return NaN for arguments
//    that pass the validate_* checks

#ifndef GRANLIQ_LIQUID_VISCOUS_H
#define GRANLIQ_LIQUID_VISCOUS_H

#include "liquid_constants.h"

#include <cmath>

namespace GranularLiquid {

// Finite-bridge correction of the normal force
enum class ViscousBridgeVolume {
  FINITE,      // default: Pitois, Moucheront & Chateau 2000, (1 - h/H)^2 with the wetted gap H(V)
  UNBOUNDED    // Reynolds' film without the correction (the bridge fills the whole gap region)
};

// Radius dependence of the tangential (shear) lubrication coefficient of two spheres
enum class ViscousTangentialLaw {
  // default: Goldman, Cox & Brenner 1967 sphere-plane translation with R -> R*, as used by
  // Nase et al. 2001 and LIGGGHTS: c_t = 6 pi mu R* (8/15 ln(R*/h) + 0.9588)
  GOLDMAN_REDUCED_RADIUS,
  // leading logarithm of Jeffrey & Onishi 1984 (Y^A, unequal spheres) with Goldman, Cox &
  // Brenner's constant: c_t = 6 pi mu (4/15) R* (2 - 3 R*/(Ri+Rj)) (ln(R*/h) + 15/8 0.9588)
  JEFFREY_ONISHI
};

struct ViscousOptions {
  ViscousBridgeVolume volume_correction = ViscousBridgeVolume::FINITE;
  ViscousTangentialLaw tangential_law = ViscousTangentialLaw::GOLDMAN_REDUCED_RADIUS;
};

// Goldman, Cox & Brenner 1967 (Part I) constant of the translating sphere near a wall
constexpr double GCB_TRANSLATION_CONSTANT = 0.9588;

// ---- argument checks (setup time); throw std::invalid_argument naming the argument ----

void validate_viscosity(double mu);    // mu finite and >= 0
void validate_min_gap(double s0);      // s0 finite and > 0
void validate_viscous_arguments(double mu, double s0, double ri, double rj);    // + radii > 0
void validate_viscous_wall_arguments(double mu, double s0, double r);

// ---- radii and gap ----

inline double reduced_radius(double ri, double rj)
{
  return ri * rj / (ri + rj);
}

// the film thickness used by every viscous formula
inline double viscous_gap(double gap, double min_gap)
{
  return gap > min_gap ? gap : min_gap;
}

// wetted gap H of Pitois et al. 2000 eq. 6: V = pi R* (H^2 - h^2); h = h_eff
inline double wetted_gap(double h_eff, double volume, double rstar)
{
  return std::sqrt(h_eff * h_eff + volume / (PI * rstar));
}

// ---- dimensionless forms (tests and documentation) ----

// finite-bridge factor (1 - h/H)^2 in [0, 1]; h_star = h/R*, v_star = V/R*^3
double pitois_factor(double h_star, double v_star);
// F_n / (6 pi mu R* v_n) = (R*/h) (1 - h/H)^2 (UNBOUNDED: factor 1)
double normal_lubrication_fstar(double h_star, double v_star, ViscousBridgeVolume correction);
// Goldman, Cox & Brenner: F / (6 pi mu a U) = 8/15 ln(a/h) + 0.9588, clipped at >= 0
double gcb_translation_fstar(double h_over_a);
// Jeffrey & Onishi leading-log coefficients (lambda = Rj/Ri, normalisations of J&O 1984):
// squeeze 2 l^2/(1+l)^3 (of 1/xi), shear (4/15) l (2+l+2l^2)/(1+l)^3, coupling
// (1/5) l (4+l)/(1+l)^2 (magnitude), rotation (2/5) l/(1+l) (of ln(1/xi))
double jeffrey_onishi_xa_g1(double lambda);
double jeffrey_onishi_ya_g2(double lambda);
double jeffrey_onishi_yb_g2(double lambda);
double jeffrey_onishi_yc_g2(double lambda);

// ---- dimensional hot path ----

// the normal lubrication force in two factors, for callers that keep the first while the
// film thickness h (the viscous gap) is fixed: the finite-bridge factor (1 - h/H)^2 (1 for
// ViscousBridgeVolume::UNBOUNDED), and the force 6 pi mu R*^2 v_n / h times that factor
double normal_lubrication_factor(ViscousBridgeVolume correction, double h, double volume,
                                 double rstar);
inline double normal_lubrication_force(double factor, double h, double v_n, double mu, double rstar)
{
  // multiplied last, so that the force equals 6 pi mu R*^2 v_n / h without the correction
  return (6.0 * PI * mu * rstar * rstar * v_n / h) * factor;
}

// normal lubrication force, attraction along the centre line [force]; v_n = dh/dt
double viscous_normal_force(const ViscousOptions &opt, double gap, double v_n, double volume,
                            double mu, double min_gap, double ri, double rj);
double viscous_normal_force_wall(const ViscousOptions &opt, double gap, double v_n, double volume,
                                 double mu, double min_gap, double r);

// tangential lubrication coefficient c_t >= 0 [force / velocity]: F_i = -c_t v_t
double viscous_tangential_coefficient(const ViscousOptions &opt, double gap, double mu,
                                      double min_gap, double ri, double rj);
double viscous_tangential_coefficient_wall(double gap, double mu, double min_gap, double r);

// apply the tangential force: v_t (3-vector, surface of i relative to surface of j at the
// contact point, tangential to n), n unit vector from i to j; writes F_i (F_j = -F_i) and the
// torques on i and j
inline void viscous_tangential_force_torque(double c_t, const double v_t[3], const double n[3],
                                            double ri, double rj, double f_i[3], double torque_i[3],
                                            double torque_j[3])
{
  f_i[0] = -c_t * v_t[0];
  f_i[1] = -c_t * v_t[1];
  f_i[2] = -c_t * v_t[2];
  const double nxf[3] = {n[1] * f_i[2] - n[2] * f_i[1], n[2] * f_i[0] - n[0] * f_i[2],
                         n[0] * f_i[1] - n[1] * f_i[0]};
  for (int k = 0; k < 3; ++k) {
    torque_i[k] = ri * nxf[k];
    torque_j[k] = rj * nxf[k];
  }
}

}    // namespace GranularLiquid

#endif
