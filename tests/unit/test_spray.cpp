// Spray-nozzle kernels (liquid_spray.h): the counter-based random stream, drop directions in a
// cone and a flat fan, and the entry point of a ray into a sphere.
#include "liquid_spray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;
double dot(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}    // namespace

TEST(Spray, UniformStreamIsReproducibleOpenAndUniform)
{
  const std::uint64_t seed = 4711;
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  int bins[10] = {0};
  std::set<double> seen;
  for (int k = 0; k < n; ++k) {
    const double u = spray_uniform(seed, k);
    EXPECT_EQ(u, spray_uniform(seed, k));
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    bins[static_cast<int>(u * 10)]++;
    if (k < 1000) seen.insert(u);
  }
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_NEAR(sum / n, 0.5, 3e-3);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0 - 0.25 + 0.25, 3e-3);
  for (int b : bins) EXPECT_NEAR(b, n / 10, 5 * std::sqrt(n / 10.0));
  // another seed gives another stream
  int equal = 0;
  for (int k = 0; k < 1000; ++k) equal += spray_uniform(seed, k) == spray_uniform(seed + 1, k);
  EXPECT_EQ(equal, 0);
}

TEST(Spray, OrthonormalBasis)
{
  const double axes[4][3] = {
      {0, 0, 1}, {1, 0, 0}, {0, -1, 0}, {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)}};
  for (const auto &a : axes) {
    double e1[3], e2[3];
    orthonormal_basis(a, e1, e2);
    EXPECT_NEAR(dot(e1, e1), 1.0, 1e-15);
    EXPECT_NEAR(dot(e2, e2), 1.0, 1e-15);
    EXPECT_NEAR(dot(e1, a), 0.0, 1e-15);
    EXPECT_NEAR(dot(e2, a), 0.0, 1e-15);
    EXPECT_NEAR(dot(e1, e2), 0.0, 1e-15);
    // right-handed: e1 x e2 = axis
    EXPECT_NEAR(e1[1] * e2[2] - e1[2] * e2[1], a[0], 1e-15);
  }
}

// uniform in solid angle: the fraction of drops within t of the axis is
// (1 - cos t) / (1 - cos alpha); every drop inside the cone
TEST(Spray, ConeDirectionsFillTheConeUniformlyInSolidAngle)
{
  const double axis[3] = {0.0, 0.0, -1.0};
  double e1[3], e2[3];
  orthonormal_basis(axis, e1, e2);
  const double alpha = 30.0 * DEG, half = 15.0 * DEG;
  const int n = 100000;
  int inner = 0;
  double mean[3] = {0, 0, 0};
  for (int k = 0; k < n; ++k) {
    double d[3];
    cone_direction(axis, e1, e2, std::cos(alpha), spray_uniform(9, 2 * k), spray_uniform(9, 2 * k + 1),
                   d);
    ASSERT_NEAR(dot(d, d), 1.0, 1e-14);
    ASSERT_GE(dot(d, axis), std::cos(alpha) - 1e-15);
    if (dot(d, axis) >= std::cos(half)) ++inner;
    for (int c = 0; c < 3; ++c) mean[c] += d[c] / n;
  }
  const double expected = (1.0 - std::cos(half)) / (1.0 - std::cos(alpha));
  EXPECT_NEAR(inner / static_cast<double>(n), expected, 5 * std::sqrt(expected / n));
  // symmetric about the axis
  EXPECT_NEAR(mean[0], 0.0, 3e-3);
  EXPECT_NEAR(mean[1], 0.0, 3e-3);
  // the extreme numbers give the axis and the rim
  double d[3];
  cone_direction(axis, e1, e2, std::cos(alpha), 0.0, 0.3, d);
  EXPECT_NEAR(dot(d, axis), 1.0, 1e-15);
  cone_direction(axis, e1, e2, std::cos(alpha), 1.0, 0.3, d);
  EXPECT_NEAR(dot(d, axis), std::cos(alpha), 1e-15);
}

TEST(Spray, FanDirectionsStayInTheFanPlane)
{
  const double axis[3] = {0.0, 0.0, -1.0}, e[3] = {1.0, 0.0, 0.0};
  const double alpha = 40.0 * DEG;
  for (int k = 0; k < 1000; ++k) {
    double d[3];
    fan_direction(axis, e, alpha, spray_uniform(3, k), d);
    EXPECT_NEAR(d[1], 0.0, 1e-15);
    EXPECT_NEAR(dot(d, d), 1.0, 1e-14);
    EXPECT_GE(dot(d, axis), std::cos(alpha) - 1e-15);
  }
  double d[3];
  fan_direction(axis, e, alpha, 1.0, d);
  EXPECT_NEAR(std::atan2(d[0], -d[2]), alpha, 1e-14);
  fan_direction(axis, e, alpha, 0.0, d);
  EXPECT_NEAR(std::atan2(d[0], -d[2]), -alpha, 1e-14);
}

TEST(Spray, RaySphereEntry)
{
  const double o[3] = {0.0, 0.0, 10.0}, down[3] = {0.0, 0.0, -1.0};
  const double c[3] = {0.0, 0.0, 0.0};
  // straight down onto a unit sphere: enters at z = 1
  EXPECT_NEAR(ray_sphere_entry(o, down, c, 1.0), 9.0, 1e-14);
  // off-centre by b: enters at z = sqrt(1 - b^2)
  const double c2[3] = {0.6, 0.0, 0.0};
  EXPECT_NEAR(ray_sphere_entry(o, down, c2, 1.0), 10.0 - 0.8, 1e-14);
  // grazing and passing by
  const double c3[3] = {1.0 + 1e-9, 0.0, 0.0};
  EXPECT_LT(ray_sphere_entry(o, down, c3, 1.0), 0.0);
  // behind the origin
  const double up[3] = {0.0, 0.0, 1.0};
  EXPECT_LT(ray_sphere_entry(o, up, c, 1.0), 0.0);
  // origin inside the sphere
  EXPECT_LT(ray_sphere_entry(c, down, c2, 1.0), 0.0);
  // oblique ray: the entry point lies on the sphere, and is the nearer intersection
  double d[3] = {0.1, 0.2, -1.0};
  const double len = std::sqrt(dot(d, d));
  for (double &v : d) v /= len;
  const double cs[3] = {0.9, 1.9, 0.5};
  const double t = ray_sphere_entry(o, d, cs, 1.0);
  ASSERT_GT(t, 0.0);
  double p[3], far[3];
  for (int k = 0; k < 3; ++k) p[k] = o[k] + t * d[k] - cs[k];
  EXPECT_NEAR(dot(p, p), 1.0, 1e-12);
  EXPECT_LT(dot(p, d), 0.0);    // the ray enters against the outward normal
  for (int k = 0; k < 3; ++k) far[k] = o[k] + (t - 1e-6) * d[k] - cs[k];
  EXPECT_GT(dot(far, far), 1.0);
  // a small sphere far away keeps its digits
  const double tiny[3] = {0.0, 0.0, -1.0e3};
  EXPECT_NEAR(ray_sphere_entry(o, down, tiny, 1.0e-6) / (1.0e3 + 10.0 - 1.0e-6), 1.0, 1e-15);
}
