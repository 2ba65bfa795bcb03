// One step of `umbra simulate` (the centralised reference: every robot's cell,
// integrals and control, then the move, with H checked) for 10 to 10000
// robots, to set beside the distributed runtime's per-agent figures
// (docs/benchmarks.md, "What distribution costs"). Constant robot density:
// side = 10·sqrt(n/10) m; five φ1 and three φ2 components per 100 m².
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "umbra/core/simulation.h"

namespace umbra::bench {
namespace {

// With `pairs`, every second robot starts 2·radius_m to the right of the one
// before (touching, for radius_m > 0: half the team in contact clusters, so
// the joint step's QP runs); radius_m = 0 gives the same starts to point robots.
Scenario MakeScenario(int robots, bool pairs = false, double radius_m = 0.0) {
  Rng rng(static_cast<std::uint64_t>(robots) + 17);
  const double side = 10.0 * std::sqrt(robots / 10.0);
  const int per_100m2 = std::max(1, static_cast<int>(side * side / 100.0));
  Scenario s;
  s.name = "bench";
  s.region = Square(side);
  s.interest = RandomMixture(rng, 5 * per_100m2, side);
  s.avoid = RandomMixture(rng, 3 * per_100m2, side);
  for (auto& c : s.avoid.components) c.weight *= 0.1;
  std::vector<Vec2> starts = RandomPoints(rng, robots, side);
  if (pairs) {
    constexpr double kPairRadius_m = 0.2;
    s.robot_radius_m = radius_m;
    for (Vec2& p : starts) p = p.cwiseMax(Vec2::Constant(0.6)).cwiseMin(Vec2::Constant(side - 1.0));
    for (std::size_t i = 1; i < starts.size(); i += 2)
      starts[i] = starts[i - 1] + Vec2(2.0 * kPairRadius_m, 0.0);
    // Random points may still put two bodies on each other: drop the later one.
    std::vector<Vec2> kept;
    for (const Vec2& p : starts) {
      bool apart = true;
      for (const Vec2& q : kept) apart = apart && (p - q).norm() >= 2.0 * kPairRadius_m;
      if (apart) kept.push_back(p);
    }
    starts = kept;
  }
  for (std::size_t i = 0; i < starts.size(); ++i)
    s.robots.push_back({RobotId(static_cast<int>(i) + 1), starts[i], {}, {}});
  s.controller.gain_per_s = 4.0;
  s.controller.rate_hz = 10.0;
  s.controller.tolerance = 1e-9;  // never converged: every iteration steps
  s.hardware.max_speed_mps = 1.0;
  s.Validate();
  return s;
}

// Every iteration steps from the start configuration, so the figure is one
// step's cost (Evaluate, controls, moves, one more Evaluate for the H check)
// and not an average over a run's step halvings.
void SimulateStep(benchmark::State& state, bool pairs, double radius_m) {
  const int n = static_cast<int>(state.range(0));
  const Scenario scenario = MakeScenario(n, pairs, radius_m);
  for (auto _ : state) {
    state.PauseTiming();
    Simulation sim(scenario);
    state.ResumeTiming();
    if (!sim.Step()) state.SkipWithError("converged");
    state.PauseTiming();
    if (sim.last_halvings() > 0) state.SkipWithError("the first step needed halvings");
    state.ResumeTiming();
  }
  state.SetComplexityN(n);
  state.counters["per_robot"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

void BM_SimulateStep(benchmark::State& state) { SimulateStep(state, false, 0.0); }
// What bodies cost: the same paired starts as point robots, then as bodies of
// 0.2 m (half the team in touching pairs).
void BM_SimulateStepPairsAsPoints(benchmark::State& state) { SimulateStep(state, true, 0.0); }
void BM_SimulateStepPairsAsBodies(benchmark::State& state) { SimulateStep(state, true, 0.2); }

BENCHMARK(BM_SimulateStepPairsAsPoints)
    ->ArgName("n")
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateStepPairsAsBodies)
    ->ArgName("n")
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateStep)
    ->ArgName("n")
    ->Arg(10)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

}  // namespace
}  // namespace umbra::bench

BENCHMARK_MAIN();
