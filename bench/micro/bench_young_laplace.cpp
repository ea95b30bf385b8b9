// Exact Young-Laplace bridge: direct solve vs table lookup, and table build time.
#include "liquid_bridge_table.h"
#include "liquid_young_laplace.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

using GranularLiquid::BridgeTable;
using GranularLiquid::YoungLaplaceBridge;

namespace {
constexpr double DEG = M_PI / 180.0;

const YoungLaplaceBridge &equal_spheres()
{
  static const YoungLaplaceBridge bridge(1.0, 1.0, 20 * DEG, 20 * DEG);
  return bridge;
}

// (V / Ri^3, S / S_c) samples inside the default table range
std::vector<std::pair<double, double>> samples(int n)
{
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < n; ++k) out.push_back({1e-4 * std::pow(1e3, uni(gen)), 0.95 * uni(gen)});
  return out;
}
}    // namespace

// one force: rupture search + profile at S (what the table replaces)
static void BM_YoungLaplaceDirectForce(benchmark::State &state)
{
  const auto pts = samples(16);
  size_t k = 0;
  for (auto _ : state) {
    const auto &p = pts[k++ % pts.size()];
    // S below S_c(1e-4) = 0.053 for every sampled volume
    benchmark::DoNotOptimize(equal_spheres().solve_reduced(p.first, 0.05 * p.second));
  }
}
BENCHMARK(BM_YoungLaplaceDirectForce)->Unit(benchmark::kMillisecond);

static void BM_YoungLaplaceRupture(benchmark::State &state)
{
  const auto pts = samples(16);
  size_t k = 0;
  for (auto _ : state) {
    const auto &p = pts[k++ % pts.size()];
    benchmark::DoNotOptimize(equal_spheres().rupture_reduced(p.first));
  }
}
BENCHMARK(BM_YoungLaplaceRupture)->Unit(benchmark::kMillisecond);

// run-time lookup: force (includes the S_c interpolation) and neck fraction
static void BM_BridgeTableLookup(benchmark::State &state)
{
  static const BridgeTable table(equal_spheres(), 1e-4, 1e-1, 1.0);
  std::vector<std::pair<double, double>> pts;
  for (const auto &p : samples(1024)) {
    double sc;
    table.rupture_distance_reduced(p.first, sc);
    pts.push_back({p.first, p.second * sc});
  }
  size_t k = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const auto &p = pts[k++ & 1023];
    double f;
    table.force_reduced(p.first, p.second, f);
    sum += f;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BridgeTableLookup);

static void BM_BridgeTableBuild(benchmark::State &state)
{
  const int nvol = static_cast<int>(state.range(0));
  const int nsep = static_cast<int>(state.range(1));
  for (auto _ : state) {
    BridgeTable table(equal_spheres(), 1e-4, 1e-1, 1.0, nvol, nsep);
    benchmark::DoNotOptimize(table.volumes());
  }
}
BENCHMARK(BM_BridgeTableBuild)->Args({30, 20})->Args({16, 14})->Unit(benchmark::kMillisecond);

static void BM_BridgeTableBuildPaperPair(benchmark::State &state)
{
  // Rj = Ri / 2, theta 0 / 60 deg (model-reference 3.4)
  const YoungLaplaceBridge bridge(1.0, 0.5, 0.0, 60 * DEG);
  for (auto _ : state) {
    BridgeTable table(bridge, 1e-4, 5e-2, 1.0);
    benchmark::DoNotOptimize(table.volumes());
  }
}
BENCHMARK(BM_BridgeTableBuildPaperPair)->Unit(benchmark::kMillisecond);
