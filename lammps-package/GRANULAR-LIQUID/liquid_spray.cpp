/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_spray.h"

#include "liquid_constants.h"

#include <algorithm>
#include <cmath>

using namespace GranularLiquid;

/* ----------------------------------------------------------------------
   SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijection of 64-bit integers whose
   outputs for consecutive inputs pass the usual statistical tests
------------------------------------------------------------------------- */

static std::uint64_t mix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double GranularLiquid::spray_uniform(std::uint64_t seed, std::uint64_t counter)
{
  const std::uint64_t bits = mix64(mix64(seed) + counter) >> 11;
  // (bits + 0.5) / 2^53: never 0, never 1
  return (static_cast<double>(bits) + 0.5) * (1.0 / 9007199254740992.0);
}

/* ---------------------------------------------------------------------- */

void GranularLiquid::orthonormal_basis(const double *axis, double *e1, double *e2)
{
  // start from the coordinate axis least parallel to the axis
  double a[3] = {0.0, 0.0, 0.0};
  const double ax = std::fabs(axis[0]), ay = std::fabs(axis[1]), az = std::fabs(axis[2]);
  if (ax <= ay && ax <= az)
    a[0] = 1.0;
  else if (ay <= az)
    a[1] = 1.0;
  else
    a[2] = 1.0;
  // e1 = normalised (a - (a.axis) axis), e2 = axis x e1
  const double dot = a[0] * axis[0] + a[1] * axis[1] + a[2] * axis[2];
  for (int d = 0; d < 3; ++d) e1[d] = a[d] - dot * axis[d];
  const double len = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (int d = 0; d < 3; ++d) e1[d] /= len;
  e2[0] = axis[1] * e1[2] - axis[2] * e1[1];
  e2[1] = axis[2] * e1[0] - axis[0] * e1[2];
  e2[2] = axis[0] * e1[1] - axis[1] * e1[0];
}

/* ---------------------------------------------------------------------- */

void GranularLiquid::cone_direction(const double *axis, const double *e1, const double *e2,
                                    double cos_alpha, double u1, double u2, double *dir)
{
  const double c = 1.0 - u1 * (1.0 - cos_alpha);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double phi = 2.0 * PI * u2;
  const double cp = std::cos(phi), sp = std::sin(phi);
  for (int d = 0; d < 3; ++d) dir[d] = c * axis[d] + s * (cp * e1[d] + sp * e2[d]);
}

void GranularLiquid::fan_direction(const double *axis, const double *e, double alpha, double u,
                                   double *dir)
{
  const double a = (2.0 * u - 1.0) * alpha;
  const double c = std::cos(a), s = std::sin(a);
  for (int d = 0; d < 3; ++d) dir[d] = c * axis[d] + s * e[d];
}

/* ----------------------------------------------------------------------
   |o + t d - c|^2 = r^2 with b = d.(c - o) and the ray's closest approach h = |(c - o) - b d|:
   entry t = b - sqrt(r^2 - h^2). h from the perpendicular vector (not |c - o|^2 - b^2) keeps
   the digits of a small sphere far from the nozzle
------------------------------------------------------------------------- */

double GranularLiquid::ray_sphere_entry(const double *origin, const double *dir,
                                        const double *centre, double radius)
{
  const double oc[3] = {centre[0] - origin[0], centre[1] - origin[1], centre[2] - origin[2]};
  if (!(oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] > radius * radius))
    return -1.0;    // the origin lies inside or on the sphere
  const double b = dir[0] * oc[0] + dir[1] * oc[1] + dir[2] * oc[2];
  if (!(b > 0.0)) return -1.0;    // the sphere lies behind the origin
  const double p[3] = {oc[0] - b * dir[0], oc[1] - b * dir[1], oc[2] - b * dir[2]};
  const double disc = radius * radius - (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (disc < 0.0) return -1.0;    // the ray passes by
  return b - std::sqrt(disc);
}
