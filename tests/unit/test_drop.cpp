// Drop model after rupture against model-reference.md section 7 and 10.6 (values copied from
// the reference / test_cases.json "drop_table", "drop_example", "ct_profile", "drop_error").
#include "liquid_drop.h"
#include "liquid_lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;
constexpr double CLOSED_FORM_TOL = 1e-9;

const double PLUS_Z[3] = {0.0, 0.0, 1.0};
const double PLUS_X[3] = {1.0, 0.0, 0.0};
const double DIAG[3] = {1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0)};
const double MINUS_X[3] = {-1.0, 0.0, 0.0};
const double *const DIRS[4] = {PLUS_Z, PLUS_X, DIAG, MINUS_X};

double particle_volume(double r)
{
  return 4.0 / 3.0 * M_PI * r * r * r;
}
}    // namespace

// model-reference 10.6, exact volume function (8 digits given)
TEST(DropShape, ExactVolumeFunction)
{
  EXPECT_NEAR(drop_volume_ratio(15 * DEG, 60 * DEG), 0.00510708, 5e-9);
  EXPECT_NEAR(drop_volume_ratio(40 * DEG, 30 * DEG), 0.04328362, 5e-9);
  // 7.1 / test_cases.json drop_error: volume at beta = 90 deg (a/r_i = 1)
  const double theta_deg[] = {10, 20, 30, 45, 60, 67, 80};
  const double v_max[] = {0.15848506858170086, 0.3996630381270132, 0.7990381056766579,
                          2.164213562373094,   7.397114317029957,  16.186201579571023,
                          190.4477329086457};
  for (int m = 0; m < 7; ++m)
    EXPECT_NEAR(drop_volume_ratio(M_PI / 2, theta_deg[m] * DEG) / v_max[m], 1.0, CLOSED_FORM_TOL)
        << theta_deg[m];
}

// model-reference 10.6 / test_cases.json drop_table: a/r_i from (3.11) and exact (1e-9)
TEST(DropShape, ContactRadiusTable)
{
  struct Row {
    double theta_deg, v_ratio, a_approx, a_exact;
  };
  const Row rows[] = {{20, 1e-05, 0.05467457040326596, 0.052904430944047655},
                      {20, 0.0001, 0.11684024767792796, 0.11337515847671467},
                      {20, 0.001, 0.2487009895590982, 0.24048654675205836},
                      {20, 0.0043, 0.3961974799684362, 0.3813442996743456},
                      {20, 0.01, 0.5102888337972907, 0.4917975791434345},
                      {20, 0.05, 0.7557780527979823, 0.7558107026789669},
                      {45, 1e-05, 0.04063556432000825, 0.03911379997490238},
                      {45, 0.0001, 0.08686158987708091, 0.0836504056410866},
                      {45, 0.001, 0.18537233498842215, 0.17699878384878054},
                      {45, 0.0043, 0.29802664009037033, 0.2808166073565278},
                      {45, 0.01, 0.3894421487030486, 0.3633696557640732},
                      {45, 0.05, 0.6187006943928274, 0.5727956238777874},
                      {60, 1e-05, 0.035825211197146545, 0.034392658201211526},
                      {60, 0.0001, 0.076583489923395, 0.07344896386782646},
                      {60, 0.001, 0.16353103796323853, 0.15502126633014848},
                      {60, 0.0043, 0.2634511948140402, 0.24545443370555245},
                      {60, 0.01, 0.34542807435581974, 0.3173252019603857},
                      {60, 0.05, 0.5594882756978298, 0.5009589465712058},
                      {67, 1e-05, 0.033897799332777555, 0.03250243680067417},
                      {67, 0.0001, 0.07246464485765597, 0.0693627773801339},
                      {67, 0.001, 0.1547652992862995, 0.14620224482120553},
                      {67, 0.0043, 0.2495001765396483, 0.23121251566375875},
                      {67, 0.01, 0.3275101310282707, 0.29869809867604635},
                      {67, 0.05, 0.5341085516088997, 0.4712781806549841},
                      {90, 1e-05, 0.028140838401762305, 0.02686639462674342},
                      {90, 0.0001, 0.06016047242463735, 0.05718401487035032},
                      {90, 0.001, 0.12854451513433277, 0.11991990511904141},
                      {90, 0.0043, 0.20756648497646038, 0.18871458318675144},
                      {90, 0.01, 0.27321330311118297, 0.24298656263857416},
                      {90, 0.05, 0.45325271466910305, 0.3812878559796809}};
  for (const Row &r : rows) {
    const double t = r.theta_deg * DEG;
    EXPECT_NEAR(drop_contact_radius_approx(r.v_ratio, t), r.a_approx, CLOSED_FORM_TOL)
        << r.theta_deg << " " << r.v_ratio;
    EXPECT_NEAR(std::sin(drop_cap_angle(r.v_ratio, t, DropShapeMode::PAPER_APPROX)), r.a_approx,
                CLOSED_FORM_TOL);
    EXPECT_NEAR(std::sin(drop_cap_angle(r.v_ratio, t, DropShapeMode::EXACT)), r.a_exact,
                CLOSED_FORM_TOL)
        << r.theta_deg << " " << r.v_ratio;
  }
}

// model-reference 7.5 / test_cases.json drop_example and ct_profile (theta 60, v = 0.43 %)
TEST(DropShape, PaperExample)
{
  const double theta = 60 * DEG, vr = 0.0043;
  const DropShape s = drop_shape(vr, theta, DropShapeMode::PAPER_APPROX);
  EXPECT_NEAR(s.beta / DEG, 15.274942834660129, CLOSED_FORM_TOL);
  EXPECT_NEAR(s.rt, 0.27239763637894204, CLOSED_FORM_TOL);
  EXPECT_NEAR(s.h0, 0.8954344397698205, CLOSED_FORM_TOL);
  // 7.5, 5 digits: h_i/r_i, h_t/r_i
  EXPECT_NEAR(1.0 - std::cos(s.beta), 0.035327, 5e-7);
  EXPECT_NEAR(s.rt * (1.0 - std::cos(theta + s.beta)), 0.20316, 5e-6);
  const double ct[4][2] = {{0.0, 0.1678320761487626},
                           {5.0, 0.1530057358155279},
                           {10.0, 0.10548935425502681},
                           {14.0, 0.033984616982301485}};
  for (const auto &row : ct)
    EXPECT_NEAR(drop_thickness(s, std::cos(row[0] * DEG)), row[1], CLOSED_FORM_TOL) << row[0];
  // zero at the contact line and outside
  EXPECT_NEAR(drop_thickness(s, std::cos(s.beta)), 0.0, 1e-12);
  EXPECT_EQ(drop_thickness(s, std::cos(s.beta + 0.1)), 0.0);
  // exact shape of the same drop
  EXPECT_NEAR(std::sin(drop_cap_angle(vr, theta, DropShapeMode::EXACT)), 0.24545443370555245,
              CLOSED_FORM_TOL);
  // the approximate shape would hold 0.541 % (7.2)
  EXPECT_NEAR(drop_volume_ratio(s.beta, theta), 0.005410872571587136, CLOSED_FORM_TOL);
}

// test_cases.json drop_example.ndrop: points receiving liquid and the largest share
TEST(DropDeposit, PaperExampleOnLattices)
{
  struct Row {
    int npoints, dir, n;
    double vmax;
  };
  const Row rows[] = {{75, 0, 1, 1.0},
                      {75, 1, 1, 1.0},
                      {75, 2, 1, 1.0},
                      {75, 3, 2, 0.5},
                      {151, 0, 3, 0.5906536120969068},
                      {151, 1, 1, 1.0},
                      {151, 2, 3, 0.5559127627346541},
                      {151, 3, 4, 0.32926779317179145},
                      {301, 0, 5, 0.3208915987645955},
                      {301, 1, 7, 0.3232077757876374},
                      {301, 2, 6, 0.33033089700716173},
                      {301, 3, 4, 0.28672486479158377},
                      {1001, 0, 18, 0.10185020592655543},
                      {1001, 1, 17, 0.10376957487627149},
                      {1001, 2, 19, 0.10394363097581405},
                      {1001, 3, 20, 0.1040117017281838}};
  const double r = 0.46e-3, theta = 60 * DEG;
  const double v = 0.0043 * particle_volume(r);
  std::vector<int> idx;
  std::vector<double> w;
  for (const Row &row : rows) {
    FibonacciLattice lat(row.npoints);
    std::vector<double> liquid(row.npoints, 0.0);
    const int n = deposit_drop(lat, DIRS[row.dir], r, theta, v, DropShapeMode::PAPER_APPROX,
                               liquid.data(), idx, w);
    EXPECT_EQ(n, row.n) << row.npoints << " dir " << row.dir;
    EXPECT_EQ(std::count_if(liquid.begin(), liquid.end(),
                            [](double x) {
                              return x > 0;
                            }),
              n);
    const double vmax = *std::max_element(liquid.begin(), liquid.end());
    EXPECT_NEAR(vmax / v, row.vmax, CLOSED_FORM_TOL) << row.npoints << " dir " << row.dir;
    // 10.6: conserve to 1e-12; we ask for 1e-15 (the largest share takes the round-off)
    const double sum = std::accumulate(liquid.begin(), liquid.end(), 0.0);
    EXPECT_NEAR(sum, v, 1e-15 * v);
  }
}

TEST(DropDeposit, AddsToExistingLiquidAndConserves)
{
  FibonacciLattice lat(1001);
  std::vector<double> liquid(1001);
  for (int k = 0; k < 1001; ++k) liquid[k] = 1e-13 * (k % 5);
  const std::vector<double> before = liquid;
  std::vector<int> idx;
  std::vector<double> w;
  idx.reserve(1001);
  w.reserve(1001);
  const double r = 1e-3, v = 0.02 * particle_volume(r);
  for (DropShapeMode mode : {DropShapeMode::PAPER_APPROX, DropShapeMode::EXACT})
    for (double theta : {5 * DEG, 30 * DEG, 67 * DEG, 100 * DEG, 150 * DEG}) {
      liquid = before;
      const int n = deposit_drop(lat, DIAG, r, theta, v, mode, liquid.data(), idx, w);
      EXPECT_GT(n, 0);
      double added = 0.0;
      for (int k = 0; k < 1001; ++k) {
        ASSERT_GE(liquid[k], before[k]);
        ASSERT_TRUE(std::isfinite(liquid[k]));
        added += liquid[k] - before[k];
      }
      EXPECT_NEAR(added, v, 1e-12 * v) << theta;    // subtraction of the old values rounds
    }
  // shares themselves sum to v to 1e-15 (fresh lattice)
  for (double theta : {10 * DEG, 45 * DEG, 89 * DEG}) {
    std::vector<double> fresh(1001, 0.0);
    deposit_drop(lat, MINUS_X, r, theta, v, DropShapeMode::EXACT, fresh.data(), idx, w);
    EXPECT_NEAR(std::accumulate(fresh.begin(), fresh.end(), 0.0), v, 1e-15 * v);
  }
}

TEST(DropDeposit, EdgeCases)
{
  std::vector<int> idx;
  std::vector<double> w;
  const double r = 1.0;
  // tiny drop on a coarse lattice: nobody inside the cap -> the nearest point gets all
  {
    FibonacciLattice lat(75);
    std::vector<double> liquid(75, 0.0);
    const double n[3] = {0.3, -0.4, std::sqrt(1 - 0.25)};
    const double v = 1e-9 * particle_volume(r);
    EXPECT_EQ(deposit_drop(lat, n, r, 40 * DEG, v, DropShapeMode::EXACT, liquid.data(), idx, w), 1);
    EXPECT_EQ(liquid[lat.nearest(n)], v);
  }
  // theta = 0: film behaviour, spread uniformly
  {
    FibonacciLattice lat(151);
    std::vector<double> liquid(151, 0.0);
    const double v = 0.01;
    EXPECT_EQ(
        deposit_drop(lat, PLUS_Z, r, 0.0, v, DropShapeMode::PAPER_APPROX, liquid.data(), idx, w),
        151);
    EXPECT_NEAR(liquid[3], v / 151, 1e-18);
    EXPECT_EQ(std::accumulate(liquid.begin(), liquid.end(), 0.0), v);
  }
  // one-point lattice = film
  {
    FibonacciLattice lat(1);
    double liquid = 1.0;
    deposit_drop(lat, PLUS_Z, r, 30 * DEG, 0.25, DropShapeMode::EXACT, &liquid, idx, w);
    EXPECT_EQ(liquid, 1.25);
  }
  // huge drop, theta < 90: beta clamps at 90 deg, liquid on the hemisphere only
  {
    FibonacciLattice lat(301);
    std::vector<double> liquid(301, 0.0);
    EXPECT_EQ(drop_cap_angle_exact(5.0, 30 * DEG), M_PI / 2);
    // (3.11) approaches a = 1 only asymptotically; asin amplifies 1 - a
    EXPECT_NEAR(drop_cap_angle(1e6, 30 * DEG, DropShapeMode::PAPER_APPROX), M_PI / 2, 1e-3);
    const double v = 5.0 * particle_volume(r);
    deposit_drop(lat, PLUS_X, r, 30 * DEG, v, DropShapeMode::EXACT, liquid.data(), idx, w);
    for (int k = 0; k < 301; ++k)
      if (lat.point(k)[0] < 0.0) EXPECT_EQ(liquid[k], 0.0);
    EXPECT_NEAR(std::accumulate(liquid.begin(), liquid.end(), 0.0), v, 1e-15 * v);
  }
  // theta >= 90: beta stays below pi - theta
  EXPECT_LT(drop_cap_angle_exact(1e3, 120 * DEG), M_PI - 120 * DEG);
  EXPECT_LT(drop_cap_angle(1e3, 120 * DEG, DropShapeMode::PAPER_APPROX), M_PI - 120 * DEG);
  // zero volume: nothing happens
  {
    FibonacciLattice lat(75);
    std::vector<double> liquid(75, 0.5);
    EXPECT_EQ(
        deposit_drop(lat, PLUS_X, r, 30 * DEG, 0.0, DropShapeMode::EXACT, liquid.data(), idx, w),
        0);
    EXPECT_EQ(std::accumulate(liquid.begin(), liquid.end(), 0.0), 37.5);
  }
}

TEST(DropDeposit, SpreadUniformlyIsExact)
{
  for (int n : {1, 3, 75, 1001}) {
    std::vector<double> liquid(n, 0.0);
    spread_uniformly(0.1, n, liquid.data());
    double sum = 0.0;
    for (double x : liquid) sum += x;
    EXPECT_EQ(sum, 0.1) << n;
  }
}
