/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_evaporation.h"

#include "liquid_constants.h"
#include "liquid_sum.h"

#include <algorithm>
#include <cmath>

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
