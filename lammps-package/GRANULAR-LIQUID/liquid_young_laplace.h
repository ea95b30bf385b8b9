/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Exact, gravity-free, constant-volume, axisymmetric Young-Laplace liquid bridge between two
// spheres (unequal radii and contact angles allowed) or between a sphere and a plane.
// LAMMPS-independent; see docs/liquid_young_laplace.inc for the equations solved.
//
// Reduced units (suffix _reduced): lengths / Ri, volumes / Ri^3, force / (pi Ri gamma),
// pressure difference * Ri / gamma. For a sphere-plane bridge Ri is the sphere radius.
// S = surface-to-surface gap; S <= 0 (overlap) is evaluated as S = 0.

#ifndef GRANLIQ_LIQUID_YOUNG_LAPLACE_H
#define GRANLIQ_LIQUID_YOUNG_LAPLACE_H

namespace GranularLiquid {

enum class BridgeStatus {
  OK,            // equilibrium profile found
  RUPTURED,      // S >= S_c(V): no stable bridge at this gap
  NO_SOLUTION    // the solver could not find the profile (outside its working range)
};

const char *bridge_status_name(BridgeStatus status);

// one equilibrium profile, reduced units
struct YoungLaplaceState {
  BridgeStatus status = BridgeStatus::NO_SOLUTION;
  double volume = 0.0;             // V / Ri^3
  double separation = 0.0;         // S / Ri
  double force = 0.0;              // F / (pi Ri gamma), attractive > 0
  double pressure = 0.0;           // (p_liquid - p_gas) Ri / gamma, < 0 for suction
  double neck_radius = 0.0;        // y / Ri where the meridian has y' = 0
  double beta_i = 0.0;             // filling (half-)angle on sphere i [rad]
  double beta_j = 0.0;             // filling angle on sphere j [rad], 0 for a plane
  double neck_fraction_i = 0.0;    // share of V between contact line i and the neck plane
  double force_mismatch = 0.0;     // |F(contact line) - F(neck)| / F: accuracy diagnostic
};

// rupture point of a bridge of given volume: the largest gap with a stable solution
struct YoungLaplaceRupture {
  BridgeStatus status = BridgeStatus::NO_SOLUTION;    // OK or NO_SOLUTION
  double separation = 0.0;                            // S_c / Ri
  // true if S(yn) was still rising where the neck-parameterised branch ends (the contact
  // line reaches a tangency, seen for sphere-plane bridges with theta >= ~40 deg): S_c is
  // then a lower bound of the true rupture distance (about 2e-4 relative in the tests)
  bool at_branch_end = false;
  YoungLaplaceState state;    // the profile at S = S_c
};

class YoungLaplaceBridge {
 public:
  // two spheres; radii > 0 [any length unit], contact angles in [0, pi) [rad]
  YoungLaplaceBridge(double radius_i, double radius_j, double theta_i, double theta_j);

  // a sphere (i) and a plane (j)
  static YoungLaplaceBridge sphere_plane(double radius, double theta_sphere, double theta_plane);

  // the same bridge seen from the other partner (sphere-sphere only)
  YoungLaplaceBridge swapped() const;

  bool is_plane() const { return plane; }
  double radius_i() const { return radius; }
  double radius_ratio() const { return ratio_j; }    // Rj / Ri (0 for a plane)
  double theta_i() const { return angle_i; }
  double theta_j() const { return angle_j; }

  // reduced units; volume > 0 else std::invalid_argument
  YoungLaplaceState solve_reduced(double volume, double separation) const;
  YoungLaplaceRupture rupture_reduced(double volume) const;

  // several points of one constant-volume branch (one rupture search for all of them):
  // states[k] at S = fractions[k] * S_c(V), fractions in [0, 1], any order; returns the
  // rupture point (status NO_SOLUTION if any point failed; failed states say so)
  YoungLaplaceRupture solve_branch_reduced(double volume, int npoints, const double *fractions,
                                           YoungLaplaceState *states) const;

  // dimensional wrappers (lengths in the unit of the radii, gamma in force/length)
  // capillary force (attractive > 0); 0 with status RUPTURED for S >= S_c
  double force(double volume, double separation, double gamma,
               BridgeStatus *status = nullptr) const;
  // rupture distance S_c; 0 with status NO_SOLUTION on failure
  double rupture_distance(double volume, BridgeStatus *status = nullptr) const;
  // fraction of V on sphere i's side of the neck at S = S_c; -1 with NO_SOLUTION on failure
  double neck_fraction_i(double volume, BridgeStatus *status = nullptr) const;

  // V -> 0 limit of F / (pi Ri gamma) at contact: (Rh / Ri)(cos thi + cos thj) for two spheres
  // (Rh = 2 Ri Rj / (Ri + Rj)), 2 (cos thi + cos thj) for a sphere and a plane
  double contact_limit_reduced() const;

 private:
  YoungLaplaceBridge(bool plane, double radius, double ratio_j, double theta_i, double theta_j);

  bool plane;
  double radius;     // Ri
  double ratio_j;    // Rj / Ri
  double angle_i, angle_j;
};

}    // namespace GranularLiquid

#endif
