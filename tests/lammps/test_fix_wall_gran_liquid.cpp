// fix wall/gran/liquid and wall/gran/region/liquid: a sphere pulled off a flat wall and off a
// moving region wall, against the kernels; liquid returned or kept; input errors.
#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "fix.h"
#include "lammps.h"
#include "liquid_bridge_laws.h"
#include "liquid_viscous.h"
#include "liquid_young_laplace.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_granular_liquid.h"
#include "update.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using LAMMPS_NS::AtomVecSphereLiquid;
using ::testing::ContainsRegex;

namespace GL = GranularLiquid;

namespace {

constexpr double RADIUS = 0.92e-3;
constexpr double GAMMA = 0.0728;
constexpr double THETA_PARTICLE = 20.0 * M_PI / 180.0;
constexpr double THETA_WALL = 40.0 * M_PI / 180.0;
constexpr double DT = 1.0e-6;
constexpr double SPEED = 0.01;
constexpr int NPOINTS = 151;
const std::string DRY = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                        "tangential mindlin NULL 0.9258 0.5 rolling sds 1.0e3 0.0 0.01";

enum { NBRIDGES, VBRIDGES, RESERVOIR, FORMED, RUPTURED };

class WallLiquidTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "WallLiquidTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // one wet film bead (5 wt.% water) at height RADIUS + gap above z = 0, nothing integrated
  void make_bead(double gap)
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere/liquid " + std::to_string(NPOINTS));
    command("atom_modify map array");
    command("boundary f f f");
    command("comm_modify vel yes");
    command("region box block -0.004 0.004 -0.004 0.004 -0.001 0.007");
    command("create_box 1 box");
    command("create_atoms 1 single 0 0 " + std::to_string(RADIUS + gap));
    command("set type 1 diameter " + std::to_string(2 * RADIUS));
    command("set type 1 density 2500");
    command("set_liquid all mass_fraction 0.05 density 1000");
    command("pair_style granular/liquid");
    command("pair_coeff 1 1 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 20 wetting film");
    command("timestep " + std::to_string(DT));
    command("thermo 0");
    END_HIDE_OUTPUT();
  }

  void add_wall(const std::string &wall_args)
  {
    BEGIN_HIDE_OUTPUT();
    command("fix wall all " + wall_args);
    END_HIDE_OUTPUT();
  }

  void move_bead(double speed)
  {
    BEGIN_HIDE_OUTPUT();
    command("fix move all move linear 0 0 " + std::to_string(speed));
    // runs with "pre no" skip init(): a new fix move needs one full setup
    command("run 0 post no");
    END_HIDE_OUTPUT();
  }

  void run(int nsteps)
  {
    BEGIN_HIDE_OUTPUT();
    command("run " + std::to_string(nsteps) + " pre no post no");
    END_HIDE_OUTPUT();
  }

  double particle_liquid()
  {
    auto *avec = dynamic_cast<AtomVecSphereLiquid *>(lmp->atom->avec);
    double sum = 0.0;
    for (int k = 0; k < NPOINTS; ++k) sum += avec->get_liquid()[0][k];
    return sum;
  }
  double wall(int n) { return lmp->modify->get_fix_by_id("wall")->compute_vector(n); }
  double z() { return lmp->atom->x[0][2]; }
  double fz() { return lmp->atom->f[0][2]; }
};

const GL::BridgeLawOptions MIKAMI;    // defaults: Mikami (log10 reading), Mikami rupture

}    // namespace

TEST_F(WallLiquidTest, ExactSpherePlaneBridge)
{
  // young/laplace and rupture exact: the table of the exact sphere-plane bridge, compared with
  // the direct solver (force within 1 %, rupture distance within 1e-3)
  make_bead(5.0e-6);
  add_wall("wall/gran/liquid granular " + DRY +
           " zplane 0.0 NULL liquid young/laplace surface_tension 0.0728 contact_angle 40");
  move_bead(-SPEED);
  run(1000);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double vbridge = wall(VBRIDGES);
  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  END_HIDE_OUTPUT();
  move_bead(SPEED);
  const auto exact = GL::YoungLaplaceBridge::sphere_plane(RADIUS, THETA_PARTICLE, THETA_WALL);
  const double s_rupture = exact.rupture_distance(vbridge);
  ASSERT_GT(s_rupture, 1.0e-5);
  int samples = 0;
  double previous_gap = 0.0;
  while (wall(NBRIDGES) > 0.0) {
    const double remaining = s_rupture - (z() - RADIUS);
    run(remaining > 400 * SPEED * DT ? 300 : 1);
    if (wall(NBRIDGES) == 0.0) break;
    previous_gap = z() - RADIUS;
    if (previous_gap <= 0.0 || samples > 20) continue;
    const double expected = exact.force(vbridge, previous_gap, GAMMA);
    EXPECT_NEAR(-fz(), expected, 0.01 * expected) << "gap " << previous_gap;
    samples++;
  }
  EXPECT_GT(samples, 5);
  EXPECT_NEAR(previous_gap, s_rupture, 1e-3 * s_rupture + 2 * SPEED * DT);
}

TEST_F(WallLiquidTest, WallFixesShareTheirExactTables)
{
  // three wall fixes with exact laws, two of them with the same wall: two sphere-plane tables
  // are built, once, and kept for the next run while nothing changed
  make_bead(5.0e-6);
  const std::string law = " liquid young/laplace surface_tension 0.0728 contact_angle ";
  BEGIN_HIDE_OUTPUT();
  // little liquid: the tables' ranges follow the load (below their cap of 0.05 R^3)
  command("set_liquid all mass_fraction 0.0001 density 1000");
  command("fix floor all wall/gran/liquid granular " + DRY + " zplane 0.0 NULL" + law + "40");
  command("fix lid all wall/gran/liquid granular " + DRY + " zplane NULL 0.006" + law + "40");
  command("region side block -0.003 0.003 -0.003 0.003 -0.001 0.007 side in");
  command("fix side all wall/gran/region/liquid granular " + DRY + " region side" + law + "30");
  END_HIDE_OUTPUT();
  auto *pair = dynamic_cast<LAMMPS_NS::PairGranularLiquid *>(lmp->force->pair);
  ASSERT_NE(pair, nullptr);

  auto count = [](const std::string &text, const std::string &what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  BEGIN_CAPTURE_OUTPUT();
  command("run 0 post no");
  std::string output = END_CAPTURE_OUTPUT();
  EXPECT_EQ(count(output, "sphere-plane Young-Laplace table for type 1"), 2) << output;
  const int builds = pair->bridge_tables().builds();
  EXPECT_EQ(builds, 3);    // the particle pair's table, and one per wall angle
  EXPECT_EQ(pair->bridge_tables().size(), 3);

  BEGIN_CAPTURE_OUTPUT();
  command("run 0 post no");
  output = END_CAPTURE_OUTPUT();
  EXPECT_EQ(count(output, "Young-Laplace table"), 0) << output;
  EXPECT_EQ(pair->bridge_tables().builds(), builds);

  // more liquid: new ranges, new tables; the old ones are dropped at the next set-up
  BEGIN_HIDE_OUTPUT();
  command("set_liquid all mass_fraction 0.0002 density 1000");
  command("run 0 post no");
  END_HIDE_OUTPUT();
  EXPECT_EQ(pair->bridge_tables().builds(), 2 * builds);
  BEGIN_HIDE_OUTPUT();
  command("run 0 post no");
  END_HIDE_OUTPUT();
  EXPECT_EQ(pair->bridge_tables().size(), 3);
  EXPECT_EQ(pair->bridge_tables().builds(), 2 * builds);
}

TEST_F(WallLiquidTest, PullOffFromFlatWallFollowsTheSpherePlaneLaw)
{
  make_bead(5.0e-6);
  add_wall("wall/gran/liquid granular " + DRY +
           " zplane 0.0 NULL liquid mikami surface_tension 0.0728 contact_angle 40");
  const double initial = particle_liquid();
  ASSERT_GT(initial, 0.0);

  move_bead(-SPEED);
  run(1000);    // 5 um gap, then 5 um of overlap
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  EXPECT_EQ(wall(FORMED), 1.0);
  // a film gives the share (1 - cos 30 deg)/2 of its liquid (wall cap angle default 30 deg)
  const double vbridge = wall(VBRIDGES);
  const double expected_volume = initial * 0.5 * (1.0 - std::cos(30.0 * M_PI / 180.0));
  EXPECT_NEAR(vbridge, expected_volume, 1e-14 * expected_volume);
  EXPECT_NEAR(particle_liquid() + vbridge, initial, 1e-14 * initial);

  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  END_HIDE_OUTPUT();
  move_bead(SPEED);
  const double s_rupture = GL::rupture_distance_wall(GL::RuptureLaw::MIKAMI, vbridge, RADIUS,
                                                     THETA_PARTICLE, THETA_WALL);
  ASSERT_GT(s_rupture, 1.0e-5);

  int samples = 0;
  double previous_gap = 0.0, previous_force = 1e30;
  while (wall(NBRIDGES) > 0.0) {
    const double remaining = s_rupture - (z() - RADIUS);
    run(remaining > 200 * SPEED * DT ? 100 : 1);
    if (wall(NBRIDGES) == 0.0) break;
    previous_gap = z() - RADIUS;
    if (previous_gap <= 0.0) continue;
    const double expected = GL::capillary_force_wall(MIKAMI, previous_gap, vbridge, RADIUS,
                                                     THETA_PARTICLE, THETA_WALL, GAMMA);
    ASSERT_GT(expected, 0.0);
    // attraction towards the wall; no dry force, friction or torque while apart
    EXPECT_NEAR(-fz(), expected, 1e-12 * expected) << "gap " << previous_gap;
    EXPECT_EQ(lmp->atom->f[0][0], 0.0);
    EXPECT_EQ(lmp->atom->f[0][1], 0.0);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(lmp->atom->torque[0][d], 0.0);
    EXPECT_LE(-fz(), previous_force);
    previous_force = -fz();
    samples++;
    ASSERT_LT(samples, 100000);
  }
  EXPECT_GT(samples, 50);
  // ruptured in the first step whose gap reached S_c; the whole bridge is back on the bead
  EXPECT_LT(previous_gap, s_rupture);
  EXPECT_GE(z() - RADIUS, s_rupture);
  EXPECT_LT(z() - RADIUS - s_rupture, 2.0 * SPEED * DT);
  EXPECT_EQ(fz(), 0.0);
  EXPECT_EQ(wall(VBRIDGES), 0.0);
  EXPECT_EQ(wall(RUPTURED), 1.0);
  EXPECT_EQ(wall(RESERVOIR), 0.0);
  EXPECT_NEAR(particle_liquid(), initial, 1e-14 * initial);
}

// a bead that starts farther from the wall than the neighbor skin enters the wall fix's list
// of atoms near the wall at a neighbor list build before it can touch, bounces off the wall
// with the inlined dry law, and follows the generic GranularModel's trajectory to round-off
TEST_F(WallLiquidTest, BeadFromBeyondTheSkinBouncesAsWithTheGenericModel)
{
  const double skin = 2.0e-5, start_gap = 5.0 * skin, speed = 0.05;
  struct Bounce {
    double min_gap, z, vz, wz;
    int builds;
  };
  auto bounce = [&](bool fast) {
    make_bead(start_gap);
    BEGIN_HIDE_OUTPUT();
    if (!fast) {
      command("pair_style granular/liquid fast_contact no");
      command("pair_coeff 1 1 " + DRY +
              " liquid mikami surface_tension 0.0728 contact_angle 20 wetting film");
    }
    command("neighbor " + std::to_string(skin) + " bin");
    command("neigh_modify every 1 delay 0 check yes");
    END_HIDE_OUTPUT();
    add_wall("wall/gran/liquid granular " + DRY + " zplane 0.0 NULL liquid none");
    BEGIN_HIDE_OUTPUT();
    command("fix integrate all nve/sphere");
    // falling at an angle, spinning: friction and rolling act during the impact
    command("velocity all set 0.01 0 " + std::to_string(-speed));
    command("set atom 1 omega 0 30 0");
    command("run 0 post no");
    END_HIDE_OUTPUT();
    Bounce b{1e30, 0, 0, 0, 0};
    const int nsteps = (int) (4.0 * start_gap / (speed * DT));
    for (int n = 0; n < nsteps; n += 10) {
      run(10);
      b.min_gap = std::min(b.min_gap, z() - RADIUS);
    }
    b.z = z();
    b.vz = lmp->atom->v[0][2];
    b.wz = lmp->atom->omega[0][1];
    b.builds = lmp->neighbor->ncalls;
    BEGIN_HIDE_OUTPUT();
    command("clear");
    END_HIDE_OUTPUT();
    return b;
  };
  const Bounce fast = bounce(true), generic = bounce(false);
  // it touched the wall (overlap) and left it again, upwards
  EXPECT_LT(fast.min_gap, -1.0e-8);
  EXPECT_GT(fast.min_gap, -1.0e-5);
  EXPECT_GT(fast.z, RADIUS);
  EXPECT_GT(fast.vz, 0.0);
  EXPECT_GT(fast.builds, 2);
  EXPECT_NEAR(fast.min_gap, generic.min_gap, 1e-12 * RADIUS);
  EXPECT_NEAR(fast.z, generic.z, 1e-12 * fast.z);
  EXPECT_NEAR(fast.vz, generic.vz, 1e-9 * fabs(fast.vz));
  EXPECT_NEAR(fast.wz, generic.wz, 1e-9 * fabs(fast.wz) + 1e-12);
  EXPECT_NE(fast.wz, 30.0);    // friction changed the spin
}

TEST_F(WallLiquidTest, KeptWallLiquidIsAReservoirThatReWets)
{
  make_bead(5.0e-6);
  add_wall("wall/gran/liquid granular " + DRY +
           " zplane 0.0 NULL liquid mikami surface_tension 0.0728 contact_angle 40 "
           "wall_cap_angle 45 wall_liquid keep 0.25");
  const double initial = particle_liquid();
  const double cap = 0.5 * (1.0 - std::cos(45.0 * M_PI / 180.0));

  move_bead(-SPEED);
  run(1000);
  const double v1 = wall(VBRIDGES);
  EXPECT_NEAR(v1, cap * initial, 1e-14 * initial);    // the reservoir is empty at first
  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  END_HIDE_OUTPUT();
  move_bead(SPEED);
  run(60000);
  ASSERT_EQ(wall(NBRIDGES), 0.0);
  // the wall keeps the share 0.25 of the ruptured bridge, the bead gets the rest
  EXPECT_NEAR(wall(RESERVOIR), 0.25 * v1, 1e-15 * v1);
  EXPECT_NEAR(particle_liquid(), initial - 0.25 * v1, 1e-14 * initial);

  // second contact: the bead gives its cap, the wall adds a third of that from its reservoir
  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  END_HIDE_OUTPUT();
  move_bead(-SPEED);
  const double before = particle_liquid();
  const double reservoir = wall(RESERVOIR);
  run(60000 + 500);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double given = cap * before;
  const double from_wall = std::min(reservoir, given * 0.25 / 0.75);
  EXPECT_NEAR(wall(VBRIDGES), given + from_wall, 1e-14 * initial);
  EXPECT_NEAR(wall(RESERVOIR), reservoir - from_wall, 1e-15 * initial);
  EXPECT_NEAR(particle_liquid() + wall(VBRIDGES) + wall(RESERVOIR), initial, 1e-14 * initial);
}

TEST_F(WallLiquidTest, BridgeToMovingRegionWallLivesUntilTheRuptureDistance)
{
  // the bead rests at gap 5 um above the plane z = 0, which rises by 10 um and then recedes
  constexpr double GAP0 = 5.0e-6;
  constexpr int TURN = 1000;
  make_bead(GAP0);
  BEGIN_HIDE_OUTPUT();
  command(fmt::format("variable dz equal {}*({}-abs(step-{}))*{}", SPEED, TURN, TURN, DT));
  command("region floor plane 0 0 0 0 0 1 move NULL NULL v_dz");
  END_HIDE_OUTPUT();
  add_wall("wall/gran/region/liquid granular " + DRY +
           " region floor liquid mikami surface_tension 0.0728 contact_angle 40");
  const double initial = particle_liquid();
  run(TURN);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double vbridge = wall(VBRIDGES);
  const double expected_volume = initial * 0.5 * (1.0 - std::cos(30.0 * M_PI / 180.0));
  EXPECT_NEAR(vbridge, expected_volume, 1e-14 * expected_volume);
  const double s_rupture = GL::rupture_distance_wall(GL::RuptureLaw::MIKAMI, vbridge, RADIUS,
                                                     THETA_PARTICLE, THETA_WALL);

  auto wall_gap = [&]() {
    const double step = (double) lmp->update->ntimestep;
    const double dz = SPEED * (TURN - std::fabs(step - TURN)) * DT;
    return z() - dz - RADIUS;
  };
  int samples = 0;
  double previous_gap = 0.0;
  while (wall(NBRIDGES) > 0.0) {
    run(s_rupture - wall_gap() > 200 * SPEED * DT ? 100 : 1);
    if (wall(NBRIDGES) == 0.0) break;
    previous_gap = wall_gap();
    EXPECT_LT(previous_gap, s_rupture);
    if (previous_gap <= 1.0e-9) continue;
    const double expected = GL::capillary_force_wall(MIKAMI, previous_gap, vbridge, RADIUS,
                                                     THETA_PARTICLE, THETA_WALL, GAMMA);
    EXPECT_NEAR(-fz(), expected, 1e-9 * expected) << "gap " << previous_gap;
    samples++;
    ASSERT_LT(samples, 100000);
  }
  EXPECT_GT(samples, 50);
  EXPECT_GE(wall_gap(), s_rupture * (1.0 - 1e-9));
  EXPECT_LT(wall_gap() - s_rupture, 2.0 * SPEED * DT);
  EXPECT_EQ(wall(RUPTURED), 1.0);
  EXPECT_NEAR(particle_liquid(), initial, 1e-14 * initial);
}

TEST_F(WallLiquidTest, BadInputGivesClearErrors)
{
  make_bead(5.0e-6);
  const std::string wall = "fix wall all wall/gran/liquid granular " + DRY + " zplane 0.0 NULL ";
  const std::string law = "liquid mikami surface_tension 0.0728 contact_angle 40";
  TEST_FAILURE(".*Fix wall/gran/liquid: needs the liquid sub-model.*", command(wall););
  TEST_FAILURE(".*wall_cap_angle must be in \\[0, 90\\] degrees, got 100.*",
               command(wall + law + " wall_cap_angle 100"););
  TEST_FAILURE(".*liquid: keyword transfer does not apply to walls.*",
               command(wall + law + " transfer half"););
  TEST_FAILURE(".*liquid: keyword max_volume does not apply to walls.*",
               command(wall + law + " max_volume 1e-9"););
  TEST_FAILURE(".*liquid: keyword viscous_tangential does not apply to walls.*",
               command(wall + law + " viscosity 0.1 min_gap 1e-6 viscous_tangential goldman"););
  TEST_FAILURE(".*viscous_overlap: unknown value 1: expected one of yes, no.*",
               command(wall + law + " viscosity 0.1 min_gap 1e-6 viscous_overlap 1"););
  TEST_FAILURE(".*wall_liquid keep: share must be in \\[0, 1\\), got 1.5.*",
               command(wall + law + " wall_liquid keep 1.5"););
  TEST_FAILURE(".*wall_liquid: unknown value some: expected none or keep.*",
               command(wall + law + " wall_liquid some"););
  TEST_FAILURE(".*give one contact_angle, the wall's.*",
               command(wall + "liquid mikami surface_tension 0.07 contact_angle 40 30"););
  TEST_FAILURE(".*wetting film/lattice is a particle property.*",
               command(wall + law + " wetting lattice"););
  TEST_FAILURE(".*unknown keyword bogus.*", command(wall + law + " bogus 1"););
  TEST_FAILURE(".*contact_angle is required.*",
               command(wall + "liquid mikami surface_tension 0.07"););
  TEST_FAILURE(".*Fix wall/gran/region/liquid: needs the liquid sub-model.*",
               command("fix wall all wall/gran/region/liquid granular " + DRY + " region box"););

  // the particle side comes from pair style granular/liquid
  BEGIN_HIDE_OUTPUT();
  command("pair_style granular");
  command("pair_coeff * * " + DRY);
  command(wall + law);
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Fix wall/gran/liquid: requires pair style granular/liquid.*", command("run 0"););
}

// The viscous part of a wall bridge (viscosity, min_gap): a bead pulled off a flat wall at
// constant speed, obliquely (along z and x); apart, the force is the sphere-plane capillary
// law plus the normal lubrication force along z and the tangential one against the slip of
// its surface along x, with its torque about y, all from the kernels
TEST_F(WallLiquidTest, ViscousWallBridgeForceFollowsTheKernels)
{
  constexpr double MU = 0.05, S0 = 1.0e-6, VX = 0.02;
  make_bead(5.0e-6);
  add_wall("wall/gran/liquid granular " + DRY +
           " zplane 0.0 NULL liquid mikami surface_tension 0.0728 contact_angle 40 viscosity " +
           std::to_string(MU) + " min_gap 1.0e-6");
  move_bead(-SPEED);
  run(1000);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double vbridge = wall(VBRIDGES);
  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  command("fix move all move linear " + std::to_string(VX) + " 0 " + std::to_string(SPEED));
  command("run 0 post no");
  END_HIDE_OUTPUT();
  const GL::ViscousOptions lubrication;
  int samples = 0;
  for (int chunk = 0; chunk < 10; ++chunk) {
    run(100);
    if (wall(NBRIDGES) == 0.0) break;
    const double gap = z() - RADIUS;
    if (!(gap > 0.0)) continue;
    const double fcap =
        GL::capillary_force_wall(MIKAMI, gap, vbridge, RADIUS, THETA_PARTICLE, THETA_WALL, GAMMA);
    const double fn =
        GL::viscous_normal_force_wall(lubrication, gap, SPEED, vbridge, MU, S0, RADIUS);
    const double ct = GL::viscous_tangential_coefficient_wall(gap, MU, S0, RADIUS);
    ASSERT_GT(fn, 0.0);
    // attraction and lubrication towards the wall (-z), slip against the motion along x
    EXPECT_NEAR(-fz(), fcap + fn, 1e-10 * (fcap + fn));
    EXPECT_NEAR(lmp->atom->f[0][0], -ct * VX, 1e-10 * ct * VX);
    EXPECT_NEAR(lmp->atom->torque[0][1], RADIUS * ct * VX, 1e-10 * RADIUS * ct * VX);
    ++samples;
  }
  EXPECT_GE(samples, 5);
}

// The lubrication coefficients of a wall bridge are kept in its history while the gap is at
// most min_gap: a bead held within min_gap of a flat or region wall and drawn off slowly (along
// z, slipping along x) feels, after runs of 100 steps, exactly (bitwise) the kernels' normal
// force, tangential force and torque, as they were computed in every step before the cache
// (surface tension 0: no capillary force, the viscous force is the whole force). Drying the
// bridge (fix liquid/evaporate bridges yes) changes its volume within a run: the normal force
// follows the new volume
TEST_F(WallLiquidTest, ViscousWallCoefficientsAreCachedBitwiseAndFollowTheVolume)
{
  constexpr double MU = 0.05, S0 = 1.0e-6, VX = 0.02, VZ = 1.0e-4, GAP = 0.1e-6;
  const std::string law = fmt::format(
      " liquid mikami surface_tension 0 contact_angle 40 viscosity {:.17g} min_gap {:.17g}", MU,
      S0);
  const GL::ViscousOptions lubrication;
  for (const std::string &wall_args :
       {"wall/gran/liquid granular " + DRY + " zplane 0.0 NULL" + law,
        "wall/gran/region/liquid granular " + DRY + " region floor" + law}) {
    BEGIN_HIDE_OUTPUT();
    command("clear");
    END_HIDE_OUTPUT();
    make_bead(5.0e-6);
    BEGIN_HIDE_OUTPUT();
    command("region floor plane 0 0 0 0 0 1");
    END_HIDE_OUTPUT();
    add_wall(wall_args);
    move_bead(-SPEED);
    run(1000);
    ASSERT_EQ(wall(NBRIDGES), 1.0) << wall_args;
    BEGIN_HIDE_OUTPUT();
    command("unfix move");
    command(fmt::format("set atom 1 z {:.17g}", RADIUS + GAP));
    command(fmt::format("fix move all move linear {:.17g} 0 {:.17g}", VX, VZ));
    command("run 0 post no");
    END_HIDE_OUTPUT();

    auto check = [&](double vbridge, const std::string &when) {
      const double gap = z() - RADIUS;
      ASSERT_GT(gap, 0.0) << when;
      ASSERT_LT(gap, S0) << when;
      const double fn = GL::viscous_normal_force_wall(lubrication, gap, VZ, vbridge, MU, S0, RADIUS);
      const double ct = GL::viscous_tangential_coefficient_wall(gap, MU, S0, RADIUS);
      ASSERT_GT(fn, 0.0);
      EXPECT_EQ(fz(), -fn) << when;
      EXPECT_EQ(lmp->atom->f[0][0], -ct * VX) << when;
      EXPECT_EQ(lmp->atom->torque[0][1], RADIUS * (ct * VX)) << when;
    };
    const double vbridge = wall(VBRIDGES);
    for (int chunk = 0; chunk < 4; ++chunk) {
      run(100);
      check(vbridge, wall_args + ", run " + std::to_string(chunk));
    }

    // drying every 10 steps; each run ends 5 steps after a drying step, so that the force of
    // its last step saw the volume the fix reports now
    BEGIN_HIDE_OUTPUT();
    command("fix dry all liquid/evaporate 10 0.01 bridges yes");
    command("run 0 post no");
    END_HIDE_OUTPUT();
    double previous = vbridge;
    for (int chunk = 0; chunk < 3; ++chunk) {
      const int step = static_cast<int>(lmp->update->ntimestep % 10);
      run(100 + (15 - step) % 10);
      ASSERT_EQ(lmp->update->ntimestep % 10, 5);
      const double volume = wall(VBRIDGES);
      ASSERT_LT(volume, previous) << wall_args;
      ASSERT_GT(volume, 0.5 * vbridge) << wall_args;
      // the normal force of the first volume would differ
      EXPECT_NE(GL::viscous_normal_force_wall(lubrication, S0, VZ, volume, MU, S0, RADIUS),
                GL::viscous_normal_force_wall(lubrication, S0, VZ, previous, MU, S0, RADIUS));
      check(volume, wall_args + ", drying run " + std::to_string(chunk));
      previous = volume;
    }
  }
}

// Restart files carry the wall histories with their viscous slots (version 3 of the wall
// liquid state; version 2 files, without them, are read with the slots cleared): a bridged
// bead is restarted with its bridge and forces; a fix defined with another dry model than
// the one that wrote the file stops with a clear error instead of misreading the values
TEST_F(WallLiquidTest, WallHistoryRestartIsCheckedAgainstItsLayout)
{
  constexpr double MU = 0.05, S0 = 1.0e-6, VZ = 1.0e-4;
  const std::string law = fmt::format(
      " liquid mikami surface_tension 0 contact_angle 40 viscosity {:.17g} min_gap {:.17g}", MU,
      S0);
  const std::string restart = "granliq_wall_visc.restart";
  make_bead(5.0e-6);
  add_wall("wall/gran/liquid granular " + DRY + " zplane 0.0 NULL" + law);
  move_bead(-SPEED);
  run(1000);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double vbridge = wall(VBRIDGES);
  BEGIN_HIDE_OUTPUT();
  command("unfix move");
  command(fmt::format("set atom 1 z {:.17g}", RADIUS + 0.1e-6));
  command("write_restart " + restart);
  command("clear");
  command("read_restart " + restart);
  command("pair_coeff 1 1 " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 20 wetting film");
  command("timestep " + std::to_string(DT));
  command("thermo 0");
  END_HIDE_OUTPUT();
  add_wall("wall/gran/liquid granular " + DRY + " zplane 0.0 NULL" + law);
  EXPECT_EQ(wall(NBRIDGES), 1.0);
  EXPECT_EQ(wall(VBRIDGES), vbridge);
  EXPECT_EQ(wall(FORMED), 1.0);
  move_bead(VZ);
  run(10);
  const GL::ViscousOptions lubrication;
  EXPECT_EQ(fz(), -GL::viscous_normal_force_wall(lubrication, z() - RADIUS, VZ, vbridge, MU, S0,
                                                 RADIUS));

  // without tangential and rolling history the dry model keeps no values: 7 per contact
  BEGIN_HIDE_OUTPUT();
  command("clear");
  command("read_restart " + restart);
  command("pair_coeff 1 1 " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 20 wetting film");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Fix wall/gran/liquid: the restart file \\(wall liquid state of version 3\\) "
               "holds 1[0-9] history values per wall contact, but this fix with its dry model "
               "reads 7.*",
               command("fix wall all wall/gran/liquid granular hertz/material 5.4e8 0.6 0.25 "
                       "damping coeff_restitution tangential linear_nohistory 0 0 zplane 0.0 "
                       "NULL" + law););
  std::remove(restart.c_str());
}

// The viscous force of a bridge to a moving region wall uses the region's velocity at the
// contact also while the bead is apart: the plane rises into a resting bead (the bridge forms)
// and recedes at SPEED; apart, the force is the normal lubrication force of the kernels for
// dh/dt = SPEED (surface tension 0: no capillary force)
TEST_F(WallLiquidTest, ViscousBridgeToMovingRegionWallFollowsTheWallVelocity)
{
  constexpr double GAP0 = 5.0e-6, MU = 0.05, S0 = 1.0e-6;
  constexpr int TURN = 1000;
  make_bead(GAP0);
  BEGIN_HIDE_OUTPUT();
  command(fmt::format("variable dz equal {}*({}-abs(step-{}))*{}", SPEED, TURN, TURN, DT));
  command("region floor plane 0 0 0 0 0 1 move NULL NULL v_dz");
  END_HIDE_OUTPUT();
  add_wall("wall/gran/region/liquid granular " + DRY +
           fmt::format(" region floor liquid mikami surface_tension 0 contact_angle 40 "
                       "viscosity {:.17g} min_gap {:.17g}",
                       MU, S0));
  run(TURN);
  ASSERT_EQ(wall(NBRIDGES), 1.0);
  const double vbridge = wall(VBRIDGES);
  const GL::ViscousOptions lubrication;
  int samples = 0;
  for (int chunk = 0; chunk < 20; ++chunk) {
    run(50);
    ASSERT_EQ(wall(NBRIDGES), 1.0);
    const double step = (double) lmp->update->ntimestep;
    const double gap = z() - SPEED * (TURN - std::fabs(step - TURN)) * DT - RADIUS;
    if (gap <= 1.0e-9) continue;
    const double fn = GL::viscous_normal_force_wall(lubrication, gap, SPEED, vbridge, MU, S0,
                                                    RADIUS);
    ASSERT_GT(fn, 0.0);
    EXPECT_NEAR(fz(), -fn, 1e-6 * fn) << "gap " << gap;
    ++samples;
  }
  EXPECT_GE(samples, 5);
}
