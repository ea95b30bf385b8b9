// Micro-benchmarks of the liquid-bridge kernels: ns per force / rupture evaluation for each law,
// lattice cap query vs brute force, drop deposit, at the lattice sizes of the paper.
#include "liquid_bridge_laws.h"
#include "liquid_bridge_volume.h"
#include "liquid_drop.h"
#include "liquid_lattice.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace GranularLiquid;

namespace {
constexpr double DEG = M_PI / 180.0;
constexpr int NGAPS = 64;

// a spread of gaps so that the branch predictor and the compiler cannot cache one value
std::vector<double> gaps()
{
  std::vector<double> s(NGAPS);
  for (int k = 0; k < NGAPS; ++k) s[k] = 1e-6 * k;
  return s;
}

void force_law(benchmark::State &state, ForceLaw law, AngleCombination rule, bool wall)
{
  BridgeLawOptions opt;
  opt.force_law = law;
  opt.angle_combination = rule;
  const std::vector<double> s = gaps();
  const double ri = 0.92e-3, rj = 0.46e-3, v = 1.1659e-11, gamma = 0.0728;
  int k = 0;
  for (auto _ : state) {
    const double f = wall ? capillary_force_wall(opt, s[k], v, ri, 0.0, 60 * DEG, gamma)
                          : capillary_force(opt, s[k], v, ri, rj, 0.0, 60 * DEG, gamma);
    benchmark::DoNotOptimize(f);
    k = (k + 1) % NGAPS;
  }
}

void rupture_law(benchmark::State &state, RuptureLaw law)
{
  const double ri = 0.92e-3, rj = 0.46e-3;
  double v = 1.1659e-11;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(rupture_distance(law, v, ri, rj, 0.0, 60 * DEG));
  }
}

// unit directions spread over the sphere (the lattice of another size serves)
std::vector<double> directions()
{
  FibonacciLattice dirs(101);
  return std::vector<double>(dirs.point(0), dirs.point(0) + 3 * dirs.size());
}

void cap_query(benchmark::State &state, bool brute)
{
  const FibonacciLattice lat(static_cast<int>(state.range(0)));
  const std::vector<double> n = directions();
  const int ndir = static_cast<int>(n.size() / 3);
  std::vector<int> out;
  out.reserve(lat.size());
  const double cos_alpha = shi_mccarthy_cos_cap_angle(1.0, 1.0);    // 30 deg cap
  int k = 0;
  for (auto _ : state) {
    out.clear();
    if (brute)
      lat.cap_brute_force(&n[3 * k], cos_alpha, out);
    else
      lat.cap(&n[3 * k], cos_alpha, out);
    benchmark::DoNotOptimize(out.data());
    k = (k + 1) % ndir;
  }
}

void drop_deposit(benchmark::State &state, DropShapeMode mode)
{
  const FibonacciLattice lat(static_cast<int>(state.range(0)));
  const std::vector<double> n = directions();
  const int ndir = static_cast<int>(n.size() / 3);
  std::vector<double> liquid(lat.size(), 0.0);
  std::vector<int> idx;
  std::vector<double> w;
  idx.reserve(lat.size());
  w.reserve(lat.size());
  const double r = 0.46e-3, v = 0.0043 * 4.0 / 3.0 * M_PI * r * r * r;    // paper example
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        deposit_drop(lat, &n[3 * k], r, 60 * DEG, v, mode, liquid.data(), idx, w));
    k = (k + 1) % ndir;
  }
}
}    // namespace

BENCHMARK_CAPTURE(force_law, mikami_pp, ForceLaw::MIKAMI, AngleCombination::MEAN_COSINE, false);
BENCHMARK_CAPTURE(force_law, mikami_pp_mean_angle, ForceLaw::MIKAMI, AngleCombination::MEAN_ANGLE,
                  false);
BENCHMARK_CAPTURE(force_law, mikami_pw, ForceLaw::MIKAMI, AngleCombination::MEAN_COSINE, true);
BENCHMARK_CAPTURE(force_law, willett_closed, ForceLaw::WILLETT_CLOSED,
                  AngleCombination::MEAN_COSINE, false);
BENCHMARK_CAPTURE(force_law, willett_numeric, ForceLaw::WILLETT_NUMERIC,
                  AngleCombination::MEAN_COSINE, false);
BENCHMARK_CAPTURE(rupture_law, lian, RuptureLaw::LIAN);
BENCHMARK_CAPTURE(rupture_law, willett, RuptureLaw::WILLETT);
BENCHMARK_CAPTURE(rupture_law, mikami, RuptureLaw::MIKAMI);
BENCHMARK_CAPTURE(cap_query, band, false)->Arg(75)->Arg(151)->Arg(301)->Arg(1001);
BENCHMARK_CAPTURE(cap_query, brute_force, true)->Arg(75)->Arg(151)->Arg(301)->Arg(1001);
BENCHMARK_CAPTURE(drop_deposit, paper_approx, DropShapeMode::PAPER_APPROX)
    ->Arg(75)
    ->Arg(151)
    ->Arg(301)
    ->Arg(1001);
BENCHMARK_CAPTURE(drop_deposit, exact, DropShapeMode::EXACT)
    ->Arg(75)
    ->Arg(151)
    ->Arg(301)
    ->Arg(1001);
