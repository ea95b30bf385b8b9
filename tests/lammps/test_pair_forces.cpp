// pair_style granular/liquid as LAMMPS's force-style tests check a pair style (their YAML
// driver has no granular styles: it cannot carry contact histories): a cluster of wet beads
// with overlaps, bridges and lattice drops gives the same forces and torques with newton on
// and off, after write_restart / read_restart, and single() gives the capillary force of
// every bridged pair that compute() applied. A restart read back in the same process (after
// "clear", as a second LAMMPS instance in Python would) keeps every bridge.
#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "liquid_bridge_laws.h"
#include "pair.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr double RADIUS = 0.5e-3;
constexpr int NSIDE = 3;    // 27 beads, every other one a lattice additive

struct Snapshot {
  std::map<int, std::vector<double>> values;    // atom ID -> f, torque, x
  double nbridges = 0.0;
};

class PairForcesTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "PairForcesTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // beads on a cubic grid 1.9 R apart (overlapping), with spins, after nsteps steps
  void make_cluster(const std::string &newton, int nsteps)
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere/liquid 75");
    command("atom_modify map array");
    command("newton " + newton);
    command("boundary f f f");
    command("comm_modify vel yes");
    command("region box block -0.004 0.004 -0.004 0.004 -0.004 0.004");
    command("create_box 2 box");
    for (int ix = 0; ix < NSIDE; ++ix)
      for (int iy = 0; iy < NSIDE; ++iy)
        for (int iz = 0; iz < NSIDE; ++iz) {
          const double d = 1.9 * RADIUS;
          const int type = 1 + (ix + iy + iz) % 2;
          command("create_atoms " + std::to_string(type) + " single " + std::to_string(ix * d) +
                  " " + std::to_string(iy * d + 1e-5 * ix) + " " + std::to_string(iz * d));
        }
    command("set group all diameter " + std::to_string(2 * RADIUS));
    command("set group all density 2500");
    command("set group all quat/random 5");
    command("variable wx atom 200*sin(1.3*id)");
    command("variable wy atom 200*cos(2.1*id)");
    command("set group all omega v_wx v_wy 0.0");
    command("group filler type 1");
    command("group additive type 2");
    command("set_liquid filler mass_fraction 0.05 density 1000");
    command("set_liquid additive volume 1e-12 cap 0 0 1 40");
    command("pair_style granular/liquid");
    const std::string dry = "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution "
                            "tangential mindlin NULL 0.9258 0.5 rolling sds 1.0e3 0.0 0.01";
    command("pair_coeff 1 1 " + dry +
            " liquid mikami surface_tension 0.0728 contact_angle 0 wetting film");
    command("pair_coeff 2 2 " + dry +
            " liquid mikami surface_tension 0.0728 contact_angle 50 wetting lattice");
    command("fix integrate all nve/bpm/sphere");
    command("timestep 1e-7");
    command("thermo 0");
    command("run " + std::to_string(nsteps) + " post no");
    END_HIDE_OUTPUT();
  }

  Snapshot snapshot()
  {
    Snapshot s;
    auto *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i) {
      std::vector<double> row;
      for (int d = 0; d < 3; ++d) row.push_back(atom->f[i][d]);
      for (int d = 0; d < 3; ++d) row.push_back(atom->torque[i][d]);
      for (int d = 0; d < 3; ++d) row.push_back(atom->x[i][d]);
      s.values[static_cast<int>(atom->tag[i])] = row;
    }
    s.nbridges = lmp->force->pair->pvector[0];
    return s;
  }

  // largest difference of forces and torques relative to the largest force (torque) in a
  static double difference(const Snapshot &a, const Snapshot &b)
  {
    double fmax = 0.0, tmax = 0.0, worst = 0.0;
    for (const auto &kv : a.values)
      for (int d = 0; d < 3; ++d) {
        fmax = std::max(fmax, std::fabs(kv.second[d]));
        tmax = std::max(tmax, std::fabs(kv.second[3 + d]));
      }
    for (const auto &kv : a.values) {
      const auto &other = b.values.at(kv.first);
      for (int d = 0; d < 3; ++d) {
        worst = std::max(worst, std::fabs(kv.second[d] - other[d]) / fmax);
        worst = std::max(worst, std::fabs(kv.second[3 + d] - other[3 + d]) / tmax);
      }
    }
    return worst;
  }
};

}    // namespace

TEST_F(PairForcesTest, NewtonOnAndOffAndRestartGiveTheSameForces)
{
  make_cluster("on", 400);
  const Snapshot on = snapshot();
  ASSERT_EQ(on.values.size(), 27u);
  ASSERT_GT(on.nbridges, 10.0);    // bridges of the neighbours pushed apart by the overlaps

  // the forces of a set-up (run 0) from this state: what a restart must give again
  BEGIN_HIDE_OUTPUT();
  command("run 0 post no");
  END_HIDE_OUTPUT();
  const Snapshot setup = snapshot();
  BEGIN_HIDE_OUTPUT();
  command("write_restart " + testbinary + ".restart");
  command("clear");
  END_HIDE_OUTPUT();
  make_cluster("off", 400);
  const Snapshot off = snapshot();
  EXPECT_EQ(off.nbridges, on.nbridges);
  // the same trajectory: only the order of the force sums differs
  EXPECT_LT(difference(on, off), 1e-12);

  // read back in this process, after two more pair styles were created in it: the history
  // fix's ID must not depend on how many (it did, as PairGranular's, and every bridge was lost)
  BEGIN_HIDE_OUTPUT();
  command("clear");
  command("read_restart " + testbinary + ".restart");
  command("fix integrate all nve/bpm/sphere");
  command("thermo 0");
  command("run 0 post no");
  END_HIDE_OUTPUT();
  const Snapshot restarted = snapshot();
  EXPECT_EQ(restarted.nbridges, on.nbridges);
  for (const auto &kv : on.values)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(restarted.values.at(kv.first)[6 + d], kv.second[6 + d]);
  EXPECT_LT(difference(setup, restarted), 1e-14);
  remove((testbinary + ".restart").c_str());
}

TEST_F(PairForcesTest, SingleGivesTheCapillaryForceOfEveryBridge)
{
  make_cluster("on", 400);
  auto *atom = lmp->atom;
  auto *pair = lmp->force->pair;
  const int nextra = pair->single_extra;
  ASSERT_GE(nextra, 2);
  const double theta[3] = {0.0, 0.0, 50.0 * M_PI / 180.0};    // by type
  const GranularLiquid::BridgeLawOptions mikami;    // the pair's defaults
  // single()'s last two extra values are the bridge volume and its capillary force; the
  // half neighbor list holds each pair once, so one of the two orders finds it
  int bridged = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int j = i + 1; j < atom->nlocal; ++j) {
      double dx[3];
      for (int d = 0; d < 3; ++d) dx[d] = atom->x[i][d] - atom->x[j][d];
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      double fforce = 0.0;
      int a = i, b = j;
      pair->single(a, b, atom->type[a], atom->type[b], rsq, 1.0, 1.0, fforce);
      if (pair->svector[nextra - 2] <= 0.0) {
        std::swap(a, b);
        pair->single(a, b, atom->type[a], atom->type[b], rsq, 1.0, 1.0, fforce);
      }
      const double volume = pair->svector[nextra - 2];
      const double fcap = pair->svector[nextra - 1];
      if (volume <= 0.0) {
        EXPECT_EQ(fcap, 0.0);
        continue;
      }
      ++bridged;
      const double gap = std::max(0.0, std::sqrt(rsq) - 2.0 * RADIUS);
      const double expected =
          GranularLiquid::capillary_force(mikami, gap, volume, RADIUS, RADIUS,
                                          theta[atom->type[a]], theta[atom->type[b]], 0.0728);
      EXPECT_GT(fcap, 0.0);
      EXPECT_NEAR(fcap, expected, 1e-13 * expected) << "atoms " << atom->tag[a] << " " << atom->tag[b];
      EXPECT_TRUE(std::isfinite(fforce));
    }
  EXPECT_EQ(bridged, static_cast<int>(pair->pvector[0]));
}
