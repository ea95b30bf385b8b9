/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(LIQUID_LEDGER,FixLiquidLedger);
// clang-format on
#else

#ifndef LMP_FIX_LIQUID_LEDGER_H
#define LMP_FIX_LIQUID_LEDGER_H

#include "fix.h"
#include "liquid_sum.h"

namespace LAMMPS_NS {

// Internal fix that books the liquid leaving and entering the system (and counts bridge events): liquid carried away by
// particles that are deleted (delete_atoms, fix evaporate, ...) or lost through a
// non-periodic boundary, and liquid added after the start (set_liquid once a run was made).
// Each rank books what happens to its own atoms; the totals are summed only when compute
// liquid/budget asks (no communication in a time step). The totals go into restart files.
class FixLiquidLedger : public Fix {
 public:
  // liquid accounts, then the bridge event counters of pair_style granular/liquid (each rank
  // counts the events of the bridges whose lower atom ID it owns), then the accounts of the
  // liquid sources and sinks during a run (appended: restart files of version 2 hold only the
  // first six)
  enum Account {
    REMOVED,
    LOST,
    ADDED,
    BRIDGES_FORMED,
    BRIDGES_RUPTURED,
    BRIDGES_CLIPPED,
    SPRAYED,          // liquid given out by fix liquid/spray (drops that hit and that missed)
    SPRAY_TO_WALL,    // the part of it that met no particle (caught by walls, gone)
    EVAPORATED,       // liquid removed by fix liquid/evaporate
    NACCOUNTS
  };

  FixLiquidLedger(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the ledger of this LAMMPS instance; created if missing and create is true (between
  // runs or at a run's init, never while a run steps: the atom style creates it at every
  // init)
  static FixLiquidLedger *find(class LAMMPS *, bool create);

  void book(Account account, double volume) { accounts[account].add(volume); }
  // this rank's part of an account
  double local(Account account) const { return accounts[account].value(); }
  // sum over all ranks of one account (collective)
  double total(Account account);
  // sums over all ranks of every account, out[NACCOUNTS] (one collective)
  void totals(double *out);
  // true once a run was made or the ledger came from a restart file: liquid given to
  // particles from then on counts as added
  bool started() const;

 private:
  GranularLiquid::CompensatedSum accounts[NACCOUNTS];
  bool restored;
};

}    // namespace LAMMPS_NS

#endif
#endif
