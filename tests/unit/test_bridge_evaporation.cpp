// Drying of liquid bridges (liquid_evaporation.h): the toroidal bridge at contact against the
// closed form of Pietsch & Rumpf for perfect wetting, against an independent integration of
// the circular meridian, the cylinder limit, and the free-surface table against the shape it
// tabulates.
#include "liquid_evaporation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;

// the same bridge integrated independently: the meridian circle of radius rho1 centred at
// (z = 0, rho = a + rho1 cos(beta + theta)) traced in z with Simpson's rule
ToroidalBridge simpson_bridge(double beta, double theta)
{
  const double a = std::sin(beta), h = 1.0 - std::cos(beta);
  const double rho1 = h / std::cos(beta + theta);    // < 0: convex
  const double centre = a + rho1 * std::sin(beta + theta);
  const int n = 400000;
  double v = 0.0, area = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double z = -h + 2.0 * h * k / n;
    const double root = std::sqrt(rho1 * rho1 - z * z);
    const double rho = (rho1 > 0.0) ? centre - root : centre + root;
    // ds/dz = |rho1| / root
    const double weight = (k == 0 || k == n) ? 1.0 : ((k % 2) ? 4.0 : 2.0);
    v += weight * rho * rho;
    area += weight * rho * std::fabs(rho1) / root;
  }
  const double dz = 2.0 * h / n;
  const double caps = 2.0 * M_PI * h * h * (3.0 - h) / 3.0;
  return {M_PI * v * dz / 3.0 - caps, 2.0 * M_PI * area * dz / 3.0};
}

// the filling angle of a toroidal bridge of volume v at contact (bisection)
double filling_angle(double v, double theta)
{
  double lo = 0.0, hi = M_PI / 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (toroidal_bridge_at_contact(mid, theta).volume < v ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}    // namespace

// theta = 0: V/R^3 = 2 pi (sec beta - 1)^2 (1 - (pi/2 - beta) tan beta) (Pietsch & Rumpf 1967)
TEST(BridgeEvaporation, ToroidalVolumeMatchesTheClosedFormForPerfectWetting)
{
  for (double beta : {0.01, 0.05, 0.2, 0.5, 0.9, 1.3}) {
    const double sec = 1.0 / std::cos(beta);
    const double closed = 2.0 * M_PI * (sec - 1.0) * (sec - 1.0) *
        (1.0 - (M_PI / 2.0 - beta) * std::tan(beta));
    EXPECT_NEAR(toroidal_bridge_at_contact(beta, 0.0).volume / closed, 1.0, 1e-11) << beta;
  }
}

TEST(BridgeEvaporation, ToroidalShapeMatchesAnIndependentIntegration)
{
  for (double theta : {0.0, 20 * DEG, 50 * DEG, 80 * DEG, 120 * DEG})
    for (double beta : {0.02, 0.15, 0.4, 0.7}) {
      if (std::fabs(beta + theta - M_PI / 2.0) < 0.05) continue;    // rho1 -> infinity
      const ToroidalBridge b = toroidal_bridge_at_contact(beta, theta);
      const ToroidalBridge s = simpson_bridge(beta, theta);
      EXPECT_NEAR(b.volume / s.volume, 1.0, 1e-6) << theta << " " << beta;
      EXPECT_NEAR(b.free_area / s.free_area, 1.0, 1e-6) << theta << " " << beta;
      EXPECT_GT(b.volume, 0.0);
    }
}

// beta + theta = pi/2: the meridian is straight, a cylinder of radius sin(beta)
TEST(BridgeEvaporation, CylinderLimit)
{
  const double beta = 0.3, theta = M_PI / 2.0 - beta;
  const double a = std::sin(beta), h = 1.0 - std::cos(beta);
  const double caps = 2.0 * M_PI * h * h * (3.0 - h) / 3.0;
  const ToroidalBridge b = toroidal_bridge_at_contact(beta, theta);
  EXPECT_NEAR(b.free_area, 2.0 * M_PI * a * 2.0 * h, 1e-14);
  EXPECT_NEAR(b.volume, M_PI * a * a * 2.0 * h - caps, 1e-14);
  // and continuous across it
  const ToroidalBridge near = toroidal_bridge_at_contact(beta, theta + 1e-9);
  EXPECT_NEAR(near.free_area / b.free_area, 1.0, 1e-8);
}

TEST(BridgeEvaporation, EquivalentRadius)
{
  EXPECT_DOUBLE_EQ(bridge_equivalent_radius(1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(bridge_equivalent_radius(2.0, 0.0), 4.0);    // sphere and plane
  EXPECT_EQ(bridge_equivalent_radius(0.3, 0.7), bridge_equivalent_radius(0.7, 0.3));
}

TEST(BridgeEvaporation, TableGivesTheFreeSurfaceOfTheToroidalBridge)
{
  for (double theta : {0.0, 30 * DEG, 70 * DEG, 100 * DEG}) {
    const BridgeSurfaceTable table(theta);
    double last = 0.0;
    for (double v = 1e-9; v < 1.0; v *= 2.3) {
      const double beta = filling_angle(v, theta);
      const double exact = toroidal_bridge_at_contact(beta, theta).free_area;
      const double a = table.free_area(v, 1.0);
      EXPECT_NEAR(a / exact, 1.0, 2e-5) << theta << " " << v;
      EXPECT_GT(a, last);    // more liquid, more surface
      last = a;
    }
    // scales as R^2 at fixed V / R^3
    const double s = 3.7e-4;
    EXPECT_NEAR(table.free_area(1e-3 * s * s * s, s) / (s * s * table.free_area(1e-3, 1.0)), 1.0,
                1e-12);
    // below the table: A ~ V^(3/4), the small-bridge limit, continuous at its first node
    const double v0 = toroidal_bridge_at_contact(BridgeSurfaceTable::BETA_MIN, theta).volume;
    EXPECT_NEAR(table.free_area(v0 * 0.999999, 1.0) / table.free_area(v0, 1.0), 1.0, 1e-6);
    EXPECT_NEAR(table.free_area(1e-6 * v0, 1.0) / table.free_area(v0, 1.0), std::pow(1e-6, 0.75),
                1e-12);
    EXPECT_EQ(table.free_area(0.0, 1.0), 0.0);
  }
}

TEST(BridgeEvaporation, LossIsAtMostTheVolume)
{
  EXPECT_DOUBLE_EQ(bridge_evaporation_loss(1e-9, 1e-6, 1e-3, 1e-2), 1e-11);
  EXPECT_EQ(bridge_evaporation_loss(1e-12, 1e-6, 1e-3, 1e-2), 1e-12);
  EXPECT_EQ(bridge_evaporation_loss(1e-9, 1e-6, 0.0, 1e-2), 0.0);
  EXPECT_EQ(bridge_evaporation_loss(0.0, 1e-6, 1e-3, 1e-2), 0.0);
}
