/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "fix_liquid_bridge_events.h"

#include "atom.h"
#include "comm.h"
#include "error.h"

#include <algorithm>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixLiquidBridgeEvents::FixLiquidBridgeEvents(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), size(1)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix LIQUID_BRIDGE_EVENTS command: it takes no arguments");
  // buffer room per communicated atom: a count, then (position, record) per record
  comm_reverse = 1 + MAX_RECORDS_PER_ATOM * (1 + MAX_RECORD_SIZE);
  // the owner rank of every ghost, sent with the ghost when the ghosts are rebuilt
  comm_border = 1;
  atom->add_callback(Atom::BORDER);
}

/* ---------------------------------------------------------------------- */

FixLiquidBridgeEvents::~FixLiquidBridgeEvents()
{
  atom->delete_callback(id, Atom::BORDER);
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::clear(int record_size)
{
  if (record_size < 1 || record_size > MAX_RECORD_SIZE)
    error->all(FLERR, "Fix LIQUID_BRIDGE_EVENTS: record size {} outside [1, {}]", record_size,
               MAX_RECORD_SIZE);
  for (int i : touched) head[i] = -1;
  touched.clear();
  link.clear();
  owner.clear();
  data.clear();
  size = record_size;
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::attach(int i, const double *record)
{
  if (i >= (int) head.size()) head.resize(std::max(i + 1, atom->nmax), -1);
  const int k = (int) owner.size();
  // records keep the order they came in: append at the tail of the atom's list
  if (head[i] < 0) {
    head[i] = k;
    touched.push_back(i);
  } else {
    int last = head[i];
    while (link[last] >= 0) last = link[last];
    link[last] = k;
  }
  link.push_back(-1);
  owner.push_back(i);
  data.insert(data.end(), record, record + size);
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::to_owners()
{
  // the fixed-size reverse communication with messages of the records only: LAMMPS's
  // variable-size one is not available with comm_style tiled
  comm->reverse_comm(this);
}

/* ---------------------------------------------------------------------- */

int FixLiquidBridgeEvents::rank_of(int i) const
{
  const int nlocal = atom->nlocal;
  if (i < nlocal) return comm->me;
  if (i - nlocal >= (int) ghost_rank.size())
    error->one(FLERR, "Fix LIQUID_BRIDGE_EVENTS: no owner rank for ghost atom {}", i);
  return ghost_rank[i - nlocal];
}

/* ----------------------------------------------------------------------
   border communication: the owner rank of each atom sent (also of ghosts that are passed on)
------------------------------------------------------------------------- */

int FixLiquidBridgeEvents::pack_border(int n, int *list, double *buf)
{
  for (int k = 0; k < n; ++k) buf[k] = (double) rank_of(list[k]);
  return n;
}

/* ---------------------------------------------------------------------- */

int FixLiquidBridgeEvents::unpack_border(int n, int first_atom, double *buf)
{
  const int offset = first_atom - atom->nlocal;
  if ((int) ghost_rank.size() < offset + n) ghost_rank.resize(offset + n);
  for (int k = 0; k < n; ++k) ghost_rank[offset + k] = (int) buf[k];
  return n;
}

/* ---------------------------------------------------------------------- */

int FixLiquidBridgeEvents::nrecords_of(int i) const
{
  int n = 0;
  for (int k = first(i); k >= 0; k = next(k)) ++n;
  return n;
}

/* ----------------------------------------------------------------------
   message: the number of records, then per record the atom's position in the message's
   atom list and the record
------------------------------------------------------------------------- */

int FixLiquidBridgeEvents::pack_atoms(int n, const int *index, int first_atom, double *buf) const
{
  int m = 1, count = 0;
  for (int p = 0; p < n; ++p) {
    const int i = index ? index[p] : first_atom + p;
    for (int k = first(i); k >= 0; k = next(k)) {
      buf[m++] = (double) p;
      const double *rec = record(k);
      for (int d = 0; d < size; ++d) buf[m++] = rec[d];
      ++count;
    }
  }
  buf[0] = (double) count;
  return m;
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::unpack_atoms(int n, const int *index, int first_atom, const double *buf)
{
  if (n == 0) return;    // nothing was received for an empty atom list
  const int count = (int) buf[0];
  int m = 1;
  for (int r = 0; r < count; ++r) {
    const int p = (int) buf[m++];
    attach(index ? index[p] : first_atom + p, buf + m);
    m += size;
  }
}

/* ---------------------------------------------------------------------- */

/* ---------------------------------------------------------------------- */

int FixLiquidBridgeEvents::pack_reverse_comm(int n, int first_atom, double *buf)
{
  if (n == 0) return 0;
  // most steps no atom of the message has a record: say so without visiting its atoms
  bool any = false;
  for (const int i : touched) any = any || (i >= first_atom && i < first_atom + n);
  if (!any) {
    buf[0] = 0.0;
    return 1;
  }
  check_capacity(message_size(n, nullptr, first_atom), n, comm_reverse);
  return pack_atoms(n, nullptr, first_atom, buf);
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::unpack_reverse_comm(int n, int *list, double *buf)
{
  unpack_atoms(n, list, 0, buf);
}

/* ---------------------------------------------------------------------- */

int FixLiquidBridgeEvents::message_size(int n, const int *index, int first_atom) const
{
  int total = 1;
  for (int p = 0; p < n; ++p) total += nrecords_of(index ? index[p] : first_atom + p) * (1 + size);
  return total;
}

/* ---------------------------------------------------------------------- */

void FixLiquidBridgeEvents::check_capacity(int total, int n, int per_atom) const
{
  if (n > 0 && total > per_atom * n)
    error->one(FLERR,
               "Fix LIQUID_BRIDGE_EVENTS: {} bridge records for {} communicated atoms in one "
               "step exceed the communication buffer ({} records per atom on average)",
               (total - 1) / (1 + size), n, MAX_RECORDS_PER_ATOM);
}
