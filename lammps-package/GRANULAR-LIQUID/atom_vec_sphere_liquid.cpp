/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "atom_vec_sphere_liquid.h"

#include "atom.h"
#include "compute_liquid_budget.h"
#include "domain.h"
#include "error.h"
#include "fix_liquid_data.h"
#include "fix_liquid_ledger.h"
#include "input.h"
#include "liquid_holder.h"
#include "liquid_sum.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

// room for the sphere fields, the quaternion and bookkeeping on top of the N' liquid values
static constexpr int EXCHANGE_EXTRA = 64;

// read_restart replaces the style of the input with the one stored in the file
static bool replaced_by_read_restart(LAMMPS *lmp)
{
  const char *cmd = lmp->input ? lmp->input->command : nullptr;
  return cmd && (strcmp(cmd, "read_restart") == 0);
}

/* ---------------------------------------------------------------------- */

AtomVecSphereLiquid::AtomVecSphereLiquid(LAMMPS *lmp) :
    AtomVec(lmp), AtomVecSphere(lmp), npoints(1), liquid(nullptr), quat(nullptr),
    packed_for_exchange(-1), custom_liquid(-1), owner(atom)
{
  atom->quat_flag = 1;

  // the liquid array is registered by the package, not by the core Atom class;
  // a previous instance of this style may have registered it already: re-point it
  bool found = false;
  for (auto &item : atom->peratom) {
    if (item.name == "liquid") {
      item.address = &liquid;
      item.datatype = Atom::DOUBLE;
      item.cols = 1;
      found = true;
    }
  }
  if (!found) atom->add_peratom("liquid", &liquid, Atom::DOUBLE, 1);

  // quat and liquid are read only on owned atoms (bridge events are applied by the owners
  // of the particles): they travel with atoms that migrate or are written to restarts, never
  // to ghosts
  fields_grow.insert(fields_grow.end(), {"quat", "liquid"});
  fields_copy.insert(fields_copy.end(), {"quat", "liquid"});
  fields_exchange.insert(fields_exchange.end(), {"quat", "liquid"});
  fields_restart.insert(fields_restart.end(), {"quat", "liquid"});
  fields_create.insert(fields_create.end(), {"quat", "liquid"});
}

/* ---------------------------------------------------------------------- */

AtomVecSphereLiquid::~AtomVecSphereLiquid()
{
  remove_custom_liquid();

  // the data-file fix belongs to this style; read_restart keeps it, so that the style it
  // creates can compare the lattice size of the file with the one the input asked for, and
  // replicate has made a new style with its own fix already (lmp->atom is then another
  // Atom). modify is gone already when LAMMPS itself is deleted
  if (modify && lmp->atom == owner && !replaced_by_read_restart(lmp) &&
      modify->get_fix_by_id(DATA_FIX_ID))
    modify->delete_fix(DATA_FIX_ID);
}

/* ----------------------------------------------------------------------
   arguments: number of Fibonacci lattice points N' per particle, then the optional
   arguments of atom_style sphere (0/1 = static/dynamic radius)
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::process_args(int narg, char **arg)
{
  if (narg < 1 || narg > 2)
    error->all(FLERR,
               "atom_style sphere/liquid needs the number of lattice points N' (an odd integer "
               "in [1, {}]) and optionally the argument of atom_style sphere (0/1 for a "
               "static/dynamic radius), got {} arguments",
               MAX_LATTICE_POINTS, narg);

  const std::string word = arg[0];
  const bool is_int = utils::is_integer(word);
  const long value = is_int ? std::strtol(arg[0], nullptr, 10) : 0;
  if (!is_int || value < 1 || value > MAX_LATTICE_POINTS || value % 2 == 0)
    error->all(FLERR,
               "atom_style sphere/liquid: number of lattice points N' must be an odd "
               "integer in [1, {}] (1 = film model), got '{}'",
               MAX_LATTICE_POINTS, word);
  npoints = static_cast<int>(value);

  // a restart file cannot change the lattice size the input asked for
  auto *data_fix = dynamic_cast<FixLiquidData *>(modify->get_fix_by_id(DATA_FIX_ID));
  if (data_fix && replaced_by_read_restart(lmp) && data_fix->get_npoints() != npoints)
    error->all(FLERR,
               "read_restart: the restart file has atom_style sphere/liquid {} but "
               "the input asked for atom_style sphere/liquid {}; the lattice size "
               "of a restart cannot be changed",
               npoints, data_fix->get_npoints());

  atom->add_peratom_change_columns("liquid", npoints);
  maxexchange = npoints + EXCHANGE_EXTRA;

  // the remaining arguments are those of atom_style sphere (it may replace the lists of
  // fields communicated every step: dynamic radius); quat and liquid are not among them
  AtomVecSphere::process_args(narg - 1, &arg[1]);
  setup_fields();

  register_custom_liquid();

  // reads and writes the Liquid section of data files. read_data looks its fix up before it
  // creates the box, and Modify allows only a fixed list of fix styles before the box
  // exists; fix LIQUID_DATA reads nothing of the box when it is created, so the check is
  // lifted for it alone (this command runs only before the box exists, or in replicate)
  const int box_exist = domain->box_exist;
  domain->box_exist = 1;
  modify->add_fix(fmt::format("{} all LIQUID_DATA {}", DATA_FIX_ID, npoints));
  domain->box_exist = box_exist;
}

/* ----------------------------------------------------------------------
   make the liquid array reachable as the custom array d2_liquid, N' columns; its rows are
   the owned particles only (the ghosts' copies are refreshed at reneighboring)
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::register_custom_liquid()
{
  remove_custom_liquid();
  int flag, cols;
  if (owner->find_custom("liquid", flag, cols) >= 0)
    error->all(FLERR,
               "atom_style sphere/liquid: a custom per-atom property named 'liquid' exists "
               "already (fix property/atom?); the atom style provides d2_liquid itself");
  custom_liquid = owner->add_custom("liquid", 1, npoints, 0);
  // the memory is this style's array: free the one add_custom made and point to ours
  memory->destroy(owner->darray[custom_liquid]);
  owner->darray[custom_liquid] = liquid;
}

/* ---------------------------------------------------------------------- */

void AtomVecSphereLiquid::remove_custom_liquid()
{
  if (custom_liquid < 0) return;
  // the array is freed with this style's fields, not by Atom
  owner->darray[custom_liquid] = nullptr;
  owner->remove_custom(custom_liquid, 1, npoints);
  custom_liquid = -1;
}

/* ----------------------------------------------------------------------
   set local copies of all grow ptrs used by this class, except defaults
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::grow_pointers()
{
  AtomVecSphere::grow_pointers();
  quat = atom->quat;
  // liquid is grown through its own registration: nothing to fetch from Atom, but the
  // custom array d2_liquid must follow it to its new memory
  if (custom_liquid >= 0) owner->darray[custom_liquid] = liquid;
}

/* ----------------------------------------------------------------------
   new particles start dry with the identity orientation
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::create_atom_post(int ilocal)
{
  AtomVecSphere::create_atom_post(ilocal);
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
}

/* ----------------------------------------------------------------------
   the Atoms section uses the sphere format: a particle starts dry with the identity
   orientation, until the Liquid section of its file (fix LIQUID_DATA) sets both
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::data_atom_post(int ilocal)
{
  AtomVecSphere::data_atom_post(ilocal);
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
  for (int k = 0; k < npoints; ++k) liquid[ilocal][k] = 0.0;
  data_atoms.push_back(ilocal);
}

/* ---------------------------------------------------------------------- */

AtomVecSphereLiquid *AtomVecSphereLiquid::require(LAMMPS *lmp, const std::string &who)
{
  auto *avec = dynamic_cast<AtomVecSphereLiquid *>(lmp->atom->avec);
  if (!avec)
    lmp->error->all(FLERR, "{} requires atom_style sphere/liquid (current atom style: {})", who,
                    lmp->atom->atom_style ? lmp->atom->atom_style : "none");
  return avec;
}

/* ---------------------------------------------------------------------- */

void AtomVecSphereLiquid::init()
{
  AtomVecSphere::init();
  // the ledger must exist before a run: atoms may be deleted or lost during it
  FixLiquidLedger::find(lmp, true);
}

/* ---------------------------------------------------------------------- */

double AtomVecSphereLiquid::carried_liquid(int i)
{
  GranularLiquid::CompensatedSum carried;
  for (int k = 0; k < npoints; ++k) carried.add(liquid[i][k]);
  for (const auto &holder : ComputeLiquidBudget::find_holders(lmp))
    carried.add(holder.holder->departing_liquid(i));
  return carried.value();
}

/* ----------------------------------------------------------------------
   lost atoms: outside the global box in a non-periodic dimension when the exchange packs
   them (exchange works in lamda coordinates for triclinic boxes); such an atom is dropped
   unless a rank takes it, see unpack_exchange()
------------------------------------------------------------------------- */

bool AtomVecSphereLiquid::outside_nonperiodic_box(int i) const
{
  if (domain->nonperiodic == 0) return false;
  const double *xi = atom->x[i];
  for (int d = 0; d < domain->dimension; ++d) {
    if (domain->periodicity[d]) continue;
    const double lo = domain->triclinic ? 0.0 : domain->boxlo[d];
    const double hi = domain->triclinic ? 1.0 : domain->boxhi[d];
    if (xi[d] < lo || xi[d] >= hi) return true;
  }
  return false;
}

/* ----------------------------------------------------------------------
   forward communication with velocities (comm_modify vel yes, as granular runs need): for
   fixed radii and no velocity remapping of a deforming box, x, v and omega of each ghost
   in one record, in a plain loop; LAMMPS's generic loop over the registered fields costs
   about 1.5 x as much per ghost. Pack and unpack decide alike (radvary is fixed by the
   style's arguments, deform_vremap at init), so that they agree on the layout
------------------------------------------------------------------------- */

int AtomVecSphereLiquid::pack_comm_vel(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  if (radvary || deform_vremap) return AtomVec::pack_comm_vel(n, list, buf, pbc_flag, pbc);
  double dx = 0.0, dy = 0.0, dz = 0.0;
  if (pbc_flag) {
    if (domain->triclinic == 0) {
      dx = pbc[0] * domain->xprd;
      dy = pbc[1] * domain->yprd;
      dz = pbc[2] * domain->zprd;
    } else {
      dx = pbc[0] * domain->xprd + pbc[5] * domain->xy + pbc[4] * domain->xz;
      dy = pbc[1] * domain->yprd + pbc[3] * domain->yz;
      dz = pbc[2] * domain->zprd;
    }
  }
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    buf[m++] = x[j][0] + dx;
    buf[m++] = x[j][1] + dy;
    buf[m++] = x[j][2] + dz;
    buf[m++] = v[j][0];
    buf[m++] = v[j][1];
    buf[m++] = v[j][2];
    buf[m++] = omega[j][0];
    buf[m++] = omega[j][1];
    buf[m++] = omega[j][2];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void AtomVecSphereLiquid::unpack_comm_vel(int n, int first, double *buf)
{
  if (radvary || deform_vremap) {
    AtomVec::unpack_comm_vel(n, first, buf);
    return;
  }
  int m = 0;
  const int last = first + n;
  for (int i = first; i < last; i++) {
    x[i][0] = buf[m++];
    x[i][1] = buf[m++];
    x[i][2] = buf[m++];
    v[i][0] = buf[m++];
    v[i][1] = buf[m++];
    v[i][2] = buf[m++];
    omega[i][0] = buf[m++];
    omega[i][1] = buf[m++];
    omega[i][2] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   newton on: force and torque of a ghost in one record, in a plain loop (LAMMPS's generic
   field loop visits the send list once per field: twice as many scattered accesses to the
   owners' rows)
------------------------------------------------------------------------- */

int AtomVecSphereLiquid::pack_reverse(int n, int first, double *buf)
{
  // f and omega are members of the atom style, torque is not
  double **torque = atom->torque;
  int m = 0;
  const int last = first + n;
  for (int i = first; i < last; i++) {
    buf[m++] = f[i][0];
    buf[m++] = f[i][1];
    buf[m++] = f[i][2];
    buf[m++] = torque[i][0];
    buf[m++] = torque[i][1];
    buf[m++] = torque[i][2];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void AtomVecSphereLiquid::unpack_reverse(int n, int *list, double *buf)
{
  double **torque = atom->torque;
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    f[j][0] += buf[m++];
    f[j][1] += buf[m++];
    f[j][2] += buf[m++];
    torque[j][0] += buf[m++];
    torque[j][1] += buf[m++];
    torque[j][2] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   copy atom i to j; delflag = 1: j leaves this rank. Unless j was just packed for
   migration, it leaves the simulation (delete_atoms, fix evaporate, change_box, ...)
------------------------------------------------------------------------- */

void AtomVecSphereLiquid::copy(int i, int j, int delflag)
{
  if (delflag && j != packed_for_exchange) {
    const double carried = carried_liquid(j);
    if (carried != 0.0) {
      // between runs the ledger may be created; a run's init always creates it
      auto *ledger = FixLiquidLedger::find(lmp, update->whichflag == 0);
      if (!ledger)
        error->one(FLERR,
                   "An atom carrying liquid was deleted before the liquid ledger "
                   "existed; define the deleting fix after the atom style is initialized");
      ledger->book(FixLiquidLedger::REMOVED, carried);
    }
  }
  packed_for_exchange = -1;
  AtomVecSphere::copy(i, j, delflag);
}

/* ---------------------------------------------------------------------- */

int AtomVecSphereLiquid::pack_exchange(int i, double *buf)
{
  packed_for_exchange = i;
  if (outside_nonperiodic_box(i)) {
    auto *ledger = FixLiquidLedger::find(lmp, false);
    if (ledger) ledger->book(FixLiquidLedger::LOST, carried_liquid(i));
  }
  return AtomVecSphere::pack_exchange(i, buf);
}

/* ---------------------------------------------------------------------- */

int AtomVecSphereLiquid::unpack_exchange(double *buf)
{
  const int n = AtomVecSphere::unpack_exchange(buf);
  const int i = atom->nlocal - 1;
  if (outside_nonperiodic_box(i)) {
    auto *ledger = FixLiquidLedger::find(lmp, false);
    if (ledger) ledger->book(FixLiquidLedger::LOST, -carried_liquid(i));
  }
  return n;
}
