/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Liquid bridges between partially wet particles (Schmelzle et al. 2018):
   the dry contact law of pair_style granular plus capillary bridges that form
   at first contact from the liquid on the lattice points facing the partner,
   act until the rupture distance and return their liquid as drops.

   Liquid is only ever moved by the owner of a particle. Formation and rupture
   events are found by one copy of each pair (the "master" copy) in the force
   pass, and applied by the owners in the order of the atom IDs
   (BridgeEventEngine), so that results do not depend on the neighbor order or
   the number of ranks. The particles' surface liquid is taken and returned
   through SurfaceLiquid.
------------------------------------------------------------------------- */

#include "pair_granular_liquid.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_liquid_bridge_events.h"
#include "fix_liquid_ledger.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "gran_sub_mod_normal.h"
#include "granular_fast_contact_choice.h"
#include "granular_liquid_event_engine.h"
#include "granular_liquid_settings.h"
#include "granular_liquid_surface.h"
#include "granular_model.h"
#include "input.h"
#include "liquid_bridge_laws.h"
#include "liquid_bridge_table.h"
#include "liquid_bridge_volume.h"
#include "liquid_sum.h"
#include "liquid_transfer.h"
#include "liquid_viscous.h"
#include "math_const.h"
#include "math_extra.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using MathConst::DEG2RAD;
using MathConst::RAD2DEG;

namespace GL = GranularLiquid;

// the event records of the force pass, in the layout the event engine reads
static constexpr int EVENT_SIZE = BridgeEventEngine::EVENT_SIZE;
static constexpr double RUPTURE = BridgeEventEngine::RUPTURE;
static constexpr double FORMATION = BridgeEventEngine::FORMATION;
enum { NBRIDGES, VBRIDGES, NFORMED, NRUPTURED, NCLIPPED, NOUTSIDE, NRELEASED, NEXTRA };

// exact tables cover V up to this multiple of the larger radius cubed (the solver's checked
// range); beyond, the closed-form laws take over and the bridge is counted in output 6
static constexpr double TABLE_MAX_REDUCED_VOLUME = 0.05;
static constexpr double TABLE_VOLUME_DECADES = 4.0;
static constexpr double TABLE_HEADROOM = 2.0;
static constexpr double RADIUS_TOLERANCE = 1.0e-9;
static constexpr double BIG_RADIUS = 1.0e300;
static constexpr char HISTORY_FIX_ID[] = "NEIGH_HISTORY_GRANULAR_LIQUID";

/* ---------------------------------------------------------------------- */

PairGranularLiquid::PairGranularLiquid(LAMMPS *lmp) :
    PairGranular(lmp), params(nullptr), wetting(nullptr), granular_history(0),
    max_liquid_type(nullptr), id_guard(nullptr), ledger(nullptr), events_fix(nullptr),
    id_events(nullptr), nclipped_run_start(0.0), surface_liquid(lmp, *this),
    event_engine(lmp, *this), attribution(nullptr), nmax_attribution(0), fast_contact_enabled(true),
    fast_contact_pending(true), any_viscous(false), any_wet(true)
{
  cite_granular_liquid(lmp);

  // LAMMPS' pair granular never initializes its global cutoff: after read_restart without
  // a new pair_style it would be 0 and no pair would ever be found
  cutoff_global = -1.0;
  newton_pair_now = 1;

  restartinfo = 1;
  comm_reverse = 1;
  nextra = NEXTRA;
  pvector = new double[nextra];
  for (int m = 0; m < nextra; ++m) pvector[m] = 0.0;

  // The internal fixes get fixed IDs, not IDs numbered by the pair instance as PairGranular's:
  // the restart file names the history fix by its ID, and the count of pair styles created
  // in the process (an earlier pair_style, "clear", a second LAMMPS instance in Python)
  // differs between the writer and the reader, which then silently lost every bridge.
  // Unique, since one granular/liquid exists at a time (Force deletes the old pair style
  // first; no hybrid).
  if (modify->get_fix_by_id(HISTORY_FIX_ID))
    error->all(FLERR,
               "Pair style granular/liquid: only one instance at a time (not as a sub-style of "
               "pair_style hybrid)");
  modify->delete_fix(id_dummy);
  delete[] id_dummy;
  delete[] id_history;
  id_dummy = utils::strdup(std::string(HISTORY_FIX_ID) + "_DUMMY");
  id_history = utils::strdup(HISTORY_FIX_ID);
  // the restart guard must come before the history fix, which takes the dummy's place
  id_guard = utils::strdup("LIQUID_RESTART_GUARD");
  modify->add_fix(fmt::format("{} all LIQUID_RESTART_GUARD", id_guard));
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(fmt::format("{} all DUMMY", id_dummy)));
  // moves bridge events between the ranks that hold the two particles
  id_events = utils::strdup("LIQUID_BRIDGE_EVENTS");
  events_fix = dynamic_cast<FixLiquidBridgeEvents *>(
      modify->add_fix(fmt::format("{} all LIQUID_BRIDGE_EVENTS", id_events)));
}

/* ---------------------------------------------------------------------- */

PairGranularLiquid::~PairGranularLiquid()
{
  // replaced by another pair style: its bridges' liquid is gone, say how much and book it
  const char *cmd = lmp->input ? lmp->input->command : nullptr;
  if (cmd && strcmp(cmd, "pair_style") == 0 && fix_history && fix_history->get_npartner()) {
    GL::CompensatedSum held;
    for (int i = 0; i < atom->nlocal; ++i) held.add(departing_liquid(i));
    double parts[2] = {held.sum, held.compensation}, parts_all[2];
    MPI_Allreduce(parts, parts_all, 2, MPI_DOUBLE, MPI_SUM, world);
    const double lost = parts_all[0] + parts_all[1];
    if (lost > 0.0) {
      auto *ledger = FixLiquidLedger::find(lmp, true);
      if (ledger && comm->me == 0) ledger->book(FixLiquidLedger::REMOVED, lost);
      if (comm->me == 0)
        error->warning(FLERR,
                       "Pair style granular/liquid: replaced while its bridges held liquid "
                       "volume {:.10g}: that liquid is removed from the system (booked as "
                       "removed by compute liquid/budget)",
                       lost);
    }
  }
  delete[] pvector;
  if (modify->get_fix_by_id(id_guard)) modify->delete_fix(id_guard);
  delete[] id_guard;
  if (modify->get_fix_by_id(id_events)) modify->delete_fix(id_events);
  delete[] id_events;
  memory->sfree(params);
  delete[] wetting;
  delete[] max_liquid_type;
  memory->destroy(attribution);
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::allocate_liquid()
{
  if (params) return;
  const int n = atom->ntypes;
  params = (BridgeParams **) memory->smalloc((n + 1) * sizeof(BridgeParams *) +
                                                 (n + 1) * (n + 1) * sizeof(BridgeParams),
                                             "pair:liquid_params");
  auto *block = reinterpret_cast<BridgeParams *>(params + (n + 1));
  for (int i = 0; i <= n; ++i) params[i] = block + i * (n + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) params[i][j] = BridgeParams{};
  wetting = new int[n + 1];
  max_liquid_type = new double[n + 1];
  for (int i = 0; i <= n; ++i) {
    wetting[i] = BridgeParams::WETTING_DEFAULT;
    max_liquid_type[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   pair_style granular/liquid [cutoff]
------------------------------------------------------------------------- */

void PairGranularLiquid::settings(int narg, char **arg)
{
  // fast_contact yes|no may follow the optional cutoff
  fast_contact_enabled = true;
  if (narg >= 2 && strcmp(arg[narg - 2], "fast_contact") == 0) {
    fast_contact_enabled = utils::logical(FLERR, arg[narg - 1], false, lmp) != 0;
    narg -= 2;
  }
  if (narg > 1)
    error->all(FLERR,
               "Pair style granular/liquid: takes at most a global neighbor cutoff and "
               "fast_contact yes/no, got {} other arguments",
               narg);
  if (narg == 1 && !(utils::numeric(FLERR, arg[0], false, lmp) > 0.0))
    error->all(FLERR, 1,
               "Pair style granular/liquid: the global cutoff must be > 0 and cover the "
               "contact distance of every type pair plus the rupture distance of its "
               "bridges, got {}; leave it out to let the pair style size it",
               arg[0]);
  PairGranular::settings(narg, arg);
}

/* ----------------------------------------------------------------------
   pair_coeff I J <granular model ...> liquid <law> keyword value ...
   or ... liquid none
------------------------------------------------------------------------- */

void PairGranularLiquid::coeff(int narg, char **arg)
{
  int iliquid = -1;
  for (int iarg = 2; iarg < narg; ++iarg)
    if (strcmp(arg[iarg], "liquid") == 0) iliquid = iarg;
  if (iliquid < 0)
    error->all(FLERR,
               "Pair style granular/liquid: pair_coeff needs the liquid sub-model: "
               "add 'liquid <law> surface_tension <gamma> contact_angle <theta>' or "
               "'liquid none'");

  // the dry contact law is parsed by pair_style granular
  PairGranular::coeff(iliquid, arg);
  allocate_liquid();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  parse_liquid(narg, arg, iliquid, ilo, ihi, jlo, jhi);
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::parse_liquid(int narg, char **arg, int iarg, int ilo, int ihi, int jlo,
                                      int jhi)
{
  BridgeParams bp;
  int nangles;
  parse_liquid_settings(lmp, "Pair style granular/liquid: pair_coeff", narg, arg, iarg, bp,
                        nangles);
  const int wetting_one = bp.wetting;
  // wetting applies to the like pairs I I of the line; a line with none would ignore it
  if (wetting_one != BridgeParams::WETTING_DEFAULT && (std::max(ilo, jlo) > std::min(ihi, jhi)))
    error->all(FLERR,
               "Pair style granular/liquid: pair_coeff {} {}: wetting (film or lattice) is a "
               "property of one particle "
               "type: give it in pair_coeff I I for that type",
               arg[0], arg[1]);

  for (int i = ilo; i <= ihi; ++i) {
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      if (i == j && nangles == 2)
        error->all(FLERR,
                   "Pair style granular/liquid: pair_coeff liquid: two contact angles are for "
                   "unlike types I J; "
                   "pair_coeff {} {} sets like types and takes one contact_angle",
                   arg[0], arg[1]);
      params[i][j] = bp;
      params[j][i] = bp;
      std::swap(params[j][i].theta_i, params[j][i].theta_j);
    }
    if (wetting_one != BridgeParams::WETTING_DEFAULT && i >= jlo && i <= jhi)
      wetting[i] = wetting_one;
  }
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::init_style()
{
  auto *avec = AtomVecSphereLiquid::require(lmp, "Pair style granular/liquid:");
  surface_liquid.init(avec);
  const int npoints = surface_liquid.lattice_points();
  newton_pair_now = force->newton_pair;
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style granular/liquid: requires ghost atoms store velocity: use "
               "comm_modify vel yes");
  if (heat_flag) error->all(FLERR, "Pair style granular/liquid: does not support heat models");
  if (force->pair != this)
    error->all(FLERR,
               "Pair style granular/liquid: cannot be a sub-style of pair_style {}: the "
               "liquid computes and wall fixes find the bridges only in the pair style itself",
               force->pair_style);
  for (int t = 1; t <= atom->ntypes; ++t)
    if (wetting && wetting[t] == BridgeParams::WETTING_LATTICE && npoints <= 1)
      error->all(FLERR,
                 "Pair style granular/liquid: type {} asks for wetting lattice, but atom_style "
                 "sphere/liquid {} has no lattice: use N > 1 lattice points or wetting film",
                 t, npoints);
  if (!params) error->all(FLERR, "Pair style granular/liquid: no pair_coeff given");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR,
               "Pair style granular/liquid: requires an atom map: use atom_modify map "
               "array (or hash)");

  // the orientation of lattice particles must follow their rotation
  bool lattice_types = false;
  for (int t = 1; t <= atom->ntypes; ++t)
    if (uses_lattice(t)) lattice_types = true;
  if (lattice_types && modify->get_fix_by_style("^nve/bpm/sphere").empty() && comm->me == 0)
    error->warning(FLERR,
                   "Pair style granular/liquid: no fix nve/bpm/sphere integrates the "
                   "particle orientations; the surface liquid will not turn with the "
                   "particles");

  // as LAMMPS PairGranular::init_style() (LAMMPS 4 Jul 2026), up to the radii per type:
  // history layout, neighbor request, history fix, fix freeze and fix rigid; it cannot be
  // called since the history gets the bridge values and its fix the pair style's own ID.
  // History layout: the dry contact model's values (shared by all models, as in pair
  // granular), then the liquid given to the bridge by the lower and the higher atom ID
  int size_max[NSUBMODELS] = {0};
  extra_svector = 0;
  for (int n = 0; n < nmodels; n++) {
    GranularModel *model = models_list[n];
    if (model->nondefault_history_transfer)
      error->all(FLERR,
                 "Pair style granular/liquid: does not support the sub-model of types "
                 "with non-default history transfer (e.g. mdr)");
    if (model->normal_model->name == "dmt")
      error->all(FLERR,
                 "Pair style granular/liquid: does not support normal model dmt: its adhesion "
                 "would act on top of the capillary bridge; use hertz/material or hertz");
    if (model->beyond_contact)
      error->all(FLERR,
                 "Pair style granular/liquid: needs a dry normal model that acts only "
                 "in contact (e.g. hertz/material), not {}",
                 model->normal_model->name);
    int nsvector_total = 0;
    for (int i = 0; i < NSUBMODELS; i++) {
      nsvector_total += model->sub_models[i]->nsvector;
      size_max[i] = std::max(size_max[i], model->sub_models[i]->size_history);
    }
    extra_svector = std::max(extra_svector, nsvector_total);
  }
  granular_history = 0;
  for (int i = 0; i < NSUBMODELS; i++) granular_history += size_max[i];
  for (int n = 0; n < nmodels; n++) {
    int next_index = 0;
    for (int i = 0; i < NSUBMODELS; i++) {
      models_list[n]->sub_models[i]->history_index = next_index;
      next_index += size_max[i];
    }
  }
  size_history = granular_history + LIQUID_SLOTS;
  use_history = 1;
  beyond_contact = 1;
  nondefault_history_transfer = 1;

  // svector: the 12 values of pair granular, its sub-model extras, bridge volume and force
  single_extra = 12 + extra_svector + 2;
  delete[] svector;
  svector = new double[single_extra];

  neighbor->add_request(this, NeighConst::REQ_HISTORY);
  fast_contact_pending = true;

  if (fix_history == nullptr) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        id_dummy, fmt::format("{} all NEIGH_HISTORY {}", id_history, size_history), 1));
    fix_history->pair = this;
  } else {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->get_fix_by_id(id_history));
    if (!fix_history)
      error->all(FLERR, "Pair style granular/liquid: could not find its fix neigh history {}",
                 id_history);
  }

  auto fixlist = modify->get_fix_by_style("^freeze");
  if (fixlist.size() > 1)
    error->all(FLERR, "Pair style granular/liquid: only one fix freeze command at a time allowed");
  freeze_group_bit = fixlist.empty() ? 0 : fixlist.front()->groupbit;

  fix_rigid = nullptr;
  for (const auto &ifix : modify->get_fix_list()) {
    if (ifix->rigid_flag) {
      if (fix_rigid)
        error->all(FLERR,
                   "Pair style granular/liquid: only one fix rigid command at a time allowed");
      fix_rigid = ifix;
    }
  }

  // largest radius and largest liquid load per type, for the neighbor cutoff
  const int ntypes = atom->ntypes;
  std::vector<double> rad_dynamic(ntypes + 1, 0.0), rad_frozen(ntypes + 1, 0.0);
  std::vector<double> liquid_one(ntypes + 1, 0.0);
  std::vector<double> rad_min(ntypes + 1, BIG_RADIUS);
  // for the liquid wall fixes' tables: the largest radius of the atoms present (no fix pour)
  // and the largest surface liquid of one atom (no bridge shares)
  std::vector<double> rad_atoms(ntypes + 1, 0.0), surface_one(ntypes + 1, 0.0);
  for (auto &ifix : modify->get_fix_by_style("^pour|^deposit")) {
    for (int t = 1; t <= ntypes; t++) {
      int itype = t;
      double maxrad = *((double *) ifix->extract("radius", itype));
      if (maxrad > 0.0) rad_dynamic[t] = std::max(rad_dynamic[t], maxrad);
    }
  }
  double **liquid = avec->get_liquid();
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rad_min[t] = std::min(rad_min[t], atom->radius[i]);
    if (atom->mask[i] & freeze_group_bit)
      rad_frozen[t] = std::max(rad_frozen[t], atom->radius[i]);
    else
      rad_dynamic[t] = std::max(rad_dynamic[t], atom->radius[i]);
    // what the particle holds, and gets back when its bridges rupture
    double sum = departing_liquid(i);
    double surface = 0.0;
    for (int k = 0; k < npoints; ++k) {
      sum += liquid[i][k];
      surface += liquid[i][k];
    }
    liquid_one[t] = std::max(liquid_one[t], sum);
    rad_atoms[t] = std::max(rad_atoms[t], atom->radius[i]);
    surface_one[t] = std::max(surface_one[t], surface);
  }
  MPI_Allreduce(&rad_dynamic[1], &maxrad_dynamic[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&rad_frozen[1], &maxrad_frozen[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  // the three per-type maxima of the liquid in one collective
  std::vector<double> maxima(3 * ntypes), maxima_all(3 * ntypes);
  std::copy(&liquid_one[1], &liquid_one[1] + ntypes, maxima.begin());
  std::copy(&rad_atoms[1], &rad_atoms[1] + ntypes, maxima.begin() + ntypes);
  std::copy(&surface_one[1], &surface_one[1] + ntypes, maxima.begin() + 2 * ntypes);
  MPI_Allreduce(maxima.data(), maxima_all.data(), 3 * ntypes, MPI_DOUBLE, MPI_MAX, world);
  std::copy(maxima_all.begin(), maxima_all.begin() + ntypes, &max_liquid_type[1]);
  maxrad_atoms_type.assign(ntypes + 1, 0.0);
  max_surface_liquid_type.assign(ntypes + 1, 0.0);
  std::copy(maxima_all.begin() + ntypes, maxima_all.begin() + 2 * ntypes, &maxrad_atoms_type[1]);
  std::copy(maxima_all.begin() + 2 * ntypes, maxima_all.end(), &max_surface_liquid_type[1]);
  ledger = FixLiquidLedger::find(lmp, true);
  events_fix = dynamic_cast<FixLiquidBridgeEvents *>(modify->get_fix_by_id(id_events));
  if (!ledger || !events_fix)
    error->all(FLERR,
               "Pair style granular/liquid: its internal fixes LIQUID_LEDGER and {} "
               "were deleted",
               id_events);
  nclipped_run_start = ledger->total(FixLiquidLedger::BRIDGES_CLIPPED);
  minrad_type.assign(ntypes + 1, 0.0);
  MPI_Allreduce(&rad_min[1], &minrad_type[1], ntypes, MPI_DOUBLE, MPI_MIN, world);

  // tables that no style used in the last run are dropped (the pair's own are still held
  // here, so an unchanged table is kept); init_one() sets the laws again
  table_cache.prune();
  laws.assign(static_cast<size_t>(ntypes + 1) * (ntypes + 1), GL::BridgeLawProvider());
}

/* ---------------------------------------------------------------------- */

double PairGranularLiquid::init_one(int i, int j)
{
  double cutoff = PairGranular::init_one(i, j);

  BridgeParams &bp = params[i][j];
  // mixed entries (set 2) are mixed again: their I I or J J may have changed since
  if (bp.set != 1) {
    const BridgeParams &pi = params[i][i], &pj = params[j][j];
    if (!pi.set || !pj.set)
      error->all(FLERR,
                 "Pair style granular/liquid: no liquid sub-model for types {} {}: "
                 "give pair_coeff {} {} ... liquid ... (or liquid none)",
                 i, j, i, j);
    const std::string differences = pi.law_differences(pj);
    if (!differences.empty())
      error->all(FLERR,
                 "Pair style granular/liquid: the liquid sub-models of types {} and {} "
                 "differ in {}; set pair_coeff {} {} explicitly",
                 i, j, differences, i, j);
    // unlike types keep both contact angles: no averaging at this point
    bp = pi;
    bp.set = 2;
    bp.theta_i = pi.theta_i;
    bp.theta_j = pj.theta_i;
    bp.drop_mode = pi.drop_mode;
    bp.max_volume = (pi.max_volume > 0.0 && pj.max_volume > 0.0)
        ? std::max(pi.max_volume, pj.max_volume)
        : -1.0;
  }
  params[j][i] = bp;
  std::swap(params[j][i].theta_i, params[j][i].theta_j);

  // the neighbor list must hold every pair until its bridge can rupture: extend the dry
  // cutoff by the rupture distance of the largest bridge these types can form.
  // Liquid moves between types: any particle may come to hold the largest initial load;
  // a film gives the cap's share of it
  double max_load = 0.0;
  for (int t = 1; t <= atom->ntypes; ++t) max_load = std::max(max_load, max_liquid_type[t]);
  const double ri = std::max(maxrad_dynamic[i], maxrad_frozen[i]);
  const double rj = std::max(maxrad_dynamic[j], maxrad_frozen[j]);
  const double given_cutoff = (cutoff_type[i][j] >= 0.0) ? cutoff_type[i][j] : cutoff_global;
  if (given_cutoff >= 0.0 && given_cutoff < ri + rj)
    error->all(FLERR,
               "Pair style granular/liquid: the cutoff {} of types {} {} is shorter than their "
               "contact distance {} (sum of the largest radii): these particles would pass "
               "through each other",
               given_cutoff, i, j, ri + rj);
  if (!bp.wet || !(ri > 0.0) || !(rj > 0.0)) {
    configure_laws(i, j, ri, rj, 0.0);
    return cutoff;
  }
  double vmax = bp.max_volume;
  if (vmax <= 0.0) {
    // a film gives the cap's share of its load; on a lattice all of it may sit in the cap
    const double fi = GL::shi_mccarthy_fraction(ri, rj), fj = GL::shi_mccarthy_fraction(rj, ri);
    const double share_i = uses_lattice(i) ? 1.0 : fi;
    const double share_j = uses_lattice(j) ? 1.0 : fj;
    vmax = (share_i + share_j) * max_load;
  }

  if (bp.uses_tables()) {
    for (int t : {i, j})
      if (minrad_type[t] < (1.0 - RADIUS_TOLERANCE) * std::max(maxrad_dynamic[t], maxrad_frozen[t]))
        error->all(FLERR,
                   "Pair style granular/liquid: the exact Young-Laplace tables need one radius "
                   "per atom type, but type {} has radii from {} to {}",
                   t, minrad_type[t], std::max(maxrad_dynamic[t], maxrad_frozen[t]));
  }
  configure_laws(i, j, ri, rj, vmax);

  if (vmax > 0.0 && cutoff_type[i][j] < 0.0 && cutoff_global < 0.0) {
    double reach =
        GL::rupture_distance(bp.law_options().rupture_law, vmax, ri, rj, bp.theta_i, bp.theta_j);
    reach = std::max(reach, rupture_distance(i, j, vmax, ri, rj));
    cutoff = ri + rj + reach;
  }
  return cutoff;
}

/* ----------------------------------------------------------------------
   end of a run: bridges ruptured early at the neighbor cutoff are reported (the counter is
   summed over the ranks: not in a time step); the next run sizes its cutoff from the liquid
   present then
------------------------------------------------------------------------- */

void PairGranularLiquid::report_clipped_bridges()
{
  if (!ledger) return;
  const double nclipped = ledger->total(FixLiquidLedger::BRIDGES_CLIPPED);
  const double clipped = nclipped - nclipped_run_start;
  nclipped_run_start = nclipped;
  if (clipped > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair style granular/liquid: {:.0f} bridges ruptured at the neighbor cutoff "
                   "before their rupture distance in this run (output 5 of compute pair); the "
                   "next run sizes the cutoff from the liquid present then, or give a larger "
                   "cutoff or max_volume",
                   clipped);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the rows (volumes) of a new exact table are solved by the ranks in turn, row k by rank
   k % nprocs, and summed over the ranks (the other ranks' rows are zero: the sum is exact):
   one collective at set-up that divides the build time by the number of ranks, up to the
   number of rows; every rank calls it for the same tables in the same order
------------------------------------------------------------------------- */

GL::BridgeTable::RowDistributor PairGranularLiquid::table_row_distributor() const
{
  const MPI_Comm comm_world = world;
  const int me = comm->me, nprocs = comm->nprocs;
  return [comm_world, me, nprocs](int nrows, int row_size,
                                  const std::function<void(int, double *)> &solve, double *rows) {
    std::vector<double> mine(static_cast<size_t>(nrows) * row_size, 0.0);
    for (int k = me; k < nrows; k += nprocs) {
      double *row = mine.data() + static_cast<size_t>(k) * row_size;
      // a throw would leave the other ranks waiting below: an unsolved row (all zero) makes
      // every rank report the same failure instead
      try {
        solve(k, row);
      } catch (std::exception &) {
        std::fill(row, row + row_size, 0.0);
      }
    }
    MPI_Allreduce(mine.data(), rows, nrows * row_size, MPI_DOUBLE, MPI_SUM, comm_world);
  };
}

/* ----------------------------------------------------------------------
   the bridge laws of type pairs (i, j) and (j, i), i <= j, with the exact Young-Laplace table
   of the pair where configured (built for (i, j), shared through the table cache)
------------------------------------------------------------------------- */

void PairGranularLiquid::configure_laws(int i, int j, double ri, double rj, double vmax)
{
  const size_t n = atom->ntypes + 1;
  for (int order = 0; order < (i == j ? 1 : 2); ++order) {
    const int a = order ? j : i, b = order ? i : j;
    const BridgeParams &bp = params[a][b];
    const bool neck = bp.transfer_rule == BridgeParams::TRANSFER_NECK;
    laws[a * n + b].configure(GL::BridgeGeometry::SPHERES, bp.law_options(),
                              bp.force_law == BridgeParams::FORCE_YOUNG_LAPLACE,
                              bp.rupture_law == BridgeParams::RUPTURE_EXACT, neck,
                              neck ? GL::TransferRule::RADIUS_CUBED
                                   : static_cast<GL::TransferRule>(bp.transfer_rule),
                              bp.theta_i, bp.theta_j, bp.surface_tension);
    laws[a * n + b].clear_table();
  }
  const BridgeParams &bp = params[i][j];
  if (!bp.wet || !bp.uses_tables()) return;

  const double rbig = std::max(ri, rj);
  // headroom: the largest bridge must lie inside the table, not on its last node
  const double vtop =
      std::min(TABLE_HEADROOM * vmax, TABLE_MAX_REDUCED_VOLUME * rbig * rbig * rbig);
  if (!(vtop > 0.0)) return;
  GL::BridgeTableKey key;
  key.geometry = GL::BridgeGeometry::SPHERES;
  key.ri = ri;
  key.rj = rj;
  key.theta_i = bp.theta_i;
  key.theta_j = bp.theta_j;
  key.surface_tension = bp.surface_tension;
  key.volume_max = vtop;
  key.volume_min = vtop * std::pow(10.0, -TABLE_VOLUME_DECADES);
  const GL::BridgeTableCache::Entry entry = table_cache.acquire(key, table_row_distributor());
  if (!entry.table) {
    // documented fallback: the closed-form laws, the split by particle volume
    if (entry.built_now && comm->me == 0)
      error->warning(FLERR,
                     "Pair style granular/liquid: no exact Young-Laplace table for types {} {} "
                     "(radii {} {}, contact angles {} {} deg, volumes {} to {}): {}; "
                     "these types use the Mikami force and rupture laws and the split by "
                     "particle volume instead",
                     i, j, ri, rj, bp.theta_i * RAD2DEG, bp.theta_j * RAD2DEG, key.volume_min,
                     key.volume_max, entry.error);
    return;
  }
  laws[i * n + j].set_table(entry.table, false);
  if (i != j) laws[j * n + i].set_table(entry.table, true);
  if (entry.built_now && comm->me == 0)
    utils::logmesg(lmp,
                   "  granular/liquid: Young-Laplace table for types {} {}: volumes {:.4g} "
                   "to {:.4g}, built in {:.2f} s\n",
                   i, j, key.volume_min, key.volume_max, entry.table->build_seconds());
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::compute(int eflag, int vflag)
{
  const bool history_update = update->setupflag == 0;
  for (int n = 0; n < nmodels; n++) models_list[n]->history_update = history_update;

  ev_init(eflag, vflag);
  if (fast_contact_pending) choose_fast_contact();

  // as LAMMPS PairGranular::compute() (LAMMPS 4 Jul 2026): effective masses of rigid bodies
  if (fix_rigid && neighbor->ago == 0) {
    int tmp;
    int *body = (int *) fix_rigid->extract("body", tmp);
    auto *mass_body = (double *) fix_rigid->extract("masstotal", tmp);
    if (atom->nmax > nmax) {
      memory->destroy(mass_rigid);
      nmax = atom->nmax;
      memory->create(mass_rigid, nmax, "pair:mass_rigid");
    }
    for (int i = 0; i < atom->nlocal; i++)
      mass_rigid[i] = (body[i] >= 0) ? mass_body[body[i]] : 0.0;
    comm->forward_comm(this);
  }

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  // one pass over the candidates: the forces of every pair and, in a step (not during setup,
  // so that run 0 and the first step of a run agree), the bridge events that the master
  // copies find. The force of a pair does not depend on the events of other pairs: a bridge
  // that ruptures now exerts no force in this step (every copy sees that itself), and a new
  // contact gets the force of its new bridge once the events are applied, below
  if (!history_update || neighbor->ago == 0 || candidate_start.size() != (size_t) inum + 1)
    find_candidates();
  const int *candidates = candidate_jj.data();
  if (history_update) {
    events_fix->clear(EVENT_SIZE);
    new_contacts.clear();
  }

  ForcePass pass;
  pass.history_update = history_update;
  // the counts of pvector: compute pair reads them only in steps that tally energy (it
  // stops with an error otherwise), so the other steps need not count
  pass.tally_bridges = eflag_global != 0;
  pass.viscous_pairs = any_viscous;
  const bool viscous_pairs = any_viscous;
  // the inlined common case needs the atoms' own masses and a step's history update
  const bool common_case_allowed = history_update && !fix_rigid;
  const double dt = update->dt;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const BridgeParams *params_i = params[itype];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    // held in registers: the stores to f and torque below would make the compiler reload them
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], radi = radius[i];
    const double mass_i = rmass[i];
    const tagint tag_i = tag[i];
    const bool frozen_i = (mask[i] & freeze_group_bit) != 0;

    const int cend = candidate_start[ii + 1];
    for (int c = candidate_start[ii]; c < cend; c++) {
      // many candidates are apart and unbridged: dismiss them before the history and the
      // granular model are touched (a bridge always has its touch flag set), in a loop of
      // their own (the compiler then keeps its values in registers)
      int jj, j;
      double delx, dely, delz, radsum, rsq;
      bool apart;
      for (;; c++) {
        jj = candidates[2 * c];
        j = candidates[2 * c + 1] & NEIGHMASK;
        const double *xj = x[j];
        delx = xi - xj[0];
        dely = yi - xj[1];
        delz = zi - xj[2];
        radsum = radi + radius[j];
        rsq = delx * delx + dely * dely + delz * delz;
        apart = rsq >= radsum * radsum;
        if (!apart || touch[jj] || c + 1 == cend) break;
      }
      if (apart && !touch[jj]) continue;
      const int jtype = type[j];
      const int model_index = types_indices[itype][jtype];
      double *history = &allhistory[size_history * jj];
      const double *liq = history + granular_history;
      const bool bridged = liq[SLOT_LO] + liq[SLOT_HI] > 0.0;
      // the common case inlined: touching now and in the last step (no bridge event) with an
      // inlined dry law, with or without the bridge's lubrication force; everything else in
      // compute_general_pair()
      if (!common_case_allowed || apart || !touch[jj] || !model_is_fast[model_index]) {
        compute_general_pair(pass, ii, c, delx, dely, delz, rsq, radsum, apart);
        continue;
      }
      const double factor_lj = special_lj[sbmask(candidates[2 * c + 1])];
      const double mj = rmass[j];
      double meff = mass_i * mj / (mass_i + mj);
      if (frozen_i) meff = mj;
      if (mask[j] & freeze_group_bit) meff = mass_i;
      double dx[3] = {delx, dely, delz};
      GranularLiquid::FastContactInput in;
      in.dx = dx;
      in.r = sqrt(rsq);
      in.radi = radi;
      in.radj = radius[j];
      in.radsum = radsum;
      in.reff = radi * radius[j] / radsum;
      in.vi = v[i];
      in.vj = v[j];
      in.omegai = omega[i];
      in.omegaj = omega[j];
      in.meff = meff;
      in.dt = dt;
      in.history_update = true;
      in.history = history;
      in.viscous = viscous_pairs && bridged && params_i[jtype].viscosity > 0.0;
      if (in.viscous) {
        // the bridge's lubrication force joins the dry law's forces and torques
        const BridgeParams &bp = params_i[jtype];
        double *cache = history + granular_history + SLOT_VISC_NORMAL;
        viscous_coefficients(bp, 0.0, liq[SLOT_LO] + liq[SLOT_HI], radi, radius[j], cache,
                             in.visc_normal, in.visc_tangential);
        if (!bp.viscous_overlap) in.visc_normal = 0.0;
      }
      GranularLiquid::FastContactResult fast;
      GranularLiquid::fast_contact_forces<true>(fast_laws[model_index], in, fast);
      double fpair[3] = {fast.forces[0], fast.forces[1], fast.forces[2]};
      for (int d = 0; d < 3; ++d) torque[i][d] += factor_lj * fast.torque_i[d];
      if (newton_pair || j < nlocal)
        for (int d = 0; d < 3; ++d) torque[j][d] += factor_lj * fast.torque_j[d];
      if (bridged) {
        // the capillary force at contact, attractive along the line of centres
        const double rinv = 1.0 / in.r;
        const double fcap = liq[SLOT_FORCE_CONTACT];
        const double unit[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
        for (int d = 0; d < 3; ++d) fpair[d] -= fcap * unit[d];
        const double sign = (tag_i < tag[j]) ? -rinv : rinv;
        double *n_lo_hi = history + granular_history + SLOT_NX;
        for (int d = 0; d < 3; ++d) n_lo_hi[d] = sign * dx[d];
        if (pass.tally_bridges && is_master_copy(i, j)) {
          pass.nbridges += 1.0;
          pass.vbridges += liq[SLOT_LO] + liq[SLOT_HI];
          if (liq[SLOT_OUTSIDE] > 0.0) pass.noutside += 1.0;
        }
      }
      apply_pair_force(i, j, factor_lj, fpair, dx);
    }
  }

  if (history_update) {
    // on one rank, a step without events has nothing to move or apply (most steps); with
    // several, another rank may have found one for an atom of this rank
    if ((comm->nprocs > 1 && any_wet) || !events_fix->atoms_with_records().empty())
      event_engine.process_events();
    // the new contacts that got a bridge just now: its force in this step (in contact: the
    // capillary force at contact and the viscous force with the film at min_gap)
    for (size_t m = 0; m < new_contacts.size(); m += 2) {
      const int ii = new_contacts[m], jj = new_contacts[m + 1];
      const int i = ilist[ii];
      int j = firstneigh[i][jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      double *history = &firsthistory[i][size_history * jj];
      double *liq = history + granular_history;
      const double vbridge = liq[SLOT_LO] + liq[SLOT_HI];
      if (!(vbridge > 0.0)) continue;
      const BridgeParams &bp = params[type[i]][type[j]];
      double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rinv = 1.0 / sqrt(MathExtra::lensq3(dx));
      const double unit[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
      double fpair[3];
      for (int d = 0; d < 3; ++d) fpair[d] = -liq[SLOT_FORCE_CONTACT] * unit[d];
      if (bp.viscosity > 0.0)
        add_viscous_force(bp, i, j, radius[i], radius[j], unit, 0.0,
                          radius[i] + radius[j] - 1.0 / rinv, vbridge, liq + SLOT_VISC_NORMAL,
                          fpair, torque[i], (newton_pair || j < nlocal) ? torque[j] : nullptr,
                          factor_lj, !bp.viscous_overlap);
      const double sign = (tag[i] < tag[j]) ? -rinv : rinv;
      for (int d = 0; d < 3; ++d) liq[SLOT_NX + d] = sign * dx[d];
      if (pass.tally_bridges && is_master_copy(i, j)) {
        pass.nbridges += 1.0;
        pass.vbridges += vbridge;
        if (liq[SLOT_OUTSIDE] > 0.0) pass.noutside += 1.0;
      }
      apply_pair_force(i, j, factor_lj, fpair, dx);
    }
  }

  // pvector is summed over ranks by compute pair: every value is this rank's part
  if (pass.tally_bridges) {
    pvector[NBRIDGES] = pass.nbridges;
    pvector[VBRIDGES] = pass.vbridges;
    pvector[NOUTSIDE] = pass.noutside;
  }
  pvector[NFORMED] = ledger->local(FixLiquidLedger::BRIDGES_FORMED);
  pvector[NRUPTURED] = ledger->local(FixLiquidLedger::BRIDGES_RUPTURED);
  pvector[NCLIPPED] = ledger->local(FixLiquidLedger::BRIDGES_CLIPPED);
  pvector[NRELEASED] = event_engine.released();
}

/* ----------------------------------------------------------------------
   one candidate pair of the force pass, in every case that the inlined common case of
   compute() does not cover: bridge events (formation, rupture), bridges of apart pairs, the
   generic GranularModel, lubrication forces, rigid bodies, the setup's force computation.
   A function of its own, so that the compiler keeps the common case's values in registers
   (ii, c): the atom's index in the neighbor list and the candidate; del, rsq, radsum and
   apart as the caller found them
------------------------------------------------------------------------- */

void PairGranularLiquid::compute_general_pair(ForcePass &pass, int ii, int c, double delx,
                                              double dely, double delz, double rsq, double radsum,
                                              bool apart)
{
  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;
  const int *candidates = candidate_jj.data();

  const int i = list->ilist[ii];
  const int itype = type[i];
  const BridgeParams *params_i = params[itype];
  int *touch = fix_history->firstflag[i];
  double *allhistory = fix_history->firstvalue[i];
  const double radi = radius[i];
  const int jj = candidates[2 * c];
  const int j = candidates[2 * c + 1] & NEIGHMASK;

  const double factor_lj = special_lj[sbmask(candidates[2 * c + 1])];
  double *history = &allhistory[size_history * jj];
  const double *liq = history + granular_history;
  const double vbridge = liq[0] + liq[1];
  const bool bridged = vbridge > 0.0;
  // every setup computes the bridge's lubrication coefficients afresh (settings or radii
  // may have changed), whichever path then uses them
  if (!pass.history_update && bridged && params_i[type[j]].viscosity > 0.0)
    history[granular_history + SLOT_VISC_NORMAL] = 0.0;
  if (apart && !bridged) {
    touch[jj] = 0;
    for (int k = 0; k < granular_history; ++k) history[k] = 0.0;
    return;
  }
  // events: touching and already touching in the last step neither forms nor ruptures
  if (pass.history_update && (apart || !touch[jj]) && params_i[type[j]].wet) {
    if (!apart && !bridged) {
      // a new contact: its bridge forms in the events below (decided by the master copy)
      new_contacts.push_back(ii);
      new_contacts.push_back(jj);
      if (is_master_copy(i, j)) {
        const bool i_is_lo = tag[i] < tag[j];
        attach_event(FORMATION, i, j, sqrt(rsq), delx, dely, delz, radius[i_is_lo ? i : j],
                     radius[i_is_lo ? j : i]);
      }
    } else if (apart) {
      const double r = sqrt(rsq);
      const double gap = r - radsum;
      const double s_rupture = liq[SLOT_RUPTURE];
      const double s_cutoff = sqrt(cutsq[itype][type[j]]) - radsum;
      if (gap >= s_rupture || gap >= s_cutoff) {
        if (is_master_copy(i, j)) {
          const double v_lo = liq[SLOT_SHARE_LO];
          // a bridge that outlives the neighbor cutoff is ruptured at the cutoff: counted
          const double clipped = (gap < s_rupture) ? 1.0 : 0.0;
          attach_event(RUPTURE + 2.0 * clipped, i, j, r, delx, dely, delz, v_lo, vbridge - v_lo);
        }
        // ruptured: no force in this step; the event clears the history of every copy
        return;
      }
    }
  }
  const int jtype = type[j];
  const int model_index = types_indices[itype][jtype];
  GranularModel *model = models_list[model_index];

  const bool fast_law = model_is_fast[model_index] != 0;
  bool contact = !apart;    // the test of the normal models the fast path covers
  if (!fast_law) {
    model->xi = x[i];
    model->xj = x[j];
    model->radi = radius[i];
    model->radj = radius[j];
    model->i = i;
    model->j = j;
    model->itype = itype;
    model->jtype = jtype;
    model->touch = touch[jj];
    contact = model->check_contact();
  }

  double fpair[3] = {0.0, 0.0, 0.0};
  double dx[3];
  double rinv;
  // the inlined law's result; viscous_done: it holds the bridge's viscous force too
  GranularLiquid::FastContactResult fast;
  bool viscous_done = false;
  // the dry contact: as LAMMPS PairGranular::compute() (LAMMPS 4 Jul 2026), effective mass,
  // model call, torques and forces, with the inlined law where chosen
  if (contact) {
    // during setup a new contact is not marked, so that its bridge forms in the first step
    if (pass.history_update || bridged) touch[jj] = 1;
    double mi = rmass[i], mj = rmass[j];
    if (fix_rigid) {
      if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
      if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
    }
    double meff = mi * mj / (mi + mj);
    if (mask[i] & freeze_group_bit) meff = mj;
    if (mask[j] & freeze_group_bit) meff = mi;
    // the torques in locals, copied from either path: a pointer to one or the other
    // would keep the inlined law's results in memory
    double torque_on_i[3], torque_on_j[3];
    if (fast_law) {
      // the same law inlined (granular_fast_contact.h): no virtual calls, no copies
      dx[0] = delx;
      dx[1] = dely;
      dx[2] = delz;
      GranularLiquid::FastContactInput in;
      in.dx = dx;
      in.r = sqrt(rsq);
      in.radi = radius[i];
      in.radj = radius[j];
      in.radsum = radsum;
      in.reff = radius[i] * radius[j] / radsum;
      in.vi = v[i];
      in.vj = v[j];
      in.omegai = omega[i];
      in.omegaj = omega[j];
      in.meff = meff;
      in.dt = model->dt;
      in.history_update = pass.history_update;
      in.history = history;
      in.viscous = pass.viscous_pairs && bridged && params_i[jtype].viscosity > 0.0;
      if (in.viscous) {
        // the bridge's lubrication force joins the dry law's forces and torques
        const BridgeParams &bp = params_i[jtype];
        double *cache = history + granular_history + SLOT_VISC_NORMAL;
        viscous_coefficients(bp, 0.0, vbridge, radi, radius[j], cache, in.visc_normal,
                             in.visc_tangential);
        if (!bp.viscous_overlap) in.visc_normal = 0.0;
        viscous_done = true;
      }
      GranularLiquid::fast_contact_forces<true>(fast_laws[model_index], in, fast);
      for (int d = 0; d < 3; ++d) fpair[d] = fast.forces[d];
      rinv = 1.0 / in.r;
      for (int d = 0; d < 3; ++d) {
        torque_on_i[d] = fast.torque_i[d];
        torque_on_j[d] = fast.torque_j[d];
      }
    } else {
      model->meff = meff;
      model->vi = v[i];
      model->vj = v[j];
      model->omegai = omega[i];
      model->omegaj = omega[j];
      model->history = history;
      model->calculate_forces();
      for (int d = 0; d < 3; ++d) {
        fpair[d] = model->forces[d];
        dx[d] = model->dx[d];
      }
      rinv = model->rinv;
      for (int d = 0; d < 3; ++d) {
        torque_on_i[d] = model->torquesi[d];
        torque_on_j[d] = model->torquesj[d];
      }
    }
    for (int d = 0; d < 3; ++d) torque[i][d] += factor_lj * torque_on_i[d];
    if (newton_pair || j < nlocal)
      for (int d = 0; d < 3; ++d) torque[j][d] += factor_lj * torque_on_j[d];
  } else {
    // apart: the dry law does not act, its history starts afresh at the next contact
    for (int k = 0; k < granular_history; ++k) history[k] = 0.0;
    if (!bridged) {
      touch[jj] = 0;
      return;
    }
    touch[jj] = 1;
    for (int d = 0; d < 3; ++d) dx[d] = x[i][d] - x[j][d];
    rinv = 1.0 / sqrt(MathExtra::lensq3(dx));
  }

  if (bridged) {
    const BridgeParams &bp = params_i[jtype];
    const double gap = contact ? 0.0 : 1.0 / rinv - radius[i] - radius[j];
    bool outside = liq[SLOT_OUTSIDE] > 0.0;
    const double fcap = contact
        ? liq[SLOT_FORCE_CONTACT]
        : capillary_force(itype, jtype, gap, vbridge, radius[i], radius[j], outside);
    // attractive, along the line of centres (unit: from j to i, shared with the viscous
    // force)
    const double unit[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
    for (int d = 0; d < 3; ++d) fpair[d] -= fcap * unit[d];
    if (bp.viscosity > 0.0 && !viscous_done) {
      double *cache = history + granular_history + SLOT_VISC_NORMAL;
      add_viscous_force(bp, i, j, radi, radius[j], unit, gap, contact ? radsum - 1.0 / rinv : 0.0,
                        vbridge, cache, fpair, torque[i],
                        (newton_pair || j < nlocal) ? torque[j] : nullptr, factor_lj,
                        contact && !bp.viscous_overlap);
    }
    // where the partner is, should it leave the simulation before the next step
    const double sign = (tag[i] < tag[j]) ? -rinv : rinv;
    double *n_lo_hi = history + granular_history + SLOT_NX;
    for (int d = 0; d < 3; ++d) n_lo_hi[d] = sign * dx[d];
    if (pass.tally_bridges && is_master_copy(i, j)) {
      pass.nbridges += 1.0;
      pass.vbridges += vbridge;
      if (outside) pass.noutside += 1.0;
    }
  }

  apply_pair_force(i, j, factor_lj, fpair, dx);
}

/* ----------------------------------------------------------------------
   per granular model: the inlined dry law if its sub-models are exactly those it covers
   (granular_fast_contact_choice.h), else LAMMPS's GranularModel; reported once in the log.
   With it, the run's flags of the force loop: any_viscous, any_wet
------------------------------------------------------------------------- */

void PairGranularLiquid::choose_fast_contact()
{
  fast_contact_pending = false;
  any_viscous = false;
  any_wet = false;
  model_is_fast.assign(nmodels, 0);
  fast_laws.assign(nmodels, GranularLiquid::FastContactLaw());
  std::string report = "  granular/liquid dry contact law:\n";
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      const int n = types_indices[i][j];
      std::string choice;
      const bool fast = GranularFastContact::choose_and_report(
          models_list[n], fast_contact_enabled, "fast_contact no", fast_laws[n], choice);
      model_is_fast[n] = fast ? 1 : 0;
      if (params[i][j].viscosity > 0.0) any_viscous = true;
      if (params[i][j].wet || params[j][i].wet) any_wet = true;
      report += fmt::format("    types {} {} {}\n", i, j, choice);
    }
  }
  GranularFastContact::log_if_changed(lmp, report, fast_contact_report);
}

/* ----------------------------------------------------------------------
   an event record of the pair i, j at distance r (del = x_i - x_j) for the owners of both
   particles: kind, the IDs, the direction from the lower to the higher ID, a_lo and a_hi
   (radii at formation, shares at rupture) and the types
------------------------------------------------------------------------- */

void PairGranularLiquid::attach_event(double kind, int i, int j, double r, double delx, double dely,
                                      double delz, double a_lo, double a_hi)
{
  tagint *tag = atom->tag;
  int *type = atom->type;
  const bool i_is_lo = tag[i] < tag[j];
  const int lo = i_is_lo ? i : j, hi = i_is_lo ? j : i;
  const double sign = (i_is_lo ? -1.0 : 1.0) / r;
  const double rec[EVENT_SIZE] = {
      kind, ubuf(tag[lo]).d,   ubuf(tag[hi]).d,  sign * delx, sign * dely, sign * delz, a_lo,
      a_hi, (double) type[lo], (double) type[hi]};
  events_fix->attach(i, rec);
  events_fix->attach(j, rec);
}

/* ----------------------------------------------------------------------
   lubrication coefficients of the bridge of a pair: F_n = c_n dh/dt along n, F_t = -c_t v_t
   (liquid_viscous.h). While the gap is at most min_gap (the film held there, in contact too)
   both depend only on the bridge and the settings: computed once and kept in cache (normal,
   > 0 once computed, and tangential)
------------------------------------------------------------------------- */

inline void PairGranularLiquid::viscous_coefficients(const BridgeParams &bp, double gap,
                                                     double volume, double ri, double rj,
                                                     double *cache, double &c_normal,
                                                     double &c_tangential) const
{
  if (gap <= bp.min_gap) {
    // (viscosity > 0 and a bridge volume > 0 make the normal coefficient > 0)
    if (!(cache[0] > 0.0)) {
      const GL::ViscousOptions options = bp.viscous_options();
      cache[0] =
          GL::viscous_normal_force(options, 0.0, 1.0, volume, bp.viscosity, bp.min_gap, ri, rj);
      cache[1] = GL::viscous_tangential_coefficient(options, 0.0, bp.viscosity, bp.min_gap, ri, rj);
    }
    c_normal = cache[0];
    c_tangential = cache[1];
  } else {
    const GL::ViscousOptions options = bp.viscous_options();
    c_normal =
        GL::viscous_normal_force(options, gap, 1.0, volume, bp.viscosity, bp.min_gap, ri, rj);
    c_tangential =
        GL::viscous_tangential_coefficient(options, gap, bp.viscosity, bp.min_gap, ri, rj);
  }
}

/* ----------------------------------------------------------------------
   viscous force of the bridge of pair i, j where the inlined dry law does not carry it
   (apart, or the generic law in contact; unit = (x_i - x_j) / r, gap = surface gap, or 0 in
   contact): the normal lubrication force opposing dh/dt and the tangential one opposing the
   slip of the surfaces at the contact point, added to the force on i, with their torques;
   lever arms to the contact point, R - delta/2 (the dry law's, R apart); skip_normal:
   without the normal part (in overlap with viscous_overlap no)
------------------------------------------------------------------------- */

inline void PairGranularLiquid::add_viscous_force(const BridgeParams &bp, int i, int j, double ri,
                                                  double rj, const double *unit, double gap,
                                                  double delta, double volume, double *cache,
                                                  double *fpair, double *torque_i, double *torque_j,
                                                  double factor_lj, bool skip_normal) const
{
  const double n[3] = {-unit[0], -unit[1], -unit[2]};    // from i to j
  double cn, ct;
  viscous_coefficients(bp, gap, volume, ri, rj, cache, cn, ct);
  if (skip_normal) cn = 0.0;
  // velocity of i's surface relative to j's at the contact point: v_i - v_j + (ri w_i +
  // rj w_j) x n, its normal part vn = v_rel . n = -dh/dt (the rotation adds nothing along
  // n) and its tangential part v_t
  const double *vi = atom->v[i], *vj = atom->v[j];
  const double *wi = atom->omega[i], *wj = atom->omega[j];
  const double w[3] = {ri * wi[0] + rj * wj[0], ri * wi[1] + rj * wj[1], ri * wi[2] + rj * wj[2]};
  const double vrel[3] = {vi[0] - vj[0] + w[1] * n[2] - w[2] * n[1],
                          vi[1] - vj[1] + w[2] * n[0] - w[0] * n[2],
                          vi[2] - vj[2] + w[0] * n[1] - w[1] * n[0]};
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  double vt[3];
  for (int d = 0; d < 3; ++d) vt[d] = vrel[d] - vn * n[d];
  // F = c_n dh/dt n - c_t v_t = -c_n vn n - c_t v_t; torques arm n x F = -c_t arm n x v_t
  const double fn = -cn * vn;
  const double f[3] = {fn * n[0] - ct * vt[0], fn * n[1] - ct * vt[1], fn * n[2] - ct * vt[2]};
  const double nxv[3] = {n[1] * vt[2] - n[2] * vt[1], n[2] * vt[0] - n[0] * vt[2],
                         n[0] * vt[1] - n[1] * vt[0]};
  const double si = -ct * factor_lj * (ri - 0.5 * delta), sj = -ct * factor_lj * (rj - 0.5 * delta);
  for (int d = 0; d < 3; ++d) {
    fpair[d] += f[d];
    torque_i[d] += si * nxv[d];
  }
  if (torque_j)
    for (int d = 0; d < 3; ++d) torque_j[d] += sj * nxv[d];
}

/* ----------------------------------------------------------------------
   pairs that can touch or be bridged before the next neighbor list rebuild (see header)
------------------------------------------------------------------------- */

void PairGranularLiquid::find_candidates()
{
  double **x = atom->x;
  double *radius = atom->radius;
  double *special_lj = force->special_lj;
  const double skin = neighbor->skin;
  const int inum = list->inum;
  candidate_start.resize(inum + 1);
  candidate_jj.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = list->ilist[ii];
    const int *touch = fix_history->firstflag[i];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    candidate_start[ii] = (int) candidate_jj.size() / 2;
    for (int jj = 0; jj < jnum; jj++) {
      if (special_lj[sbmask(jlist[jj])] == 0.0) continue;
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double reach = radius[i] + radius[j] + skin;
      if (touch[jj] || dx * dx + dy * dy + dz * dz < reach * reach)
        candidate_jj.insert(candidate_jj.end(), {jj, jlist[jj]});
    }
  }
  candidate_start[inum] = (int) candidate_jj.size() / 2;
}

/* ----------------------------------------------------------------------
   the values of a bridge that stay fixed while its volume does (liquid slots liq of the
   pair i, j): capillary force in contact, rupture distance, table coverage, the split at
   rupture; they depend only on the two contributions, the types and the radii, so that
   every copy of the bridge gets the same
------------------------------------------------------------------------- */

void PairGranularLiquid::set_bridge_constants(int i, int j, bool i_is_lo, double *liq) const
{
  int *type = atom->type;
  double *radius = atom->radius;
  const int itype = type[i], jtype = type[j];
  const double ri = radius[i], rj = radius[j];
  const double vbridge = liq[SLOT_LO] + liq[SLOT_HI];
  bool outside = false;
  liq[SLOT_FORCE_CONTACT] = capillary_force(itype, jtype, 0.0, vbridge, ri, rj, outside);
  liq[SLOT_RUPTURE] = rupture_distance(itype, jtype, vbridge, ri, rj);
  liq[SLOT_OUTSIDE] = outside ? 1.0 : 0.0;
  // the split at rupture depends only on the volume and the particles
  const int jlo = i_is_lo ? i : j, jhi = i_is_lo ? j : i;
  double v_lo, v_hi;
  split(type[jlo], type[jhi], vbridge, radius[jlo], radius[jhi], liq[SLOT_LO], liq[SLOT_HI], v_lo,
        v_hi);
  liq[SLOT_SHARE_LO] = v_lo;
}

/* ----------------------------------------------------------------------
   drying of the bridges with a particle of the group (fix liquid/evaporate bridges yes):
   every copy of a bridge loses the same volume, from its volume, types and radii only
   (liquid_evaporation.h), shared by its two sides in proportion to what they hold; the
   fixed values follow the new volume; a bridge that dries up is gone (its contact stays).
   Returns the volume removed from the master copies of this rank
------------------------------------------------------------------------- */

double PairGranularLiquid::evaporate_bridges(int groupbit, double rate, double dt)
{
  if (!list || !fix_history || !fix_history->firstvalue) return 0.0;
  const int ntypes = atom->ntypes;
  surface_tables.resize(static_cast<size_t>(ntypes + 1) * (ntypes + 1));
  int *mask = atom->mask;
  int *type = atom->type;
  tagint *tag = atom->tag;
  double *radius = atom->radius;
  GL::CompensatedSum removed;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int jnum = list->numneigh[i];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *liq = &fix_history->firstvalue[i][size_history * jj + granular_history];
      const double lo = liq[SLOT_LO], hi = liq[SLOT_HI];
      const double vbridge = lo + hi;
      if (!(vbridge > 0.0)) continue;
      if (!(mask[i] & groupbit) && !(mask[j] & groupbit)) continue;
      const BridgeParams &bp = params[type[i]][type[j]];
      // the same for both orders of the pair: the mean angle, the Derjaguin radius
      const double theta = 0.5 * (bp.theta_i + bp.theta_j);
      const GL::BridgeSurfaceTable &table = GL::BridgeSurfaceTable::of_angle(
          surface_tables[static_cast<size_t>(type[i]) * (ntypes + 1) + type[j]], theta);
      const double area =
          table.free_area(vbridge, GL::bridge_equivalent_radius(radius[i], radius[j]));
      const double loss = GL::bridge_evaporation_loss(vbridge, area, rate, dt);
      if (!(loss > 0.0)) continue;
      double new_lo = 0.0, new_hi = 0.0;
      if (loss < vbridge) {
        const double kept = (vbridge - loss) / vbridge;
        new_lo = lo * kept;
        new_hi = hi * kept;
      }
      liq[SLOT_LO] = new_lo;
      liq[SLOT_HI] = new_hi;
      liq[SLOT_VISC_NORMAL] = 0.0;
      if (new_lo + new_hi > 0.0) set_bridge_constants(i, j, tag[i] < tag[j], liq);
      if (is_master_copy(i, j)) {
        removed.add(lo - new_lo);
        removed.add(hi - new_hi);
      }
    }
  }
  return removed.value();
}

/* ----------------------------------------------------------------------
   history transfer between the two atoms of a pair: the dry model's values change sign,
   the bridge liquid (given by lower / higher ID, a symmetric quantity) does not
------------------------------------------------------------------------- */

void PairGranularLiquid::transfer_history(double *source, double *target, int, int)
{
  for (int k = 0; k < granular_history; ++k) target[k] = -source[k];
  for (int k = granular_history; k < size_history; ++k) target[k] = source[k];
}

/* ----------------------------------------------------------------------
   called by the write_restart command after it migrated atoms: the neighbor list of the
   last run no longer matches the atom indices, rebuild it and the per-pair history from
   the per-atom history (which migrated with the atoms), as the setup of a run does
------------------------------------------------------------------------- */

void PairGranularLiquid::rebuild_history_after_migration()
{
  if (!fix_history || !list || neighbor->lastcall < 0) return;
  candidate_start.clear();
  if (neighbor->style) neighbor->setup_bins();
  neighbor->build(1);
  fix_history->post_neighbor();
}

/* ---------------------------------------------------------------------- */

double PairGranularLiquid::liquid_held()
{
  GL::CompensatedSum local;
  if (list && fix_history && fix_history->firstvalue) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = list->firstneigh[i][jj] & NEIGHMASK;
        if (!is_master_copy(i, j)) continue;
        const double *liq = &fix_history->firstvalue[i][size_history * jj + granular_history];
        local.add(liq[SLOT_LO]);
        local.add(liq[SLOT_HI]);
      }
    }
  }
  double parts[2] = {local.sum, local.compensation}, parts_all[2];
  MPI_Allreduce(parts, parts_all, 2, MPI_DOUBLE, MPI_SUM, world);
  return parts_all[0] + parts_all[1];
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::attribute_liquid(double *per_atom, Attribution how)
{
  if (how == ATTRIBUTE_NONE || !list || !fix_history || !fix_history->firstvalue) return;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  if (nall > nmax_attribution) {
    memory->destroy(attribution);
    nmax_attribution = atom->nmax;
    memory->create(attribution, nmax_attribution, "pair:attribution");
  }
  for (int i = 0; i < nall; ++i) attribution[i] = 0.0;

  tagint *tag = atom->tag;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double *liq = &fix_history->firstvalue[i][size_history * jj + granular_history];
      const double vbridge = liq[0] + liq[1];
      if (!(vbridge > 0.0)) continue;
      const bool i_is_lo = tag[i] < tag[j];
      double share_i, share_j;
      if (how == ATTRIBUTE_HALF) {
        share_i = share_j = 0.5 * vbridge;
      } else {
        share_i = i_is_lo ? liq[0] : liq[1];
        share_j = i_is_lo ? liq[1] : liq[0];
      }
      // newton off: a pair with a ghost is held by both owners, each credits its own atom
      attribution[i] += share_i;
      if (newton_pair || j < nlocal) attribution[j] += share_j;
    }
  }
  if (newton_pair) comm->reverse_comm(this);
  for (int i = 0; i < nlocal; ++i) per_atom[i] += attribution[i];
}

/* ----------------------------------------------------------------------
   owned atom i's shares of the bridges in its per-atom history (current after the history
   fix's pre_exchange(), i.e. at every exchange and between runs)
------------------------------------------------------------------------- */

double PairGranularLiquid::departing_liquid(int i)
{
  if (!fix_history || !fix_history->get_npartner()) return 0.0;
  const int np = fix_history->get_npartner()[i];
  const tagint *partner = fix_history->get_partner()[i];
  const double *values = fix_history->get_valuepartner()[i];
  const int dnum = fix_history->get_dnum();
  double own = 0.0;
  for (int m = 0; m < np; ++m) {
    const double *liq = values + dnum * m + granular_history;
    const double vbridge = liq[SLOT_LO] + liq[SLOT_HI];
    if (!(vbridge > 0.0)) continue;
    own += (atom->tag[i] < partner[m]) ? liq[SLOT_SHARE_LO] : vbridge - liq[SLOT_SHARE_LO];
  }
  return own;
}

/* ---------------------------------------------------------------------- */

int PairGranularLiquid::pack_reverse_comm(int n, int first, double *buf)
{
  for (int m = 0; m < n; ++m) buf[m] = attribution[first + m];
  return n;
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::unpack_reverse_comm(int n, int *list_in, double *buf)
{
  for (int m = 0; m < n; ++m) attribution[list_in[m]] += buf[m];
}

/* ---------------------------------------------------------------------- */

double PairGranularLiquid::single(int i, int j, int itype, int jtype, double rsq,
                                  double factor_coul, double factor_lj, double &fforce)
{
  PairGranular::single(i, j, itype, jtype, rsq, factor_coul, factor_lj, fforce);
  svector[single_extra - 2] = svector[single_extra - 1] = 0.0;
  if (factor_lj == 0.0 || !fix_history || !fix_history->firstvalue) return 0.0;

  const int jnum = list->numneigh[i];
  int *jlist = list->firstneigh[i];
  int found = -1;
  for (int jj = 0; jj < jnum; jj++)
    if ((jlist[jj] & NEIGHMASK) == j) found = jj;
  if (found < 0) return 0.0;
  const double *liq = &fix_history->firstvalue[i][size_history * found + granular_history];
  const double vbridge = liq[0] + liq[1];
  if (!(vbridge > 0.0)) return 0.0;

  const double r = sqrt(rsq);
  const double gap = std::max(0.0, r - atom->radius[i] - atom->radius[j]);
  bool outside = false;
  const double fcap =
      capillary_force(itype, jtype, gap, vbridge, atom->radius[i], atom->radius[j], outside);
  fforce -= factor_lj * fcap / r;
  svector[single_extra - 2] = vbridge;
  svector[single_extra - 1] = fcap;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::write_restart(FILE *fp)
{
  PairGranular::write_restart(fp);
  // typed fields behind a header (version, number of int and double fields per type pair)
  const int header[3] = {BridgeParams::RESTART_VERSION, BridgeParams::RESTART_INTS,
                         BridgeParams::RESTART_DOUBLES};
  fwrite(header, sizeof(int), 3, fp);
  int ints[BridgeParams::RESTART_INTS];
  double doubles[BridgeParams::RESTART_DOUBLES];
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    fwrite(&wetting[i], sizeof(int), 1, fp);
    for (int j = 1; j <= n; j++) {
      params[i][j].pack_restart(ints, doubles);
      fwrite(ints, sizeof(int), BridgeParams::RESTART_INTS, fp);
      fwrite(doubles, sizeof(double), BridgeParams::RESTART_DOUBLES, fp);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairGranularLiquid::read_restart(FILE *fp)
{
  PairGranular::read_restart(fp);
  allocate_liquid();
  int header[3] = {0, 0, 0};
  if (comm->me == 0) utils::sfread(FLERR, header, sizeof(int), 3, fp, nullptr, error);
  MPI_Bcast(header, 3, MPI_INT, 0, world);
  if (header[0] != BridgeParams::RESTART_VERSION || header[1] != BridgeParams::RESTART_INTS ||
      header[2] != BridgeParams::RESTART_DOUBLES)
    error->all(FLERR, Error::NOLASTLINE,
               "Pair style granular/liquid: the restart file holds liquid settings of "
               "version {} ({} int and {} double fields per type pair); this build reads "
               "only version {} ({} and {}): write the restart file with this build",
               header[0], header[1], header[2], BridgeParams::RESTART_VERSION,
               BridgeParams::RESTART_INTS, BridgeParams::RESTART_DOUBLES);
  const int n = atom->ntypes;
  std::vector<int> ints(n * BridgeParams::RESTART_INTS);
  std::vector<double> doubles(n * BridgeParams::RESTART_DOUBLES);
  for (int i = 1; i <= n; i++) {
    if (comm->me == 0) {
      utils::sfread(FLERR, &wetting[i], sizeof(int), 1, fp, nullptr, error);
      for (int j = 0; j < n; j++) {
        utils::sfread(FLERR, &ints[j * BridgeParams::RESTART_INTS], sizeof(int),
                      BridgeParams::RESTART_INTS, fp, nullptr, error);
        utils::sfread(FLERR, &doubles[j * BridgeParams::RESTART_DOUBLES], sizeof(double),
                      BridgeParams::RESTART_DOUBLES, fp, nullptr, error);
      }
    }
    MPI_Bcast(&wetting[i], 1, MPI_INT, 0, world);
    MPI_Bcast(ints.data(), (int) ints.size(), MPI_INT, 0, world);
    MPI_Bcast(doubles.data(), (int) doubles.size(), MPI_DOUBLE, 0, world);
    for (int j = 1; j <= n; j++)
      params[i][j].unpack_restart(&ints[(j - 1) * BridgeParams::RESTART_INTS],
                                  &doubles[(j - 1) * BridgeParams::RESTART_DOUBLES]);
  }
  // mixed pairs are mixed again at init, with the settings of their types
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++)
      if (params[i][j].set == 2) params[i][j].set = 0;
}

/* ---------------------------------------------------------------------- */

double PairGranularLiquid::memory_usage()
{
  double bytes = PairGranular::memory_usage();
  bytes += (double) nmax_attribution * sizeof(double);
  bytes += event_engine.memory_usage();
  return bytes;
}
