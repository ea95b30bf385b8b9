// Fibonacci lattice and cap queries against model-reference.md section 10.1.
#include "liquid_lattice.h"
#include "liquid_rotation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using GranularLiquid::FibonacciLattice;

namespace {
constexpr double DEG = M_PI / 180.0;

void expect_point(const FibonacciLattice &lat, int k, double x, double y, double z)
{
  const double *p = lat.point(k + (lat.size() - 1) / 2);
  EXPECT_NEAR(p[0], x, 1e-9) << "k = " << k;
  EXPECT_NEAR(p[1], y, 1e-9) << "k = " << k;
  EXPECT_NEAR(p[2], z, 1e-9) << "k = " << k;
}

int cap_count(const FibonacciLattice &lat, const double *n, double alpha)
{
  std::vector<int> out;
  lat.cap(n, std::cos(alpha), out);
  return static_cast<int>(out.size());
}
}    // namespace

TEST(FibonacciLattice, ReferencePointsN75)
{
  FibonacciLattice lat(75);
  ASSERT_EQ(lat.size(), 75);
  expect_point(lat, -37, 0.109352049, 0.120544674, -0.986666667);
  expect_point(lat, -1, -0.737106656, 0.675250077, -0.026666667);
  expect_point(lat, 0, 1.0, 0.0, 0.0);
  expect_point(lat, 1, -0.737106656, -0.675250077, 0.026666667);
  expect_point(lat, 10, 0.408498031, 0.872936565, 0.266666667);
  expect_point(lat, 37, 0.109352049, -0.120544674, 0.986666667);
}

TEST(FibonacciLattice, FirstPointsOfLargerLattices)
{
  FibonacciLattice l151(151), l1001(1001);
  const double *p = l151.point(0);
  EXPECT_NEAR(p[0], -0.069014, 1e-6);
  EXPECT_NEAR(p[1], -0.091860, 1e-6);
  EXPECT_NEAR(p[2], -0.993377, 1e-6);
  p = l1001.point(0);
  EXPECT_NEAR(p[0], 0.044433, 1e-6);
  EXPECT_NEAR(p[1], -0.004763, 1e-6);
  EXPECT_NEAR(p[2], -0.999001, 1e-6);
}

TEST(FibonacciLattice, UnitNormAndUniformZ)
{
  for (int n : {1, 3, 75, 151, 301, 1001}) {
    FibonacciLattice lat(n);
    ASSERT_EQ(lat.size(), n);
    for (int i = 0; i < n; ++i) {
      const double *p = lat.point(i);
      EXPECT_NEAR(p[0] * p[0] + p[1] * p[1] + p[2] * p[2], 1.0, 1e-14);
      EXPECT_NEAR(p[2], 2.0 * (i - (n - 1) / 2) / n, 1e-15);
    }
  }
}

TEST(FibonacciLattice, RejectsBadSizes)
{
  for (int n : {0, -1, -75, 2, 76, FibonacciLattice::MAX_POINTS + 2})
    EXPECT_THROW(FibonacciLattice{n}, std::invalid_argument) << n;
  EXPECT_NO_THROW(FibonacciLattice{FibonacciLattice::MAX_POINTS});
}

TEST(FibonacciLattice, ReferenceCapCounts)
{
  const double s14 = std::sqrt(14.0);
  const double dirs[4][3] = {{0, 0, 1}, {1, 0, 0}, {1 / s14, 2 / s14, 3 / s14}, {-1, 0, 0}};
  const double a1 = std::asin(1.0 / 3.0), a2 = 30 * DEG, a3 = std::asin(2.0 / 3.0), a4 = 90 * DEG;
  struct Row {
    int n;
    double alpha;
    int counts[4];
  };
  const Row rows[] = {{75, a1, {2, 1, 2, 2}},          {75, a2, {5, 5, 6, 6}},
                      {75, a3, {10, 9, 11, 8}},        {75, a4, {37, 39, 37, 36}},
                      {151, a1, {4, 5, 4, 4}},         {151, a2, {10, 9, 12, 10}},
                      {151, a3, {19, 21, 17, 16}},     {1001, a1, {29, 27, 27, 28}},
                      {1001, a2, {67, 67, 68, 66}},    {1001, a3, {127, 129, 126, 130}},
                      {1001, a4, {500, 501, 500, 500}}};
  for (const auto &row : rows) {
    FibonacciLattice lat(row.n);
    for (int d = 0; d < 4; ++d)
      EXPECT_EQ(cap_count(lat, dirs[d], row.alpha), row.counts[d])
          << "N' = " << row.n << " alpha = " << row.alpha / DEG << " dir " << d;
  }
}

TEST(FibonacciLattice, BandQueryEqualsBruteForce)
{
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uni(0.0, M_PI);
  for (int n : {1, 3, 75, 151, 301, 1001}) {
    FibonacciLattice lat(n);
    for (int trial = 0; trial < 500; ++trial) {
      double v[3] = {gauss(rng), gauss(rng), gauss(rng)};
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (double &c : v) c /= len;
      // include lattice points themselves as directions: boundary ties must agree too
      if (trial % 5 == 0) std::copy(lat.point(trial % n), lat.point(trial % n) + 3, v);
      const double cos_alpha = std::cos(uni(rng));
      std::vector<int> band, brute;
      lat.cap(v, cos_alpha, band);
      lat.cap_brute_force(v, cos_alpha, brute);
      std::sort(band.begin(), band.end());
      ASSERT_EQ(band, brute) << "N' = " << n << " trial " << trial;
    }
  }
}

TEST(FibonacciLattice, NearestPoint)
{
  FibonacciLattice lat(151);
  for (int i = 0; i < lat.size(); ++i) EXPECT_EQ(lat.nearest(lat.point(i)), i);
}

TEST(Rotation, QuarterTurnAboutZ)
{
  // omega = (0,0,pi/2) rad/s for 1 s maps body x onto world y (model-reference 10.1)
  const double axis[3] = {0, 0, 1};
  double q[4];
  GranularLiquid::axis_angle_to_quat(axis, 0.5 * M_PI, q);
  const double ex[3] = {1, 0, 0};
  double w[3], b[3];
  GranularLiquid::body_to_world(q, ex, w);
  EXPECT_NEAR(w[0], 0.0, 1e-15);
  EXPECT_NEAR(w[1], 1.0, 1e-15);
  EXPECT_NEAR(w[2], 0.0, 1e-15);
  GranularLiquid::world_to_body(q, w, b);
  EXPECT_NEAR(b[0], 1.0, 1e-15);
  EXPECT_NEAR(b[1], 0.0, 1e-15);
}
