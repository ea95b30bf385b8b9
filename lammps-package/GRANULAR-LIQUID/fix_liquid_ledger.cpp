/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "fix_liquid_ledger.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr char LEDGER_ID[] = "LIQUID_LEDGER";
static constexpr int LEDGER_VERSION = 3;
// version 2 (before the spray and evaporation accounts) held the first six accounts
static constexpr int LEDGER_V2_ACCOUNTS = 6;

/* ---------------------------------------------------------------------- */

FixLiquidLedger::FixLiquidLedger(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), restored(false)
{
  if (narg != 3) error->all(FLERR, "Fix LIQUID_LEDGER: takes no arguments");
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

FixLiquidLedger *FixLiquidLedger::find(LAMMPS *lmp, bool create)
{
  auto *ledger = dynamic_cast<FixLiquidLedger *>(lmp->modify->get_fix_by_id(LEDGER_ID));
  if (ledger || !create || !lmp->domain->box_exist) return ledger;
  return dynamic_cast<FixLiquidLedger *>(
      lmp->modify->add_fix(std::string(LEDGER_ID) + " all LIQUID_LEDGER"));
}

/* ---------------------------------------------------------------------- */

double FixLiquidLedger::total(Account account)
{
  double parts[2] = {accounts[account].sum, accounts[account].compensation}, parts_all[2];
  MPI_Allreduce(parts, parts_all, 2, MPI_DOUBLE, MPI_SUM, world);
  return parts_all[0] + parts_all[1];
}

/* ---------------------------------------------------------------------- */

void FixLiquidLedger::totals(double *out)
{
  double parts[2 * NACCOUNTS], parts_all[2 * NACCOUNTS];
  for (int a = 0; a < NACCOUNTS; ++a) {
    parts[2 * a] = accounts[a].sum;
    parts[2 * a + 1] = accounts[a].compensation;
  }
  MPI_Allreduce(parts, parts_all, 2 * NACCOUNTS, MPI_DOUBLE, MPI_SUM, world);
  for (int a = 0; a < NACCOUNTS; ++a) out[a] = parts_all[2 * a] + parts_all[2 * a + 1];
}

/* ---------------------------------------------------------------------- */

bool FixLiquidLedger::started() const
{
  return restored || update->first_update != 0;
}

/* ----------------------------------------------------------------------
   called on all ranks: the totals of every account (version, count, sum and compensation)
------------------------------------------------------------------------- */

void FixLiquidLedger::write_restart(FILE *fp)
{
  double local[2 * NACCOUNTS], global[2 * NACCOUNTS];
  for (int a = 0; a < NACCOUNTS; ++a) {
    local[2 * a] = accounts[a].sum;
    local[2 * a + 1] = accounts[a].compensation;
  }
  MPI_Allreduce(local, global, 2 * NACCOUNTS, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const double header[2] = {(double) LEDGER_VERSION, (double) NACCOUNTS};
    int size = (int) sizeof(header) + (int) sizeof(global);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(header, sizeof(double), 2, fp);
    fwrite(global, sizeof(double), 2 * NACCOUNTS, fp);
  }
}

/* ----------------------------------------------------------------------
   the totals are added to rank 0's accounts: each account is a sum over the ranks
------------------------------------------------------------------------- */

void FixLiquidLedger::restart(char *buf)
{
  double header[2];
  memcpy(header, buf, sizeof(header));
  const int version = (int) header[0], naccounts = (int) header[1];
  const bool known = (version == LEDGER_VERSION && naccounts == NACCOUNTS) ||
      (version == 2 && naccounts == LEDGER_V2_ACCOUNTS);
  if (!known)
    error->all(FLERR,
               "Fix LIQUID_LEDGER: the restart file holds the liquid ledger of version {} with {} "
               "accounts; "
               "this build reads version {} with {} (and version 2 with {})",
               version, naccounts, LEDGER_VERSION, (int) NACCOUNTS, LEDGER_V2_ACCOUNTS);
  std::vector<double> values(2 * naccounts);
  memcpy(values.data(), buf + sizeof(header), sizeof(double) * values.size());
  // accounts missing from an older file start at zero
  for (int a = 0; a < naccounts; ++a) {
    if (comm->me == 0) {
      accounts[a].add(values[2 * a]);
      accounts[a].add(values[2 * a + 1]);
    }
  }
  restored = true;
}
