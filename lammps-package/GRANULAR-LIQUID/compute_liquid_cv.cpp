/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "compute_liquid_cv.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "compute_liquid_budget.h"
#include "error.h"
#include "liquid_holder.h"
#include "liquid_sum.h"
#include "math_const.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_4PI;

/* ----------------------------------------------------------------------
   compute ID group-ID liquid/cv keyword value ...
------------------------------------------------------------------------- */

ComputeLiquidCV::ComputeLiquidCV(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), basis(BASIS_VOLUME), attribution(-1), nmax(0), per_atom(nullptr)
{
  AtomVecSphereLiquid::require(lmp, "Compute liquid/cv:");
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("compute liquid/cv ") + arg[iarg], error);
    if (strcmp(arg[iarg], "basis") == 0) {
      if (strcmp(arg[iarg + 1], "volume") == 0)
        basis = BASIS_VOLUME;
      else if (strcmp(arg[iarg + 1], "mass") == 0)
        basis = BASIS_MASS;
      else if (strcmp(arg[iarg + 1], "area") == 0)
        basis = BASIS_AREA;
      else
        error->all(FLERR, iarg + 1, "Compute liquid/cv: basis must be volume, mass or area, got {}",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "bridges") == 0) {
      if (strcmp(arg[iarg + 1], "none") == 0)
        attribution = -1;
      else if (strcmp(arg[iarg + 1], "half") == 0)
        attribution = LiquidHolder::ATTRIBUTE_HALF;
      else if (strcmp(arg[iarg + 1], "contribution") == 0)
        attribution = LiquidHolder::ATTRIBUTE_CONTRIBUTION;
      else
        error->all(FLERR, iarg + 1,
                   "Compute liquid/cv: bridges must be none, half or contribution, got {}",
                   arg[iarg + 1]);
    } else {
      error->all(FLERR, iarg, "Compute liquid/cv: unknown keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  extscalar = 0;
  extvector = 0;
  for (double &r : result) r = 0.0;
  vector = result;
}

/* ---------------------------------------------------------------------- */

ComputeLiquidCV::~ComputeLiquidCV()
{
  memory->destroy(per_atom);
}

/* ---------------------------------------------------------------------- */

void ComputeLiquidCV::init()
{
  AtomVecSphereLiquid::require(lmp, "Compute liquid/cv:");
}

/* ---------------------------------------------------------------------- */

double ComputeLiquidCV::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = result[0];
  return scalar;
}

/* ----------------------------------------------------------------------
   two passes (mean, then the squared deviations from it), each one collective
------------------------------------------------------------------------- */

void ComputeLiquidCV::compute_vector()
{
  invoked_vector = update->ntimestep;
  auto *avec = AtomVecSphereLiquid::require(lmp, "Compute liquid/cv:");
  const int npoints = avec->get_npoints();
  double **liquid = avec->get_liquid();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;

  if (atom->nmax > nmax) {
    memory->destroy(per_atom);
    nmax = atom->nmax;
    memory->create(per_atom, nmax, "liquid/cv:per_atom");
  }
  for (int i = 0; i < nlocal; ++i) {
    double total = 0.0;
    for (int k = 0; k < npoints; ++k) total += liquid[i][k];
    per_atom[i] = total;
  }
  if (attribution >= 0)
    for (const auto &h : ComputeLiquidBudget::find_holders(lmp))
      h.holder->attribute_liquid(per_atom, static_cast<LiquidHolder::Attribution>(attribution));

  GranularLiquid::CompensatedSum sum;
  double count = 0.0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (basis == BASIS_MASS)
      per_atom[i] = atom->rmass[i] > 0.0 ? per_atom[i] / atom->rmass[i] : 0.0;
    else if (basis == BASIS_AREA)
      per_atom[i] /= MY_4PI * atom->radius[i] * atom->radius[i];
    sum.add(per_atom[i]);
    count += 1.0;
  }
  double local[3] = {sum.sum, sum.compensation, count}, all[3];
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double n = all[2];
  const double mean = n > 0.0 ? (all[0] + all[1]) / n : 0.0;

  GranularLiquid::CompensatedSum squares;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dev = per_atom[i] - mean;
    squares.add(dev * dev);
  }
  double local2[2] = {squares.sum, squares.compensation}, all2[2];
  MPI_Allreduce(local2, all2, 2, MPI_DOUBLE, MPI_SUM, world);
  const double sdev = n > 0.0 ? std::sqrt(std::max(0.0, all2[0] + all2[1]) / n) : 0.0;
  result[0] = mean > 0.0 ? sdev / mean : 0.0;
  result[1] = mean;
  result[2] = sdev;
  result[3] = n;
  vector = result;
}
