// The bridge-law provider shared by the pair style and the wall fixes, and its table cache:
// closed-form answers equal the laws' functions, table answers equal the table's lookups
// (with the neck split of the swapped order), a volume above the table falls back and says
// so, and one table is built per distinct key, however many providers ask for it.
#include "liquid_bridge_provider.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>
#include <random>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;

BridgeTableKey small_key(BridgeGeometry geometry, double ri, double rj, double ti, double tj)
{
  BridgeTableKey key;
  key.geometry = geometry;
  key.ri = ri;
  key.rj = rj;
  key.theta_i = ti;
  key.theta_j = tj;
  key.surface_tension = 0.0728;
  key.volume_max = 1e-2 * ri * ri * ri;
  key.volume_min = 1e-4 * ri * ri * ri;
  key.nvolumes = 8;    // coarse: the test checks the plumbing, not the table's accuracy
  key.nseparations = 8;
  return key;
}
}    // namespace

TEST(BridgeLawProvider, ClosedFormEqualsTheLaws)
{
  BridgeLawOptions opt;
  opt.force_law = ForceLaw::MIKAMI;
  opt.rupture_law = RuptureLaw::LIAN;
  const double ri = 1e-3, rj = 0.5e-3, ti = 10 * DEG, tj = 40 * DEG, gamma = 0.07;
  BridgeLawProvider spheres, plane;
  spheres.configure(BridgeGeometry::SPHERES, opt, false, false, false, TransferRule::RADIUS_CUBED,
                    ti, tj, gamma);
  plane.configure(BridgeGeometry::SPHERE_PLANE, opt, false, false, false, TransferRule::HALF, ti,
                  tj, gamma);
  EXPECT_FALSE(spheres.wants_table());
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const double v = 1e-12 * std::pow(100.0, uni(gen));
    const double gap = (uni(gen) - 0.2) * 1e-4;
    bool outside = false;
    EXPECT_EQ(spheres.force(gap, v, ri, rj, outside),
              capillary_force(opt, gap, v, ri, rj, ti, tj, gamma));
    EXPECT_EQ(plane.force(gap, v, ri, 0.0, outside),
              capillary_force_wall(opt, gap, v, ri, ti, tj, gamma));
    EXPECT_FALSE(outside);
    EXPECT_EQ(spheres.rupture_distance(v, ri, rj),
              rupture_distance(opt.rupture_law, v, ri, rj, ti, tj));
    EXPECT_EQ(plane.rupture_distance(v, ri, 0.0),
              rupture_distance_wall(opt.rupture_law, v, ri, ti, tj));
    double vi, vj, ei, ej;
    spheres.split(v, ri, rj, 0.3, 0.7, vi, vj);
    TransferInput in;
    in.ri = ri;
    in.rj = rj;
    in.contribution_i = 0.3;
    in.contribution_j = 0.7;
    split_bridge(TransferRule::RADIUS_CUBED, in, v, ei, ej);
    EXPECT_EQ(vi, ei);
    EXPECT_EQ(vj, ej);
  }
}

TEST(BridgeTableCache, OneTablePerKey)
{
  BridgeTableCache cache;
  const BridgeTableKey key = small_key(BridgeGeometry::SPHERE_PLANE, 1e-3, 0.0, 0.0, 30 * DEG);
  auto first = cache.acquire(key);
  auto second = cache.acquire(key);
  ASSERT_TRUE(first.table);
  EXPECT_TRUE(first.built_now);
  EXPECT_FALSE(second.built_now);
  EXPECT_EQ(first.table.get(), second.table.get());
  EXPECT_EQ(cache.builds(), 1);

  // another wall angle is another table
  BridgeTableKey other = key;
  other.theta_j = 20 * DEG;
  auto third = cache.acquire(other);
  ASSERT_TRUE(third.table);
  EXPECT_NE(third.table.get(), first.table.get());
  EXPECT_EQ(cache.builds(), 2);
  EXPECT_EQ(cache.size(), 2);

  // a table nobody holds is dropped by prune; a held one stays
  third.table.reset();
  EXPECT_EQ(cache.prune(), 1);
  EXPECT_EQ(cache.size(), 1);
  first.table.reset();
  EXPECT_EQ(cache.prune(), 0);    // second still holds it
  second.table.reset();
  EXPECT_EQ(cache.prune(), 1);
  EXPECT_EQ(cache.size(), 0);
}

TEST(BridgeTableCache, FailedBuildIsRememberedWithItsMessage)
{
  BridgeTableCache cache;
  BridgeTableKey key = small_key(BridgeGeometry::SPHERES, 1e-3, 1e-3, 0.0, 0.0);
  key.volume_min = 2.0 * key.volume_max;    // the table refuses an empty range
  auto first = cache.acquire(key);
  EXPECT_FALSE(first.table);
  EXPECT_FALSE(first.error.empty());
  EXPECT_TRUE(first.built_now);
  auto second = cache.acquire(key);
  EXPECT_FALSE(second.table);
  EXPECT_EQ(second.error, first.error);
  EXPECT_FALSE(second.built_now);
  EXPECT_EQ(cache.builds(), 1);
  EXPECT_EQ(cache.prune(), 0);    // kept: it is what stops a retry
}

TEST(BridgeLawProvider, TableAnswersAndSwappedNeckSplit)
{
  const double ri = 1e-3, rj = 0.5e-3, ti = 0.0, tj = 60 * DEG, gamma = 0.0728;
  BridgeTableCache cache;
  auto entry = cache.acquire(small_key(BridgeGeometry::SPHERES, ri, rj, ti, tj));
  ASSERT_TRUE(entry.table);
  const BridgeTable &table = *entry.table;

  BridgeLawOptions opt;
  opt.rupture_law = RuptureLaw::LIAN;
  // (i, j) as the table was built, and (j, i) with the swapped flag
  BridgeLawProvider ij, ji;
  ij.configure(BridgeGeometry::SPHERES, opt, true, true, true, TransferRule::RADIUS_CUBED, ti, tj,
               gamma);
  ji.configure(BridgeGeometry::SPHERES, opt, true, true, true, TransferRule::RADIUS_CUBED, tj, ti,
               gamma);
  ij.set_table(entry.table, false);
  ji.set_table(entry.table, true);
  EXPECT_EQ(entry.table.use_count(), 4);    // the cache, entry and the two providers

  std::mt19937 gen(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const double v = table.volume_min() * std::pow(table.volume_max() / table.volume_min(), uni(gen));
    double sc, f_table, fi;
    ASSERT_EQ(table.rupture_distance(v, sc), TableStatus::OK);
    EXPECT_EQ(ij.rupture_distance(v, ri, rj), sc);
    EXPECT_EQ(ji.rupture_distance(v, rj, ri), sc);
    const double gap = 0.9 * uni(gen) * sc;
    ASSERT_EQ(table.force(v, gap, f_table), TableStatus::OK);
    bool outside = false;
    EXPECT_EQ(ij.force(gap, v, ri, rj, outside), f_table);
    EXPECT_EQ(ji.force(gap, v, rj, ri, outside), f_table);
    EXPECT_FALSE(outside);
    EXPECT_EQ(ij.force(1.01 * sc, v, ri, rj, outside), 0.0);    // beyond rupture

    // the neck split: i of the table gets fraction_i; the swapped provider's i is the
    // table's j, so both orders give each sphere the same volume
    ASSERT_EQ(table.neck_fraction_i(v, fi), TableStatus::OK);
    double vi, vj, wi, wj;
    ij.split(v, ri, rj, 0.0, 0.0, vi, vj);
    ji.split(v, rj, ri, 0.0, 0.0, wi, wj);
    EXPECT_NEAR(vi, fi * v, 1e-14 * v);
    EXPECT_NEAR(wj, vi, 1e-14 * v);
    EXPECT_NEAR(wi, vj, 1e-14 * v);
    EXPECT_EQ(vi + vj, v);
  }

  // above the table: the closed form answers, flagged outside; the split by particle volume
  const double vbig = 10.0 * table.volume_max();
  bool outside = false;
  const double f = ij.force(0.0, vbig, ri, rj, outside);
  EXPECT_TRUE(outside);
  EXPECT_EQ(f, capillary_force(opt, 0.0, vbig, ri, rj, ti, tj, gamma));
  EXPECT_EQ(ij.rupture_distance(vbig, ri, rj), rupture_distance(opt.rupture_law, vbig, ri, rj, ti, tj));
  double vi, vj;
  ij.split(vbig, ri, rj, 0.0, 0.0, vi, vj);
  EXPECT_NEAR(vi / vbig, ri * ri * ri / (ri * ri * ri + rj * rj * rj), 1e-15);
}

TEST(BridgeTable, RowsSolvedByTwoProcessesGiveTheSameTable)
{
  // what the pair style does on two MPI ranks: each solves every other row into a zeroed
  // copy, and the copies are summed; the table must equal the serial one bit for bit
  const BridgeTableKey key = small_key(BridgeGeometry::SPHERES, 1e-3, 0.5e-3, 0.0, 60 * DEG);
  const YoungLaplaceBridge bridge(key.ri, key.rj, key.theta_i, key.theta_j);
  const BridgeTable serial(bridge, key.volume_min, key.volume_max, key.surface_tension,
                           key.nvolumes, key.nseparations);
  int solved = 0;
  auto two_ranks = [&solved](int nrows, int row_size,
                             const std::function<void(int, double *)> &solve, double *rows) {
    std::vector<double> rank0(static_cast<size_t>(nrows) * row_size, 0.0), rank1 = rank0;
    for (int k = 1; k < nrows; k += 2) solve(k, rank1.data() + static_cast<size_t>(k) * row_size);
    for (int k = 0; k < nrows; k += 2) solve(k, rank0.data() + static_cast<size_t>(k) * row_size);
    for (size_t n = 0; n < rank0.size(); ++n) rows[n] = rank0[n] + rank1[n];
    solved += nrows;
  };
  const BridgeTable parallel(bridge, key.volume_min, key.volume_max, key.surface_tension,
                             key.nvolumes, key.nseparations, two_ranks);
  EXPECT_EQ(solved, key.nvolumes);
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double v = key.volume_min * std::pow(key.volume_max / key.volume_min, uni(gen));
    double a, b;
    EXPECT_EQ(serial.rupture_distance(v, a), parallel.rupture_distance(v, b));
    EXPECT_EQ(a, b);
    EXPECT_EQ(serial.neck_fraction_i(v, a), parallel.neck_fraction_i(v, b));
    EXPECT_EQ(a, b);
    const double gap = uni(gen) * 0.2 * key.ri;
    EXPECT_EQ(serial.force(v, gap, a), parallel.force(v, gap, b));
    EXPECT_EQ(a, b);
  }
  EXPECT_EQ(serial.max_force_mismatch(), parallel.max_force_mismatch());
  EXPECT_EQ(serial.branch_end_nodes(), parallel.branch_end_nodes());

  // a row nobody solved (all zero) is reported as the solver's failure, not used
  auto lose_one = [](int nrows, int row_size, const std::function<void(int, double *)> &solve,
                     double *rows) {
    for (int k = 0; k < nrows - 1; ++k) solve(k, rows + static_cast<size_t>(k) * row_size);
  };
  EXPECT_THROW(BridgeTable(bridge, key.volume_min, key.volume_max, key.surface_tension,
                           key.nvolumes, key.nseparations, lose_one),
               std::runtime_error);
}
