// Cost of IntegrateGaussian per (cell edge, Gaussian) pair. Target: <= 150 ns.
//
// A 6-gon cell of circumradius 1 m and 50 components whose means sit at a
// chosen distance from the cell's centre, in units of the circumradius:
// inside (< 1), near (1-3, partly inside the 9σ cut-off) or spread (0-10,
// where the far ones are culled by the bounding-box test). The counter
// `per_pair` is the time per edge-Gaussian pair.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "umbra/core/cell_integrals.h"

namespace umbra::bench {
namespace {

constexpr int kComponents = 50;

// Hexagon (irregular = 0) or a random 6-gon inscribed in the unit circle.
ConvexPolygon MakeCell(Rng& rng, bool irregular) {
  std::vector<Vec2> v;
  for (int k = 0; k < 6; ++k) {
    const double jitter = irregular ? Uniform(rng, -0.4, 0.4) : 0.0;
    const double angle = M_PI / 3.0 * (k + jitter);
    v.push_back(Vec2(std::cos(angle), std::sin(angle)));
  }
  return ConvexPolygon::FromVertices(std::move(v));
}

PreparedMixture MakeComponents(Rng& rng, double min_distance, double max_distance) {
  GaussianMixture mixture;
  for (int j = 0; j < kComponents; ++j) {
    const double r = Uniform(rng, min_distance, max_distance);
    const double angle = Uniform(rng, 0.0, 2.0 * M_PI);
    const double sxx = Uniform(rng, 0.05, 0.5), syy = Uniform(rng, 0.05, 0.5);
    const double sxy = Uniform(rng, -0.5, 0.5) * std::sqrt(sxx * syy);
    GaussianComponent c;
    c.mean = r * Vec2(std::cos(angle), std::sin(angle));
    c.covariance << sxx, sxy, sxy, syy;
    mixture.components.push_back(c);
  }
  mixture.Validate();
  return PreparedMixture::From(mixture);
}

// Args: {irregular cell (0/1), placement: 0 inside, 1 near, 2 spread}.
void BM_IntegrateGaussian(benchmark::State& state) {
  Rng rng(17);
  const ConvexPolygon cell = MakeCell(rng, state.range(0) != 0);
  const double ranges[3][2] = {{0.0, 1.0}, {1.0, 3.0}, {0.0, 10.0}};
  const PreparedMixture mixture =
      MakeComponents(rng, ranges[state.range(1)][0], ranges[state.range(1)][1]);
  const Vec2 p(0.1, -0.2);
  for (auto _ : state) {
    for (const WhitenedGaussian& g : mixture.components) {
      benchmark::DoNotOptimize(IntegrateGaussian(cell, g, p));
    }
  }
  const double pairs = static_cast<double>(cell.size() * mixture.components.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pairs));
  state.counters["per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_IntegrateGaussian)
    ->ArgNames({"irregular", "placement"})
    ->ArgsProduct({{0, 1}, {0, 1, 2}});

// The same pairs through IntegrateMixture (one bounding box per cell).
void BM_IntegrateMixture(benchmark::State& state) {
  Rng rng(17);
  const ConvexPolygon cell = MakeCell(rng, true);
  const PreparedMixture mixture = MakeComponents(rng, 0.0, 3.0);
  const Vec2 p(0.1, -0.2);
  for (auto _ : state) benchmark::DoNotOptimize(IntegrateMixture(cell, mixture, p));
  const double pairs = static_cast<double>(cell.size() * mixture.components.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pairs));
  state.counters["per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_IntegrateMixture);

}  // namespace
}  // namespace umbra::bench

BENCHMARK_MAIN();
