/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Drop model after bridge rupture (Schmelzle et al. 2018, eqs. 3.8-3.16; reconstruction in
// model-reference section 7): the share v_t of a particle (radius r_i, contact angle theta)
// forms a spherical-cap drop centred on the contact direction. The wetted cap has polar half
// angle beta (contact-line radius a = r_i sin beta); the drop sphere has radius r_t and its
// centre lies at distance h0 from the particle centre:
//   r_t = r_i sin(beta)/sin(theta + beta),  h0 = r_i sin(theta)/sin(theta + beta).
// Lattice points inside the wetted cap receive liquid in proportion to the local radial drop
// thickness c_t(delta). LAMMPS-independent so that it can be unit tested on its own.

#ifndef GRANLIQ_LIQUID_DROP_H
#define GRANLIQ_LIQUID_DROP_H

#include <vector>

namespace GranularLiquid {

class FibonacciLattice;

enum class DropShapeMode {
  EXACT,          // solve v_t/v_i = drop_volume_ratio(beta, theta) for beta
  PAPER_APPROX    // paper eq. 3.11: a/r_i = (u/(1+u))^0.33 (default of the paper)
};

// drop geometry in units of the particle radius
struct DropShape {
  double beta = 0.0;    // half angle of the wetted cap [rad]
  double h0 = 0.0;      // particle centre -> drop-sphere centre / r_i
  double rt = 1.0;      // drop-sphere radius / r_i
};

// exact volume ratio v_t / v_i (v_i = 4/3 pi r_i^3) of a drop with cap angle beta, theta > 0:
// 1/4 [ (sin b / sin p)^3 (1 - cos p)^2 (2 + cos p) - (1 - cos b)^2 (2 + cos b) ], p = theta + b
double drop_volume_ratio(double beta, double theta);

// largest wetted-cap angle: pi/2 for theta < pi/2 (the drop would wrap the particle beyond
// it: clamp), pi - theta otherwise (the volume diverges there)
double drop_max_cap_angle(double theta);

// beta from v_t/v_i: exact (bisection, clamped at drop_max_cap_angle) or paper's (3.11)
double drop_cap_angle_exact(double volume_ratio, double theta);
double drop_contact_radius_approx(double volume_ratio, double theta);    // a/r_i of (3.11)
double drop_cap_angle(double volume_ratio, double theta, DropShapeMode mode);

// geometry for a cap angle beta, and from a volume ratio
DropShape drop_shape_from_cap_angle(double beta, double theta);
DropShape drop_shape(double volume_ratio, double theta, DropShapeMode mode);

// radial liquid thickness c_t / r_i above a surface point at angle delta from the drop axis
// (argument cos(delta)); 0 outside the wetted cap
double drop_thickness(const DropShape &shape, double cos_delta);

// adds volume / npoints to each of the npoints entries of liquid; the last entry takes the
// round-off so that the added amounts sum to volume (film model, theta = 0)
void spread_uniformly(double volume, int npoints, double *liquid);

// Deposits a drop of the given volume on particle i: the points k with p_k . n_body >= cos beta
// receive volume * c_t(k) / sum_l c_t(l), ADDED to what they hold; the largest share takes
// the round-off so that the deposited amounts sum to volume. n_body is the unit contact
// direction in the body frame at rupture. Edge cases: no point with c_t > 0 -> everything to
// the nearest point; theta == 0 or a one-point lattice -> spread_uniformly (film).
// indices / weights are caller-owned scratch: reserve lattice.size() once, no allocation then.
// Returns the number of points that received liquid.
int deposit_drop(const FibonacciLattice &lattice, const double *n_body, double radius, double theta,
                 double volume, DropShapeMode mode, double *liquid, std::vector<int> &indices,
                 std::vector<double> &weights);

}    // namespace GranularLiquid

#endif
