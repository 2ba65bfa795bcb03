// Robots with bodies through the whole runtime (real processes, domain 70): a
// mission whose point robots pile up, given bodies and 10% command and pose
// loss. The bridge (ground truth) must see no overlap, the team must
// converge, and it must end where `umbra simulate` ends, contacts included.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "runtime_support.h"
#include "umbra/core/random_mission.h"
#include "umbra/core/simulation.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;

// A mission drawn by RandomMission whose point robots meet within seconds.
constexpr std::uint64_t kPileUpSeed = 5;

Scenario PileUpMission() {
  Scenario scenario = RandomMission(kPileUpSeed, RandomMissionOptions{});
  scenario.hardware.cmd_loss = 0.1;
  scenario.hardware.pose_loss = 0.1;
  scenario.controller.max_time_s = 180.0;
  return scenario;
}

std::set<std::pair<int, int>> Pairs(const nlohmann::json& contacts) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& c : contacts) pairs.emplace(c[0].get<int>(), c[1].get<int>());
  return pairs;
}

TEST(Bodies, LaunchWithTenPercentLossOnAPileUpMissionNeverOverlapsAndEndsWhereSimulateEnds) {
  const Scenario scenario = PileUpMission();
  {
    Scenario points = scenario;
    points.robot_radius_m = 0.0;
    for (RobotSpec& robot : points.robots) robot.radius_m.reset();
    Simulation sim(points);
    while (sim.time_s() < 60.0 && sim.Step()) {
    }
    ASSERT_TRUE(sim.singular()) << "the mission no longer piles up point robots";
  }
  Simulation reference(scenario);
  while (reference.time_s() < scenario.controller.max_time_s && reference.Step()) {
  }
  ASSERT_TRUE(reference.converged());
  std::set<std::pair<int, int>> simulated_contacts;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    for (int j : reference.controls()[i].contacts) {
      if (static_cast<int>(i) < j) simulated_contacts.emplace(scenario.robots[i].id.value(), scenario.robots[j].id.value());
    }
  }
  ASSERT_FALSE(simulated_contacts.empty());

  const std::filesystem::path dir = TestDir("bodies");
  const std::filesystem::path mission = dir / "mission.yaml";
  std::ofstream(mission) << ScenarioToYaml(scenario);
  supervisor::ChildProcess launch({(BinDir() / "umbra").string(), "launch", mission.string(), "--out",
                                   (dir / "run").string(), "--domain", "70", "--quiet", "--profiles", ProfilesFile()},
                                  dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(300s);
  ASSERT_TRUE(status.has_value()) << "umbra launch did not finish";
  ASSERT_EQ(*status, 0) << "see " << (dir / "launch.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary["outcome"], "converged");
  EXPECT_EQ(summary["overlaps"], 0);
  EXPECT_GE(summary["min_separation_m"].get<double>(), 0.0);
  std::ifstream events(dir / "run/events.csv");
  std::string line;
  while (std::getline(events, line)) EXPECT_THAT(line, ::testing::Not(::testing::HasSubstr("overlap")));
  EXPECT_EQ(Pairs(summary["contacts"]), simulated_contacts);
  const double agreement_m = 1e-3 * scenario.region.Diameter();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const nlohmann::json& agent = summary["agents"][i];
    const Vec2 launched(agent["final"][0].get<double>(), agent["final"][1].get<double>());
    EXPECT_LE((launched - reference.positions()[i]).norm(), agreement_m) << "robot " << agent["id"];
  }
}

}  // namespace
}  // namespace umbra::testing
