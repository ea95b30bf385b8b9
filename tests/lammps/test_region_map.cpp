// RegionMotionMap (the rotating region of fix wall/gran/region/liquid as two affine maps per
// step) against LAMMPS's own Region::match() and Region::surface(): the same contacts, to
// round-off, for a drum rotating about its axis, a tilted block rotating about an axis off
// its centre while it moves, and points inside, outside and near the surfaces.
#include "domain.h"
#include "granular_liquid_region_map.h"
#include "lammps.h"
#include "region.h"
#include "update.h"

#include "core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

class RegionMapTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "RegionMapTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere");
    command("region box block -0.03 0.03 -0.03 0.03 -0.03 0.03");
    command("create_box 1 box");
    command("variable theta equal 2.0*PI*0.3*step*1.0e-3");
    command("variable shift equal 0.002*sin(step*1.0e-3)");
    command("region drum cylinder y 0 0 0.02 -0.01 0.01 side in rotate v_theta 0 0 0 0 1 0");
    command("region tumbler block -0.01 0.012 -0.008 0.009 -0.011 0.01 side out "
            "move v_shift NULL NULL rotate v_theta 0.003 -0.002 0.001 0.3 0.8 -0.5");
    command("region lid block -0.01 0.012 -0.008 0.009 -0.011 0.01 side in open 3 "
            "rotate v_theta 0.003 -0.002 0.001 0.3 0.8 -0.5");
    END_HIDE_OUTPUT();
  }

  // the largest difference in the contacts of n points at elapsed step `step`: count, wall
  // and curvature exactly, distances and vectors relative to the region's size
  void compare(const std::string &id, long step, int n, int &ncontacts, double &worst)
  {
    auto *lmp_region = lmp->domain->get_region_by_id(id);
    ASSERT_NE(lmp_region, nullptr);
    lmp->update->ntimestep = step;
    lmp->update->beginstep = 0;
    lmp_region->prematch();
    // the region has turned (and the tumbler moved) by this step
    if (step > 0) EXPECT_GT(std::fabs(lmp_region->theta), 1e-4) << id;
    if (step > 0 && id == "tumbler") EXPECT_GT(std::fabs(lmp_region->dx), 1e-7);
    LAMMPS_NS::RegionMotionMap map;
    map.capture(lmp_region, lmp->domain);
    std::mt19937 rng(4711 + step);
    std::uniform_real_distribution<double> coordinate(-0.025, 0.025);
    for (int k = 0; k < n; ++k) {
      const double x[3] = {coordinate(rng), coordinate(rng), coordinate(rng)};
      const double cutoff = 0.004;
      int nref = 0;
      std::vector<LAMMPS_NS::Region::Contact> ref;
      if (lmp_region->match(x[0], x[1], x[2])) nref = lmp_region->surface(x[0], x[1], x[2], cutoff);
      ref.assign(lmp_region->contact, lmp_region->contact + nref);
      const int nmap = map.contacts(lmp_region, x, cutoff);
      ASSERT_EQ(nmap, nref) << id << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
      for (int c = 0; c < nmap; ++c) {
        const auto &a = lmp_region->contact[c];
        const auto &b = ref[c];
        EXPECT_EQ(a.iwall, b.iwall);
        EXPECT_EQ(a.radius, b.radius);
        for (double d : {a.r - b.r, a.delx - b.delx, a.dely - b.dely, a.delz - b.delz})
          worst = std::max(worst, std::fabs(d) / 0.02);
      }
      ncontacts += nmap;
    }
  }
};

TEST_F(RegionMapTest, ContactsEqualLammpsRegionCalls)
{
  for (const std::string id : {"drum", "tumbler", "lid"}) {
    int ncontacts = 0;
    double worst = 0.0;
    for (long step : {0L, 137L, 2500L, 40001L}) compare(id, step, 4000, ncontacts, worst);
    // points near every face were met, and the contacts agree to round-off
    EXPECT_GT(ncontacts, 500) << id;
    EXPECT_LT(worst, 1e-13) << id;
  }
}

}    // namespace
