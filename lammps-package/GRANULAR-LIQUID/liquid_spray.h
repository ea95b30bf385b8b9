/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Geometry and random numbers of a spray nozzle (fix liquid/spray): drop directions in a
// cone or a flat fan drawn from a counter-based random stream, and the first hit of a ray
// with a sphere. A counter-based stream gives drop n of a nozzle the same direction on every
// MPI rank and for any number of ranks, and its state is one integer (restart files).
// LAMMPS-independent so that it can be unit tested on its own.

#ifndef GRANLIQ_LIQUID_SPRAY_H
#define GRANLIQ_LIQUID_SPRAY_H

#include <cstdint>

namespace GranularLiquid {

// uniform number in the open interval (0, 1) for (seed, counter): the 53 upper bits of a
// SplitMix64 finaliser applied twice (to the seed, then to the seed's hash plus the counter)
double spray_uniform(std::uint64_t seed, std::uint64_t counter);

// unit vectors e1, e2 with (axis, e1, e2) a right-handed orthonormal basis (axis a unit vector)
void orthonormal_basis(const double *axis, double *e1, double *e2);

// direction uniformly distributed in solid angle inside the cone of half angle alpha around
// the unit axis (e1, e2 from orthonormal_basis): cos t = 1 - u1 (1 - cos alpha), phi = 2 pi u2,
// d = cos t axis + sin t (cos phi e1 + sin phi e2)
void cone_direction(const double *axis, const double *e1, const double *e2, double cos_alpha,
                    double u1, double u2, double *dir);

// direction of a flat fan: in the plane of the unit axis and the unit fan vector e (normal to
// the axis), angle uniform in [-alpha, alpha]: a = (2u - 1) alpha, d = cos a axis + sin a e
void fan_direction(const double *axis, const double *e, double alpha, double u, double *dir);

// ray origin + t dir (dir a unit vector, t > 0) and the sphere |x - c| = r: the parameter t of
// the entry point, or a negative number if the ray misses the sphere, if the sphere lies
// behind the origin, or if the origin lies inside the sphere (a nozzle inside a particle
// does not wet it)
double ray_sphere_entry(const double *origin, const double *dir, const double *centre,
                        double radius);

}    // namespace GranularLiquid

#endif
