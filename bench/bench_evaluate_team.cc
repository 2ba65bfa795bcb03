// `umbra eval` in C++ (EvaluateTeam, and EvaluateTeam plus its JSON object) on
// scenario files named on the command line, at their starts: the baseline of
// the Python package's evaluate (bench/python_overhead.py runs both).
//   bench_evaluate_team [benchmark flags] SCENARIO.yaml...
#include <benchmark/benchmark.h>

#include <iostream>

#include "umbra/core/team_evaluation.h"
#include "umbra/report/json_encoding.h"

namespace umbra::bench {
namespace {

void BM_EvaluateTeam(benchmark::State& state, const Scenario& scenario) {
  const TeamPlacement placement = StartPlacement(scenario);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateTeam(scenario, placement, "starts"));
}

void BM_EvaluateTeamJson(benchmark::State& state, const Scenario& scenario) {
  const TeamPlacement placement = StartPlacement(scenario);
  for (auto _ : state) {
    const TeamEvaluation e = EvaluateTeam(scenario, placement, "starts");
    benchmark::DoNotOptimize(
        report::EvaluationToJson(e.placement.ids, e.placement.positions, e.evaluation, e.controls));
  }
}

}  // namespace
}  // namespace umbra::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc < 2) {
    std::cerr << "usage: bench_evaluate_team [benchmark flags] SCENARIO.yaml...\n";
    return 2;
  }
  std::vector<umbra::Scenario> scenarios;
  scenarios.reserve(static_cast<std::size_t>(argc - 1));
  try {
    for (int i = 1; i < argc; ++i) scenarios.push_back(umbra::LoadScenario(argv[i]));
  } catch (const std::exception& e) {
    std::cerr << "bench_evaluate_team: error: " << e.what() << '\n';
    return 2;
  }
  for (const umbra::Scenario& s : scenarios) {
    const std::string n = std::to_string(s.robots.size());
    benchmark::RegisterBenchmark(("EvaluateTeam/n=" + n).c_str(), umbra::bench::BM_EvaluateTeam, s)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("EvaluateTeamJson/n=" + n).c_str(),
                                 umbra::bench::BM_EvaluateTeamJson, s)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
