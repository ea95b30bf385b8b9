// Shi & McCarthy bridge volume at formation against model-reference.md 5, 8, 10.1 and 10.5
// (values copied from the reference / test_cases.json "shi_mccarthy" and "cap_counts").
#include "liquid_bridge_volume.h"
#include "liquid_lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;

// the four body-frame directions of the cap-count table, model-reference 10.1
const double PLUS_Z[3] = {0.0, 0.0, 1.0};
const double PLUS_X[3] = {1.0, 0.0, 0.0};
const double DIAG[3] = {1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0)};
const double MINUS_X[3] = {-1.0, 0.0, 0.0};
const double *const DIRS[4] = {PLUS_Z, PLUS_X, DIAG, MINUS_X};

// lattice particle holding one unit of liquid per point: the collected volume is the count
double collect_unit_lattice(int npoints, const double *n, double ri, double rj, double &left)
{
  FibonacciLattice lat(npoints);
  std::vector<double> liquid(npoints, 1.0);
  std::vector<int> scratch;
  scratch.reserve(npoints);
  const double got = take_lattice_contribution(lat, liquid.data(), n, ri, rj, scratch);
  left = std::accumulate(liquid.begin(), liquid.end(), 0.0);
  return got;
}
}    // namespace

// model-reference 10.5 / test_cases.json shi_mccarthy.caps (full precision -> 1e-9)
TEST(ShiMcCarthy, CapAnglesAndFractions)
{
  EXPECT_NEAR(shi_mccarthy_cap_angle(1.0, 1.0) / DEG, 30.000000000000004, 1e-9);
  EXPECT_NEAR(shi_mccarthy_cap_angle(0.92, 0.46) / DEG, 19.47122063449069, 1e-9);
  EXPECT_NEAR(shi_mccarthy_cap_angle(0.46, 0.92) / DEG, 41.810314895778596, 1e-9);
  EXPECT_NEAR(shi_mccarthy_fraction(1.0, 1.0), 0.0669872981077807, 1e-12);
  EXPECT_NEAR(shi_mccarthy_fraction(2.0, 1.0), 0.028595479208968322, 1e-12);
  EXPECT_NEAR(shi_mccarthy_fraction(1.0, 2.0), 0.12732200375003505, 1e-12);
  // the stable form equals (1 - cos alpha)/2
  for (double ratio : {0.01, 0.3, 1.0, 4.0, 100.0})
    EXPECT_NEAR(shi_mccarthy_fraction(1.0, ratio),
                cap_area_fraction(shi_mccarthy_cap_angle(1.0, ratio)), 1e-15);
  // wall default: the equal-sphere cap, 30 deg (model-reference 5.2)
  EXPECT_DOUBLE_EQ(DEFAULT_WALL_CAP_ANGLE, 30.0 * DEG);
  EXPECT_NEAR(cap_area_fraction(DEFAULT_WALL_CAP_ANGLE), 0.0669872981077807, 1e-12);
}

// model-reference 8 / 10.5: the paper's film bridges (full precision values of test_cases.json)
TEST(ShiMcCarthy, PaperFilmBridges)
{
  const double ri = 0.92e-3, rj = 0.46e-3;
  const double film = 0.125 * 4.0 / 3.0 * M_PI * ri * ri * ri;    // X_w = 5 wt% -> 0.125 V_p
  EXPECT_NEAR(film / 4.077200833730882e-10, 1.0, 1e-12);

  // filler (film) - dry additive: only the filler gives
  double film_i = film, film_j = 0.0;
  const double vb = take_film_contribution(film_i, ri, rj) + take_film_contribution(film_j, rj, ri);
  EXPECT_NEAR(vb / 1.1658951167173974e-11, 1.0, 1e-9);
  EXPECT_NEAR(vb, 1.16590e-11, 1e-16);      // 10.5, 6 digits
  EXPECT_NEAR(film_i + vb, film, 1e-24);    // conserved

  // filler - filler
  double fa = film, fb = film;
  const double vff = take_film_contribution(fa, ri, ri) + take_film_contribution(fb, ri, ri);
  EXPECT_NEAR(vff / 5.462413353888452e-11, 1.0, 1e-9);
  EXPECT_EQ(fa, fb);

  // wall: 30 deg default, any angle selectable
  double fw = film;
  const double vw = take_film_contribution_wall(fw);
  EXPECT_NEAR(vw / film, 0.0669872981077807, 1e-12);
  fw = film;
  EXPECT_NEAR(take_film_contribution_wall(fw, 90 * DEG) / film, 0.5, 1e-15);
}

// model-reference 10.1 cap-count table: the lattice contribution with one unit of liquid per
// point equals the number of points inside the Shi & McCarthy cap
TEST(ShiMcCarthy, LatticeCapCounts)
{
  struct Row {
    int npoints;
    double rj_over_ri;    // 0.5 -> 19.47 deg, 1 -> 30 deg, 2 -> 41.81 deg
    int counts[4];
  };
  const Row rows[] = {{75, 0.5, {2, 1, 2, 2}},          {75, 1.0, {5, 5, 6, 6}},
                      {75, 2.0, {10, 9, 11, 8}},        {151, 0.5, {4, 5, 4, 4}},
                      {151, 1.0, {10, 9, 12, 10}},      {151, 2.0, {19, 21, 17, 16}},
                      {1001, 0.5, {29, 27, 27, 28}},    {1001, 1.0, {67, 67, 68, 66}},
                      {1001, 2.0, {127, 129, 126, 130}}};
  for (const Row &r : rows)
    for (int d = 0; d < 4; ++d) {
      double left = 0.0;
      const double got = collect_unit_lattice(r.npoints, DIRS[d], 1.0, r.rj_over_ri, left);
      EXPECT_EQ(got, r.counts[d]) << "N' " << r.npoints << " Rj/Ri " << r.rj_over_ri << " dir "
                                  << d;
      EXPECT_EQ(got + left, r.npoints);    // nothing lost, nothing created
    }
}

TEST(ShiMcCarthy, LatticeEmptiesOnlyTheCap)
{
  FibonacciLattice lat(151);
  std::vector<double> liquid(151);
  for (int k = 0; k < 151; ++k) liquid[k] = 1e-12 * (1 + k % 7);
  const double before = std::accumulate(liquid.begin(), liquid.end(), 0.0);
  std::vector<int> scratch;
  const double got = take_lattice_contribution(lat, liquid.data(), DIAG, 1.0, 1.0, scratch);
  const double cos_alpha = shi_mccarthy_cos_cap_angle(1.0, 1.0);
  for (int k = 0; k < 151; ++k) {
    const double *p = lat.point(k);
    const bool inside = p[0] * DIAG[0] + p[1] * DIAG[1] + p[2] * DIAG[2] >= cos_alpha;
    if (inside)
      EXPECT_EQ(liquid[k], 0.0);
    else
      EXPECT_EQ(liquid[k], 1e-12 * (1 + k % 7));
  }
  const double after = std::accumulate(liquid.begin(), liquid.end(), 0.0);
  EXPECT_NEAR(got + after, before, 1e-15 * before);
  // a second contact at the same place finds nothing
  EXPECT_EQ(take_lattice_contribution(lat, liquid.data(), DIAG, 1.0, 1.0, scratch), 0.0);
  // wall at the default 30 deg = the equal-sphere cap
  std::vector<double> l1(151, 1.0), l2(151, 1.0);
  EXPECT_EQ(take_lattice_contribution_wall(lat, l1.data(), MINUS_X, scratch),
            take_lattice_contribution(lat, l2.data(), MINUS_X, 1.0, 1.0, scratch));
}

// model-reference 1.1: N' = 1 is the film, not a location
TEST(ShiMcCarthy, OnePointLatticeIsFilm)
{
  FibonacciLattice lat(1);
  std::vector<int> scratch;
  for (const double *n : DIRS) {
    double liquid = 2.0;
    const double got = take_lattice_contribution(lat, &liquid, n, 2.0, 1.0, scratch);
    EXPECT_NEAR(got, 2.0 * 0.028595479208968322, 1e-12);
    EXPECT_EQ(got + liquid, 2.0);
  }
  double liquid = 1.0;
  EXPECT_NEAR(take_lattice_contribution_wall(lat, &liquid, PLUS_X, scratch), 0.0669872981077807,
              1e-12);
}

TEST(ShiMcCarthy, WallCapAngleValidation)
{
  EXPECT_NO_THROW(validate_wall_cap_angle(DEFAULT_WALL_CAP_ANGLE));
  try {
    validate_wall_cap_angle(2.0);
    FAIL() << "no exception";
  } catch (std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("wall cap angle"), std::string::npos);
  }
  EXPECT_THROW(validate_wall_cap_angle(-0.1), std::invalid_argument);
}
