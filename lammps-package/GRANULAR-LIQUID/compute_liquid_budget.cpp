/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "compute_liquid_budget.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_liquid_ledger.h"
#include "force.h"
#include "liquid_holder.h"
#include "liquid_sum.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

// total = particles + bridges + walls + removed - added + to_walls + evaporated - sprayed:
// constant while liquid is only moved (the columns after the first six were appended so that
// the indices of the older ones stay valid)
enum {
  PARTICLES,
  BRIDGES,
  WALLS,
  TOTAL,
  REMOVED,
  ADDED,
  SPRAYED,
  SPRAY_TO_WALLS,
  EVAPORATED,
  NBUDGET
};

/* ---------------------------------------------------------------------- */

std::vector<ComputeLiquidBudget::Holder> ComputeLiquidBudget::find_holders(LAMMPS *lmp)
{
  std::vector<Holder> found;
  if (lmp->force->pair) {
    auto *holder = dynamic_cast<LiquidHolder *>(lmp->force->pair);
    if (holder) found.push_back({std::string("pair ") + lmp->force->pair_style, holder, true});
  }
  for (auto *fix : lmp->modify->get_fix_list()) {
    auto *holder = dynamic_cast<LiquidHolder *>(fix);
    if (holder) found.push_back({std::string("fix ") + fix->id, holder, false});
  }
  return found;
}

/* ----------------------------------------------------------------------
   compute ID group-ID liquid/budget
------------------------------------------------------------------------- */

ComputeLiquidBudget::ComputeLiquidBudget(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), budget(nullptr), per_holder(nullptr), nholders_alloc(0)
{
  AtomVecSphereLiquid::require(lmp, "Compute liquid/budget:");
  if (narg > 3) error->all(FLERR, 3, "Compute liquid/budget: unknown keyword {}", arg[3]);

  vector_flag = 1;
  size_vector = NBUDGET;
  extvector = 1;    // liquid volumes add up over the system
  array_flag = 1;
  size_array_cols = 1;
  size_array_rows = 0;
  size_array_rows_variable = 1;    // fixes that hold liquid may come and go between runs
  extarray = 1;

  // bookings of liquid leaving or entering start no later than the budget
  FixLiquidLedger::find(lmp, true);
  budget = new double[NBUDGET];
  for (int k = 0; k < NBUDGET; ++k) budget[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

ComputeLiquidBudget::~ComputeLiquidBudget()
{
  delete[] budget;
  memory->destroy(per_holder);
}

/* ---------------------------------------------------------------------- */

void ComputeLiquidBudget::init()
{
  AtomVecSphereLiquid::require(lmp, "Compute liquid/budget:");
  update_holders();
  if (comm->me == 0) {
    std::string names;
    for (const auto &h : holders) names += " [" + h.name + "]";
    if (names.empty()) names = " none";
    utils::logmesg(lmp, "compute liquid/budget {}: styles holding liquid:{}\n", id, names);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeLiquidBudget::update_holders()
{
  holders = find_holders(lmp);
  const int nholders = static_cast<int>(holders.size());
  if (nholders > nholders_alloc) {
    memory->destroy(per_holder);
    nholders_alloc = nholders;
    memory->create(per_holder, nholders_alloc, 1, "liquid/budget:per_holder");
  }
  size_array_rows = nholders;
  array = per_holder;
}

/* ---------------------------------------------------------------------- */

void ComputeLiquidBudget::compute_vector()
{
  invoked_vector = update->ntimestep;
  // fixes may have been added since init(), and Python may invoke the compute before a run
  update_holders();
  auto *avec = AtomVecSphereLiquid::require(lmp, "Compute liquid/budget:");
  const int npoints = avec->get_npoints();
  double **liquid = avec->get_liquid();
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  GranularLiquid::CompensatedSum on_particles;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < npoints; ++k) on_particles.add(liquid[i][k]);
  }
  double parts[2] = {on_particles.sum, on_particles.compensation}, parts_all[2];
  MPI_Allreduce(parts, parts_all, 2, MPI_DOUBLE, MPI_SUM, world);
  budget[PARTICLES] = parts_all[0] + parts_all[1];

  // liquid_held() is collective: every rank walks the same list in the same order
  budget[BRIDGES] = budget[WALLS] = 0.0;
  for (std::size_t h = 0; h < holders.size(); ++h) {
    const double held = holders[h].holder->liquid_held();
    if (static_cast<int>(h) < nholders_alloc) per_holder[h][0] = held;
    if (holders[h].is_pair)
      budget[BRIDGES] += held;
    else
      budget[WALLS] += held;
  }
  // the ledger books what left with particles and what was added after the start
  // and what the spray nozzles gave out, what of it met no particle, what evaporated
  budget[REMOVED] = budget[ADDED] = 0.0;
  budget[SPRAYED] = budget[SPRAY_TO_WALLS] = budget[EVAPORATED] = 0.0;
  auto *ledger = FixLiquidLedger::find(lmp, false);
  if (ledger) {
    double accounts[FixLiquidLedger::NACCOUNTS];
    ledger->totals(accounts);
    budget[REMOVED] = accounts[FixLiquidLedger::REMOVED] + accounts[FixLiquidLedger::LOST];
    budget[ADDED] = accounts[FixLiquidLedger::ADDED];
    budget[SPRAYED] = accounts[FixLiquidLedger::SPRAYED];
    budget[SPRAY_TO_WALLS] = accounts[FixLiquidLedger::SPRAY_TO_WALL];
    budget[EVAPORATED] = accounts[FixLiquidLedger::EVAPORATED];
  }
  budget[TOTAL] = budget[PARTICLES] + budget[BRIDGES] + budget[WALLS] + budget[REMOVED] -
      budget[ADDED] + budget[SPRAY_TO_WALLS] + budget[EVAPORATED] - budget[SPRAYED];
  vector = budget;
}

/* ---------------------------------------------------------------------- */

void ComputeLiquidBudget::compute_array()
{
  invoked_array = update->ntimestep;
  // the per-holder values come with the budget; recompute both so they belong together
  compute_vector();
}
