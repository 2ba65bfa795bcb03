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

Scenario MakeScenario(int robots) {
  Rng rng(static_cast<std::uint64_t>(robots) + 17);
  const double side = 10.0 * std::sqrt(robots / 10.0);
  const int per_100m2 = std::max(1, static_cast<int>(side * side / 100.0));
  Scenario s;
  s.name = "bench";
  s.region = Square(side);
  s.interest = RandomMixture(rng, 5 * per_100m2, side);
  s.avoid = RandomMixture(rng, 3 * per_100m2, side);
  for (auto& c : s.avoid.components) c.weight *= 0.1;
  const std::vector<Vec2> starts = RandomPoints(rng, robots, side);
  for (int i = 0; i < robots; ++i) s.robots.push_back({RobotId(i + 1), starts[static_cast<std::size_t>(i)], {}});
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
void BM_SimulateStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario scenario = MakeScenario(n);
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
  state.counters["per_robot"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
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
