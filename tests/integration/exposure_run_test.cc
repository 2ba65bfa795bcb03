// Cumulative exposure through the whole runtime (real processes, domains 163
// and 164): `umbra launch` on scenarios/detour.yaml, whose robots bend around
// an observer in transit, must end where umbra simulate ends and record the
// exposure it measured on the way (objective.csv, summary.json); on a mission
// whose observer stands beside the interest peak, with path_exposure_weight,
// it must end at simulate's KKT point of J, away from the paper's.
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

constexpr int kDetourDomain = 163;
constexpr int kBesideDomain = 164;

// An observer beside the interest peak: k3 moves the robot that covers the
// peak out of its view, at some cost in H.
constexpr const char* kObserverBesidePeak = R"(
name: observer-beside-peak
region: [[0, 0], [10, 0], [10, 10], [0, 10]]
k1: 1
k2: 0.5
interest: [{mean: [5, 5], sigma2: 1.0, weight: 2.0}, {mean: [2, 8], sigma2: 1.0}]
avoid: [{mean: [5.8, 5], sigma2: 0.3}]
robot_radius_m: 0.1
robots: [{id: 1, start: [1, 1]}, {id: 2, start: [2, 1.5]}, {id: 3, start: [8, 2]}]
controller: {gain: 1, rate_hz: 10, tolerance: 1e-4, max_time_s: 200, path_exposure_weight: 5}
hardware: {max_speed_mps: 1.0}
)";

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
    for (std::size_t i = 0; i < sim.positions().size(); ++i)
      exposure.Sample(i, sim.time_s(), sim.positions()[i]);
  };
  sample();
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) sample();
  return {sim.positions(), exposure.team_cumulative(), sim.converged()};
}

// `umbra launch MISSION` to convergence (exit 0); its summary.
nlohmann::json Launch(const std::filesystem::path& mission, const std::filesystem::path& dir,
                      int domain) {
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", mission.string(), "--out", (dir / "run").string(),
       "--domain", std::to_string(domain), "--quiet", "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(300s);
  EXPECT_TRUE(status.has_value()) << "umbra launch did not finish";
  EXPECT_EQ(status.value_or(-1), 0) << "see " << dir / "launch.log";
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  return summary;
}

std::vector<Vec2> Finals(const nlohmann::json& summary) {
  std::vector<Vec2> finals;
  for (const auto& agent : summary["agents"]) {
    finals.emplace_back(agent["final"][0].get<double>(), agent["final"][1].get<double>());
  }
  return finals;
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
  const nlohmann::json summary = Launch(mission, dir, kDetourDomain);
  ASSERT_EQ(summary["agents"].size(), scenario.robots.size());
  double per_agent_sum = 0.0;
  for (const auto& agent : summary["agents"])
    per_agent_sum += agent["cumulative_exposure"].get<double>();
  const double distance_m = MatchedDistance(Finals(summary), bent.positions);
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

TEST(ExposureRun, LaunchWithPathExposureWeightEndsAtSimulatesKktPointOfJ) {
  const std::filesystem::path dir = TestDir("path-exposure-weight");
  const std::filesystem::path mission = dir / "mission.yaml";
  std::ofstream(mission) << kObserverBesidePeak;
  const Scenario scenario = LoadScenario(mission);
  Scenario paper_weights = scenario;
  paper_weights.controller.path_exposure_weight = 0.0;
  const Reference with_k3 = Simulate(scenario);
  const Reference paper = Simulate(paper_weights);
  ASSERT_TRUE(with_k3.converged && paper.converged);
  // k3 matters here: its end is not the paper's.
  ASSERT_GT(MatchedDistance(with_k3.positions, paper.positions), 0.1);
  const nlohmann::json summary = Launch(mission, dir, kBesideDomain);
  const double distance_m = MatchedDistance(Finals(summary), with_k3.positions);
  EXPECT_LE(distance_m, 1e-3 * scenario.region.Diameter());
  EXPECT_LT(summary["J_final"].get<double>(), summary["H_final"].get<double>());
  EXPECT_EQ(summary["path_exposure_weight"], 5.0);
  RecordProperty("from_simulate_m", std::to_string(distance_m));
}

}  // namespace
}  // namespace umbra::testing
