/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Liquid bridges between particles and flat granular walls: the dry wall
   contact of fix wall/gran plus a capillary bridge that forms at first
   contact from the liquid on the particle's cap facing the wall, acts
   until the sphere-plane rupture distance and then returns to the particle
   as a drop (or partly to the wall's reservoir, which re-wets later bridges).

   Walls act on owned atoms only, so the particle side needs no communication;
   events are still gathered on all ranks and applied in atom-ID order, so
   that the shared reservoir and the counters agree on every rank and results
   do not depend on the decomposition.
------------------------------------------------------------------------- */

#include "fix_wall_gran_liquid.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "comm.h"
#include "error.h"
#include "fix_wall.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "liquid_sum.h"
#include "math_extra.h"
#include "memory.h"
#include "neighbor.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

static constexpr double BIG = 1.0e20;

/* ====================================================================== */

FixWallGranLiquid::FixWallGranLiquid(LAMMPS *lmp, int narg, char **arg) :
    FixWallGran(lmp, WallLiquidBridges::liquid_start(lmp, "wall/gran/liquid", narg, arg), arg)
{
  const int iliquid = WallLiquidBridges::liquid_start(lmp, "wall/gran/liquid", narg, arg);
  liquid.parse(lmp, "Fix wall/gran/liquid:", narg, arg, iliquid);
  cite_granular_liquid(lmp);

  vector_flag = 1;
  size_vector = WallLiquidBridges::NOUTPUT;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;

  // the liquid slots follow the dry model's history: grow and migrate with it
  dry_history = model->size_history;
  size_history = dry_history + WallLiquidBridges::NSLOTS;
  use_history = restart_peratom = 1;
  memory->destroy(history_one);
  history_one = nullptr;
  FixWallGranLiquid::grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::init()
{
  FixWallGran::init();
  liquid.init(lmp, "wall/gran/liquid", model->beyond_contact != 0, model->normal_model->name);
  liquid.choose_fast_contact(lmp, model, "wall/gran/liquid");
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::post_force(int /*vflag*/)
{
  history_update = update->setupflag ? 0 : 1;
  model->history_update = history_update;

  if (neighbor->ago == 0 && fix_rigid)
    WallLiquidBridges::update_rigid_masses(lmp, fix_rigid, mass_rigid, nmax,
                                           "wall/gran/liquid:mass_rigid");

  // wall position and velocity: as LAMMPS FixWallGran::post_force() (LAMMPS 4 Jul 2026)
  double wlo = lo, whi = hi;
  double vwall[3] = {0.0, 0.0, 0.0};
  double w0[3] = {0.0, 0.0, 0.0};
  if (wiggle) {
    const double phase = omega * (update->ntimestep - time_origin) * dt;
    if (wallstyle == axis) {
      wlo = lo + amplitude - amplitude * cos(phase);
      whi = hi + amplitude - amplitude * cos(phase);
    }
    vwall[axis] = amplitude * omega * sin(phase);
  } else if (wshear) {
    vwall[axis] = vshear;
  }

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega_atom = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool wet = liquid.wet();

  // signed distance vector wall -> particle centre of the nearer wall
  auto wall_vector = [&](int i, double *dx) {
    dx[0] = dx[1] = dx[2] = 0.0;
    const double del1 = x[i][wallstyle] - wlo;
    const double del2 = whi - x[i][wallstyle];
    dx[wallstyle] = (del1 < del2) ? del1 : -del2;
  };

  // which atoms touched or held a bridge at the end of the last step: read from the history
  // in every setup and after reneighboring (atoms may have moved between ranks or been
  // reordered), with the atoms near the wall; between those the force pass below keeps the
  // flags up to date
  auto touch_flag = [&](int i) {
    return history_one[i][dry_history + WallLiquidBridges::SLOT_TOUCH] != 0.0;
  };
  if (!history_update || neighbor->ago == 0 || (int) wall_active.size() != nlocal) {
    wall_active.resize(nlocal);
    near_wall.clear();
    const double skin = neighbor->skin;
    for (int i = 0; i < nlocal; i++) {
      wall_active[i] = touch_flag(i);
      const double del1 = x[i][wallstyle] - wlo, del2 = whi - x[i][wallstyle];
      const double dwall = (del1 < del2) ? del1 : -del2;
      const double reach = radius[i] + skin;
      if (wiggle || wall_active[i] || dwall * dwall < reach * reach) near_wall.push_back(i);
    }
  }
  unsigned char *active = wall_active.data();

  // pass 1: bridges that form or rupture in this step (none during setup, as the pair style).
  // A bridge forms only in contact and a bridged atom was active in the last step
  if (wet && history_update) {
    for (const int i : near_wall) {
      if (!(mask[i] & groupbit)) continue;
      double dx[3];
      wall_vector(i, dx);
      const double r = fabs(dx[wallstyle]);
      const double gap = r - radius[i];
      if (gap >= 0.0 && !active[i]) continue;
      double *liq = history_one[i] + dry_history;
      double n[3] = {0.0, 0.0, 0.0};
      n[wallstyle] = (dx[wallstyle] > 0.0) ? -1.0 : 1.0;
      if (gap < 0.0 && liq[WallLiquidBridges::SLOT_TOUCH] == 0.0 &&
          liq[WallLiquidBridges::SLOT_VOLUME] <= 0.0) {
        liquid.add_formation((double) tag[i], 0, n);
      } else if (gap >= 0.0 && liq[WallLiquidBridges::SLOT_VOLUME] > 0.0) {
        const double volume = liq[WallLiquidBridges::SLOT_VOLUME];
        if (gap >= liquid.rupture_distance(volume, radius[i], type[i])) {
          liquid.add_rupture((double) tag[i], 0, volume, n);
          for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
        }
      }
    }
    liquid.process(lmp, [this](int i, int) {
      return history_one[i] + dry_history;
    });
  }

  model->calculate_svector = 0;
  if (peratom_flag) {
    model->calculate_svector = 1;
    clear_stored_contacts();
  }
  model->radj = 0.0;
  model->vj = vwall;
  model->omegaj = w0;

  // the common case inlined: an unbridged particle in contact with the inlined dry law (no
  // per-atom output, which needs the model's fields); the others through the model below
  const bool inline_contacts = liquid.fast_contact && !peratom_flag;
  const double dt_step = model->dt;

  // pass 2: forces
  for (const int i : near_wall) {
    if (!(mask[i] & groupbit)) continue;
    // apart (the test of check_contact) and neither touching nor bridged in the last step:
    // its history is already clear and nothing acts, so the model need not be set up; the
    // distance as wall_vector() gives it, kept local (no store to the model in between)
    const double del1 = x[i][wallstyle] - wlo, del2 = whi - x[i][wallstyle];
    const double dwall = (del1 < del2) ? del1 : -del2;
    if (dwall * dwall >= radius[i] * radius[i] && !active[i]) continue;
    double *history = history_one[i];
    if (inline_contacts) {
      // the quantities check_contact() and contact_forces() give a flat wall (radius 0)
      double dx[3] = {0.0, 0.0, 0.0};
      dx[wallstyle] = dwall;
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      const double radi = radius[i];
      double *liq = history + dry_history;
      if (rsq < radi * radi && !(liq[WallLiquidBridges::SLOT_VOLUME] > 0.0)) {
        if (history_update) liq[WallLiquidBridges::SLOT_TOUCH] = 1.0;
        GranularLiquid::FastContactInput in;
        in.dx = dx;
        in.r = sqrt(rsq);
        in.radi = radi;
        in.radj = 0.0;
        in.radsum = radi;
        in.reff = radi;
        in.vi = v[i];
        in.vj = vwall;
        in.omegai = omega_atom[i];
        in.omegaj = w0;
        in.meff = (fix_rigid && mass_rigid[i] > 0.0) ? mass_rigid[i] : rmass[i];
        in.dt = dt_step;
        in.history_update = history_update;
        in.history = history;
        GranularLiquid::FastContactResult out;
        GranularLiquid::fast_contact_forces<false>(liquid.fast_law, in, out);
        for (int d = 0; d < 3; ++d) {
          f[i][d] += out.forces[d];
          torque[i][d] += out.torque_i[d];
        }
        active[i] = touch_flag(i);
        continue;
      }
    }
    wall_vector(i, model->dx);
    model->radi = radius[i];
    model->radj = 0.0;
    model->i = i;
    model->touch = touch_flag(i);
    model->history = history;
    const bool contact = model->check_contact();

    const double meff = (fix_rigid && mass_rigid[i] > 0.0) ? mass_rigid[i] : rmass[i];
    double forces[3];
    const bool acting = liquid.contact_forces(model, contact, history_update, dry_history,
                                              fabs(model->dx[wallstyle]), meff, v[i], omega_atom[i],
                                              torque[i], radius[i], type[i], forces);
    active[i] = touch_flag(i);
    if (!acting) continue;
    MathExtra::add3(f[i], forces, f[i]);
    if (peratom_flag)
      WallLiquidBridges::store_contact(array_atom[i], x[i], model, radius[i], forces, contact);
  }

  update_wall_image(wlo, whi);
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::update_wall_image(double wlo, double whi)
{
  static constexpr int LO[3] = {FixWall::XLO, FixWall::YLO, FixWall::ZLO};
  static constexpr int HI[3] = {FixWall::XHI, FixWall::YHI, FixWall::ZHI};
  int m = 0;
  if (lo != -BIG) FixWall::update_image_plane(m++, LO[wallstyle], wlo, imgparms, domain);
  if (hi != BIG) FixWall::update_image_plane(m++, HI[wallstyle], whi, imgparms, domain);
}

/* ---------------------------------------------------------------------- */

double FixWallGranLiquid::compute_vector(int n)
{
  double nbridges = 0.0, vbridges = 0.0;
  if (n == WallLiquidBridges::OUT_NBRIDGES || n == WallLiquidBridges::OUT_VBRIDGES) {
    for (int i = 0; i < atom->nlocal; i++) {
      const double volume = history_one[i][dry_history + WallLiquidBridges::SLOT_VOLUME];
      if (volume > 0.0) {
        nbridges += 1.0;
        vbridges += volume;
      }
    }
  }
  return liquid.output(lmp, n, nbridges, vbridges);
}

/* ---------------------------------------------------------------------- */

double FixWallGranLiquid::liquid_held()
{
  double local = (comm->me == 0) ? liquid.reservoir : 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double volume = history_one[i][dry_history + WallLiquidBridges::SLOT_VOLUME];
    if (volume > 0.0) local += volume;
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::attribute_liquid(double *per_atom, Attribution how)
{
  // a wall bridge belongs to its particle under every rule; the reservoir to nobody
  if (how == ATTRIBUTE_NONE) return;
  for (int i = 0; i < atom->nlocal; i++) {
    const double volume = history_one[i][dry_history + WallLiquidBridges::SLOT_VOLUME];
    if (volume > 0.0) per_atom[i] += volume;
  }
}

/* ----------------------------------------------------------------------
   a wall bridge has no partner to keep a share: it leaves with its particle
------------------------------------------------------------------------- */

double FixWallGranLiquid::departing_liquid(int i)
{
  const double volume = history_one[i][dry_history + WallLiquidBridges::SLOT_VOLUME];
  return volume > 0.0 ? volume : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const int size = liquid.restart_size();
    fwrite(&size, sizeof(int), 1, fp);
  }
  liquid.write_restart(lmp, fp);    // collective: the counters are summed over the ranks
}

/* ---------------------------------------------------------------------- */

void FixWallGranLiquid::restart(char *buf)
{
  liquid.read_restart(lmp, buf, "wall/gran/liquid");
}

/* ----------------------------------------------------------------------
   per-atom history from a restart file, with the stored size checked against the file's
   version (version 2 had no viscous slots: they are cleared)
------------------------------------------------------------------------- */

void FixWallGranLiquid::unpack_restart(int nlocal, int nth)
{
  // as LAMMPS FixWallGran::unpack_restart() (LAMMPS 4 Jul 2026)
  double *extra = atom->extra[nlocal];
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[m]);
  const int n_stored = static_cast<int>(extra[m]) - 1;
  liquid.unpack_history(lmp, "wall/gran/liquid", extra + m + 1, n_stored, history_one[nlocal],
                        dry_history);
}

/* ----------------------------------------------------------------------
   drying of the wall bridges of the particles of group bit groupbit_dry (fix
   liquid/evaporate bridges yes); volume removed on this rank
------------------------------------------------------------------------- */

double FixWallGranLiquid::evaporate_bridges(int groupbit_dry, double rate, double dt)
{
  if (!liquid.wet()) return 0.0;
  int *mask = atom->mask;
  GranularLiquid::CompensatedSum removed;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit_dry)
      removed.add(liquid.evaporate_bridge(history_one[i] + dry_history, atom->radius[i],
                                          atom->type[i], rate, dt));
  return removed.value();
}
