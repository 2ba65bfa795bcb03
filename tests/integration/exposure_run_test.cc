// Cumulative exposure through the whole runtime (real processes, domain 163):
// `umbra launch` on scenarios/detour.yaml, whose robots bend around an
// observer in transit, must end where umbra simulate ends, and record the
// exposure it measured on the way (objective.csv, summary.json).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "runtime_support.h"
#include "umbra/core/path_exposure.h"
#include "umbra/core/simulation.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 163;

// umbra simulate's end and its cumulative exposure (from its steps).
struct Reference {
  std::vector<Vec2> positions;
  double cumulative_exposure = 0.0;
  bool converged = false;
};

Reference Simulate(const Scenario& scenario) {
  Simulation sim(scenario);
  PathExposure exposure(MakeProblem(scenario).avoid, scenario.robots.size());
  const auto sample = [&] {
    for (std::size_t i = 0; i < sim.positions().size(); ++i) exposure.Sample(i, sim.time_s(), sim.positions()[i]);
  };
  sample();
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) sample();
  return {sim.positions(), exposure.team_cumulative(), sim.converged()};
}

TEST(ExposureRun, LaunchBendsAroundTheObserverAndEndsWhereSimulateEnds) {
  const std::filesystem::path mission = SourceDir() / "scenarios/detour.yaml";
  const Scenario scenario = LoadScenario(mission);
  ASSERT_GT(scenario.controller.transit_exposure_weight, 0.0);
  Scenario straight = scenario;
  straight.controller.transit_exposure_weight = 0.0;
  const Reference bent = Simulate(scenario);
  const Reference paper = Simulate(straight);
  ASSERT_TRUE(bent.converged && paper.converged);

  const std::filesystem::path dir = TestDir("path-exposure");
  supervisor::ChildProcess launch({(BinDir() / "umbra").string(), "launch", mission.string(), "--out",
                                   (dir / "run").string(), "--domain", std::to_string(kDomain), "--quiet",
                                   "--profiles", ProfilesFile()},
                                  dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(300s);
  ASSERT_TRUE(status.has_value()) << "umbra launch did not finish";
  EXPECT_EQ(*status, 0) << "see " << dir / "launch.log";
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  std::vector<Vec2> finals;
  double per_agent_sum = 0.0;
  for (const auto& agent : summary["agents"]) {
    finals.emplace_back(agent["final"][0].get<double>(), agent["final"][1].get<double>());
    per_agent_sum += agent["cumulative_exposure"].get<double>();
  }
  const double distance_m = MatchedDistance(finals, bent.positions);
  EXPECT_LE(distance_m, 1e-3 * scenario.region.Diameter());
  // Seen on the way: the bent paths' exposure, well below the straight ones'.
  const double seen = summary["cumulative_exposure"].get<double>();
  EXPECT_NEAR(seen, per_agent_sum, 1e-12 * seen);
  EXPECT_LE(seen, 0.7 * paper.cumulative_exposure) << "simulate: bent " << bent.cumulative_exposure;
  EXPECT_EQ(summary["J_final"], summary["H_final"]);  // k3 = 0: J is H
  std::ifstream objective(dir / "run/objective.csv");
  std::string header;
  std::getline(objective, header);
  EXPECT_EQ(header, "t,H,coverage,exposure,exposure_rate,J");
  RecordProperty("from_simulate_m", std::to_string(distance_m));
  RecordProperty("cumulative_exposure", std::to_string(seen));
}

}  // namespace
}  // namespace umbra::testing
