/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "fix_liquid_evaporate.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "compute_liquid_budget.h"
#include "error.h"
#include "fix_liquid_ledger.h"
#include "force.h"
#include "liquid_evaporation.h"
#include "liquid_holder.h"
#include "liquid_sum.h"
#include "math_const.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::DEG2RAD;

namespace GL = GranularLiquid;

/* ----------------------------------------------------------------------
   fix ID group-ID liquid/evaporate N k keyword value ...
------------------------------------------------------------------------- */

FixLiquidEvaporate::FixLiquidEvaporate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), theta_own(0.0),
    drop_mode(static_cast<int>(GL::DropShapeMode::PAPER_APPROX)),
    dry_bridges(false), evaporated_local{0.0, 0.0}, ledger(nullptr), pair(nullptr), avec(nullptr)
{
  avec = AtomVecSphereLiquid::require(lmp, "Fix liquid/evaporate:");
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix liquid/evaporate", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0)
    error->all(FLERR, 3, "Fix liquid/evaporate: N (act every N steps) must be > 0, got {}", arg[3]);
  rate.parse(lmp, arg[4]);
  if (!rate.is_variable() && rate.value < 0.0)
    error->all(FLERR, 4,
               "Fix liquid/evaporate: k (evaporated volume per wetted area and time) must be "
               ">= 0, got {}",
               arg[4]);

  int iarg = 5;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix liquid/evaporate " + key, error);
    if (key == "contact_angle") {
      const double theta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(theta >= 0.0 && theta < 180.0))
        error->all(FLERR, iarg + 1,
                   "Fix liquid/evaporate: contact_angle must be in [0, 180) degrees, got {}",
                   arg[iarg + 1]);
      theta_own = theta * DEG2RAD;
    } else if (key == "drop_shape") {
      if (strcmp(arg[iarg + 1], "exact") == 0)
        drop_mode = static_cast<int>(GL::DropShapeMode::EXACT);
      else if (strcmp(arg[iarg + 1], "approx") == 0)
        drop_mode = static_cast<int>(GL::DropShapeMode::PAPER_APPROX);
      else
        error->all(FLERR, iarg + 1,
                   "Fix liquid/evaporate: drop_shape must be exact or approx, got {}",
                   arg[iarg + 1]);
    } else if (key == "bridges") {
      dry_bridges = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
    } else {
      error->all(FLERR, iarg, "Fix liquid/evaporate: unknown keyword {}", key);
    }
    iarg += 2;
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  dynamic_group_allow = 1;
}

/* ----------------------------------------------------------------------
   the ledger is a fix too: created once this fix is in the fix list
------------------------------------------------------------------------- */

void FixLiquidEvaporate::post_constructor()
{
  ledger = FixLiquidLedger::find(lmp, true);
}

/* ---------------------------------------------------------------------- */

int FixLiquidEvaporate::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixLiquidEvaporate::init()
{
  avec = AtomVecSphereLiquid::require(lmp, "Fix liquid/evaporate:");
  rate.init(lmp, "Fix liquid/evaporate: k");
  ledger = FixLiquidLedger::find(lmp, true);
  pair = dynamic_cast<PairGranularLiquid *>(force->pair);
  holders.clear();
  if (dry_bridges)
    for (const auto &h : ComputeLiquidBudget::find_holders(lmp)) holders.push_back(h.holder);
}

/* ---------------------------------------------------------------------- */

void FixLiquidEvaporate::end_of_step()
{
  const double k = rate.evaluate(lmp);
  if (!(k >= 0.0))
    error->all(FLERR, "Fix liquid/evaporate: k variable {} is {}: must be >= 0", rate.name, k);
  if (k == 0.0) return;
  const double dt = update->dt * nevery;
  const int npoints = avec->get_npoints();
  double **liquid = avec->get_liquid();
  double *radius = atom->radius;
  int *mask = atom->mask;
  int *type = atom->type;
  const int nlocal = atom->nlocal;

  GL::CompensatedSum removed;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    // film particles (and perfectly wetting ones) wet the whole share of every wet point
    double theta = theta_own;
    int mode = drop_mode;
    if (pair) {
      theta = pair->uses_lattice(type[i]) ? pair->particle_contact_angle(type[i]) : 0.0;
      mode = pair->liquid_settings(type[i], type[i]).drop_mode;
    }
    removed.add(GL::evaporate_points(liquid[i], npoints, radius[i], theta,
                                     static_cast<GL::DropShapeMode>(mode), k, dt));
  }
  // bridges by their free surface: each style dries its own, no communication
  GL::CompensatedSum removed_bridges;
  for (auto *holder : holders) removed_bridges.add(holder->evaporate_bridges(groupbit, k, dt));
  const double volume[2] = {removed.value(), removed_bridges.value()};
  for (int m = 0; m < 2; ++m) {
    if (!(volume[m] > 0.0)) continue;
    ledger->book(FixLiquidLedger::EVAPORATED, volume[m]);
    evaporated_local[m] += volume[m];
  }
}

/* ----------------------------------------------------------------------
   liquid evaporated by this fix so far (collective: only when output asks)
------------------------------------------------------------------------- */

double FixLiquidEvaporate::compute_scalar()
{
  double all[2] = {0.0, 0.0};
  MPI_Allreduce(evaporated_local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[0] + all[1];
}

/* ----------------------------------------------------------------------
   1: evaporated from the lattice points, 2: from bridges (collective)
------------------------------------------------------------------------- */

double FixLiquidEvaporate::compute_vector(int n)
{
  double all = 0.0;
  MPI_Allreduce(&evaporated_local[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
