/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// The motion of a rotating LAMMPS region (a rotating drum) as two affine maps, lab frame to
// region frame and back, taken once per step from the region's own transforms. Matching a
// particle and finding its contacts then costs two matrix products instead of LAMMPS's
// rotation of every point (a sine and a cosine per call, two calls per particle and step).
// Otherwise Region::match() and Region::surface() are followed step by step, so the contacts
// agree with LAMMPS's to round-off. Regions that are not rotating, and the styles that
// override match() or surface() (union, intersect), keep LAMMPS's calls.

#ifndef LMP_GRANULAR_LIQUID_REGION_MAP_H
#define LMP_GRANULAR_LIQUID_REGION_MAP_H

namespace LAMMPS_NS {

class Domain;
class Region;

class RegionMotionMap {
 public:
  // after the region's prematch() of this step
  void capture(Region *region, const Domain *domain);
  // the contacts of a particle at x within cutoff of the surface, in region->contact: as
  // region->match(x) ? region->surface(x, cutoff) : 0
  int contacts(Region *region, const double *x, double cutoff) const;

 private:
  bool mapped = false;
  // x_region = region_origin + to_region (x - centre), x_lab = lab_origin + to_lab (x - centre)
  double centre[3] = {0.0, 0.0, 0.0};
  double region_origin[3] = {0.0, 0.0, 0.0}, lab_origin[3] = {0.0, 0.0, 0.0};
  double to_region[3][3] = {}, to_lab[3][3] = {};
};

}    // namespace LAMMPS_NS

#endif
