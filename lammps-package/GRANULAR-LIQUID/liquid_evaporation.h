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

}    // namespace GranularLiquid

#endif
