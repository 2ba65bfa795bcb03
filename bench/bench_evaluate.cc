// A full Evaluate (Voronoi cells, integrals, H and gradients) for n robots
// and 50 Gaussians, split 25/25 between φ1 and φ2 (second argument 25), or 50
// in each (argument 50). The region grows with n so the robot density is
// constant: side = 10·sqrt(n/10) m. Target: <= 20 ms for n = 1000.
// Complexity fits use the CPU time of the runs of one family.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "umbra/core/objective.h"
#include "umbra/core/voronoi.h"

namespace umbra::bench {
namespace {

struct Scene {
  CoverageProblem problem;
  std::vector<Vec2> positions;
};

Scene MakeScene(int robots, int gaussians_per_density) {
  Rng rng(static_cast<std::uint64_t>(robots));
  const double side = 10.0 * std::sqrt(robots / 10.0);
  Scene scene;
  scene.problem = {
      Square(side), PreparedMixture::From(RandomMixture(rng, gaussians_per_density, side)),
      PreparedMixture::From(RandomMixture(rng, gaussians_per_density, side)), 1.0, 2.0};
  scene.positions = RandomPoints(rng, robots, side);
  return scene;
}

void BM_Evaluate(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(Evaluate(scene.problem, scene.positions));
  state.SetComplexityN(state.range(0));
  state.counters["per_robot"] = benchmark::Counter(
      static_cast<double>(state.range(0)),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Evaluate)
    ->ArgNames({"n", "per_density"})
    ->ArgsProduct({{10, 100, 1000, 10000}, {25}})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);
BENCHMARK(BM_Evaluate)
    ->ArgNames({"n", "per_density"})
    ->ArgsProduct({{10, 100, 1000, 10000}, {50}})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// Gaussians growing with the region too (n/2 per density, so their density is
// fixed as well): every cell still checks every component's cut-off, so this
// shows the n·m term of Evaluate's O(n log n + n·m·g).
void BM_EvaluateConstantDensity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scene scene = MakeScene(n, n / 2);
  for (auto _ : state) benchmark::DoNotOptimize(Evaluate(scene.problem, scene.positions));
  state.SetComplexityN(n);
}
BENCHMARK(BM_EvaluateConstantDensity)
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// The scene of CoverageControl, the main grid-based peer (its defaults): a
// square of side 1024 m, robots and means uniform, isotropic σ uniform in
// [40, 60] m, weights in [6, 10]; every Gaussian is an interest (φ2 empty).
// Args: {robots = Gaussians}.
Scene MakePeerScene(int count) {
  Rng rng(static_cast<std::uint64_t>(count) + 1000);
  constexpr double kSide_m = 1024.0;
  GaussianMixture interest;
  for (int j = 0; j < count; ++j) {
    GaussianComponent c;
    c.mean = Vec2(Uniform(rng, 0.0, kSide_m), Uniform(rng, 0.0, kSide_m));
    const double sigma_m = Uniform(rng, 40.0, 60.0);
    c.covariance = sigma_m * sigma_m * Eigen::Matrix2d::Identity();
    c.weight = Uniform(rng, 6.0, 10.0);
    interest.components.push_back(c);
  }
  interest.Validate();
  Scene scene;
  scene.problem = {Square(kSide_m), PreparedMixture::From(interest), PreparedMixture{}, 1.0, 1.0};
  scene.positions = RandomPoints(rng, count, kSide_m);
  return scene;
}

void BM_EvaluatePeerScene(benchmark::State& state) {
  const Scene scene = MakePeerScene(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(Evaluate(scene.problem, scene.positions));
}
BENCHMARK(BM_EvaluatePeerScene)->ArgName("n")->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);

// The Voronoi part alone, to show where the time goes.
void BM_VoronoiCells(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), 25);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeVoronoiCells(scene.problem.region, scene.positions));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_VoronoiCells)
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

}  // namespace
}  // namespace umbra::bench

BENCHMARK_MAIN();
