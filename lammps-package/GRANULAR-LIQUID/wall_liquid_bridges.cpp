/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The liquid-bridge sub-model shared by the granular wall fixes with liquid
   (fix wall/gran/liquid, fix wall/gran/region/liquid): keywords, the
   sphere-plane laws and tables, the per-contact forces, the wall reservoir,
   and the events gathered from all ranks and applied in atom-ID order.
------------------------------------------------------------------------- */

#include "wall_liquid_bridges.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_wall.h"
#include "force.h"
#include "gran_sub_mod.h"
#include "granular_fast_contact_choice.h"
#include "granular_model.h"
#include "liquid_bridge_laws.h"
#include "liquid_bridge_table.h"
#include "liquid_bridge_volume.h"
#include "liquid_viscous.h"
#include "math_const.h"
#include "math_extra.h"
#include "memory.h"
#include "neighbor.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <tuple>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using MathConst::DEG2RAD;
using MathConst::MY_PI;
using MathConst::RAD2DEG;

namespace GL = GranularLiquid;

static constexpr double BIG = 1.0e20;
// event records: kind, tag, key (contact slot or wall id), volume, n (particle -> wall)
static constexpr int EVENT_SIZE = 7;
static constexpr int REPLY_SIZE = 3;      // tag, slot, volume given by the particle
static constexpr double RUPTURE = 0.0;    // ruptures are processed before formations
static constexpr double FORMATION = 1.0;
// exact sphere-plane tables: volumes up to 0.05 R^3 (the solver's checked range), four decades
static constexpr double WALL_TABLE_MAX_REDUCED_VOLUME = 0.05;
static constexpr double WALL_TABLE_RANGE = 1.0e-4;
static constexpr double TABLE_HEADROOM = 2.0;
static constexpr double WALL_RADIUS_TOLERANCE = 1.0e-9;
// as in pair granular/liquid: a lattice cap may hold 4x its share of a uniform load
static constexpr double WALL_LATTICE_HEADROOM = 4.0;

enum { XPLANE = 0, YPLANE = 1, ZPLANE = 2 };    // as fix wall/gran

/* ---------------------------------------------------------------------- */

int WallLiquidBridges::liquid_start(LAMMPS *lmp, const char *who, int narg, char **arg)
{
  // a region may be called "liquid": skip the argument of the region keyword
  int iliquid = -1;
  for (int iarg = 4; iarg < narg && iliquid < 0; ++iarg)
    if (strcmp(arg[iarg], "liquid") == 0 && strcmp(arg[iarg - 1], "region") != 0) iliquid = iarg;
  if (iliquid < 0)
    lmp->error->all(FLERR,
                    "Fix {}: needs the liquid sub-model after the wall arguments: add "
                    "'liquid <law> surface_tension <gamma> contact_angle <theta_wall>' "
                    "(or 'liquid none')",
                    who);
  for (int iarg = 4; iarg < iliquid; ++iarg)
    if (strcmp(arg[iarg], "heat") == 0)
      lmp->error->all(FLERR, iarg, "Fix {}: does not support heat models", who);

  // errors must come before the base class registers its callbacks: its destructor cannot
  // unregister them while the fix is not yet in the fix list
  WallLiquidBridges check;
  check.parse(lmp, std::string("Fix ") + who + ":", narg, arg, iliquid);
  return iliquid;
}

/* ----------------------------------------------------------------------
   liquid <law> surface_tension G contact_angle THETA_WALL [keywords of the pair style]
     [wall_cap_angle A] [wall_liquid none | keep SHARE]
------------------------------------------------------------------------- */

void WallLiquidBridges::parse(LAMMPS *lmp, const std::string &who, int narg, char **arg, int iarg)
{
  Error *error = lmp->error;
  wall_cap_angle = GL::DEFAULT_WALL_CAP_ANGLE;
  wall_liquid = WALL_LIQUID_NONE;
  wall_share = 0.0;
  reservoir = nformed = nruptured = 0.0;
  pair = nullptr;

  auto wall_keywords = [&](int i) -> int {
    const std::string kw = arg[i];
    if (kw == "transfer" || kw == "drop" || kw == "max_volume")
      error->all(FLERR, i,
                 "{} liquid: keyword {} does not apply to walls (a ruptured wall "
                 "bridge returns to the particle, see wall_liquid; drops follow the particle's "
                 "pair_coeff)",
                 who, kw);
    if (kw == "viscous_tangential")
      error->all(FLERR, i,
                 "{} liquid: keyword viscous_tangential does not apply to walls (both laws "
                 "reduce to Goldman, Cox & Brenner's sphere-plane coefficient there)",
                 who);
    if (kw == "wall_cap_angle") {
      if (i + 2 > narg) error->all(FLERR, "{} liquid wall_cap_angle: missing argument", who);
      const double degrees = utils::numeric(FLERR, arg[i + 1], false, lmp);
      if (!(degrees >= 0.0 && degrees <= 90.0))
        error->all(FLERR, i + 1, "{} liquid: wall_cap_angle must be in [0, 90] degrees, got {}",
                   who, arg[i + 1]);
      wall_cap_angle = degrees * DEG2RAD;
      return i + 2;
    }
    if (kw == "wall_liquid") {
      if (i + 2 > narg) error->all(FLERR, "{} liquid wall_liquid: missing argument", who);
      const std::string mode = arg[i + 1];
      if (mode == "none") {
        wall_liquid = WALL_LIQUID_NONE;
        wall_share = 0.0;
        return i + 2;
      }
      if (mode != "keep")
        error->all(FLERR, i + 1, "{} liquid wall_liquid: unknown value {}: expected none or keep",
                   who, mode);
      if (i + 3 > narg) error->all(FLERR, "{} liquid wall_liquid keep: missing the share", who);
      wall_liquid = WALL_LIQUID_KEEP;
      wall_share = utils::numeric(FLERR, arg[i + 2], false, lmp);
      if (!(wall_share >= 0.0 && wall_share < 1.0))
        error->all(FLERR, i + 2, "{} liquid wall_liquid keep: share must be in [0, 1), got {}", who,
                   arg[i + 2]);
      return i + 3;
    }
    return -1;
  };

  int nangles = 0;
  parse_liquid_settings(lmp, who, narg, arg, iarg, settings, nangles, wall_keywords);
  cos_wall_cap = cos(wall_cap_angle);

  if (!settings.wet) return;
  if (nangles != 1)
    error->all(FLERR,
               "{} liquid: give one contact_angle, the wall's; the particle's comes from "
               "pair_coeff of pair style granular/liquid",
               who);
  if (settings.wetting != LiquidBridgeSettings::WETTING_DEFAULT)
    error->all(FLERR,
               "{} liquid: wetting film/lattice is a particle property: set it in the "
               "pair_coeff of pair style granular/liquid",
               who);
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::init(LAMMPS *lmp, const std::string &who, bool dry_model_beyond_contact,
                             const std::string &normal_model)
{
  pair = dynamic_cast<PairGranularLiquid *>(lmp->force->pair);
  if (!pair)
    lmp->error->all(FLERR, Error::NOLASTLINE,
                    "Fix {}: requires pair style granular/liquid: it "
                    "provides the particles' contact angle and liquid storage",
                    who);
  if (normal_model == "dmt")
    lmp->error->all(FLERR, Error::NOLASTLINE,
                    "Fix {}: does not support normal model dmt: its adhesion would act on top "
                    "of the capillary bridge; use hertz/material or hertz",
                    who);
  if (dry_model_beyond_contact)
    lmp->error->all(FLERR, Error::NOLASTLINE,
                    "Fix {}: needs a dry normal model that acts only in "
                    "contact (e.g. hertz/material)",
                    who);
  configure_laws(lmp, who);
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::choose_fast_contact(LAMMPS *lmp, Granular_NS::GranularModel *model,
                                            const std::string &who)
{
  std::string choice;
  fast_contact =
      GranularFastContact::choose_and_report(model, pair && pair->fast_contact_allowed(),
                                             "fast_contact no of the pair style", fast_law, choice);
  GranularFastContact::log_if_changed(lmp, fmt::format("  {} dry contact law {}\n", who, choice),
                                      fast_contact_report);
}

/* ----------------------------------------------------------------------
   rigid-body masses of the owned atoms, as the granular wall fixes use them
   (as LAMMPS FixWallGran::post_force(), LAMMPS 4 Jul 2026)
------------------------------------------------------------------------- */

void WallLiquidBridges::update_rigid_masses(LAMMPS *lmp, Fix *fix_rigid, double *&mass_rigid,
                                            int &nmax, const char *name)
{
  int tmp;
  auto *body = (int *) fix_rigid->extract("body", tmp);
  auto *mass_body = (double *) fix_rigid->extract("masstotal", tmp);
  if (lmp->atom->nmax > nmax) {
    lmp->memory->destroy(mass_rigid);
    nmax = lmp->atom->nmax;
    lmp->memory->create(mass_rigid, nmax, name);
  }
  for (int i = 0; i < lmp->atom->nlocal; i++)
    mass_rigid[i] = (body[i] >= 0) ? mass_body[body[i]] : 0.0;
}

/* ---------------------------------------------------------------------- */

WallLiquidBridges::WallLiquidBridges() = default;
WallLiquidBridges::~WallLiquidBridges() = default;

/* ---------------------------------------------------------------------- */

double WallLiquidBridges::force(double gap, double volume, double radius, int type) const
{
  // the closed-form laws also answer above the exact table (documented fallback)
  bool outside = false;
  return laws[type].force(gap, volume, radius, 0.0, outside);
}

/* ---------------------------------------------------------------------- */

double WallLiquidBridges::rupture_distance(double volume, double radius, int type) const
{
  return laws[type].rupture_distance(volume, radius, 0.0);
}

/* ---------------------------------------------------------------------- */

bool WallLiquidBridges::contact_forces(GranularModel *model, bool contact, bool history_update,
                                       int dry_history, double r, double meff, double *vi,
                                       double *omegai, double *torque_i, double radius, int type,
                                       double *forces) const
{
  double *history = model->history;
  double *liq = history + dry_history;
  const double volume = liq[SLOT_VOLUME];
  const bool bridged = volume > 0.0;
  forces[0] = forces[1] = forces[2] = 0.0;
  if (contact) {
    // during setup a new contact is not marked, so that its bridge forms in the first step
    if (history_update || bridged) liq[SLOT_TOUCH] = 1.0;
    if (fast_contact && !model->calculate_svector) {
      // the same law inlined; the per-atom contact output needs the model's fields instead
      GranularLiquid::FastContactInput in;
      in.dx = model->dx;
      in.r = (model->contact_type == Granular_NS::WALLREGION) ? model->r : sqrt(model->rsq);
      in.radi = model->radi;
      in.radj = model->radj;
      in.radsum = model->radsum;
      in.reff = model->Reff;
      in.vi = vi;
      in.vj = model->vj;
      in.omegai = omegai;
      in.omegaj = model->omegaj;
      in.meff = meff;
      in.dt = model->dt;
      in.history_update = history_update;
      in.history = history;
      GranularLiquid::FastContactResult out;
      GranularLiquid::fast_contact_forces<false>(fast_law, in, out);
      MathExtra::copy3(out.forces, forces);
      MathExtra::add3(torque_i, out.torque_i, torque_i);
    } else {
      model->meff = meff;
      model->vi = vi;
      model->omegai = omegai;
      model->calculate_forces();
      MathExtra::copy3(model->forces, forces);
      MathExtra::add3(torque_i, model->torquesi, torque_i);
    }
  } else {
    // apart: no dry law; its history starts afresh at the next contact
    for (int m = 0; m < dry_history; m++) history[m] = 0.0;
    if (!bridged) {
      liq[SLOT_TOUCH] = 0.0;
      return false;
    }
    liq[SLOT_TOUCH] = 1.0;
  }

  if (bridged && r > 0.0) {
    // sphere-plane law, attraction along the wall normal (region walls: curvature neglected)
    const double gap = contact ? 0.0 : r - radius;
    const double fcap = force(gap, volume, radius, type);
    for (int d = 0; d < 3; ++d) {
      forces[d] -= fcap * model->dx[d] / r;
      liq[SLOT_NX + d] = -model->dx[d] / r;
    }
    if (settings.viscosity > 0.0) {
      // every setup computes the coefficients afresh (radius or settings may have changed)
      if (!history_update) liq[SLOT_VISC_NORMAL] = 0.0;
      add_viscous_force(r - radius, volume, radius, liq + SLOT_NX, vi, model->vj, omegai, forces,
                        torque_i, contact && !settings.viscous_overlap, liq);
    }
  }
  return true;
}

/* ----------------------------------------------------------------------
   viscous force of a wall bridge (liquid_viscous.h, sphere-plane forms): n = unit vector
   from the particle to the wall, gap = surface gap, v_wall = velocity of the wall point.
   While gap <= min_gap the film is held at min_gap: the finite-bridge factor and c_t depend
   only on the volume, the radius and the settings and are kept in the contact's history
   (liq[SLOT_VISC_NORMAL] > 0 once computed), cleared when the bridge forms, when its volume
   changes (evaporation) and in every setup
------------------------------------------------------------------------- */

void WallLiquidBridges::add_viscous_force(double gap, double volume, double radius, const double *n,
                                          const double *vi, const double *v_wall,
                                          const double *omegai, double *forces, double *torque_i,
                                          bool skip_normal, double *liq) const
{
  const GranularLiquid::ViscousOptions options = settings.viscous_options();
  const double mu = settings.viscosity, s0 = settings.min_gap;
  double w_n[3], vrel[3];
  MathExtra::cross3(omegai, n, w_n);
  for (int d = 0; d < 3; ++d) vrel[d] = vi[d] - v_wall[d] + radius * w_n[d];
  // dh/dt = (v_wall - v_i) . n
  const double dhdt =
      -((vi[0] - v_wall[0]) * n[0] + (vi[1] - v_wall[1]) * n[1] + (vi[2] - v_wall[2]) * n[2]);
  const bool held = gap <= s0;
  if (held && !(liq[SLOT_VISC_NORMAL] > 0.0)) {
    // (viscosity > 0 and a bridge volume > 0 make the factor > 0)
    liq[SLOT_VISC_NORMAL] =
        GranularLiquid::normal_lubrication_factor(options.volume_correction, s0, volume, radius);
    liq[SLOT_VISC_TANGENTIAL] =
        GranularLiquid::viscous_tangential_coefficient_wall(s0, mu, s0, radius);
  }
  // viscous_overlap no: no normal lubrication while the bodies overlap
  double fn = 0.0;
  if (!skip_normal)
    fn = held
        ? GranularLiquid::normal_lubrication_force(liq[SLOT_VISC_NORMAL], s0, dhdt, mu, radius)
        : GranularLiquid::viscous_normal_force_wall(options, gap, dhdt, volume, mu, s0, radius);
  const double vn = MathExtra::dot3(vrel, n);
  double vt[3];
  for (int d = 0; d < 3; ++d) vt[d] = vrel[d] - vn * n[d];
  const double ct = held ? liq[SLOT_VISC_TANGENTIAL]
                         : GranularLiquid::viscous_tangential_coefficient_wall(gap, mu, s0, radius);
  double ft[3], ti[3], tw[3];
  GranularLiquid::viscous_tangential_force_torque(ct, vt, n, radius, radius, ft, ti, tw);
  for (int d = 0; d < 3; ++d) {
    forces[d] += fn * n[d] + ft[d];
    torque_i[d] += ti[d];
  }
}

/* ----------------------------------------------------------------------
   the particle's angle (pair style) and the wall's: their mean; the plane's Derjaguin radius
------------------------------------------------------------------------- */

double WallLiquidBridges::evaporate_bridge(double *liq, double radius, int type, double rate,
                                           double dt)
{
  const double volume = liq[SLOT_VOLUME];
  if (!(volume > 0.0)) return 0.0;
  if ((int) surface_tables.size() <= type) surface_tables.resize(type + 1);
  const double theta_particle = pair ? pair->particle_contact_angle(type) : settings.theta_i;
  const double theta = 0.5 * (theta_particle + settings.theta_i);
  const double area = GranularLiquid::BridgeSurfaceTable::of_angle(surface_tables[type], theta)
                          .free_area(volume, GranularLiquid::bridge_equivalent_radius(radius, 0.0));
  const double loss = GranularLiquid::bridge_evaporation_loss(volume, area, rate, dt);
  if (!(loss > 0.0)) return 0.0;
  const double left = (loss < volume) ? volume - loss : 0.0;
  liq[SLOT_VOLUME] = left;
  liq[SLOT_VISC_NORMAL] = 0.0;    // the normal coefficient follows the volume
  return volume - left;
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::store_contact(double *row, const double *xi, const GranularModel *model,
                                      double radius, const double *forces, bool contact)
{
  row[0] = 1.0;
  for (int d = 0; d < 3; ++d) {
    row[1 + d] = forces[d];
    row[4 + d] = xi[d] - model->dx[d];
  }
  row[7] = radius;
  if (contact)
    for (int n = 0; n < model->nsvector; n++) row[8 + n] = model->svector[n];
}

/* ----------------------------------------------------------------------
   exact sphere-plane bridges of every particle type, tabulated up to the largest bridge
   a particle can form with the wall (its cap share of the largest liquid load, plus what a
   keeping wall adds), at most 0.05 R^3, the solver's checked range
------------------------------------------------------------------------- */

void WallLiquidBridges::configure_laws(LAMMPS *lmp, const std::string &who)
{
  Atom *atom = lmp->atom;
  const int ntypes = atom->ntypes;
  laws.assign(ntypes + 1, GL::BridgeLawProvider());
  const bool table_force = settings.force_law == LiquidBridgeSettings::FORCE_YOUNG_LAPLACE;
  const bool table_rupture = settings.rupture_law == LiquidBridgeSettings::RUPTURE_EXACT;
  for (int t = 1; t <= ntypes; ++t)
    laws[t].configure(GL::BridgeGeometry::SPHERE_PLANE, settings.law_options(), table_force,
                      table_rupture, false, GL::TransferRule::HALF, pair->particle_contact_angle(t),
                      settings.theta_i, settings.surface_tension);
  if (!settings.wet || !settings.uses_tables()) return;

  // the radii and the liquid load of the atoms, as the pair style found them at its init
  // (just before this one, with the same atoms): no collective of its own
  double load_all = 0.0;
  for (int t = 1; t <= ntypes; ++t) load_all = std::max(load_all, pair->max_surface_liquid(t));

  const double cap_share = 0.5 * (1.0 - cos_wall_cap);
  for (int t = 1; t <= ntypes; ++t) {
    const double rmin = pair->min_atom_radius(t), rmax = pair->max_atom_radius(t);
    if (!(rmax > 0.0)) continue;
    if (rmin < (1.0 - WALL_RADIUS_TOLERANCE) * rmax)
      lmp->error->all(FLERR, Error::NOLASTLINE,
                      "Fix {}: the exact Young-Laplace tables need one "
                      "radius per atom type, but type {} has radii from {} to {}",
                      who, t, rmin, rmax);
    const double radius = rmax;
    const double share = pair->uses_lattice(t) ? std::min(1.0, WALL_LATTICE_HEADROOM * cap_share)
                                               : cap_share;
    const double vmax = share * load_all / (1.0 - wall_share);
    // headroom: the largest bridge must lie inside the table, not on its last node
    const double vtop =
        std::min(TABLE_HEADROOM * vmax, WALL_TABLE_MAX_REDUCED_VOLUME * radius * radius * radius);
    if (!(vtop > 0.0)) continue;
    GL::BridgeTableKey key;
    key.geometry = GL::BridgeGeometry::SPHERE_PLANE;
    key.ri = radius;
    key.theta_i = pair->particle_contact_angle(t);
    key.theta_j = settings.theta_i;
    key.surface_tension = settings.surface_tension;
    key.volume_max = vtop;
    key.volume_min = vtop * WALL_TABLE_RANGE;
    // every wall fix with the same walls and particles gets the same table
    const GL::BridgeTableCache::Entry entry =
        pair->bridge_tables().acquire(key, pair->table_row_distributor());
    if (!entry.table) {
      // documented fallback: the closed-form Mikami particle-wall laws
      if (entry.built_now && lmp->comm->me == 0)
        lmp->error->warning(FLERR,
                            "Fix {}: no exact sphere-plane table for type {} (radius {}, "
                            "contact angles {} / {} deg, volumes {} to {}): {}; this type uses "
                            "the Mikami particle-wall laws instead",
                            who, t, radius, key.theta_i * RAD2DEG, key.theta_j * RAD2DEG,
                            key.volume_min, key.volume_max, entry.error);
      continue;
    }
    laws[t].set_table(entry.table);
    if (entry.built_now && lmp->comm->me == 0)
      utils::logmesg(lmp,
                     "  {}: sphere-plane Young-Laplace table for type {}: volumes {:.4g} to "
                     "{:.4g}, built in {:.2f} s (shared by every wall fix that needs it)\n",
                     who, t, key.volume_min, key.volume_max, entry.table->build_seconds());
  }
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::add_formation(double tag, int slot, const double *n)
{
  events_local.insert(events_local.end(), {FORMATION, tag, (double) slot, 0.0, n[0], n[1], n[2]});
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::add_rupture(double tag, int key, double volume, const double *n)
{
  events_local.insert(events_local.end(), {RUPTURE, tag, (double) key, volume, n[0], n[1], n[2]});
}

/* ----------------------------------------------------------------------
   ruptures first (the particle gets its share as a drop, the wall keeps the rest),
   then formations (the particle's cap, plus the wall's re-wetting share in keep mode),
   each in the order of (atom ID, key) on every rank
------------------------------------------------------------------------- */

void WallLiquidBridges::process(LAMMPS *lmp, const std::function<double *(int, int)> &history)
{
  // a wall bridge involves one particle: its events stay on the particle's owner. Only the
  // reservoir of wall_liquid keep is shared by all particles, whose events must then be
  // applied in the same order on every rank (a collective in each step)
  if (wall_liquid == WALL_LIQUID_KEEP)
    events.gather(lmp->world, lmp->comm->nprocs, events_local, events_all);
  else
    events_all.swap(events_local);
  events_local.clear();
  const int nevents = static_cast<int>(events_all.size()) / EVENT_SIZE;
  if (nevents == 0) return;

  std::vector<int> order = EventGather::sorted_order(events_all, EVENT_SIZE, [this](int e) {
    const double *rec = &events_all[EVENT_SIZE * e];
    return std::make_tuple(rec[0], (tagint) rec[1], (int) rec[2]);
  });

  Atom *atom = lmp->atom;
  const int nlocal = atom->nlocal;
  auto owned = [atom, nlocal](double tag) {
    const int i = atom->map((tagint) tag);
    return (i >= 0 && i < nlocal) ? i : -1;
  };

  replies_local.clear();
  bool any_formation = false;
  for (int e : order) {
    const double *rec = &events_all[EVENT_SIZE * e];
    const int i = owned(rec[1]);
    const double *n = rec + 4;
    if (rec[0] == RUPTURE) {
      const double volume = rec[3];
      const double to_wall = (wall_liquid == WALL_LIQUID_KEEP) ? wall_share * volume : 0.0;
      reservoir += to_wall;
      if (i >= 0) {
        pair->deposit(i, n, volume - to_wall, pair->particle_contact_angle(atom->type[i]));
        nruptured += 1.0;
      }
    } else {
      any_formation = true;
      if (i >= 0) {
        const double given = pair->take_cap(i, n, cos_wall_cap);
        replies_local.insert(replies_local.end(), {rec[1], rec[2], given});
      }
    }
  }
  if (!any_formation) return;

  // the wall re-wets in proportion to what the particle gives: share S of the bridge comes
  // from the reservoir, as long as it lasts (the bridge splits the same way at rupture)
  if (wall_liquid == WALL_LIQUID_KEEP)
    events.gather(lmp->world, lmp->comm->nprocs, replies_local, replies_all);
  else
    replies_all.swap(replies_local);
  order = EventGather::sorted_order(replies_all, REPLY_SIZE, [this](int r) {
    const double *rep = &replies_all[REPLY_SIZE * r];
    return std::make_pair((tagint) rep[0], (int) rep[1]);
  });
  for (int r : order) {
    const double *rep = &replies_all[REPLY_SIZE * r];
    double from_wall = 0.0;
    if (wall_liquid == WALL_LIQUID_KEEP && rep[2] > 0.0) {
      from_wall = std::min(reservoir, rep[2] * wall_share / (1.0 - wall_share));
      reservoir -= from_wall;
    }
    const double volume = rep[2] + from_wall;
    const int i = owned(rep[0]);
    if (i < 0) continue;
    if (volume > 0.0) nformed += 1.0;
    double *liq = history(i, (int) rep[1]);
    liq[SLOT_VOLUME] = volume;
    liq[SLOT_VISC_NORMAL] = 0.0;    // a new bridge: new viscous coefficients
  }
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::unpack_history(LAMMPS *lmp, const std::string &who, const double *stored,
                                       int n_stored, double *history, int dry_history) const
{
  // version 2 had no viscous slots; they came last, so its record is a prefix of ours
  const int nslots = (restart_version_read < RESTART_VERSION) ? NSLOTS_V2 : NSLOTS;
  if (n_stored != dry_history + nslots)
    lmp->error->one(FLERR, Error::NOLASTLINE,
                    "Fix {}: the restart file (wall liquid state of version {}) holds {} history "
                    "values per wall contact, but this fix with its dry model reads {}: define "
                    "the fix as in the run that wrote the file",
                    who, restart_version_read, n_stored, dry_history + nslots);
  for (int k = 0; k < n_stored; k++) history[k] = stored[k];
  // not stored: cleared, computed afresh at their first use (they are in every setup anyway)
  for (int k = n_stored; k < dry_history + NSLOTS; k++) history[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::write_restart(LAMMPS *lmp, FILE *fp) const
{
  // the counters are sums over the ranks (collective: called on all ranks)
  const double counts[2] = {nformed, nruptured};
  double totals[2];
  MPI_Allreduce(counts, totals, 2, MPI_DOUBLE, MPI_SUM, lmp->world);
  if (lmp->comm->me != 0) return;
  const double values[NRESTART] = {(double) RESTART_VERSION, reservoir, totals[0], totals[1]};
  fwrite(values, sizeof(double), NRESTART, fp);
}

/* ---------------------------------------------------------------------- */

void WallLiquidBridges::read_restart(LAMMPS *lmp, const char *buf, const std::string &who)
{
  double values[NRESTART];
  memcpy(values, buf, sizeof(values));
  if (values[0] != (double) RESTART_VERSION && values[0] != (double) RESTART_VERSION_READABLE)
    lmp->error->all(FLERR, Error::NOLASTLINE,
                    "Fix {}: the restart file holds wall liquid state of version {}; this "
                    "build reads only versions {} and {}: write the restart file with this build",
                    who, values[0], (int) RESTART_VERSION_READABLE, (int) RESTART_VERSION);
  restart_version_read = (int) values[0];
  reservoir = values[1];
  // rank 0 continues the counts of all ranks
  const bool first_rank = lmp->comm->me == 0;
  nformed = first_rank ? values[2] : 0.0;
  nruptured = first_rank ? values[3] : 0.0;
}

/* ---------------------------------------------------------------------- */

double WallLiquidBridges::output(LAMMPS *lmp, int n, double nbridges_local,
                                 double vbridges_local) const
{
  if (n == OUT_NBRIDGES || n == OUT_VBRIDGES) {
    const double local = (n == OUT_NBRIDGES) ? nbridges_local : vbridges_local;
    double all = 0.0;
    MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
    return all;
  }
  if (n == OUT_RESERVOIR) return reservoir;
  const double local = (n == OUT_FORMED) ? nformed : nruptured;
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
  return all;
}
