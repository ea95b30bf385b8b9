/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "granular_liquid_region_map.h"

#include "domain.h"
#include "region.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {

// the region styles that use Region::match() and Region::surface() as they are
bool plain_region_style(const char *style)
{
  for (const char *name : {"block", "cone", "cylinder", "ellipsoid", "plane", "prism", "sphere"})
    if (strcmp(style, name) == 0) return true;
  return false;
}

// an affine map probed from the transform f (applied in place): f(x) = origin + m (x - centre),
// probed at the centre and at centre + length e_k, so that the probes' round-off is relative
// to the size of the box, not to the unit of length
template <typename Transform>
void probe(Transform f, const double *centre, double length, double *origin, double m[3][3])
{
  double o[3] = {centre[0], centre[1], centre[2]};
  f(o[0], o[1], o[2]);
  for (int k = 0; k < 3; ++k) {
    double p[3] = {centre[0], centre[1], centre[2]};
    p[k] += length;
    f(p[0], p[1], p[2]);
    for (int d = 0; d < 3; ++d) m[d][k] = (p[d] - o[d]) / length;
  }
  for (int d = 0; d < 3; ++d) origin[d] = o[d];
}

inline void apply(const double *origin, const double m[3][3], const double *centre, const double *x,
                  double *out)
{
  const double r[3] = {x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]};
  for (int d = 0; d < 3; ++d) out[d] = origin[d] + m[d][0] * r[0] + m[d][1] * r[1] + m[d][2] * r[2];
}

}    // namespace

/* ---------------------------------------------------------------------- */

void RegionMotionMap::capture(Region *region, const Domain *domain)
{
  mapped = region->rotateflag && plain_region_style(region->style);
  if (!mapped) return;
  double length = 0.0;
  for (int d = 0; d < 3; ++d) {
    centre[d] = 0.5 * (domain->boxlo[d] + domain->boxhi[d]);
    length = std::max(length, domain->boxhi[d] - domain->boxlo[d]);
  }
  probe(
      [region](double &x, double &y, double &z) {
        region->inverse_transform(x, y, z);
      },
      centre, length, region_origin, to_region);
  probe(
      [region](double &x, double &y, double &z) {
        region->forward_transform(x, y, z);
      },
      centre, length, lab_origin, to_lab);
}

/* ---------------------------------------------------------------------- */

int RegionMotionMap::contacts(Region *region, const double *x, double cutoff) const
{
  if (!mapped) {
    if (!region->match(x[0], x[1], x[2])) return 0;
    return region->surface(x[0], x[1], x[2], cutoff);
  }
  // Region::match() in the region's frame
  double xnear[3];
  apply(region_origin, to_region, centre, x, xnear);
  if (!region->openflag && (region->inside(xnear[0], xnear[1], xnear[2]) ^ region->interior))
    return 0;
  // Region::surface(): the contacts in the region's frame, the surface points back to the lab
  int ncontact;
  if (!region->openflag)
    ncontact = region->interior ? region->surface_interior(xnear, cutoff)
                                : region->surface_exterior(xnear, cutoff);
  else
    ncontact = region->surface_exterior(xnear, cutoff) + region->surface_interior(xnear, cutoff);
  for (int i = 0; i < ncontact; i++) {
    Region::Contact &c = region->contact[i];
    const double surface_point[3] = {xnear[0] - c.delx, xnear[1] - c.dely, xnear[2] - c.delz};
    double lab[3];
    apply(lab_origin, to_lab, centre, surface_point, lab);
    c.delx = x[0] - lab[0];
    c.dely = x[1] - lab[1];
    c.delz = x[2] - lab[2];
  }
  return ncontact;
}
