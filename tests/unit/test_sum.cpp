// Compensated summation of the liquid budget.
#include "liquid_sum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

TEST(CompensatedSum, MatchesExtendedPrecisionWhereThePlainSumDrifts)
{
  // a million lattice values spanning ten decades, in random order
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> exponent(-22.0, -12.0);
  std::vector<double> values(1000000);
  for (double &v : values) v = std::pow(10.0, exponent(rng));
  long double exact = 0.0L;
  double plain = 0.0;
  GranularLiquid::CompensatedSum compensated;
  for (double v : values) {
    exact += v;
    plain += v;
    compensated.add(v);
  }
  const double reference = static_cast<double>(exact);
  EXPECT_LE(std::fabs(compensated.value() - reference), 2e-16 * reference);
  // the plain sum is what made a conserved budget look like a drift
  EXPECT_GT(std::fabs(plain - reference), std::fabs(compensated.value() - reference));
}

TEST(CompensatedSum, KeepsSmallTermsNextToALargeOne)
{
  GranularLiquid::CompensatedSum sum;
  sum.add(1.0);
  for (int k = 0; k < 1000; ++k) sum.add(1e-17);
  EXPECT_DOUBLE_EQ(sum.value(), 1.0 + 1e-14);
}
