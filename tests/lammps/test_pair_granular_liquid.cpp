// pair_style granular/liquid: bridge life cycle of two particles, against the kernels.
#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "compute.h"
#include "liquid_bridge_laws.h"
#include "liquid_bridge_volume.h"
#include "liquid_drop.h"
#include "liquid_lattice.h"
#include "liquid_rotation.h"
#include "pair.h"
#include "update.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using LAMMPS_NS::AtomVecSphereLiquid;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

namespace GL = GranularLiquid;

namespace {

constexpr double R_ADDITIVE = 0.46e-3;    // type 1: theta = 60 deg, lattice, dry
constexpr double R_FILLER = 0.92e-3;      // type 2: theta = 0, film, 5 wt.% water
constexpr double GAMMA = 0.0728;
constexpr double THETA_ADDITIVE = 60.0 * M_PI / 180.0;
constexpr double DT = 1.0e-6;
constexpr double PULL_SPEED = 0.01;
constexpr double SPIN_PERIOD = 0.2;

class PairLiquidTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "PairLiquidTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // an additive bead at the origin, spinning about z, and a wet filler bead on the +x axis
  // at the given surface gap; the filler is moved by fix move, nothing is integrated freely
  void make_pair(double gap, const std::string &liquid_filler = "wetting film")
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere/liquid 151");
    command("atom_modify map array");
    command("boundary f f f");
    command("comm_modify vel yes");
    command("region box block -0.004 0.004 -0.004 0.004 -0.004 0.004");
    command("create_box 2 box");
    command("create_atoms 1 single 0 0 0");
    command("create_atoms 2 single " + std::to_string(R_ADDITIVE + R_FILLER + gap) + " 0 0");
    command("set type 1 diameter " + std::to_string(2 * R_ADDITIVE));
    command("set type 2 diameter " + std::to_string(2 * R_FILLER));
    command("set type * density 2500");
    command("group additive type 1");
    command("group filler type 2");
    command("set_liquid filler mass_fraction 0.05 density 1000");
    command("pair_style granular/liquid");
    const std::string dry = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                            "tangential mindlin NULL 0.9258 0.5 rolling sds 1.0e3 0.0 0.01";
    command("pair_coeff 1 1 " + dry +
            " liquid mikami surface_tension 0.0728 contact_angle 60 transfer radius");
    command("pair_coeff 2 2 " + dry +
            " liquid mikami surface_tension 0.0728 contact_angle 0 transfer radius " +
            liquid_filler);
    command("timestep " + std::to_string(DT));
    command("fix spin additive move rotate 0 0 0 0 0 1 " + std::to_string(SPIN_PERIOD));
    command("thermo 0");
    END_HIDE_OUTPUT();
  }

  void move_filler(double speed)
  {
    BEGIN_HIDE_OUTPUT();
    command("fix pull filler move linear " + std::to_string(speed) + " 0 0");
    // runs with "pre no" skip init(), and a new fix move has no time step before it: without
    // one full setup it moves by whatever its uninitialized members hold
    command("run 0 post no");
    END_HIDE_OUTPUT();
  }

  void run(int nsteps)
  {
    BEGIN_HIDE_OUTPUT();
    command("run " + std::to_string(nsteps) + " pre no post no");
    END_HIDE_OUTPUT();
  }

  int index(int id) { return lmp->atom->map(id); }
  double gap()
  {
    return lmp->atom->x[index(2)][0] - lmp->atom->x[index(1)][0] - R_ADDITIVE - R_FILLER;
  }
  double *liquid(int id)
  {
    auto *avec = dynamic_cast<AtomVecSphereLiquid *>(lmp->atom->avec);
    return avec->get_liquid()[index(id)];
  }
  double total_liquid(int id)
  {
    double sum = 0.0;
    for (int k = 0; k < 151; ++k) sum += liquid(id)[k];
    return sum;
  }
  double nbridges() { return lmp->force->pair->pvector[0]; }
  double bridge_volume() { return lmp->force->pair->pvector[1]; }
};

}    // namespace

TEST_F(PairLiquidTest, PullOffFollowsTheKernelLawAndRupturesAtTheRuptureDistance)
{
  make_pair(5.0e-6);
  const double filler_liquid = total_liquid(2);
  ASSERT_GT(filler_liquid, 0.0);
  ASSERT_EQ(total_liquid(1), 0.0);

  // approach: 5 um gap, then 5 um of overlap
  move_filler(-PULL_SPEED);
  run(1000);
  EXPECT_EQ(nbridges(), 1.0);
  // the bridge takes the film's share of the cap facing the smaller partner (Shi-McCarthy):
  // for the paper's pair 1.16590e-11 m^3 (model-reference 10.5); the dry additive gives none
  const double vbridge = bridge_volume();
  EXPECT_NEAR(vbridge, filler_liquid * GL::shi_mccarthy_fraction(R_FILLER, R_ADDITIVE),
              1e-15 * filler_liquid);
  EXPECT_NEAR(vbridge, 1.16590e-11, 1e-15);
  // round-off of taking the same share from each of the film's 151 points
  EXPECT_NEAR(total_liquid(2) + vbridge, filler_liquid, 1e-14 * filler_liquid);
  EXPECT_EQ(total_liquid(1), 0.0);

  BEGIN_HIDE_OUTPUT();
  command("unfix pull");
  END_HIDE_OUTPUT();
  move_filler(PULL_SPEED);
  run(600);

  // per-contact output: the last two values of compute pair/local are bridge volume and force
  const int nextra = lmp->force->pair->single_extra;
  BEGIN_HIDE_OUTPUT();
  command("compute contacts all pair/local p" + std::to_string(nextra - 1) + " p" +
          std::to_string(nextra) + " cutoff type");
  command("run 0 post no");
  END_HIDE_OUTPUT();
  {
    auto *contacts = lmp->modify->get_compute_by_id("contacts");
    ASSERT_NE(contacts, nullptr);
    contacts->compute_local();
    ASSERT_EQ(contacts->size_local_rows, 1);
    ASSERT_GT(gap(), 0.0);
    EXPECT_EQ(contacts->array_local[0][0], vbridge);
    EXPECT_NEAR(contacts->array_local[0][1], lmp->atom->f[index(1)][0],
                1e-12 * lmp->atom->f[index(1)][0]);
  }

  GL::BridgeLawOptions opt;    // defaults: Mikami, log10 reading, mean cosine, Mikami rupture
  const double s_rupture = GL::rupture_distance(opt.rupture_law, vbridge, R_ADDITIVE, R_FILLER,
                                                THETA_ADDITIVE, 0.0);
  ASSERT_GT(s_rupture, 1.0e-4);

  // separate quasi-statically; compare the force on the additive with the kernel
  int samples = 0;
  double previous_gap = gap();
  double previous_force = 1e30;
  while (nbridges() > 0.0) {
    const double remaining = s_rupture - gap();
    run(remaining > 200 * PULL_SPEED * DT ? 100 : 1);
    if (nbridges() == 0.0) break;
    previous_gap = gap();
    if (previous_gap <= 0.0) continue;
    const double *f = lmp->atom->f[index(1)];
    const double expected = GL::capillary_force(opt, previous_gap, vbridge, R_ADDITIVE, R_FILLER,
                                                THETA_ADDITIVE, 0.0, GAMMA);
    ASSERT_GT(expected, 0.0);
    EXPECT_NEAR(f[0], expected, 1e-12 * expected) << "gap " << previous_gap;
    // a separated bridged pair feels no tangential or rolling force: the spin of the
    // additive would show in f_y and in the torques otherwise
    EXPECT_EQ(f[1], 0.0);
    EXPECT_EQ(f[2], 0.0);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(lmp->atom->torque[index(1)][d], 0.0);
      EXPECT_EQ(lmp->atom->torque[index(2)][d], 0.0);
    }
    EXPECT_LE(f[0], previous_force);    // monotone decrease with the gap
    previous_force = f[0];
    samples++;
    ASSERT_LT(samples, 100000);
  }
  EXPECT_GT(samples, 50);
  // ruptured in the first step whose gap reached S_c
  EXPECT_LT(previous_gap, s_rupture);
  EXPECT_GE(gap(), s_rupture);
  EXPECT_LT(gap() - s_rupture, 2.0 * PULL_SPEED * DT);
  EXPECT_EQ(lmp->atom->f[index(1)][0], 0.0);
  EXPECT_EQ(bridge_volume(), 0.0);

  // transfer by particle volume: the additive gets r1^3/(r1^3 + r2^3) = 1/9
  const double to_additive = vbridge / 9.0;
  EXPECT_NEAR(total_liquid(1), to_additive, 1e-14 * to_additive);
  EXPECT_NEAR(total_liquid(1) + total_liquid(2), filler_liquid, 1e-14 * filler_liquid);

  // the drop sits around the direction of the former partner (+x at rupture) and turns with
  // the additive: a quarter turn later it faces +y in the world frame
  const auto rupture_step = lmp->update->ntimestep;
  const int quarter = static_cast<int>(std::lround(0.25 * SPIN_PERIOD / DT));
  run(quarter);
  const double turned = 2.0 * M_PI * (lmp->update->ntimestep - rupture_step) * DT / SPIN_PERIOD;
  const double expected_dir[3] = {std::cos(turned), std::sin(turned), 0.0};
  EXPECT_NEAR(turned, 0.5 * M_PI, 0.01);
  const double particle_volume = 4.0 / 3.0 * M_PI * std::pow(R_ADDITIVE, 3);
  const double beta = GL::drop_cap_angle(to_additive / particle_volume, THETA_ADDITIVE,
                                         GL::DropShapeMode::PAPER_APPROX);
  GL::FibonacciLattice lattice(151);
  const double *q = lmp->atom->quat[index(1)];
  int wet = 0;
  for (int k = 0; k < 151; ++k) {
    if (liquid(1)[k] <= 0.0) continue;
    wet++;
    double world[3];
    GL::body_to_world(q, lattice.point(k), world);
    const double cosine = world[0] * expected_dir[0] + world[1] * expected_dir[1];
    // inside the wetted cap, up to the angle the additive turned in the rupture step
    EXPECT_GE(cosine, std::cos(beta + 1e-3)) << "point " << k;
  }
  EXPECT_GE(wet, 1);
}

TEST_F(PairLiquidTest, YoungLaplaceBridgeOfThePaperPair)
{
  // exact force, rupture and neck split for the paper's filler / additive pair:
  // Rj/Ri = 0.5, theta 0 / 60 deg, V/Ri^3 = 0.01497 (model-reference 3.4, 4.3, 6.3)
  make_pair(5.0e-6, "wetting film");
  BEGIN_HIDE_OUTPUT();
  const std::string dry = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                          "tangential mindlin NULL 0.9258 0.5 rolling sds 1.0e3 0.0 0.01";
  command("pair_coeff 1 1 " + dry + " liquid young/laplace surface_tension 0.0728 "
          "contact_angle 60 transfer neck");
  command("pair_coeff 2 2 " + dry + " liquid young/laplace surface_tension 0.0728 "
          "contact_angle 0 transfer neck wetting film");
  END_HIDE_OUTPUT();
  const double filler_liquid = total_liquid(2);
  move_filler(-PULL_SPEED);
  run(1000);
  ASSERT_EQ(nbridges(), 1.0);
  const double vbridge = bridge_volume();
  EXPECT_NEAR(vbridge / std::pow(R_FILLER, 3), 0.01497, 2e-5);
  // in contact: exact force F/(pi Ri gamma) = 0.75451 (plus the Hertz repulsion, so compare
  // just after the separation below)
  BEGIN_HIDE_OUTPUT();
  command("unfix pull");
  END_HIDE_OUTPUT();
  move_filler(PULL_SPEED);
  run(600);
  ASSERT_GT(gap(), 0.0);
  ASSERT_LT(gap(), 2.0e-6);
  const double unit = M_PI * R_FILLER * GAMMA;
  EXPECT_NEAR(lmp->atom->f[index(1)][0] / unit, 0.75451, 0.01 * 0.75451);
  EXPECT_EQ(lmp->force->pair->pvector[5], 0.0);    // inside the exact table

  double previous_gap = gap();
  while (nbridges() > 0.0) {
    const double remaining = 0.181368 * R_FILLER - gap();
    run(remaining > 300 * PULL_SPEED * DT ? 200 : 1);
    if (nbridges() > 0.0) previous_gap = gap();
  }
  // exact rupture distance S_c/Ri = 0.181368 (table accuracy ~1e-3)
  EXPECT_NEAR(gap() / R_FILLER, 0.181368, 2e-3 * 0.181368);
  EXPECT_LT(previous_gap / R_FILLER, gap() / R_FILLER);
  // neck split: 0.95597 of the bridge returns to the filler, the rest to the additive
  EXPECT_NEAR(total_liquid(1) / vbridge, 1.0 - 0.95597, 1e-3);
  EXPECT_NEAR(total_liquid(1) + total_liquid(2), filler_liquid, 1e-14 * filler_liquid);
}

TEST_F(PairLiquidTest, NoExactTableFallsBackWithAWarning)
{
  // the exact solver finds no bridge between a very poorly wetting small bead and a well
  // wetted large one at larger volumes (types 1 2: 150 / 0 deg, Rj/Ri = 2): the default neck
  // split then falls back to the closed-form laws, with a warning, not an error; the failed
  // build is remembered, so the next run neither tries again nor warns again
  make_pair(5.0e-6, "wetting film");
  BEGIN_CAPTURE_OUTPUT();
  const std::string dry = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                          "tangential mindlin NULL 0.9258 0.5";
  command("pair_coeff 1 1 " + dry + " liquid mikami surface_tension 0.0728 contact_angle 150");
  command("pair_coeff 2 2 " + dry +
          " liquid mikami surface_tension 0.0728 contact_angle 0 wetting film");
  command("run 0 post no");
  auto output = END_CAPTURE_OUTPUT();
  ASSERT_THAT(output, ContainsRegex("WARNING: Pair style granular/liquid: no exact Young-Laplace "
                                    "table for types 1 2"));
  const double filler_liquid = total_liquid(2);
  move_filler(-PULL_SPEED);
  BEGIN_CAPTURE_OUTPUT();
  command("run 1 post no");
  output = END_CAPTURE_OUTPUT();
  EXPECT_THAT(output, Not(HasSubstr("no exact Young-Laplace table")));
  EXPECT_THAT(output, Not(HasSubstr("Young-Laplace table for types")));    // nothing rebuilt
  run(999);
  EXPECT_EQ(nbridges(), 1.0) << "formed " << lmp->force->pair->pvector[2] << " ruptured "
                             << lmp->force->pair->pvector[3] << " gap " << gap();
  EXPECT_NEAR(total_liquid(2) + bridge_volume(), filler_liquid, 1e-14 * filler_liquid);
}

// the bridge forms in the step of first contact and pulls in that same step: the filler's
// motion is prescribed, so a wet and a dry run see the same dry contact, and the force on
// the additive differs by the capillary force at contact of the new bridge alone
TEST_F(PairLiquidTest, NewBridgePullsInTheStepOfFirstContact)
{
  double force[2] = {0.0, 0.0}, volume[2] = {0.0, 0.0};
  int steps[2] = {0, 0};
  for (int wet = 0; wet < 2; ++wet) {
    if (wet) {
      BEGIN_HIDE_OUTPUT();
      command("clear");
      END_HIDE_OUTPUT();
    }
    make_pair(5.0e-6);
    if (!wet) {
      BEGIN_HIDE_OUTPUT();
      command("set_liquid filler volume 0");
      END_HIDE_OUTPUT();
    }
    move_filler(-PULL_SPEED);
    while (gap() >= 0.0 && steps[wet] < 1000) {
      run(1);
      ++steps[wet];
      if (gap() >= 0.0) {
        // zero force before the first contact
        EXPECT_EQ(lmp->atom->f[index(1)][0], 0.0);
        EXPECT_EQ(nbridges(), 0.0);
      }
    }
    force[wet] = lmp->atom->f[index(1)][0];
    volume[wet] = bridge_volume();
    EXPECT_EQ(nbridges(), wet ? 1.0 : 0.0);

  }
  ASSERT_EQ(steps[0], steps[1]);
  ASSERT_GT(steps[1], 400);    // 5 um at 1e-8 m per step
  ASSERT_LT(steps[1], 1000);
  ASSERT_GT(volume[1], 0.0);
  EXPECT_LT(force[0], 0.0);    // the dry contact pushes the additive away (-x)
  GL::BridgeLawOptions opt;
  const double expected = GL::capillary_force(opt, 0.0, volume[1], R_ADDITIVE, R_FILLER,
                                              THETA_ADDITIVE, 0.0, GAMMA);
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(force[1] - force[0], expected, 1e-12 * expected);
}

TEST_F(PairLiquidTest, ApproachWithoutContactFormsNoBridge)
{
  make_pair(60.0e-6);
  const double filler_liquid = total_liquid(2);
  move_filler(-PULL_SPEED);
  // closer than any rupture distance of this pair, but never touching
  for (int chunk = 0; chunk < 55; ++chunk) {
    run(100);
    ASSERT_GT(gap(), 0.0);
    EXPECT_EQ(nbridges(), 0.0);
    EXPECT_EQ(lmp->atom->f[index(1)][0], 0.0);
  }
  EXPECT_LT(gap(), 6.0e-6);
  BEGIN_HIDE_OUTPUT();
  command("unfix pull");
  END_HIDE_OUTPUT();
  move_filler(PULL_SPEED);
  run(3000);
  EXPECT_EQ(nbridges(), 0.0);
  EXPECT_EQ(total_liquid(2), filler_liquid);
  EXPECT_EQ(total_liquid(1), 0.0);
}

TEST_F(PairLiquidTest, LatticeFillerGivesTheCapPointsOnly)
{
  make_pair(5.0e-6, "wetting lattice");
  std::vector<double> before(liquid(2), liquid(2) + 151);
  move_filler(-PULL_SPEED);
  run(1000);
  ASSERT_EQ(nbridges(), 1.0);
  // the filler's points facing the additive (-x) inside the cap sin(alpha) = r1/(r1 + r2)
  GL::FibonacciLattice lattice(151);
  const double cos_alpha = GL::shi_mccarthy_cos_cap_angle(R_FILLER, R_ADDITIVE);
  const double *q = lmp->atom->quat[index(2)];
  double taken = 0.0;
  int emptied = 0;
  for (int k = 0; k < 151; ++k) {
    double world[3];
    GL::body_to_world(q, lattice.point(k), world);
    if (-world[0] >= cos_alpha) {
      EXPECT_EQ(liquid(2)[k], 0.0) << "point " << k;
      taken += before[k];
      emptied++;
    } else {
      EXPECT_EQ(liquid(2)[k], before[k]) << "point " << k;
    }
  }
  EXPECT_GT(emptied, 0);
  EXPECT_NEAR(bridge_volume(), taken, 1e-15 * taken);
}

TEST_F(PairLiquidTest, BadInput)
{
  make_pair(5.0e-6);
  const std::string dry = "pair_coeff 1 1 hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                          "tangential mindlin NULL 0.9258 0.5";
  TEST_FAILURE(".*pair_coeff liquid force law: unknown value capillary: expected one of mikami, willett.*",
               command(dry + " liquid capillary surface_tension 0.07 contact_angle 0"););
  TEST_FAILURE(".*pair_coeff liquid: contact_angle must be in \\[0, 180\\) degrees, got 190.*",
               command(dry + " liquid mikami surface_tension 0.07 contact_angle 190"););
  TEST_FAILURE(".*pair_coeff liquid: contact_angle must be in \\[0, 180\\) degrees, got -5.*",
               command(dry + " liquid mikami surface_tension 0.07 contact_angle -5"););
  TEST_FAILURE(".*pair_coeff liquid: surface_tension must be >= 0, got -0.07.*",
               command(dry + " liquid mikami surface_tension -0.07 contact_angle 0"););
  TEST_FAILURE(".*keyword surface_tension is required.*",
               command(dry + " liquid mikami contact_angle 0"););
  TEST_FAILURE(".*keyword contact_angle is required.*",
               command(dry + " liquid mikami surface_tension 0.07"););
  TEST_FAILURE(".*needs the liquid sub-model.*", command(dry););
  TEST_FAILURE(".*pair_coeff liquid rupture: unknown value bond: expected one of mikami, lian.*",
               command(dry + " liquid mikami surface_tension 0.07 contact_angle 0 rupture bond"););
  TEST_FAILURE(".*pair_coeff liquid transfer: unknown value all: expected one of radius, half.*",
               command(dry + " liquid mikami surface_tension 0.07 contact_angle 0 transfer all"););
  TEST_FAILURE(".*two contact angles are for unlike types.*",
               command(dry + " liquid mikami surface_tension 0.07 contact_angle 0 60"););
}

TEST_F(PairLiquidTest, NeedsSphereLiquidAndMap)
{
  BEGIN_HIDE_OUTPUT();
  command("atom_style sphere");
  command("comm_modify vel yes");
  command("region box block -1 1 -1 1 -1 1");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("pair_style granular/liquid");
  command("pair_coeff * * hertz/material 5.4e8 0.6 0.25 tangential mindlin NULL 1.0 0.5 "
          "liquid mikami surface_tension 0.07 contact_angle 0");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Pair style granular/liquid: requires atom_style sphere/liquid.*",
               command("run 0 post no"););
  BEGIN_HIDE_OUTPUT();
  command("clear");
  command("atom_style sphere/liquid 1");
  command("comm_modify vel yes");
  command("region box block -1 1 -1 1 -1 1");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("pair_style granular/liquid");
  command("pair_coeff * * hertz/material 5.4e8 0.6 0.25 tangential mindlin NULL 1.0 0.5 "
          "liquid mikami surface_tension 0.07 contact_angle 0");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*requires an atom map: use atom_modify map array.*", command("run 0 post no"););
}
