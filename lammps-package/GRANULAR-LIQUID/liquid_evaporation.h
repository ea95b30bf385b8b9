/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Evaporation (drying) of the liquid on the lattice points of one particle (fix
// liquid/evaporate): each point loses volume at a rate proportional to its wetted area,
//   dV_k/dt = -k A_k(V_k),
// k [length/time] = evaporated volume per wetted area and time. The wetted area of a point is
// that of the drop model (liquid_drop.h): the liquid of the point as one spherical-cap drop of
// contact angle theta on the particle wets the cap 2 pi r^2 (1 - cos beta(V_k)), at most the
// point's share 4 pi r^2 / N' of the surface (the Fibonacci lattice has equal areas per
// point); film particles (N' = 1) and perfectly wetting ones (theta = 0) wet their whole
// share as soon as they hold liquid. LAMMPS-independent so that it can be unit tested.

#ifndef GRANLIQ_LIQUID_EVAPORATION_H
#define GRANLIQ_LIQUID_EVAPORATION_H

#include "liquid_drop.h"

#include <memory>
#include <vector>

namespace GranularLiquid {

// wetted area of a lattice point holding volume (0 if it holds none); theta in radians, 0 for
// film particles
double point_wetted_area(double volume, double radius, int npoints, double theta,
                         DropShapeMode mode);

// one explicit step of length dt of dV_k/dt = -k A_k(V_k) for the npoints values of liquid:
// each point loses min(V_k, k A_k(V_k) dt) and never goes below zero (a point that would is
// emptied). Returns the volume removed, summed as the changes of the stored values
// (old - new), so that what the caller books is what the particle lost.
double evaporate_points(double *liquid, int npoints, double radius, double theta,
                        DropShapeMode mode, double rate, double dt);

// Drying of a liquid bridge by its free (liquid-air) surface, dV/dt = -k A_free(V). The free
// surface is that of the toroidal (circular-meridian) bridge between two equal spheres of the
// Derjaguin radius R* = 2 r1 r2 / (r1 + r2) (R* = 2 r for a sphere and a plane) in contact,
// with the mean contact angle of the two surfaces. It depends only on the volume, the radii
// and the angles, so every copy of a bridge (two ranks with newton off) dries alike.

// toroidal bridge between two spheres of radius 1 in contact, half-filling angle beta,
// contact angle theta (radians): liquid volume and free surface area
struct ToroidalBridge {
  double volume;
  double free_area;
};
ToroidalBridge toroidal_bridge_at_contact(double beta, double theta);

// the Derjaguin radius of a bridge; r2 <= 0 stands for a plane
double bridge_equivalent_radius(double r1, double r2);

// the free surface of toroidal bridges of one contact angle as a function of the volume:
// ln(A/R*^2) against ln(V/R*^3), tabulated at filling angles beta_min .. pi/2 and
// interpolated linearly in the logarithms; below beta_min A ~ V^(3/4) (the small-bridge
// limit), above pi/2 A ~ V^(2/3) (a bridge that large is no pendular bridge any more)
class BridgeSurfaceTable {
 public:
  static constexpr int NODES = 400;
  static constexpr double BETA_MIN = 1.0e-3;
  explicit BridgeSurfaceTable(double theta);
  // the table of contact angle theta held in slot, built there first if it is missing or of
  // another angle (the callers keep one slot per type pair or particle type)
  static const BridgeSurfaceTable &of_angle(std::unique_ptr<BridgeSurfaceTable> &slot,
                                            double theta);
  double contact_angle() const { return theta; }
  // free surface of a bridge of the given volume between surfaces of Derjaguin radius r_eq
  double free_area(double volume, double r_eq) const;

 private:
  double theta;
  std::vector<double> log_volume, log_area;
};

// one explicit step of length dt of dV/dt = -k A for a bridge: the volume lost, at most V
double bridge_evaporation_loss(double volume, double area, double rate, double dt);

}    // namespace GranularLiquid

#endif
