// Liquid through the ordinary LAMMPS workflows around a run: particles that are deleted or
// lost take their own liquid and their own bridge shares with them (booked by compute
// liquid/budget), their partners keep theirs; atom IDs that change keep the bridges attached;
// a replaced pair style says how much bridge liquid it drops; bad input stops with an error.
#include "atom.h"
#include "atom_vec_sphere_liquid.h"
#include "compute.h"
#include "force.h"
#include "lammps.h"
#include "liquid_bridge_laws.h"
#include "liquid_transfer.h"
#include "liquid_viscous.h"
#include "liquid_young_laplace.h"
#include "modify.h"
#include "pair.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using LAMMPS_NS::AtomVecSphereLiquid;
using ::testing::ContainsRegex;

namespace GL = GranularLiquid;

namespace {

constexpr double R_ADDITIVE = 0.46e-3;    // type 1: theta = 60 deg, lattice, dry
constexpr double R_FILLER = 0.92e-3;      // type 2: theta = 0, film, 5 wt.% water
constexpr int NPOINTS = 151;
const std::string DRY = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                        "tangential mindlin NULL 0.9258 0.5 rolling sds 1.0e3 0.0 0.01";

enum { B_PARTICLES = 0, B_BRIDGES, B_WALLS, B_TOTAL, B_REMOVED, B_ADDED };

class LiquidWorkflowTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "LiquidWorkflowTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // an additive bead at x0 and a wet filler bead touching it on the +x side (2 um overlap);
  // both are moved together by fix move at speed along +x, so their bridge persists
  void make_bridged_pair(double x0, const std::string &boundary = "f f f")
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere/liquid " + std::to_string(NPOINTS));
    command("atom_modify map array");
    command("boundary " + boundary);
    command("comm_modify vel yes");
    command("region box block -0.004 0.004 -0.004 0.004 -0.004 0.004");
    command("create_box 2 box");
    command("create_atoms 1 single " + std::to_string(x0) + " 0 0");
    command("create_atoms 2 single " + std::to_string(x0 + R_ADDITIVE + R_FILLER - 2.0e-6) +
            " 0 0");
    command("set type 1 diameter " + std::to_string(2 * R_ADDITIVE));
    command("set type 2 diameter " + std::to_string(2 * R_FILLER));
    command("set type * density 2500");
    command("group additive type 1");
    command("group filler type 2");
    command("set_liquid filler mass_fraction 0.05 density 1000");
    command("pair_style granular/liquid");
    command("pair_coeff 1 1 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 60 transfer radius");
    command("pair_coeff 2 2 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 0 transfer radius wetting film");
    command("timestep 1.0e-6");
    command("compute budget all liquid/budget");
    command("compute bridges all pair granular/liquid");
    command("thermo_style custom step atoms c_budget[*] c_bridges[*]");
    command("thermo_modify lost ignore");
    command("thermo 100");
    command("run 10");
    END_HIDE_OUTPUT();
  }

  int index(int id) { return lmp->atom->map(id); }
  double total_liquid(int id)
  {
    auto *avec = dynamic_cast<AtomVecSphereLiquid *>(lmp->atom->avec);
    double sum = 0.0;
    for (int k = 0; k < NPOINTS; ++k) sum += avec->get_liquid()[index(id)][k];
    return sum;
  }
  double budget(int which)
  {
    auto *compute = lmp->modify->get_compute_by_id("budget");
    compute->compute_vector();
    return compute->vector[which];
  }
  double nbridges() { return lmp->force->pair->pvector[0]; }
  double bridge_volume() { return lmp->force->pair->pvector[1]; }
  // what the additive (the smaller bead) gets back of a bridge of volume v (transfer radius)
  double additive_share(double v)
  {
    GL::TransferInput in;
    in.ri = R_ADDITIVE;
    in.rj = R_FILLER;
    double vi, vj;
    GL::split_bridge(GL::TransferRule::RADIUS_CUBED, in, v, vi, vj);
    return vi;
  }

  // The bridged pair pulled apart at speed while the additive spins about z with period, the
  // liquid pair_coeff lines ending in viscous; per sample (apart, every 100 steps) the force
  // on the additive must be the capillary law plus the kernels' normal lubrication force
  // along x and tangential one along y, with its torque; extra(gap, fn, ct) adds a test's own
  // checks. Returns the number of samples.
  int check_viscous_pull(const std::string &viscous, const GranularLiquid::ViscousOptions &lub,
                         double mu, double s0, double speed, double period, double gamma,
                         const std::function<void(double, double, double)> &extra = nullptr)
  {
    make_bridged_pair(0.0);
    const double v = bridge_volume();
    EXPECT_GT(v, 0.0);
    if (!(v > 0.0)) return 0;
    BEGIN_HIDE_OUTPUT();
    command("pair_coeff 1 1 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 60 transfer radius" + viscous);
    command("pair_coeff 2 2 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 0 transfer radius wetting film" +
            viscous);
    command("fix spin additive move rotate 0 0 0 0 0 1 " + std::to_string(period));
    command("fix pull filler move linear " + std::to_string(speed) + " 0 0");
    command("run 0 post no");
    END_HIDE_OUTPUT();
    const double omega = 2.0 * M_PI / period;
    GranularLiquid::BridgeLawOptions capillary;
    int samples = 0;
    for (int chunk = 0; chunk < 8; ++chunk) {
      BEGIN_HIDE_OUTPUT();
      command("run 100 pre no post no");
      END_HIDE_OUTPUT();
      EXPECT_EQ(nbridges(), 1.0);
      if (nbridges() != 1.0) return samples;
      const int i = index(1), j = index(2);
      const double gap = lmp->atom->x[j][0] - lmp->atom->x[i][0] - R_ADDITIVE - R_FILLER;
      if (!(gap > 0.0)) continue;
      const double fcap = GranularLiquid::capillary_force(capillary, gap, v, R_ADDITIVE, R_FILLER,
                                                          60.0 * M_PI / 180.0, 0.0, gamma);
      // separating: the lubrication force pulls the additive towards the filler (+x)
      const double fn =
          GranularLiquid::viscous_normal_force(lub, gap, speed, v, mu, s0, R_ADDITIVE, R_FILLER);
      const double ct =
          GranularLiquid::viscous_tangential_coefficient(lub, gap, mu, s0, R_ADDITIVE, R_FILLER);
      EXPECT_GT(fn, 0.0);
      if (extra) extra(gap, fn, ct);
      EXPECT_NEAR(lmp->atom->f[i][0], fcap + fn, 1e-10 * (fcap + fn));
      // the additive's surface at the contact point moves along +y at R omega
      EXPECT_NEAR(lmp->atom->f[i][1], -ct * R_ADDITIVE * omega, 1e-10 * ct * R_ADDITIVE * omega);
      EXPECT_NEAR(lmp->atom->torque[i][2], -R_ADDITIVE * ct * R_ADDITIVE * omega,
                  1e-10 * R_ADDITIVE * ct * R_ADDITIVE * omega);
      ++samples;
    }
    return samples;
  }
};

}    // namespace

TEST_F(LiquidWorkflowTest, LostParticleTakesItsShareAndLeavesItsPartnerTheRest)
{
  make_bridged_pair(0.0015);
  ASSERT_EQ(nbridges(), 1.0);
  const double v = bridge_volume();
  const double total = budget(B_TOTAL);
  const double filler_own = total_liquid(2);
  const double additive_before = total_liquid(1);
  ASSERT_GT(v, 0.0);
  EXPECT_EQ(budget(B_REMOVED), 0.0);

  // carry both beads towards the +x wall: the filler leaves the box, the additive stays
  BEGIN_HIDE_OUTPUT();
  command("fix carry all move linear 1.0 0 0");
  command("run 1800");
  END_HIDE_OUTPUT();
  ASSERT_EQ(lmp->atom->nlocal, 1);
  ASSERT_EQ(lmp->atom->tag[0], 1);
  EXPECT_EQ(nbridges(), 0.0);
  // the additive got its share of the bridge as at a rupture
  const double share = additive_share(v);
  EXPECT_NEAR(total_liquid(1) - additive_before, share, 1e-14 * v);
  // the filler's film and its share are booked as removed: the total did not change
  EXPECT_NEAR(budget(B_REMOVED), filler_own + (v - share), 1e-14 * total);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
  EXPECT_EQ(budget(B_BRIDGES), 0.0);
  // the survivor's release is counted (output 7)
  EXPECT_EQ(lmp->force->pair->pvector[6], 1.0);
}

TEST_F(LiquidWorkflowTest, DeletedParticleTakesItsShareAndIdsAreCompressed)
{
  make_bridged_pair(0.0);
  ASSERT_EQ(nbridges(), 1.0);
  const double v = bridge_volume();
  const double total = budget(B_TOTAL);
  const double filler_own = total_liquid(2);
  const double additive_before = total_liquid(1);

  // the additive (ID 1) is deleted: compress yes renumbers the filler to ID 1
  BEGIN_HIDE_OUTPUT();
  command("delete_atoms group additive compress yes");
  command("run 0");
  END_HIDE_OUTPUT();
  ASSERT_EQ(lmp->atom->natoms, 1);
  ASSERT_EQ(lmp->atom->tag[0], 1);
  const double share = additive_share(v);
  EXPECT_NEAR(total_liquid(1), filler_own + (v - share), 1e-14 * total);
  EXPECT_NEAR(budget(B_REMOVED), additive_before + share, 1e-14 * total);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
  EXPECT_EQ(nbridges(), 0.0);
}

TEST_F(LiquidWorkflowTest, BridgeSurvivesIdChanges)
{
  make_bridged_pair(0.0);
  const double v = bridge_volume();
  const double total = budget(B_TOTAL);
  const double filler_own = total_liquid(2);
  // a third, distant particle and a renumbering by position (reset_atoms sorts by spatial
  // bins): the pair's IDs change, and may change order
  BEGIN_HIDE_OUTPUT();
  command("create_atoms 1 single -0.0035 -0.0035 -0.0035");
  command("set atom 3 diameter " + std::to_string(2 * R_ADDITIVE));
  command("set atom 3 density 2500");
  command("reset_atoms id sort yes");
  command("run 0");
  END_HIDE_OUTPUT();
  // the additive at the origin is no longer ID 1: the distant particle comes first
  for (int i = 0; i < lmp->atom->nlocal; ++i)
    if (std::fabs(lmp->atom->x[i][0]) < 1.0e-9) EXPECT_NE(lmp->atom->tag[i], 1);
  EXPECT_EQ(nbridges(), 1.0);
  EXPECT_NEAR(bridge_volume(), v, 1e-15 * v);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
  EXPECT_EQ(budget(B_REMOVED), 0.0);
  // pulled apart, the bridge ruptures as before the renumbering: the film gets its share
  BEGIN_HIDE_OUTPUT();
  command("variable film atom radius>0.0009");
  command("group film variable film");
  command("fix pull film move linear 0.5 0 0");
  command("run 2000");
  END_HIDE_OUTPUT();
  EXPECT_EQ(nbridges(), 0.0);
  EXPECT_EQ(lmp->force->pair->pvector[3], 1.0);
  double film_liquid = 0.0;
  for (int id = 1; id <= 3; ++id)
    if (lmp->atom->radius[index(id)] > 0.9e-3) film_liquid = total_liquid(id);
  EXPECT_NEAR(film_liquid, filler_own + (v - additive_share(v)), 1e-14 * total);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
}

TEST_F(LiquidWorkflowTest, SetLiquidAfterARunIsBookedAsAdded)
{
  make_bridged_pair(0.0);
  const double total = budget(B_TOTAL);
  const double filler_before = total_liquid(2);
  BEGIN_HIDE_OUTPUT();
  command("set_liquid additive volume 2.0e-12 mode add");
  command("set_liquid filler volume 1.0e-12");
  END_HIDE_OUTPUT();
  // added: 2e-12 on the additive, and the filler's film replaced by 1e-12 (a net removal)
  EXPECT_NEAR(budget(B_ADDED), 2.0e-12 + (1.0e-12 - filler_before), 1e-14 * total);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
  EXPECT_NEAR(budget(B_PARTICLES), total_liquid(1) + total_liquid(2), 1e-14 * total);
}

TEST_F(LiquidWorkflowTest, ReplacedPairStyleReportsTheBridgeLiquidItDrops)
{
  make_bridged_pair(0.0);
  const double v = bridge_volume();
  const double total = budget(B_TOTAL);
  BEGIN_CAPTURE_OUTPUT();
  command("pair_style zero 0.003");
  auto output = END_CAPTURE_OUTPUT();
  ASSERT_THAT(output, ContainsRegex("WARNING: Pair style granular/liquid: replaced while its "
                                    "bridges held liquid volume"));
  BEGIN_HIDE_OUTPUT();
  command("pair_coeff * *");
  command("thermo_style custom step c_budget[*]");
  command("uncompute bridges");
  command("run 0");
  END_HIDE_OUTPUT();
  EXPECT_NEAR(budget(B_REMOVED), v, 1e-14 * v);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
}

TEST_F(LiquidWorkflowTest, UnsupportedSetupsStopWithAnError)
{
  make_bridged_pair(0.0);
  TEST_FAILURE(".*Pair style granular/liquid: the global cutoff must be > 0.*",
               command("pair_style granular/liquid 0"););
  TEST_FAILURE(".*wetting \\(film or lattice\\) is a property of one particle type.*",
               command("pair_coeff 1 2 " + DRY +
                       " liquid mikami surface_tension 0.0728 contact_angle 30 wetting film"););
  BEGIN_HIDE_OUTPUT();
  command("pair_coeff 1 1 " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 60 transfer radius angles "
          "mean_angle mikami_log ln");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*liquid sub-models of types 1 and 2 differ in mikami_log, angles;.*",
               command("run 0"););
}

TEST_F(LiquidWorkflowTest, NormalModelDmtIsRejected)
{
  make_bridged_pair(0.0);
  BEGIN_HIDE_OUTPUT();
  command("pair_coeff * * dmt 5.4e8 0.6 0.25 0.1 damping viscoelastic tangential "
          "mindlin NULL 0.9258 0.5 liquid mikami surface_tension 0.0728 contact_angle 60 "
          "transfer radius");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Pair style granular/liquid: does not support normal model dmt.*",
               command("run 0"););
}

TEST_F(LiquidWorkflowTest, HybridSubStyleIsRejected)
{
  make_bridged_pair(0.0);
  BEGIN_HIDE_OUTPUT();
  command("pair_style hybrid/overlay granular/liquid zero 0.003");
  command("pair_coeff * * granular/liquid " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 0 transfer radius");
  command("pair_coeff * * zero");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*Pair style granular/liquid: cannot be a sub-style of pair_style hybrid/overlay.*",
               command("run 0"););
}

TEST_F(LiquidWorkflowTest, LatticeWettingNeedsALattice)
{
  BEGIN_HIDE_OUTPUT();
  command("units si");
  command("atom_style sphere/liquid 1");
  command("atom_modify map array");
  command("comm_modify vel yes");
  command("region box block -0.004 0.004 -0.004 0.004 -0.004 0.004");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("pair_style granular/liquid");
  command("pair_coeff 1 1 " + DRY +
          " liquid mikami surface_tension 0.0728 contact_angle 0 wetting lattice");
  END_HIDE_OUTPUT();
  TEST_FAILURE(".*type 1 asks for wetting lattice, but atom_style sphere/liquid 1 has no "
               "lattice.*",
               command("run 0"););
}

TEST_F(LiquidWorkflowTest, OverloadedParticlesGetAWarning)
{
  make_bridged_pair(0.0);
  BEGIN_CAPTURE_OUTPUT();
  // the additive's volume is 4.1e-10 m^3
  command("set_liquid additive volume 5.0e-9");
  auto output = END_CAPTURE_OUTPUT();
  ASSERT_THAT(output, ContainsRegex("WARNING: set_liquid: 1 particles now carry more than 10 "
                                    "times their own volume of liquid"));
}

// Two equal spheres (R = 1 mm, 20 deg, exact Young-Laplace laws) with 1e-11 m^3 on a 20 deg
// cap facing the partner: the whole cap goes into the bridge, which must last until its
// exact rupture distance, also when the pull starts in a new run (the neighbor cutoff is
// then sized with the liquid already in the bridge)
TEST_F(LiquidWorkflowTest, BridgeLastsUntilItsExactRuptureDistance)
{
  constexpr double R = 1.0e-3, VOLUME = 1.0e-11, SPEED = 0.02, DT = 1.0e-6;
  const GL::YoungLaplaceBridge exact(R, R, 20.0 * M_PI / 180.0, 20.0 * M_PI / 180.0);
  const double s_rupture = exact.rupture_distance(VOLUME);
  ASSERT_NEAR(s_rupture, 2.4965e-4, 1e-7);

  BEGIN_HIDE_OUTPUT();
  command("units si");
  command("atom_style sphere/liquid " + std::to_string(NPOINTS));
  command("atom_modify map array");
  command("boundary f f f");
  command("comm_modify vel yes");
  command("region box block -0.004 0.006 -0.004 0.004 -0.004 0.004");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("create_atoms 1 single " + std::to_string(2 * R + 5.0e-6) + " 0 0");
  command("set type 1 diameter " + std::to_string(2 * R));
  command("set type 1 density 2500");
  command("group left id 1");
  command("group right id 2");
  command("set_liquid left volume 1.0e-11 cap 1 0 0 20");
  command("pair_style granular/liquid");
  command("pair_coeff 1 1 " + DRY +
          " liquid young/laplace surface_tension 0.0728 contact_angle 20 rupture exact");
  command("timestep " + std::to_string(DT));
  command("compute bridges all pair granular/liquid");
  command("thermo_style custom step c_bridges[*]");
  command("thermo 1000");
  command("fix approach right move linear " + std::to_string(-SPEED) + " 0 0");
  command("run 500");
  command("unfix approach");
  END_HIDE_OUTPUT();
  ASSERT_EQ(nbridges(), 1.0);
  EXPECT_NEAR(bridge_volume(), VOLUME, 1e-12 * VOLUME);

  // pulled apart in a new run: ruptured within one chunk after the exact rupture distance
  BEGIN_HIDE_OUTPUT();
  command("fix pull right move linear " + std::to_string(SPEED) + " 0 0");
  command("run 2");
  END_HIDE_OUTPUT();
  const int chunk = 50;
  double gap_at_rupture = -1.0;
  for (int n = 0; n < 20000 && gap_at_rupture < 0.0; n += chunk) {
    BEGIN_HIDE_OUTPUT();
    command("run " + std::to_string(chunk) + " pre no post no");
    END_HIDE_OUTPUT();
    const double gap = lmp->atom->x[index(2)][0] - lmp->atom->x[index(1)][0] - 2 * R;
    if (nbridges() == 0.0) gap_at_rupture = gap;
  }
  ASSERT_GT(gap_at_rupture, 0.0);
  EXPECT_GE(gap_at_rupture, s_rupture);
  EXPECT_LT(gap_at_rupture, s_rupture + 1.01 * chunk * SPEED * DT);
  // not ruptured early at the neighbor cutoff
  EXPECT_EQ(lmp->force->pair->pvector[4], 0.0);
  EXPECT_EQ(lmp->force->pair->pvector[3], 1.0);
}

TEST_F(LiquidWorkflowTest, DepositedParticlesStartDryAndAddNothing)
{
  make_bridged_pair(0.0);
  const double total = budget(B_TOTAL);
  BEGIN_HIDE_OUTPUT();
  command("region top block -0.003 0.003 -0.003 0.003 0.002 0.003");
  // fix deposit gives its atoms the default radius of the atom style: dry, whatever size
  command("fix dep all deposit 3 1 20 4711 region top near 0.001 attempt 50");
  command("run 100");
  END_HIDE_OUTPUT();
  EXPECT_EQ(lmp->atom->natoms, 5);
  EXPECT_EQ(total_liquid(3) + total_liquid(4) + total_liquid(5), 0.0);
  EXPECT_EQ(budget(B_ADDED), 0.0);
  EXPECT_EQ(budget(B_REMOVED), 0.0);
  EXPECT_NEAR(budget(B_TOTAL), total, 1e-14 * total);
}

// The viscous part of a bridge (liquid viscosity mu, min_gap s0): two beads pulled apart at
// constant speed while the additive spins about z; apart, the force on the additive is the
// capillary law plus the normal lubrication force along the line of centres (x) and the
// tangential one against the slip of its surface (y), all from the kernels
TEST_F(LiquidWorkflowTest, ViscousBridgeForceFollowsTheKernels)
{
  constexpr double MU = 0.1, S0 = 1.0e-6, SPEED = 0.05, PERIOD = 0.05, GAMMA = 0.0728;
  const std::string viscous = " viscosity " + std::to_string(MU) + " min_gap 1.0e-6";
  const GL::ViscousOptions lubrication;
  EXPECT_GE(check_viscous_pull(viscous, lubrication, MU, S0, SPEED, PERIOD, GAMMA), 5);
}

// The options of the viscous force reach the pair: viscous_volume unbounded (Reynolds' film)
// and viscous_tangential jeffrey_onishi (unequal beads: differs from the default), with the
// same separating, spinning pair as above
TEST_F(LiquidWorkflowTest, ViscousOptionsReachTheBridgeForce)
{
  constexpr double MU = 0.1, S0 = 1.0e-6, SPEED = 0.05, PERIOD = 0.05, GAMMA = 0.0728;
  const std::string viscous = " viscosity " + std::to_string(MU) +
      " min_gap 1.0e-6 viscous_volume unbounded viscous_tangential jeffrey_onishi";
  GL::ViscousOptions lubrication;
  lubrication.volume_correction = GL::ViscousBridgeVolume::UNBOUNDED;
  lubrication.tangential_law = GL::ViscousTangentialLaw::JEFFREY_ONISHI;
  const GL::ViscousOptions defaults;
  // the options change both parts by more than the tolerance
  auto differ = [&](double gap, double fn, double ct) {
    EXPECT_GT(fn, 1.01 * GL::viscous_normal_force(defaults, gap, SPEED, bridge_volume(), MU, S0, R_ADDITIVE,
                                                  R_FILLER));
    EXPECT_LT(ct, 0.99 * GL::viscous_tangential_coefficient(defaults, gap, MU, S0, R_ADDITIVE,
                                                            R_FILLER));
  };
  EXPECT_GE(check_viscous_pull(viscous, lubrication, MU, S0, SPEED, PERIOD, GAMMA, differ), 5);
}

// While the gap is below min_gap the pair style takes the viscous coefficients from the
// bridge's history: the force equals the kernels' (film held at s0), also after the
// viscosity has been changed between runs (the cache is cleared in every setup)
TEST_F(LiquidWorkflowTest, ViscousForceBelowMinGapFollowsChangedSettings)
{
  constexpr double S0 = 1.0e-4, SPEED = 0.05, GAMMA = 0.0728;
  make_bridged_pair(0.0);
  const double v = bridge_volume();
  ASSERT_GT(v, 0.0);
  BEGIN_HIDE_OUTPUT();
  command("fix pull filler move linear " + std::to_string(SPEED) + " 0 0");
  END_HIDE_OUTPUT();
  GL::BridgeLawOptions capillary;
  const GL::ViscousOptions lubrication;
  int samples = 0;
  for (const double mu : {0.1, 0.3}) {
    const std::string viscous = " viscosity " + std::to_string(mu) + " min_gap 1.0e-4";
    BEGIN_HIDE_OUTPUT();
    command("pair_coeff 1 1 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 60 transfer radius" + viscous);
    command("pair_coeff 2 2 " + DRY +
            " liquid mikami surface_tension 0.0728 contact_angle 0 transfer radius wetting film" +
            viscous);
    command("run 0 post no");
    END_HIDE_OUTPUT();
    for (int chunk = 0; chunk < 4; ++chunk) {
      BEGIN_HIDE_OUTPUT();
      command("run 100 pre no post no");
      END_HIDE_OUTPUT();
      ASSERT_EQ(nbridges(), 1.0);
      const int i = index(1), j = index(2);
      const double gap = lmp->atom->x[j][0] - lmp->atom->x[i][0] - R_ADDITIVE - R_FILLER;
      if (!(gap > 0.0)) continue;
      ASSERT_LT(gap, S0);
      const double fcap = GL::capillary_force(capillary, gap, v, R_ADDITIVE, R_FILLER,
                                              60.0 * M_PI / 180.0, 0.0, GAMMA);
      const double fn =
          GL::viscous_normal_force(lubrication, gap, SPEED, v, mu, S0, R_ADDITIVE, R_FILLER);
      ASSERT_GT(fn, 0.0);
      EXPECT_NEAR(lmp->atom->f[i][0], fcap + fn, 1e-10 * (fcap + fn));
      ++samples;
    }
  }
  EXPECT_GE(samples, 6);
}

TEST_F(LiquidWorkflowTest, ViscosityNeedsAMinimumGap)
{
  make_bridged_pair(0.0);
  TEST_FAILURE(".*viscosity needs min_gap s0 > 0.*",
               command("pair_coeff 1 1 " + DRY +
                       " liquid mikami surface_tension 0.0728 contact_angle 60 viscosity 0.1"););
  TEST_FAILURE(".*viscosity must be >= 0, got -1.*",
               command("pair_coeff 1 1 " + DRY +
                       " liquid mikami surface_tension 0.0728 contact_angle 60 viscosity -1 "
                       "min_gap 1e-6"););
  const std::string wet = " liquid mikami surface_tension 0.0728 contact_angle 60 viscosity 0.1 "
                          "min_gap 1e-6 ";
  TEST_FAILURE(".*viscous_volume.*finite.*unbounded.*",
               command("pair_coeff 1 1 " + DRY + wet + "viscous_volume infinite"););
  TEST_FAILURE(".*viscous_tangential.*goldman.*jeffrey_onishi.*",
               command("pair_coeff 1 1 " + DRY + wet + "viscous_tangential stokes"););
  TEST_FAILURE(".*viscous_overlap.*yes.*no.*",
               command("pair_coeff 1 1 " + DRY + wet + "viscous_overlap maybe"););
}
