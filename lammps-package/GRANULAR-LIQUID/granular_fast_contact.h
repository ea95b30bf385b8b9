/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// Inlined dry contact laws for the combinations wet DEM uses most: normal hertz or
// hertz/material, damping viscoelastic, tsuji or coeff_restitution, tangential
// linear_history or mindlin, rolling none or sds, no twisting, no heat. They evaluate the
// formulas of LAMMPS's GranularModel and its sub-models in the same order, so that forces,
// torques and history agree with the generic path to round-off, but without the virtual
// calls, the copies into the model object and the parameter look-ups per contact.
// Plain structs and inline functions, no LAMMPS headers: unit-testable on their own.

#ifndef GRANULAR_LIQUID_FAST_CONTACT_H
#define GRANULAR_LIQUID_FAST_CONTACT_H

#include <cmath>

namespace GranularLiquid {

// the coefficients of one dry model as its sub-models hold them after their init
struct FastContactLaw {
  enum Damping { DAMPING_VISCOELASTIC, DAMPING_TSUJI };    // tsuji: also coeff_restitution
  enum Tangential { TANGENTIAL_LINEAR_HISTORY, TANGENTIAL_MINDLIN };

  double k_normal = 0.0;    // Hertz: F = k a delta, a = sqrt(delta Reff)
  int damping = DAMPING_VISCOELASTIC;
  double damp = 0.0;    // coefficient of the damping model
  bool limit_damping = false;
  int tangential = TANGENTIAL_MINDLIN;
  double k_tangential = 0.0, xt = 0.0, mu_tangential = 0.0;
  bool rolling = false;
  double k_rolling = 0.0, gamma_rolling = 0.0, mu_rolling = 0.0;
  int tangential_index = 0, rolling_index = 0;    // offsets of their history values
};

// one contact in contact: dx from the partner (or wall) to particle i, r = |dx|,
// radsum = radi + radj for a pair, radi for a wall; Reff the effective radius
struct FastContactInput {
  const double *dx;
  double r, radi, radj, radsum, reff;
  const double *vi, *vj, *omegai, *omegaj;
  double meff, dt;
  bool history_update;
  double *history;    // the dry model's history values of this contact
  // viscous: the contact's liquid bridge adds its lubrication force (liquid_viscous.h)
  // F = -c_n (v_rel . nx) nx - c_t v_t, not bounded by friction
  bool viscous = false;
  double visc_normal, visc_tangential;    // read only with viscous
};

// force on i and the torques on i and j (torque_j only for pairs)
struct FastContactResult {
  double forces[3], torque_i[3], torque_j[3];
};

namespace FastContact {
  // frame-update threshold of LAMMPS's tangential and rolling sub-models
  constexpr double EPSILON = 1e-10;

  inline double dot(const double *a, const double *b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  inline double length(const double *a)
  {
    return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  }

  // a x b
  inline void cross(const double *a, const double *b, double *out)
  {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  }

  // removes the component of v along the unit vector n and restores the length of v
  inline void rotate_into_plane(double *v, const double *n)
  {
    const double along = dot(v, n);
    const double magnitude = length(v);
    for (int d = 0; d < 3; ++d) v[d] -= along * n[d];
    const double projected = length(v);
    const double rescale = (projected > 0) ? magnitude / projected : 0;
    for (int d = 0; d < 3; ++d) v[d] *= rescale;
  }
}    // namespace FastContact

// fast_contact_forces() is always inlined, so that its result stays in registers where it is
// called (a call writes it to memory and the caller reads it back in wider loads than the
// stores, which stalls the store forwarding of x86 cores)
#if defined(__GNUC__)
#define GRANULAR_LIQUID_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GRANULAR_LIQUID_ALWAYS_INLINE inline
#endif

// the dry forces of one contact (PAIR: particle pair; else a flat or region wall);
// updates the history as the generic path does. in.viscous: with the lubrication force of
// a liquid bridge added after the friction limit, its torques with the dry law's lever arms
// (the contact point), so that both share one cross product
template <bool PAIR>
GRANULAR_LIQUID_ALWAYS_INLINE void
fast_contact_forces(const FastContactLaw &law, const FastContactInput &in, FastContactResult &out)
{
  using namespace FastContact;
  const double rinv = 1.0 / in.r;
  const double delta = in.radsum - in.r;
  const double dR = delta * in.reff;

  double vr[3], nx[3];
  for (int d = 0; d < 3; ++d) {
    vr[d] = in.vi[d] - in.vj[d];
    nx[d] = rinv * in.dx[d];
  }
  const double vnnr = dot(vr, nx);
  double wr[3], wr_x_n[3], vtr[3];
  for (int d = 0; d < 3; ++d) wr[d] = in.radi * in.omegai[d] + in.radj * in.omegaj[d];
  cross(wr, nx, wr_x_n);
  for (int d = 0; d < 3; ++d) {
    const double vn = vnnr * nx[d];
    const double vt = vr[d] - vn;
    vtr[d] = vt - wr_x_n[d];
  }

  // normal force and damping
  const double contact_radius = sqrt(dR);
  const double f_normal = law.k_normal * contact_radius * delta;
  double damp_prefactor;
  if (law.damping == FastContactLaw::DAMPING_VISCOELASTIC) {
    damp_prefactor = law.damp * in.meff * contact_radius;
  } else {
    // LAMMPS: meff F_ne / delta, which is meff k a for Hertz (no division on the critical
    // path; equal to round-off)
    double stiffness_mass = 0.0;
    if (delta > 0.0) {
      stiffness_mass = in.meff * law.k_normal * contact_radius;
      if (stiffness_mass < 0.0) stiffness_mass = 0.0;
    }
    damp_prefactor = law.damp * sqrt(stiffness_mass);
  }
  const double f_damp = -damp_prefactor * vnnr;
  double f_normal_total = f_normal + f_damp;
  if (law.limit_damping && f_normal_total < 0.0) f_normal_total = 0.0;
  const double f_normal_crit = fabs(f_normal_total);

  // tangential force: spring (history) and dashpot, limited by Coulomb friction; the
  // spring's history in locals, stored once
  double *shear_history = in.history + law.tangential_index;
  double shear[3] = {shear_history[0], shear_history[1], shear_history[2]};
  const double damp_tangential = law.xt * damp_prefactor;
  const double f_shear_crit = f_normal_crit * law.mu_tangential;
  const double k_shear = (law.tangential == FastContactLaw::TANGENTIAL_MINDLIN)
      ? law.k_tangential * contact_radius
      : law.k_tangential;
  if (in.history_update) {
    const double along = dot(shear, nx);
    if (fabs(along) * k_shear > EPSILON * f_shear_crit) rotate_into_plane(shear, nx);
    for (int d = 0; d < 3; ++d) {
      const double increment = in.dt * vtr[d];
      shear[d] += increment;
    }
  }
  double fs[3], fs_damp[3];
  for (int d = 0; d < 3; ++d) {
    fs[d] = -k_shear * shear[d];
    fs_damp[d] = -damp_tangential * vtr[d];
    fs[d] += fs_damp[d];
  }
  // LAMMPS: |fs| > F_crit; in squares, so that the branch does not wait for a square root
  // (the two tests differ only where the limited and the free force agree to round-off)
  const double fs_squared = dot(fs, fs);
  if (fs_squared > f_shear_crit * f_shear_crit) {
    if (dot(shear, shear) != 0.0) {
      const double scale = f_shear_crit / sqrt(fs_squared);
      const double unstretch = -1.0 / k_shear;
      for (int d = 0; d < 3; ++d) {
        fs[d] *= scale;
        shear[d] = fs[d] - fs_damp[d];
        shear[d] *= unstretch;
      }
    } else {
      fs[0] = fs[1] = fs[2] = 0.0;
    }
  }
  for (int d = 0; d < 3; ++d) shear_history[d] = shear[d];

  if (in.viscous) {
    f_normal_total -= in.visc_normal * vnnr;
    for (int d = 0; d < 3; ++d) fs[d] -= in.visc_tangential * vtr[d];
  }

  // built in locals and stored once at the end: out is not read back
  double torque_i[3], torque_j[3] = {0.0, 0.0, 0.0};
  cross(nx, fs, torque_i);
  for (int d = 0; d < 3; ++d) torque_i[d] *= -1;
  if (PAIR) {
    const double arm_i = in.radi - 0.5 * delta, arm_j = in.radj - 0.5 * delta;
    for (int d = 0; d < 3; ++d) {
      torque_j[d] = torque_i[d] * arm_j;
      torque_i[d] *= arm_i;
    }
  } else {
    for (int d = 0; d < 3; ++d) torque_i[d] *= in.radi;
  }

  // rolling resistance (SDS): spring on the rolling displacement and dashpot, limited
  if (law.rolling) {
    double relrot[3], vrl[3];
    for (int d = 0; d < 3; ++d) relrot[d] = in.omegai[d] - in.omegaj[d];
    vrl[0] = in.reff * (relrot[1] * nx[2] - relrot[2] * nx[1]);
    vrl[1] = in.reff * (relrot[2] * nx[0] - relrot[0] * nx[2]);
    vrl[2] = in.reff * (relrot[0] * nx[1] - relrot[1] * nx[0]);

    const double f_roll_crit = law.mu_rolling * f_normal_crit;
    double *roll_history = in.history + law.rolling_index;
    double roll[3] = {roll_history[0], roll_history[1], roll_history[2]};
    if (in.history_update) {
      const double along = dot(roll, nx);
      if (fabs(along) * law.k_rolling > EPSILON * f_roll_crit) rotate_into_plane(roll, nx);
      for (int d = 0; d < 3; ++d) {
        const double increment = in.dt * vrl[d];
        roll[d] += increment;
      }
    }
    double fr[3];
    for (int d = 0; d < 3; ++d) fr[d] = -law.k_rolling * roll[d] + -law.gamma_rolling * vrl[d];
    // as the tangential limit: in squares
    const double fr_squared = dot(fr, fr);
    if (fr_squared > f_roll_crit * f_roll_crit) {
      if (dot(roll, roll) != 0.0) {
        const double k_inv = 1.0 / law.k_rolling;
        const double fr_inv = 1.0 / sqrt(fr_squared);
        const double elastic = -f_roll_crit * k_inv * fr_inv;
        const double viscous = -law.gamma_rolling * k_inv;
        for (int d = 0; d < 3; ++d) {
          roll[d] = elastic * fr[d];
          const double dashpot = viscous * vrl[d];
          roll[d] += dashpot;
        }
        const double scale = f_roll_crit * fr_inv;
        for (int d = 0; d < 3; ++d) fr[d] *= scale;
      } else {
        fr[0] = fr[1] = fr[2] = 0.0;
      }
    }
    if (in.history_update)
      for (int d = 0; d < 3; ++d) roll_history[d] = roll[d];

    double torque_roll[3];
    cross(nx, fr, torque_roll);
    for (int d = 0; d < 3; ++d) {
      torque_roll[d] *= in.reff;
      torque_i[d] += torque_roll[d];
      if (PAIR) torque_j[d] -= torque_roll[d];
    }
  }

  for (int d = 0; d < 3; ++d) {
    out.forces[d] = f_normal_total * nx[d] + fs[d];
    out.torque_i[d] = torque_i[d];
    if (PAIR) out.torque_j[d] = torque_j[d];
  }
}

}    // namespace GranularLiquid

#endif
