/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "fix_liquid_spray.h"

#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_liquid_ledger.h"
#include "force.h"
#include "liquid_drop.h"
#include "liquid_lattice.h"
#include "liquid_spray.h"
#include "math_const.h"
#include "math_extra.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::DEG2RAD;
using MathConst::RAD2DEG;

namespace GL = GranularLiquid;

// ray parameter of "no hit"
static constexpr double NO_HIT = DBL_MAX;
static constexpr int RESTART_VERSION = 1;
static constexpr bigint DEFAULT_MAX_DROPS = 1000000;

/* ----------------------------------------------------------------------
   MPI reduction of (t, atom ID) pairs: the smaller t, equal t to the smaller ID
------------------------------------------------------------------------- */

static void first_hit(void *in, void *inout, int *len, MPI_Datatype *)
{
  const auto *a = static_cast<const double *>(in);
  auto *b = static_cast<double *>(inout);
  for (int j = 0; j < *len; ++j) {
    const double ta = a[2 * j], tb = b[2 * j];
    if (ta < tb || (ta == tb && a[2 * j + 1] < b[2 * j + 1])) {
      b[2 * j] = ta;
      b[2 * j + 1] = a[2 * j + 1];
    }
  }
}

/* ----------------------------------------------------------------------
   fix ID group-ID liquid/spray N seed keyword value ...
------------------------------------------------------------------------- */

FixLiquidSpray::FixLiquidSpray(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), drop_volume(-1.0), seed(0), pattern(CONE), half_angle(15.0 * DEG2RAD),
    theta_own(0.0), drop_mode(static_cast<int>(GL::DropShapeMode::PAPER_APPROX)),
    max_drops(DEFAULT_MAX_DROPS), periodic_images(1), ndrawn(0), carry(0.0), ndrops(0), nhit(0),
    nmiss(0), time_acting(0.0), nacting(0), ndrops_run(0), ledger(nullptr), pair(nullptr),
    avec(nullptr)
{
  avec = AtomVecSphereLiquid::require(lmp, "Fix liquid/spray:");
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix liquid/spray", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0)
    error->all(FLERR, 3, "Fix liquid/spray: N (spray every N steps) must be > 0, got {}", arg[3]);
  const bigint seed_in = utils::bnumeric(FLERR, arg[4], false, lmp);
  if (seed_in <= 0)
    error->all(FLERR, 4, "Fix liquid/spray: seed must be a positive integer, got {}", arg[4]);
  seed = static_cast<std::uint64_t>(seed_in);

  bool have_rate = false, have_nozzle = false, have_direction = false;
  fan_vector[0] = fan_vector[1] = fan_vector[2] = 0.0;
  int iarg = 5;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) utils::missing_cmd_args(FLERR, "fix liquid/spray " + key, error);
    };
    if (key == "rate") {
      need(1);
      rate.parse(lmp, arg[iarg + 1]);
      if (!rate.is_variable() && rate.value < 0.0)
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: rate (liquid volume per time) must be >= 0, got {}",
                   arg[iarg + 1]);
      have_rate = true;
      iarg += 2;
    } else if (key == "drop") {
      need(1);
      drop_volume = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(drop_volume > 0.0))
        error->all(FLERR, iarg + 1, "Fix liquid/spray: drop volume must be > 0, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "nozzle") {
      need(3);
      for (int d = 0; d < 3; ++d) nozzle[d].parse(lmp, arg[iarg + 1 + d]);
      have_nozzle = true;
      iarg += 4;
    } else if (key == "direction") {
      need(3);
      for (int d = 0; d < 3; ++d) direction[d].parse(lmp, arg[iarg + 1 + d]);
      if (!direction[0].is_variable() && !direction[1].is_variable() &&
          !direction[2].is_variable() && direction[0].value == 0.0 && direction[1].value == 0.0 &&
          direction[2].value == 0.0)
        error->all(FLERR, iarg + 1, "Fix liquid/spray: direction must not be the zero vector");
      have_direction = true;
      iarg += 4;
    } else if (key == "cone") {
      need(1);
      pattern = CONE;
      const double alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(alpha > 0.0 && alpha <= 90.0))
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: cone half angle must be in (0, 90] degrees, got {}",
                   arg[iarg + 1]);
      half_angle = alpha * DEG2RAD;
      iarg += 2;
    } else if (key == "fan") {
      need(4);
      pattern = FAN;
      const double alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(alpha > 0.0 && alpha <= 90.0))
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: fan half angle must be in (0, 90] degrees, got {}",
                   arg[iarg + 1]);
      half_angle = alpha * DEG2RAD;
      for (int d = 0; d < 3; ++d)
        fan_vector[d] = utils::numeric(FLERR, arg[iarg + 2 + d], false, lmp);
      iarg += 5;
    } else if (key == "contact_angle") {
      need(1);
      const double theta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(theta >= 0.0 && theta < 180.0))
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: contact_angle must be in [0, 180) degrees, got {}",
                   arg[iarg + 1]);
      theta_own = theta * DEG2RAD;
      iarg += 2;
    } else if (key == "drop_shape") {
      need(1);
      if (strcmp(arg[iarg + 1], "exact") == 0)
        drop_mode = static_cast<int>(GL::DropShapeMode::EXACT);
      else if (strcmp(arg[iarg + 1], "approx") == 0)
        drop_mode = static_cast<int>(GL::DropShapeMode::PAPER_APPROX);
      else
        error->all(FLERR, iarg + 1, "Fix liquid/spray: drop_shape must be exact or approx, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "images") {
      need(1);
      periodic_images = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (periodic_images < 0 || periodic_images > 10)
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: images (periodic images followed per periodic direction) "
                   "must be in [0, 10], got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "max_drops") {
      need(1);
      max_drops = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (max_drops <= 0 || max_drops > 100000000)
        error->all(FLERR, iarg + 1,
                   "Fix liquid/spray: max_drops (drops per acting step) must be in [1, 1e8], "
                   "got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Fix liquid/spray: unknown keyword {}", key);
    }
  }
  if (!have_rate) error->all(FLERR, "Fix liquid/spray: keyword rate (volume per time) is missing");
  if (drop_volume <= 0.0) error->all(FLERR, "Fix liquid/spray: keyword drop (volume) is missing");
  if (!have_nozzle) error->all(FLERR, "Fix liquid/spray: keyword nozzle (x y z) is missing");
  if (!have_direction) error->all(FLERR, "Fix liquid/spray: keyword direction is missing");
  if (pattern == FAN && !direction[0].is_variable() && !direction[1].is_variable() &&
      !direction[2].is_variable()) {
    // the fan vector must not be parallel to a constant direction
    double a[3] = {direction[0].value, direction[1].value, direction[2].value};
    MathExtra::norm3(a);
    const double dot = MathExtra::dot3(a, fan_vector);
    double e[3] = {fan_vector[0] - dot * a[0], fan_vector[1] - dot * a[1],
                   fan_vector[2] - dot * a[2]};
    if (MathExtra::len3(e) <= 1.0e-6 * MathExtra::len3(fan_vector))
      error->all(FLERR,
                 "Fix liquid/spray: the fan vector must not be zero or parallel to direction");
  }

  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  dynamic_group_allow = 1;

  // (ray parameter, atom ID) pairs, reduced by first_hit()
  MPI_Type_contiguous(2, MPI_DOUBLE, &pair_type);
  MPI_Type_commit(&pair_type);
  MPI_Op_create(&first_hit, 1, &min_op);
}

/* ----------------------------------------------------------------------
   the ledger is a fix too: created once this fix is in the fix list
------------------------------------------------------------------------- */

void FixLiquidSpray::post_constructor()
{
  ledger = FixLiquidLedger::find(lmp, true);
}

/* ---------------------------------------------------------------------- */

FixLiquidSpray::~FixLiquidSpray()
{
  MPI_Op_free(&min_op);
  MPI_Type_free(&pair_type);
}

/* ---------------------------------------------------------------------- */

int FixLiquidSpray::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixLiquidSpray::init()
{
  avec = AtomVecSphereLiquid::require(lmp, "Fix liquid/spray:");
  rate.init(lmp, "Fix liquid/spray: rate");
  for (int d = 0; d < 3; ++d) {
    nozzle[d].init(lmp, "Fix liquid/spray: nozzle");
    direction[d].init(lmp, "Fix liquid/spray: direction");
  }
  ledger = FixLiquidLedger::find(lmp, true);
  pair = dynamic_cast<PairGranularLiquid *>(force->pair);
  if (!pair && avec->get_npoints() > 1 && theta_own > 0.0) {
    if (!lattice || lattice->size() != avec->get_npoints())
      lattice = std::make_unique<GL::FibonacciLattice>(avec->get_npoints());
    scratch_indices.reserve(avec->get_npoints());
    scratch_weights.reserve(avec->get_npoints());
  }
  time_acting = 0.0;
  nacting = ndrops_run = 0;
}

/* ----------------------------------------------------------------------
   the drop of the given volume lands on owned atom i at world point hit (on its surface)
------------------------------------------------------------------------- */

void FixLiquidSpray::deposit(int i, const double *hit, double volume)
{
  const double *xi = atom->x[i];
  double n[3] = {hit[0] - xi[0], hit[1] - xi[1], hit[2] - xi[2]};
  MathExtra::norm3(n);
  if (pair) {
    pair->deposit(i, n, volume, pair->particle_contact_angle(atom->type[i]));
    return;
  }
  double *liq = avec->get_liquid()[i];
  const int npoints = avec->get_npoints();
  if (!lattice) {
    GL::spread_uniformly(volume, npoints, liq);
    return;
  }
  double world_to_body[3][3], n_body[3];
  MathExtra::quat_to_mat_trans(atom->quat[i], world_to_body);
  MathExtra::matvec(world_to_body, n, n_body);
  GL::deposit_drop(*lattice, n_body, atom->radius[i], theta_own, volume,
                   static_cast<GL::DropShapeMode>(drop_mode), liq, scratch_indices,
                   scratch_weights);
}

/* ---------------------------------------------------------------------- */

void FixLiquidSpray::end_of_step()
{
  const double start = platform::walltime();

  // liquid due since the last acting step; whole drops leave, the rest is carried
  const double r = rate.evaluate(lmp);
  if (!(r >= 0.0))
    error->all(FLERR, "Fix liquid/spray: rate variable {} is {}: must be >= 0", rate.name, r);
  carry += r * update->dt * nevery;
  bigint n = static_cast<bigint>(std::floor(carry / drop_volume));
  if (n > max_drops) n = max_drops;
  double left = carry - static_cast<double>(n) * drop_volume;
  if (left < 0.0 && n > 0) {    // carry / drop_volume rounded up to a whole number
    --n;
    left += drop_volume;
  }
  carry = left;
  if (n == 0) return;

  double origin[3], axis[3];
  for (int d = 0; d < 3; ++d) {
    origin[d] = nozzle[d].evaluate(lmp);
    axis[d] = direction[d].evaluate(lmp);
  }
  if (MathExtra::len3(axis) == 0.0)
    error->all(FLERR, "Fix liquid/spray: direction variables give the zero vector");
  MathExtra::norm3(axis);
  double e1[3], e2[3], fan_normal[3] = {0.0, 0.0, 0.0};
  if (pattern == CONE) {
    GL::orthonormal_basis(axis, e1, e2);
  } else {
    const double dot = MathExtra::dot3(axis, fan_vector);
    for (int d = 0; d < 3; ++d) e1[d] = fan_vector[d] - dot * axis[d];
    if (MathExtra::len3(e1) <= 1.0e-6 * MathExtra::len3(fan_vector))
      error->all(FLERR, "Fix liquid/spray: the fan vector is parallel to the direction");
    MathExtra::norm3(e1);
    MathExtra::cross3(axis, e1, fan_normal);
  }

  // the rays of this step: the same on every rank (counter-based stream)
  const int nrays = static_cast<int>(n);
  rays.resize(3 * (size_t) nrays);
  const double cos_alpha = std::cos(half_angle), sin_alpha = std::sin(half_angle);
  for (int j = 0; j < nrays; ++j) {
    double *dir = &rays[3 * (size_t) j];
    if (pattern == CONE) {
      const double u1 = GL::spray_uniform(seed, ndrawn++);
      const double u2 = GL::spray_uniform(seed, ndrawn++);
      GL::cone_direction(axis, e1, e2, cos_alpha, u1, u2, dir);
    } else {
      GL::fan_direction(axis, e1, half_angle, GL::spray_uniform(seed, ndrawn++), dir);
    }
  }

  // own atoms that a ray of the pattern can reach: within half_angle + their angular radius
  // of the axis (and within their radius of the fan's plane), sorted by their distance from
  // the nozzle minus their radius (a lower bound of any ray's entry parameter), so that a
  // ray's search stops at the first candidate that cannot come before its best hit
  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // the periodic images of the own atoms a ray may reach: shifts of up to periodic_images box
  // vectors along each periodic direction (triclinic: the tilted box vectors)
  const double *h = domain->h;
  const int kx = domain->xperiodic ? periodic_images : 0;
  const int ky = domain->yperiodic ? periodic_images : 0;
  const int kz = domain->zperiodic ? periodic_images : 0;
  image_shifts.clear();
  for (int ix = -kx; ix <= kx; ++ix)
    for (int iy = -ky; iy <= ky; ++iy)
      for (int iz = -kz; iz <= kz; ++iz)
        image_shifts.insert(image_shifts.end(),
                            {ix * h[0] + iy * h[5] + iz * h[4], iy * h[1] + iz * h[3], iz * h[2]});
  const int nimages = static_cast<int>(image_shifts.size() / 3);
  candidates.clear();
  candidate_image.clear();
  near_bound.clear();
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < nimages; ++m) {
      const double *shift = &image_shifts[3 * (size_t) m];
      const double w[3] = {x[i][0] + shift[0] - origin[0], x[i][1] + shift[1] - origin[1],
                           x[i][2] + shift[2] - origin[2]};
      const double len = MathExtra::len3(w);
      if (len <= radius[i]) continue;    // the nozzle lies inside the particle
      if (pattern == FAN && std::fabs(MathExtra::dot3(w, fan_normal)) > radius[i]) continue;
      // angle to the axis <= alpha + delta with sin delta = r / len, compared as cosines
      // (alpha, delta <= 90 deg: alpha + delta <= 180 deg, where the cosine is monotonic)
      const double sd = radius[i] / len, cd = std::sqrt(1.0 - sd * sd);
      if (MathExtra::dot3(w, axis) < len * (cos_alpha * cd - sin_alpha * sd)) continue;
      candidates.push_back(i);
      candidate_image.push_back(m);
      near_bound.push_back(len - radius[i]);
    }
  }
  order.resize(candidates.size());
  for (std::size_t m = 0; m < order.size(); ++m) order[m] = static_cast<int>(m);
  std::sort(order.begin(), order.end(), [this](int a, int b) {
    return near_bound[a] < near_bound[b] || (near_bound[a] == near_bound[b] && a < b);
  });

  // first hit per ray among the own atoms, then among all ranks' (one collective); the
  // result (smallest t, equal t to the lower ID) does not depend on the search order
  best_local.assign(2 * (size_t) nrays, 0.0);
  best_index.assign(nrays, -1);
  best_image.assign(nrays, 0);
  tagint *tag = atom->tag;
  for (int j = 0; j < nrays; ++j) {
    const double *dir = &rays[3 * (size_t) j];
    double tbest = NO_HIT;
    tagint tagbest = 0;
    int ibest = -1, imagebest = 0;
    for (int m : order) {
      if (near_bound[m] > tbest) break;
      const int i = candidates[m];
      const double *shift = &image_shifts[3 * (size_t) candidate_image[m]];
      const double centre[3] = {x[i][0] + shift[0], x[i][1] + shift[1], x[i][2] + shift[2]};
      const double t = GL::ray_sphere_entry(origin, dir, centre, radius[i]);
      if (t < 0.0) continue;
      if (t < tbest || (t == tbest && tag[i] < tagbest)) {
        tbest = t;
        tagbest = tag[i];
        ibest = i;
        imagebest = candidate_image[m];
      }
    }
    best_local[2 * (size_t) j] = tbest;
    best_local[2 * (size_t) j + 1] = static_cast<double>(tagbest);
    best_index[j] = ibest;
    best_image[j] = imagebest;
  }
  best_global.resize(2 * (size_t) nrays);
  MPI_Allreduce(best_local.data(), best_global.data(), nrays, pair_type, min_op, world);

  // the owner of the first particle on a ray applies its drop; rank 0 books the misses
  bigint hits = 0;
  for (int j = 0; j < nrays; ++j) {
    const double t = best_global[2 * (size_t) j];
    if (t == NO_HIT) {
      if (comm->me == 0) {
        ledger->book(FixLiquidLedger::SPRAYED, drop_volume);
        ledger->book(FixLiquidLedger::SPRAY_TO_WALL, drop_volume);
      }
      continue;
    }
    ++hits;
    const int i = best_index[j];
    if (i < 0 || best_local[2 * (size_t) j] != t ||
        best_local[2 * (size_t) j + 1] != best_global[2 * (size_t) j + 1])
      continue;
    const double *dir = &rays[3 * (size_t) j];
    // the hit point on the particle itself: the image's less its shift
    const double *shift = &image_shifts[3 * (size_t) best_image[j]];
    const double hit[3] = {origin[0] + t * dir[0] - shift[0], origin[1] + t * dir[1] - shift[1],
                           origin[2] + t * dir[2] - shift[2]};
    deposit(i, hit, drop_volume);
    ledger->book(FixLiquidLedger::SPRAYED, drop_volume);
  }
  ndrops += n;
  nhit += hits;
  nmiss += n - hits;
  ndrops_run += n;
  ++nacting;
  time_acting += platform::walltime() - start;
}

/* ---------------------------------------------------------------------- */

void FixLiquidSpray::post_run()
{
  if (comm->me != 0 || nacting == 0) return;
  utils::logmesg(lmp,
                 "Fix liquid/spray {}: {} acting steps with {} drops in this run, {:.6g} s "
                 "({:.6g} ms per acting step, rank 0)\n",
                 id, nacting, ndrops_run, time_acting, 1.0e3 * time_acting / nacting);
}

/* ----------------------------------------------------------------------
   1 drops sprayed, 2 drops that met a particle, 3 drops that met none (walls),
   4 volume sprayed, 5 volume to the walls, 6 volume due but not yet sprayed (carried);
   the same on every rank, no communication
------------------------------------------------------------------------- */

double FixLiquidSpray::compute_vector(int n)
{
  switch (n) {
    case 0:
      return static_cast<double>(ndrops);
    case 1:
      return static_cast<double>(nhit);
    case 2:
      return static_cast<double>(nmiss);
    case 3:
      return static_cast<double>(ndrops) * drop_volume;
    case 4:
      return static_cast<double>(nmiss) * drop_volume;
    case 5:
      return carry;
    default:
      return 0.0;
  }
}

/* ----------------------------------------------------------------------
   version, seed, random numbers drawn, carried volume, drops, hits, misses
------------------------------------------------------------------------- */

void FixLiquidSpray::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[7] = {(double) RESTART_VERSION, (double) seed, (double) ndrawn, carry,
                          (double) ndrops,          (double) nhit, (double) nmiss};
  int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 7, fp);
}

void FixLiquidSpray::restart(char *buf)
{
  double list[7];
  memcpy(list, buf, sizeof(list));
  if ((int) list[0] != RESTART_VERSION)
    error->all(FLERR, "Fix liquid/spray: restart record of version {}, this build reads {}",
               (int) list[0], RESTART_VERSION);
  if ((std::uint64_t) list[1] != seed && comm->me == 0)
    error->warning(FLERR,
                   "Fix liquid/spray: the restart file's seed {} differs from the input's {}; "
                   "the stream continues with the input's seed",
                   (bigint) list[1], (bigint) seed);
  ndrawn = (std::uint64_t) list[2];
  carry = list[3];
  ndrops = (bigint) list[4];
  nhit = (bigint) list[5];
  nmiss = (bigint) list[6];
}
