// Spray nozzles and drying inside LAMMPS: fix liquid/spray wets only the first particle along a
// ray (a shadowed particle gets nothing), on the side facing the nozzle; drops that meet no
// particle are booked as caught by the walls; sprayed volume + carried fraction = rate * time;
// fix liquid/evaporate dries a film drop linearly; compute liquid/budget stays constant and
// compute liquid/cv gives std/mean; bad input stops with an error naming the argument.
#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "compute.h"
#include "fix.h"
#include "lammps.h"
#include "liquid_evaporation.h"
#include "liquid_lattice.h"
#include "liquid_rotation.h"
#include "modify.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using LAMMPS_NS::AtomVecSphereLiquid;
using ::testing::ContainsRegex;

namespace {

constexpr double R = 1.0e-3;
constexpr int NPOINTS = 151;
const std::string DRY = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                        "tangential mindlin NULL 0.9258 0.5";
enum {
  B_PARTICLES = 0,
  B_BRIDGES,
  B_WALLS,
  B_TOTAL,
  B_REMOVED,
  B_ADDED,
  B_SPRAYED,
  B_TO_WALLS,
  B_EVAPORATED
};

class LiquidSprayTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "LiquidSprayTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // particles of radius R at the given positions (no integrator: they stay put), lattice
  // particles with contact angle theta (pair_style granular/liquid) or film (npoints 1)
  void make_beads(const std::vector<std::array<double, 3>> &xyz, int npoints = NPOINTS,
                  double theta_deg = 40.0, const std::string &boundary = "f f f")
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere/liquid " + std::to_string(npoints));
    command("atom_modify map array");
    command("boundary " + boundary);
    command("comm_modify vel yes");
    command("region box block -0.02 0.02 -0.02 0.02 -0.02 0.02");
    command("create_box 1 box");
    for (const auto &p : xyz)
      command(fmt::format("create_atoms 1 single {} {} {}", p[0], p[1], p[2]));
    command("set type 1 diameter " + std::to_string(2 * R));
    command("set type 1 density 2500");
    command("pair_style granular/liquid");
    command("pair_coeff * * " + DRY + " liquid mikami surface_tension 0.0728 contact_angle " +
            std::to_string(theta_deg) + " transfer radius");
    command("timestep 1.0e-6");
    command("compute budget all liquid/budget");
    command("compute cv all liquid/cv");
    END_HIDE_OUTPUT();
  }
  int index(int id) { return lmp->atom->map(id); }
  const double *lattice_liquid(int id)
  {
    auto *avec = dynamic_cast<AtomVecSphereLiquid *>(lmp->atom->avec);
    return avec->get_liquid()[index(id)];
  }
  double total_liquid(int id, int npoints = NPOINTS)
  {
    double sum = 0.0;
    for (int k = 0; k < npoints; ++k) sum += lattice_liquid(id)[k];
    return sum;
  }
  double budget(int which)
  {
    auto *compute = lmp->modify->get_compute_by_id("budget");
    compute->compute_vector();
    return compute->vector[which];
  }
  double spray(int which) { return lmp->modify->get_fix_by_id("spray")->compute_vector(which); }
  void run(int n)
  {
    BEGIN_HIDE_OUTPUT();
    command("run " + std::to_string(n));
    END_HIDE_OUTPUT();
  }
};

}    // namespace

// two beads on the nozzle's axis, one below the other: the upper one takes every drop, the
// lower one, in its shadow, none; a bead beside the cone gets nothing either
TEST_F(LiquidSprayTest, OnlyTheFirstParticleAlongARayIsWet)
{
  make_beads({{0.0, 0.0, 0.0}, {0.0, 0.0, -0.004}, {0.006, 0.0, -0.002}});
  BEGIN_HIDE_OUTPUT();
  // 3 degrees around -z from 10 mm above the upper bead: the cone's footprint (0.5 mm) lies
  // inside the upper bead
  command("fix spray all liquid/spray 10 4242 rate 1.0e-6 drop 1.0e-12 nozzle 0 0 0.010 "
          "direction 0 0 -1 cone 3");
  END_HIDE_OUTPUT();
  run(100);
  EXPECT_EQ(spray(0), 100.0);
  EXPECT_EQ(spray(1), 100.0);
  EXPECT_EQ(spray(2), 0.0);
  EXPECT_NEAR(total_liquid(1), 100 * 1.0e-12, 1e-24);
  EXPECT_EQ(total_liquid(2), 0.0);
  EXPECT_EQ(total_liquid(3), 0.0);
  // the budget: sprayed = on particles, total constant (zero)
  EXPECT_NEAR(budget(B_SPRAYED), 1.0e-10, 1e-22);
  EXPECT_EQ(budget(B_TO_WALLS), 0.0);
  EXPECT_NEAR(budget(B_TOTAL), 0.0, 1e-24);
  // std/mean of (1e-10, 0, 0): sqrt(2)
  auto *cv = lmp->modify->get_compute_by_id("cv");
  EXPECT_NEAR(cv->compute_scalar(), std::sqrt(2.0), 1e-12);

  // move the upper bead away: now the lower one is hit
  BEGIN_HIDE_OUTPUT();
  command("set atom 1 x 0.01");
  END_HIDE_OUTPUT();
  run(100);
  EXPECT_NEAR(total_liquid(1), 1.0e-10, 1e-24);
  EXPECT_NEAR(total_liquid(2), 1.0e-10, 1e-24);
  EXPECT_EQ(total_liquid(3), 0.0);
}

// a rotated lattice bead under an oblique nozzle: every wet lattice point, rotated into the
// world frame with the bead's quaternion, faces the nozzle
TEST_F(LiquidSprayTest, LiquidLandsOnTheSideFacingTheNozzle)
{
  make_beads({{0.0, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command("set atom 1 quat 1 2 3 70");
  // from (+x, +z) towards the bead, a cone of 5 degrees that covers the bead's face
  command("fix spray all liquid/spray 1 7 rate 1.0e-7 drop 1.0e-13 nozzle 0.008 0 0.006 "
          "direction -0.8 0 -0.6 cone 5");
  END_HIDE_OUTPUT();
  run(50);
  // 50 drops due; rate dt / drop rounds below 1 in the first step: 49 whole drops, every one
  // on the bead
  ASSERT_EQ(spray(0), 49.0);
  ASSERT_EQ(spray(1), 49.0);
  const double *q = lmp->atom->quat[index(1)];
  const GranularLiquid::FibonacciLattice lattice(NPOINTS);
  const double to_nozzle[3] = {0.8, 0.0, 0.6};
  int wet = 0;
  double wet_sum = 0.0;
  for (int k = 0; k < NPOINTS; ++k) {
    const double v = lattice_liquid(1)[k];
    if (v <= 0.0) continue;
    ++wet;
    wet_sum += v;
    double pw[3];
    GranularLiquid::body_to_world(q, lattice.point(k), pw);
    const double c = pw[0] * to_nozzle[0] + pw[1] * to_nozzle[1] + pw[2] * to_nozzle[2];
    EXPECT_GT(c, 0.5) << "wet point " << k << " faces away from the nozzle";
  }
  EXPECT_GT(wet, 0);
  EXPECT_NEAR(wet_sum, 49 * 1.0e-13, 1e-25);
  // and the compute's budget: all on the particle
  EXPECT_NEAR(budget(B_PARTICLES), budget(B_SPRAYED), 1e-25);
}

// a nozzle aimed past every particle: all drops go to the walls, booked as such
TEST_F(LiquidSprayTest, DropsThatMeetNoParticleAreBookedAsCaughtByWalls)
{
  make_beads({{0.0, 0.0, 0.0}, {0.003, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command("fix spray all liquid/spray 5 11 rate 2.0e-7 drop 1.0e-13 nozzle 0 0 0.01 "
          "direction 0 0 1 fan 30 1 0 0");
  END_HIDE_OUTPUT();
  run(100);
  EXPECT_EQ(spray(0), 200.0);
  EXPECT_EQ(spray(2), 200.0);
  EXPECT_NEAR(spray(4), 200 * 1.0e-13, 1e-24);
  EXPECT_EQ(total_liquid(1) + total_liquid(2), 0.0);
  EXPECT_NEAR(budget(B_TO_WALLS), 2.0e-11, 1e-24);
  EXPECT_NEAR(budget(B_SPRAYED), 2.0e-11, 1e-24);
  EXPECT_NEAR(budget(B_TOTAL), 0.0, 1e-26);
}

// sprayed volume = whole drops; the fraction of a drop still due is carried, so that
// sprayed + carried = rate * elapsed time, also with a rate from a variable
TEST_F(LiquidSprayTest, SprayedPlusCarriedEqualsRateTimesTime)
{
  make_beads({{0.0, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command("variable r equal 3.3e-7*(1+0.5*sin(step/10.0))");
  command("variable sum equal 0.0");
  command("fix spray all liquid/spray 3 5 rate v_r drop 7.0e-13 nozzle 0 0 0.01 "
          "direction 0 0 -1 cone 2");
  END_HIDE_OUTPUT();
  double expected = 0.0;
  for (int block = 0; block < 10; ++block) {
    run(30);
    // the fix acted at steps 3, 6, ... with the rate of that step times 3 dt
  }
  for (int step = 3; step <= 300; step += 3)
    expected += 3.3e-7 * (1 + 0.5 * std::sin(step / 10.0)) * 3.0e-6;
  const double sprayed = spray(3), carried = spray(5);
  EXPECT_GE(carried, 0.0);
  EXPECT_LT(carried, 7.0e-13);
  EXPECT_NEAR((sprayed + carried) / expected, 1.0, 1e-13);
  EXPECT_NEAR(sprayed, spray(0) * 7.0e-13, 1e-25);
  EXPECT_NEAR(total_liquid(1), sprayed, 1e-24);
}

// the same seed gives the same drops; another seed other ones
TEST_F(LiquidSprayTest, SeedMakesTheSprayReproducible)
{
  auto wet_pattern = [this](int seed) {
    make_beads({{0.0, 0.0, 0.0}});
    BEGIN_HIDE_OUTPUT();
    command(fmt::format("fix spray all liquid/spray 1 {} rate 1.0e-7 drop 1.0e-14 nozzle 0 0 "
                        "0.004 direction 0 0 -1 cone 10",
                        seed));
    END_HIDE_OUTPUT();
    run(20);
    std::vector<double> v(lattice_liquid(1), lattice_liquid(1) + NPOINTS);
    BEGIN_HIDE_OUTPUT();
    command("clear");
    END_HIDE_OUTPUT();
    return v;
  };
  const auto a = wet_pattern(3), b = wet_pattern(3), c = wet_pattern(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// periodic in x: a ray that leaves the box through x = 0.02 meets the periodic image of a bead
// near x = -0.02, and lands on the side of the bead that faces the nozzle's image; with
// images 0 the same drops are caught by the walls
TEST_F(LiquidSprayTest, RaysCrossPeriodicBoundaries)
{
  make_beads({{-0.019, 0.0, 0.0}}, NPOINTS, 40.0, "p f f");
  // aimed at the image at x = 0.021 from 10 mm above and 6 mm before it
  const double dir[3] = {0.006, 0.0, -0.010};
  const double len = std::sqrt(dir[0] * dir[0] + dir[2] * dir[2]);
  BEGIN_HIDE_OUTPUT();
  command("fix spray all liquid/spray 10 11 rate 1.0e-6 drop 1.0e-12 nozzle 0.015 0 0.010 "
          "direction 0.006 0 -0.010 cone 3");
  END_HIDE_OUTPUT();
  run(100);
  EXPECT_EQ(spray(1), 100.0);
  EXPECT_EQ(spray(2), 0.0);
  EXPECT_NEAR(total_liquid(1), 1.0e-10, 1e-24);
  const GranularLiquid::FibonacciLattice lattice(NPOINTS);
  int wet = 0;
  for (int k = 0; k < NPOINTS; ++k) {
    if (lattice_liquid(1)[k] <= 0.0) continue;
    ++wet;
    // identity quaternion: body frame = world frame; the wet side faces back along the ray
    const double *p = lattice.point(k);
    EXPECT_GT(-(p[0] * dir[0] + p[2] * dir[2]) / len, 0.5);
  }
  EXPECT_GT(wet, 0);
  EXPECT_NEAR(budget(B_TOTAL), 0.0, 1e-24);

  BEGIN_HIDE_OUTPUT();
  command("unfix spray");
  command("fix spray all liquid/spray 10 11 rate 1.0e-6 drop 1.0e-12 nozzle 0.015 0 0.010 "
          "direction 0.006 0 -0.010 cone 3 images 0");
  END_HIDE_OUTPUT();
  run(100);
  EXPECT_EQ(spray(1), 0.0);
  EXPECT_EQ(spray(2), 100.0);
  EXPECT_NEAR(total_liquid(1), 1.0e-10, 1e-24);
  EXPECT_NEAR(budget(B_TO_WALLS), 1.0e-10, 1e-24);
  TEST_FAILURE(".*Fix liquid/spray: images \\(periodic images followed per periodic "
               "direction\\) must be in \\[0, 10\\], got -1.*",
               command("fix s2 all liquid/spray 1 1 rate 1e-6 drop 1e-12 nozzle 0 0 0.01 "
                       "direction 0 0 -1 images -1"););
}

// film particles: each drop spreads evenly; evaporation of a film drop is linear in time,
// dV/dt = -k 4 pi r^2, and the budget's evaporated column takes what left
TEST_F(LiquidSprayTest, FilmDropSpreadsAndDriesLinearly)
{
  make_beads({{0.0, 0.0, 0.0}}, 1, 0.0);
  BEGIN_HIDE_OUTPUT();
  command("fix spray all liquid/spray 1 1 rate 1.0e-6 drop 1.0e-12 nozzle 0 0 0.01 "
          "direction 0 0 -1 cone 1");
  END_HIDE_OUTPUT();
  run(100);
  const double v0 = total_liquid(1, 1);
  EXPECT_NEAR(v0, 1.0e-10, 1e-24);
  BEGIN_HIDE_OUTPUT();
  command("unfix spray");
  command("variable k equal 2.0e-6");
  command("fix dry all liquid/evaporate 2 v_k");
  END_HIDE_OUTPUT();
  run(200);
  const double area = 4.0 * M_PI * R * R;
  const double expected = v0 - 2.0e-6 * area * 200 * 1.0e-6;
  EXPECT_NEAR(total_liquid(1, 1) / expected, 1.0, 1e-12);
  EXPECT_NEAR(budget(B_EVAPORATED), v0 - total_liquid(1, 1), 1e-24);
  EXPECT_NEAR(lmp->modify->get_fix_by_id("dry")->compute_scalar(), budget(B_EVAPORATED), 1e-26);
  EXPECT_NEAR(budget(B_TOTAL), 0.0, 1e-24);
  // dried out: never below zero, only what was there is booked (k 1e-3: 8000 steps)
  BEGIN_HIDE_OUTPUT();
  command("variable k equal 1.0e-3");
  END_HIDE_OUTPUT();
  run(10000);
  EXPECT_EQ(total_liquid(1, 1), 0.0);
  EXPECT_NEAR(budget(B_EVAPORATED), budget(B_SPRAYED), 1e-24);
}

// lattice particle: the drop's points dry by their wetted area; the total is conserved
TEST_F(LiquidSprayTest, LatticeDropDriesAndTheBudgetHolds)
{
  make_beads({{0.0, 0.0, 0.0}, {0.0025, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command("set_liquid all volume 1.0e-11");
  command("fix spray all liquid/spray 2 9 rate 1.0e-6 drop 3.0e-13 nozzle 0.001 0 0.01 "
          "direction 0 0 -1 cone 10");
  command("fix dry all liquid/evaporate 1 1.0e-4");
  END_HIDE_OUTPUT();
  const double initial = budget(B_TOTAL);
  run(300);
  EXPECT_GT(budget(B_SPRAYED), 0.0);
  EXPECT_GT(budget(B_EVAPORATED), 0.0);
  EXPECT_GT(budget(B_TO_WALLS), 0.0);
  EXPECT_NEAR(budget(B_TOTAL) / initial, 1.0, 1e-13);
  const double held = budget(B_PARTICLES);
  EXPECT_NEAR(held, 2.0e-11 + budget(B_SPRAYED) - budget(B_TO_WALLS) - budget(B_EVAPORATED),
              1e-13 * held);
}

// the free surface of the toroidal bridge of volume v at contact (Derjaguin radius r_eq,
// contact angle theta), from its shape by bisection on the filling angle: not the table
double toroidal_free_area(double v, double r_eq, double theta)
{
  const double vhat = v / (r_eq * r_eq * r_eq);
  double lo = 0.0, hi = M_PI / 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (GranularLiquid::toroidal_bridge_at_contact(mid, theta).volume < vhat ? lo : hi) = mid;
  }
  return r_eq * r_eq * GranularLiquid::toroidal_bridge_at_contact(0.5 * (lo + hi), theta).free_area;
}

// bridges yes: a bridge between two touching film beads and one to a wall dry by their free
// surface, dV/dt = -k A(V), integrated here step by step; the fix's second element and the
// budget's evaporated column book it, the total stays constant; dried up, the bridges are
// gone and the budget still holds
TEST_F(LiquidSprayTest, BridgesDryByTheirFreeSurface)
{
  const double theta = 40.0 * M_PI / 180.0, theta_wall = 20.0 * M_PI / 180.0;
  make_beads({{0.0, 0.0, 0.0}, {0.0019, 0.0, 0.0}, {0.006, 0.0, -0.0109}}, 1, 40.0);
  BEGIN_HIDE_OUTPUT();
  command("set_liquid all volume 2.0e-11");
  command("fix floor all wall/gran/liquid granular " + DRY +
          " zplane -0.0118 NULL liquid mikami surface_tension 0.0728 contact_angle 20");
  END_HIDE_OUTPUT();
  run(1);
  // the liquid held by each style: the budget's rows (pair style first, then the wall)
  auto held_by = [this](int row) {
    auto *compute = lmp->modify->get_compute_by_id("budget");
    compute->compute_array();
    return compute->array[row][0];
  };
  const double v_pair0 = held_by(0);
  double v_wall = held_by(1);
  EXPECT_NEAR(v_pair0 + v_wall, budget(B_BRIDGES) + budget(B_WALLS), 1e-26);
  ASSERT_GT(v_pair0, 0.0);
  ASSERT_GT(v_wall, 0.0);
  const double initial = budget(B_TOTAL);
  const double k = 2.0e-3, dt = 1.0e-6;
  const int nevery = 5, nsteps = 400;
  BEGIN_HIDE_OUTPUT();
  command(fmt::format("fix dry all liquid/evaporate {} {} bridges yes", nevery, k));
  END_HIDE_OUTPUT();
  run(nsteps);
  double v_pair = v_pair0;
  const double wall0 = v_wall;
  for (int n = 0; n < nsteps / nevery; ++n) {
    v_pair -= k * toroidal_free_area(v_pair, R, theta) * nevery * dt;
    v_wall -= k * toroidal_free_area(v_wall, 2.0 * R, 0.5 * (theta + theta_wall)) * nevery * dt;
  }
  ASSERT_GT(v_pair, 0.5 * v_pair0);    // dried noticeably, not yet gone
  ASSERT_LT(v_pair, 0.99 * v_pair0);
  const double held_pair = held_by(0), held_wall = held_by(1);
  EXPECT_NEAR(held_pair / v_pair, 1.0, 1e-5);
  EXPECT_NEAR(held_wall / v_wall, 1.0, 1e-5);
  auto *dry = lmp->modify->get_fix_by_id("dry");
  EXPECT_NEAR(dry->compute_vector(1), (v_pair0 - held_pair) + (wall0 - held_wall), 1e-24);
  EXPECT_NEAR(dry->compute_scalar(), budget(B_EVAPORATED), 1e-24);
  EXPECT_NEAR(budget(B_TOTAL), initial, 1e-13 * budget(B_PARTICLES));
  // until nothing is left: the bridges are gone, their contacts stay, the budget holds
  BEGIN_HIDE_OUTPUT();
  command("unfix dry");
  command("fix dry all liquid/evaporate 10 1.0 bridges yes");
  END_HIDE_OUTPUT();
  run(2000);
  EXPECT_EQ(budget(B_BRIDGES), 0.0);
  EXPECT_EQ(budget(B_PARTICLES), 0.0);
  EXPECT_NEAR(budget(B_TOTAL), initial, 1e-13 * 6.0e-11);
}

// bridges no (the default) leaves the bridges alone
TEST_F(LiquidSprayTest, BridgesKeepTheirLiquidWithBridgesNo)
{
  make_beads({{0.0, 0.0, 0.0}, {0.0019, 0.0, 0.0}}, 1, 40.0);
  BEGIN_HIDE_OUTPUT();
  command("set_liquid all volume 2.0e-11");
  END_HIDE_OUTPUT();
  run(1);
  const double v0 = budget(B_BRIDGES);
  ASSERT_GT(v0, 0.0);
  BEGIN_HIDE_OUTPUT();
  command("fix dry all liquid/evaporate 1 1.0e-3");
  END_HIDE_OUTPUT();
  run(50);
  EXPECT_EQ(budget(B_BRIDGES), v0);
  EXPECT_EQ(lmp->modify->get_fix_by_id("dry")->compute_vector(1), 0.0);
  EXPECT_GT(lmp->modify->get_fix_by_id("dry")->compute_vector(0), 0.0);
}

// without pair_style granular/liquid the fix's own contact_angle shapes the drop: a narrow
// spray wets a cap of lattice points around the top of the bead
TEST_F(LiquidSprayTest, OwnContactAngleWithoutTheLiquidPairStyle)
{
  BEGIN_HIDE_OUTPUT();
  command("units si");
  command("atom_style sphere/liquid " + std::to_string(NPOINTS));
  command("atom_modify map array");
  command("region box block -0.02 0.02 -0.02 0.02 -0.02 0.02");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("set type 1 diameter " + std::to_string(2 * R));
  command("set type 1 density 2500");
  command("timestep 1.0e-6");
  command("fix spray all liquid/spray 1 2 rate 6.0e-8 drop 5.0e-12 nozzle 0 0 0.01 "
          "direction 0 0 -1 cone 0.5 contact_angle 30 drop_shape exact");
  END_HIDE_OUTPUT();
  run(100);
  ASSERT_EQ(spray(1), 1.0);
  const GranularLiquid::FibonacciLattice lattice(NPOINTS);
  int wet = 0;
  for (int k = 0; k < NPOINTS; ++k) {
    if (lattice_liquid(1)[k] <= 0.0) continue;
    ++wet;
    EXPECT_GT(lattice.point(k)[2], 0.5);    // identity quaternion: body frame = world frame
  }
  EXPECT_GT(wet, 1);    // a drop of 5e-12 (1.2e-3 of the bead) covers several points
  EXPECT_NEAR(total_liquid(1), 5.0e-12, 1e-25);
}

// a restart continues the random stream and the carried fraction: two runs of 60 steps with
// write_restart / read_restart in between wet the bead exactly like one run of 120
TEST_F(LiquidSprayTest, RestartContinuesTheStream)
{
  const std::string fix = "fix spray all liquid/spray 3 21 rate 3.1e-7 drop 1.0e-13 nozzle "
                          "0.0005 0 0.006 direction 0 0 -1 cone 12";
  make_beads({{0.0, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command(fix);
  END_HIDE_OUTPUT();
  run(120);
  const std::vector<double> straight(lattice_liquid(1), lattice_liquid(1) + NPOINTS);
  const double drops = spray(0), misses = spray(2), carried = spray(5);
  BEGIN_HIDE_OUTPUT();
  command("clear");
  END_HIDE_OUTPUT();

  make_beads({{0.0, 0.0, 0.0}});
  BEGIN_HIDE_OUTPUT();
  command(fix);
  END_HIDE_OUTPUT();
  run(60);
  BEGIN_HIDE_OUTPUT();
  command("write_restart spray_restart.tmp");
  command("clear");
  command("read_restart spray_restart.tmp");
  command("pair_coeff * * " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 40 transfer radius");
  command("timestep 1.0e-6");
  command("compute budget all liquid/budget");
  command(fix);
  END_HIDE_OUTPUT();
  run(60);
  const std::vector<double> restarted(lattice_liquid(1), lattice_liquid(1) + NPOINTS);
  EXPECT_EQ(spray(0), drops);
  EXPECT_EQ(spray(2), misses);
  EXPECT_GT(misses, 0.0);
  EXPECT_DOUBLE_EQ(spray(5), carried);
  for (int k = 0; k < NPOINTS; ++k) EXPECT_DOUBLE_EQ(restarted[k], straight[k]) << k;
  // the ledger came through the restart: sprayed and to-walls columns, total zero
  EXPECT_NEAR(budget(B_SPRAYED), drops * 1.0e-13, 1e-24);
  EXPECT_NEAR(budget(B_TO_WALLS), misses * 1.0e-13, 1e-24);
  EXPECT_NEAR(budget(B_TOTAL), 0.0, 1e-24);
  std::remove("spray_restart.tmp");
}

TEST_F(LiquidSprayTest, BadInputStopsWithAnError)
{
  make_beads({{0.0, 0.0, 0.0}});
  const std::string rest = " rate 1e-6 drop 1e-12 nozzle 0 0 0.01 direction 0 0 -1";
  TEST_FAILURE(".*Fix liquid/spray: N \\(spray every N steps\\) must be > 0, got 0.*",
               command("fix s all liquid/spray 0 1" + rest););
  TEST_FAILURE(".*Fix liquid/spray: seed must be a positive integer, got -3.*",
               command("fix s all liquid/spray 1 -3" + rest););
  TEST_FAILURE(".*Fix liquid/spray: drop volume must be > 0, got 0.*",
               command("fix s all liquid/spray 1 1 rate 1e-6 drop 0 nozzle 0 0 0.01 direction 0 "
                       "0 -1"););
  TEST_FAILURE(".*Fix liquid/spray: rate \\(liquid volume per time\\) must be >= 0, got -1.*",
               command("fix s all liquid/spray 1 1 rate -1 drop 1e-12 nozzle 0 0 0.01 "
                       "direction 0 0 -1"););
  TEST_FAILURE(".*Fix liquid/spray: cone half angle must be in \\(0, 90\\] degrees, got 95.*",
               command("fix s all liquid/spray 1 1" + rest + " cone 95"););
  TEST_FAILURE(".*Fix liquid/spray: direction must not be the zero vector.*",
               command("fix s all liquid/spray 1 1 rate 1e-6 drop 1e-12 nozzle 0 0 0.01 "
                       "direction 0 0 0"););
  TEST_FAILURE(".*Fix liquid/spray: the fan vector must not be zero or parallel to direction.*",
               command("fix s all liquid/spray 1 1" + rest + " fan 20 0 0 2"););
  TEST_FAILURE(".*Fix liquid/spray: keyword nozzle \\(x y z\\) is missing.*",
               command("fix s all liquid/spray 1 1 rate 1e-6 drop 1e-12 direction 0 0 -1"););
  TEST_FAILURE(".*Fix liquid/spray: unknown keyword splash.*",
               command("fix s all liquid/spray 1 1" + rest + " splash yes"););
  TEST_FAILURE(".*Fix liquid/evaporate: k \\(evaporated volume per wetted area and time\\) "
               "must be >= 0, got -2.*",
               command("fix e all liquid/evaporate 1 -2"););
  TEST_FAILURE(".*Fix liquid/evaporate: N \\(act every N steps\\) must be > 0, got 0.*",
               command("fix e all liquid/evaporate 0 1e-6"););
  TEST_FAILURE(".*Expected boolean parameter instead of 'maybe'.*",
               command("fix e all liquid/evaporate 1 1e-6 bridges maybe"););
  TEST_FAILURE(".*Compute liquid/cv: basis must be volume, mass or area, got number.*",
               command("compute c2 all liquid/cv basis number"););
  BEGIN_HIDE_OUTPUT();
  command("fix s all liquid/spray 1 1 rate v_missing drop 1e-12 nozzle 0 0 0.01 direction 0 0 "
          "-1");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Fix liquid/spray: rate: variable missing does not exist.*", command("run 1"););
}
