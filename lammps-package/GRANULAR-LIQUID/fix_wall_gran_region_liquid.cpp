/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Liquid bridges between particles and region walls (fixed, moving or
   rotating regions, unions of regions): fix wall/gran/region plus the liquid
   bridge of fix wall/gran/liquid, per region contact.

   Contacts are searched up to twice the rupture distance of the atom's
   largest bridge, so a rupture is seen with the current geometry. A bridged
   contact that the region no longer reports (the atom left the region, the
   wall face disappeared) is never dropped silently: it ruptures with its last
   direction, and its liquid goes back as for any rupture.
------------------------------------------------------------------------- */

#include "fix_wall_gran_region_liquid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "liquid_sum.h"
#include "math_extra.h"
#include "memory.h"
#include "neighbor.h"
#include "region.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

static constexpr double SEARCH_FACTOR = 2.0;    // contact search: radius + 2 S_c(largest bridge)

/* ---------------------------------------------------------------------- */

FixWallGranRegionLiquid::FixWallGranRegionLiquid(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranRegion(
        lmp, WallLiquidBridges::liquid_start(lmp, "wall/gran/region/liquid", narg, arg), arg),
    nclipped(0.0)
{
  const int iliquid = WallLiquidBridges::liquid_start(lmp, "wall/gran/region/liquid", narg, arg);
  liquid.parse(lmp, "Fix wall/gran/region/liquid:", narg, arg, iliquid);
  cite_granular_liquid(lmp);

  vector_flag = 1;
  size_vector = WallLiquidBridges::NOUTPUT;
  global_freq = 1;
  extvector = 0;

  // the liquid slots follow the dry model's history of every region contact
  dry_history = model->size_history;
  size_history = dry_history + WallLiquidBridges::NSLOTS;
  use_history = restart_peratom = 1;
  memory->destroy(ncontact);
  memory->destroy(walls);
  memory->destroy(history_many);
  ncontact = nullptr;
  walls = nullptr;
  history_many = nullptr;
  FixWallGranRegion::grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) ncontact[i] = 0;
}

/* ---------------------------------------------------------------------- */

void FixWallGranRegionLiquid::init()
{
  FixWallGranRegion::init();
  liquid.init(lmp, "wall/gran/region/liquid", model->beyond_contact != 0,
              model->normal_model->name);
  liquid.choose_fast_contact(lmp, model, "wall/gran/region/liquid");
}

/* ---------------------------------------------------------------------- */

void FixWallGranRegionLiquid::remove_slot(int i, int slot)
{
  const int last = ncontact[i] - 1;
  for (int m = 0; m < size_history; m++) history_many[i][slot][m] = history_many[i][last][m];
  walls[i][slot] = walls[i][last];
  ncontact[i]--;
}

/* ----------------------------------------------------------------------
   region contacts of owned atom i; matches them to the stored contacts
   (contact_slot[ic] = history slot); with find_events, bridges whose contact
   vanished rupture and formations / ruptures of found contacts are recorded,
   otherwise (setup) vanished bridges are kept for the next step
------------------------------------------------------------------------- */

int FixWallGranRegionLiquid::find_contacts(int i, bool find_events)
{
  double **x = atom->x;
  const double radius = atom->radius[i];
  const int type = atom->type[i];
  const double tag = (double) atom->tag[i];

  double search = radius;
  if (liquid.wet()) {
    for (int m = 0; m < ncontact[i]; m++) {
      const double volume = history_many[i][m][dry_history + WallLiquidBridges::SLOT_VOLUME];
      if (volume > 0.0)
        search = std::max(search,
                          radius + SEARCH_FACTOR * liquid.rupture_distance(volume, radius, type));
    }
  }
  const int nc = region_map.contacts(region, x[i], search);
  if (nc > tmax)
    error->one(FLERR, "Fix wall/gran/region/liquid: too many contacts for one particle");

  // stored contacts the region no longer reports
  int m = 0;
  while (m < ncontact[i]) {
    bool found = false;
    for (int ic = 0; ic < nc; ic++)
      if (region->contact[ic].iwall == walls[i][m]) found = true;
    if (found) {
      m++;
      continue;
    }
    double *liq = history_many[i][m] + dry_history;
    if (liq[WallLiquidBridges::SLOT_VOLUME] > 0.0) {
      if (!find_events) {
        m++;
        continue;
      }
      liquid.add_rupture(tag, walls[i][m], liq[WallLiquidBridges::SLOT_VOLUME],
                         liq + WallLiquidBridges::SLOT_NX);
      nclipped += 1.0;
    }
    remove_slot(i, m);
  }

  // reported contacts: known ones keep their history, new ones start from zero
  contact_slot.assign(nc, -1);
  for (int ic = 0; ic < nc; ic++) {
    const int iwall = region->contact[ic].iwall;
    for (m = 0; m < ncontact[i]; m++)
      if (walls[i][m] == iwall) contact_slot[ic] = m;
    if (contact_slot[ic] >= 0) continue;
    if (ncontact[i] >= tmax)
      error->one(FLERR, "Fix wall/gran/region/liquid: too many contacts for one particle");
    m = ncontact[i]++;
    walls[i][m] = iwall;
    for (int k = 0; k < size_history; k++) history_many[i][m][k] = 0.0;
    contact_slot[ic] = m;
  }

  if (!find_events || !liquid.wet()) return nc;
  for (int ic = 0; ic < nc; ic++) {
    const auto &c = region->contact[ic];
    double *history = history_many[i][contact_slot[ic]];
    double *liq = history + dry_history;
    const double gap = c.r - radius;
    const double n[3] = {-c.delx / c.r, -c.dely / c.r, -c.delz / c.r};
    const double volume = liq[WallLiquidBridges::SLOT_VOLUME];
    if (gap < 0.0 && liq[WallLiquidBridges::SLOT_TOUCH] == 0.0 && volume <= 0.0) {
      liquid.add_formation(tag, contact_slot[ic], n);
    } else if (gap >= 0.0 && volume > 0.0 && gap >= liquid.rupture_distance(volume, radius, type)) {
      liquid.add_rupture(tag, c.iwall, volume, n);
      for (int k = 0; k < size_history; k++) history[k] = 0.0;
    }
  }
  return nc;
}

/* ---------------------------------------------------------------------- */

void FixWallGranRegionLiquid::post_force(int /*vflag*/)
{
  history_update = update->setupflag ? 0 : 1;
  model->history_update = history_update;

  if (neighbor->ago == 0 && fix_rigid)
    WallLiquidBridges::update_rigid_masses(lmp, fix_rigid, mass_rigid, nmax,
                                           "wall/gran/region/liquid:mass_rigid");

  // current motion of the region; set_velocity() also moves prev to this step: once per step
  const int regiondynamic = region->dynamic_check();
  double vwall[3] = {0.0, 0.0, 0.0};
  double w0[3] = {0.0, 0.0, 0.0};
  if (regiondynamic) {
    region->prematch();
    region->set_velocity();
  }
  region_map.capture(region, domain);

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega_atom = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  // pass 1: bridges that form or rupture in this step (none during setup, as the pair style).
  // Its region contacts serve the force pass too: the events change only history values,
  // never the slots or the contacts (a contact found only with a new bridge's longer search
  // reach would get no force in this step anyway: it neither touches nor holds a bridge)
  const bool event_pass = liquid.wet() && history_update;
  if (event_pass) {
    step_contacts.clear();
    step_slots.clear();
    step_start.assign(nlocal + 1, 0);
    for (int i = 0; i < nlocal; i++) {
      step_start[i] = static_cast<int>(step_contacts.size());
      if (!(mask[i] & groupbit)) continue;
      const int nc = find_contacts(i, true);
      step_contacts.insert(step_contacts.end(), region->contact, region->contact + nc);
      step_slots.insert(step_slots.end(), contact_slot.begin(), contact_slot.begin() + nc);
    }
    step_start[nlocal] = static_cast<int>(step_contacts.size());
    liquid.process(lmp, [this](int i, int slot) {
      return history_many[i][slot] + dry_history;
    });
  }

  // every setup computes the viscous coefficients afresh, also of the bridges kept for the
  // next step whose contact the region does not report now
  if (!history_update && liquid.settings.viscosity > 0.0)
    for (int i = 0; i < nlocal; i++)
      for (int m = 0; m < ncontact[i]; m++)
        history_many[i][m][dry_history + WallLiquidBridges::SLOT_VISC_NORMAL] = 0.0;

  model->calculate_svector = 0;
  if (peratom_flag) {
    model->calculate_svector = 1;
    clear_stored_contacts();
  }
  model->omegaj = w0;

  // pass 2: forces
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    int nc;
    const int *slots;
    if (event_pass) {
      nc = step_start[i + 1] - step_start[i];
      // back into the region: velocity_contact() reads its contact list
      std::copy(step_contacts.begin() + step_start[i], step_contacts.begin() + step_start[i + 1],
                region->contact);
      slots = step_slots.data() + step_start[i];
    } else {
      nc = find_contacts(i, false);
      slots = contact_slot.data();
    }

    for (int ic = 0; ic < nc; ic++) {
      const auto &c = region->contact[ic];
      double *history = history_many[i][slots[ic]];
      // apart (the test of check_contact) and neither touching nor bridged in the last step:
      // its history is already clear and nothing acts
      if (c.r * c.r >= radius[i] * radius[i] &&
          history[dry_history + WallLiquidBridges::SLOT_TOUCH] == 0.0)
        continue;

      model->dx[0] = c.delx;
      model->dx[1] = c.dely;
      model->dx[2] = c.delz;
      model->radi = radius[i];
      model->radj = c.radius;
      model->r = c.r;
      model->i = i;
      model->j = ic;
      model->touch = history[dry_history + WallLiquidBridges::SLOT_TOUCH] != 0.0;
      model->history = history;
      const bool contact = model->check_contact();

      // the wall's velocity at the contact point: for the dry law in contact and for the
      // viscous force of a bridge also apart (else the last one set would be used)
      if (regiondynamic && (contact || liquid.settings.viscosity > 0.0))
        region->velocity_contact(vwall, x[i], ic);
      model->vj = vwall;
      const double meff = (fix_rigid && mass_rigid[i] > 0.0) ? mass_rigid[i] : rmass[i];
      double forces[3];
      if (!liquid.contact_forces(model, contact, history_update, dry_history, c.r, meff, v[i],
                                 omega_atom[i], torque[i], radius[i], type[i], forces))
        continue;
      MathExtra::add3(f[i], forces, f[i]);
      if (peratom_flag)
        WallLiquidBridges::store_contact(array_atom[i], x[i], model, radius[i], forces, contact);
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixWallGranRegionLiquid::compute_vector(int n)
{
  double nbridges = 0.0, vbridges = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < ncontact[i]; m++) {
      const double volume = history_many[i][m][dry_history + WallLiquidBridges::SLOT_VOLUME];
      if (volume > 0.0) {
        nbridges += 1.0;
        vbridges += volume;
      }
    }
  }
  return liquid.output(lmp, n, nbridges, vbridges);
}

/* ---------------------------------------------------------------------- */

double FixWallGranRegionLiquid::liquid_held()
{
  double local = (comm->me == 0) ? liquid.reservoir : 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < ncontact[i]; m++) {
      const double volume = history_many[i][m][dry_history + WallLiquidBridges::SLOT_VOLUME];
      if (volume > 0.0) local += volume;
    }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixWallGranRegionLiquid::attribute_liquid(double *per_atom, Attribution how)
{
  // a wall bridge belongs to its particle under every rule; the reservoir to nobody
  if (how == ATTRIBUTE_NONE) return;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < ncontact[i]; m++) {
      const double volume = history_many[i][m][dry_history + WallLiquidBridges::SLOT_VOLUME];
      if (volume > 0.0) per_atom[i] += volume;
    }
}

/* ----------------------------------------------------------------------
   a wall bridge has no partner to keep a share: it leaves with its particle
------------------------------------------------------------------------- */

double FixWallGranRegionLiquid::departing_liquid(int i)
{
  double volume = 0.0;
  for (int m = 0; m < ncontact[i]; m++)
    volume += std::max(0.0, history_many[i][m][dry_history + WallLiquidBridges::SLOT_VOLUME]);
  return volume;
}

/* ----------------------------------------------------------------------
   the liquid state, then the region's motion state of fix wall/gran/region
------------------------------------------------------------------------- */

void FixWallGranRegionLiquid::write_restart(FILE *fp)
{
  int region_size = 0;
  region->length_restart_string(region_size);
  if (comm->me == 0) {
    const int size = liquid.restart_size() + region_size;
    fwrite(&size, sizeof(int), 1, fp);
  }
  liquid.write_restart(lmp, fp);    // collective: the counters are summed over the ranks
  if (comm->me == 0) region->write_restart(fp);
}

/* ---------------------------------------------------------------------- */

void FixWallGranRegionLiquid::restart(char *buf)
{
  liquid.read_restart(lmp, buf, "wall/gran/region/liquid");
  FixWallGranRegion::restart(buf + liquid.restart_size());
}

/* ----------------------------------------------------------------------
   per-atom contacts from a restart file, whose record holds 2 + count (1 + values per
   contact) values, with the stored size checked against the file's version (version 2 had
   no viscous slots: they are cleared)
------------------------------------------------------------------------- */

void FixWallGranRegionLiquid::unpack_restart(int nlocal, int nth)
{
  // as LAMMPS FixWallGranRegion::unpack_restart() (LAMMPS 4 Jul 2026)
  double *extra = atom->extra[nlocal];
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[m]);
  const int n = static_cast<int>(extra[m++]);
  const int count = static_cast<int>(ubuf(extra[m++]).i);
  if (count < 0 || count > tmax || (count > 0 && (n - 2) % count != 0))
    error->one(FLERR, Error::NOLASTLINE,
               "Fix wall/gran/region/liquid: the restart file holds {} values for {} region "
               "contacts of an atom ({} at most): not a record of this fix",
               n, count, tmax);
  const int n_stored = (count > 0) ? (n - 2) / count - 1 : size_history;
  ncontact[nlocal] = count;
  for (int iwall = 0; iwall < count; iwall++) {
    walls[nlocal][iwall] = static_cast<int>(ubuf(extra[m++]).i);
    liquid.unpack_history(lmp, "wall/gran/region/liquid", extra + m, n_stored,
                          history_many[nlocal][iwall], dry_history);
    m += n_stored;
  }
}

/* ----------------------------------------------------------------------
   drying of the wall bridges of the particles of group bit groupbit_dry (fix
   liquid/evaporate bridges yes); volume removed on this rank
------------------------------------------------------------------------- */

double FixWallGranRegionLiquid::evaporate_bridges(int groupbit_dry, double rate, double dt)
{
  if (!liquid.wet()) return 0.0;
  int *mask = atom->mask;
  GranularLiquid::CompensatedSum removed;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit_dry)) continue;
    for (int m = 0; m < ncontact[i]; m++)
      removed.add(liquid.evaporate_bridge(history_many[i][m] + dry_history, atom->radius[i],
                                          atom->type[i], rate, dt));
  }
  return removed.value();
}
