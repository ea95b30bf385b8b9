// Evaporation kernel (liquid_evaporation.h): the wetted area of a lattice point from the drop
// model, and dV/dt = -k A_wet integrated step by step against its exact integral.
#include "liquid_drop.h"
#include "liquid_evaporation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;
constexpr double R = 1.0e-3;
double particle_volume(double r)
{
  return 4.0 / 3.0 * M_PI * r * r * r;
}
// cap area of the drop model for volume v, before the limit to the point's share
double cap_area(double v, double theta, DropShapeMode mode)
{
  const double beta = drop_cap_angle(v / particle_volume(R), theta, mode);
  return 2.0 * M_PI * R * R * (1.0 - std::cos(beta));
}
}    // namespace

TEST(Evaporation, WettedAreaOfAPoint)
{
  const int n = 151;
  const double share = 4.0 * M_PI * R * R / n;
  EXPECT_EQ(point_wetted_area(0.0, R, n, 40 * DEG, DropShapeMode::EXACT), 0.0);
  EXPECT_EQ(point_wetted_area(-1e-15, R, n, 40 * DEG, DropShapeMode::EXACT), 0.0);
  // film particle and perfect wetting: the whole share (whole surface for N' = 1)
  EXPECT_DOUBLE_EQ(point_wetted_area(1e-15, R, 1, 40 * DEG, DropShapeMode::EXACT),
                   4.0 * M_PI * R * R);
  EXPECT_DOUBLE_EQ(point_wetted_area(1e-15, R, n, 0.0, DropShapeMode::EXACT), share);
  // a small drop wets its cap: 2 pi r^2 (1 - cos beta)
  for (auto mode : {DropShapeMode::EXACT, DropShapeMode::PAPER_APPROX}) {
    const double v = 1.0e-6 * particle_volume(R);
    const double a = point_wetted_area(v, R, n, 40 * DEG, mode);
    EXPECT_NEAR(a / cap_area(v, 40 * DEG, mode), 1.0, 1e-12);
    EXPECT_LT(a, share);
    // a large one at most its share
    EXPECT_DOUBLE_EQ(point_wetted_area(0.01 * particle_volume(R), R, n, 40 * DEG, mode), share);
  }
  // the area grows with the volume
  double last = 0.0;
  for (double f = 1e-9; f < 1e-2; f *= 3.0) {
    const double a = point_wetted_area(f * particle_volume(R), R, n, 60 * DEG, DropShapeMode::EXACT);
    EXPECT_GE(a, last);
    last = a;
  }
}

// a film particle has a constant wetted area: V(t) = V0 - k 4 pi r^2 t exactly, and the
// point is emptied (never negative) in the step that would take more than it holds
TEST(Evaporation, FilmDropFollowsTheLinearLawAndStopsAtZero)
{
  const double k = 2.0e-7, dt = 1.0e-3;
  const double area = 4.0 * M_PI * R * R;
  double liquid[1] = {1.0e-11};
  const double v0 = liquid[0];
  double removed = 0.0;
  int steps = 0;
  while (liquid[0] > 0.0 && steps < 100000) {
    const double before = liquid[0];
    const double got = evaporate_points(liquid, 1, R, 0.0, DropShapeMode::EXACT, k, dt);
    EXPECT_EQ(got, before - liquid[0]);
    removed += got;
    ++steps;
    if (liquid[0] > 0.0) EXPECT_NEAR(liquid[0], v0 - k * area * dt * steps, 1e-12 * v0);
    ASSERT_GE(liquid[0], 0.0);
  }
  EXPECT_EQ(liquid[0], 0.0);
  EXPECT_NEAR(removed, v0, 1e-12 * v0);    // plain sum of the steps' exact changes
  // emptied in the step in which the linear law crosses zero
  EXPECT_EQ(steps, static_cast<int>(std::ceil(v0 / (k * area * dt))));
}

// a lattice drop smaller than a point's share: the drying time is the integral
// T = int_0^V0 dV / (k A(V)); the explicit step-by-step kernel converges to it
namespace {
double drying_time_of_steps(int nsteps_exact, double t_exact, double v0, double theta, double k,
                            double &removed)
{
  const int n = 151;
  std::vector<double> liquid(n, 0.0);
  liquid[7] = v0;
  const double dt = t_exact / nsteps_exact;
  double t = 0.0;
  removed = 0.0;
  while (liquid[7] > 0.0) {
    removed += evaporate_points(liquid.data(), n, R, theta, DropShapeMode::EXACT, k, dt);
    t += dt;
  }
  for (int p = 0; p < n; ++p) EXPECT_EQ(liquid[p], 0.0);
  return t;
}
}    // namespace

TEST(Evaporation, LatticeDropFollowsTheIntegralOfItsWettedArea)
{
  const int n = 151;
  const double theta = 50 * DEG, k = 1.0e-6;
  const auto mode = DropShapeMode::EXACT;
  const double v0 = 2.0e-5 * particle_volume(R);
  ASSERT_LT(point_wetted_area(v0, R, n, theta, mode), 4.0 * M_PI * R * R / n);
  // drying time by the midpoint rule in s = V^(1/3) (A ~ V^(2/3) near zero: smooth in s)
  const int m = 20000;
  double t_exact = 0.0;
  const double s0 = std::cbrt(v0);
  for (int q = 0; q < m; ++q) {
    const double s = (q + 0.5) * s0 / m, v = s * s * s;
    t_exact += 3.0 * s * s * (s0 / m) / (k * point_wetted_area(v, R, n, theta, mode));
  }
  double removed_coarse, removed_fine;
  const double t_coarse = drying_time_of_steps(1000, t_exact, v0, theta, k, removed_coarse);
  const double t_fine = drying_time_of_steps(4000, t_exact, v0, theta, k, removed_fine);
  const double err_coarse = std::fabs(t_coarse / t_exact - 1.0);
  const double err_fine = std::fabs(t_fine / t_exact - 1.0);
  // explicit steps of dV/dt = -c V^(2/3) near V = 0 converge like dt log(1/dt)
  EXPECT_LT(err_fine, 3e-3);
  EXPECT_LT(err_fine, err_coarse / 2.0);
  // every bit of the drop is booked, nothing more
  EXPECT_NEAR(removed_coarse, v0, 1e-12 * v0);
  EXPECT_NEAR(removed_fine, v0, 1e-12 * v0);
}

TEST(Evaporation, NothingHappensWithoutRateOrTime)
{
  double liquid[3] = {1e-12, 0.0, 2e-12};
  EXPECT_EQ(evaporate_points(liquid, 3, R, 30 * DEG, DropShapeMode::EXACT, 0.0, 1.0), 0.0);
  EXPECT_EQ(evaporate_points(liquid, 3, R, 30 * DEG, DropShapeMode::EXACT, 1.0, 0.0), 0.0);
  EXPECT_EQ(liquid[0], 1e-12);
  EXPECT_EQ(liquid[2], 2e-12);
}
