/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Surface liquid of the particles: the cap a new bridge takes its liquid from
   and the drop a ruptured bridge leaves, on a film or on the lattice points
   (rotated into the body frame of the particle by its quaternion).
------------------------------------------------------------------------- */

#include "granular_liquid_surface.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "liquid_bridge_volume.h"
#include "liquid_drop.h"
#include "liquid_lattice.h"
#include "math_extra.h"
#include "pair_granular_liquid.h"

using namespace LAMMPS_NS;

namespace GL = GranularLiquid;

/* ---------------------------------------------------------------------- */

SurfaceLiquid::SurfaceLiquid(LAMMPS *lmp, const PairGranularLiquid &pair_in) :
    Pointers(lmp), pair(pair_in), avec_liquid(nullptr), npoints(0)
{
}

SurfaceLiquid::~SurfaceLiquid() = default;

/* ---------------------------------------------------------------------- */

void SurfaceLiquid::init(AtomVecSphereLiquid *avec)
{
  avec_liquid = avec;
  npoints = avec->get_npoints();
  if (!lattice || lattice->size() != npoints)
    lattice = std::make_unique<GL::FibonacciLattice>(npoints);
}

/* ---------------------------------------------------------------------- */

bool SurfaceLiquid::uses_lattice(int type) const
{
  if (npoints <= 1) return false;
  if (pair.wetting_of(type) == LiquidBridgeSettings::WETTING_FILM) return false;
  return true;
}

/* ----------------------------------------------------------------------
   take the liquid for a new bridge from owned atom i, whose partner (radius r_partner)
   lies in world direction n: the lattice points inside the Shi-McCarthy cap, or the cap's
   share of a uniform film
------------------------------------------------------------------------- */

double SurfaceLiquid::cap_contribution(int i, const double *n_world, double r_partner)
{
  return take_cap(i, n_world, GL::shi_mccarthy_cos_cap_angle(atom->radius[i], r_partner));
}

/* ---------------------------------------------------------------------- */

double SurfaceLiquid::take_cap(int i, const double *n_world, double cos_alpha)
{
  if (!avec_liquid) avec_liquid = AtomVecSphereLiquid::require(lmp, "Pair style granular/liquid:");
  double *liq = avec_liquid->get_liquid()[i];
  if (!uses_lattice(atom->type[i])) {
    const double fraction = 0.5 * (1.0 - cos_alpha);
    double taken = 0.0;
    for (int k = 0; k < npoints; ++k) {
      const double share = fraction * liq[k];
      liq[k] -= share;
      taken += share;
    }
    return taken;
  }
  double world_to_body[3][3], n_body[3];
  MathExtra::quat_to_mat_trans(atom->quat[i], world_to_body);
  MathExtra::matvec(world_to_body, n_world, n_body);
  return GL::take_cap_liquid(*lattice, liq, n_body, cos_alpha, scratch_indices);
}

/* ----------------------------------------------------------------------
   return volume to owned atom i as a drop centred on world direction n
   (film particles and perfectly wetting surfaces: spread over the whole surface)
------------------------------------------------------------------------- */

void SurfaceLiquid::deposit(int i, const double *n_world, double volume, double theta)
{
  if (!(volume > 0.0)) return;
  if (!avec_liquid) avec_liquid = AtomVecSphereLiquid::require(lmp, "Pair style granular/liquid:");
  double *liq = avec_liquid->get_liquid()[i];
  if (!uses_lattice(atom->type[i]) || !(theta > 0.0)) {
    GL::spread_uniformly(volume, npoints, liq);
    return;
  }
  const int itype = atom->type[i];
  double world_to_body[3][3], n_body[3];
  MathExtra::quat_to_mat_trans(atom->quat[i], world_to_body);
  MathExtra::matvec(world_to_body, n_world, n_body);
  GL::deposit_drop(*lattice, n_body, atom->radius[i], theta, volume,
                   static_cast<GL::DropShapeMode>(pair.liquid_settings(itype, itype).drop_mode),
                   liq, scratch_indices, scratch_weights);
}
