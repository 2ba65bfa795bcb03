// Robots with bodies through the whole runtime (real processes, domains 70
// to 72): a mission whose point robots pile up, given bodies and 10% command
// and pose loss, where the bridge (ground truth) must see no overlap and a
// converged end must be a KKT point of the joint problem; the default
// mission, whose end must be one of umbra simulate's from starts within 1 cm;
// and a random mission whose robots end pressed together in several
// clusters, where launch must end at simulate's configuration, contacts included.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "../support/joint_kkt.h"
#include "runtime_support.h"
#include "umbra/core/contact_safety.h"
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

// The pairs of robot ids touching at the end of `sim`.
std::set<std::pair<int, int>> Contacts(const Scenario& scenario, const Simulation& sim) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    for (int j : sim.controls()[i].contacts) {
      if (static_cast<int>(i) < j)
        pairs.emplace(scenario.robots[i].id.value(), scenario.robots[j].id.value());
    }
  }
  return pairs;
}

// Runs `umbra launch` on `scenario` (written to DIR/mission.yaml) and returns
// its summary; the launch must exit 0 (converged), or also 1 unless `converge`.
nlohmann::json Launch(const Scenario& scenario, const std::string& name, int domain,
                      bool converge = true) {
  const std::filesystem::path dir = TestDir(name);
  const std::filesystem::path mission = dir / "mission.yaml";
  std::ofstream(mission) << ScenarioToYaml(scenario);
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", mission.string(), "--out", (dir / "run").string(),
       "--domain", std::to_string(domain), "--quiet", "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(420s);
  EXPECT_TRUE(status.has_value()) << "umbra launch did not finish";
  if (converge) {
    EXPECT_EQ(status.value_or(-1), 0) << "see " << (dir / "launch.log");
  } else {
    EXPECT_THAT(status.value_or(-1), ::testing::AnyOf(0, 1)) << "see " << (dir / "launch.log");
  }
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  std::ifstream events(dir / "run/events.csv");
  std::string line;
  while (std::getline(events, line))
    EXPECT_THAT(line, ::testing::Not(::testing::HasSubstr("overlap")));
  return summary;
}

std::vector<Vec2> Finals(const nlohmann::json& summary) {
  std::vector<Vec2> out;
  for (const auto& agent : summary["agents"])
    out.emplace_back(agent["final"][0].get<double>(), agent["final"][1].get<double>());
  return out;
}

TEST(Bodies, LaunchWithTenPercentLossOnAPileUpMissionNeverOverlapsAndAnEndIsAJointKktPoint) {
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
  const std::set<std::pair<int, int>> simulated_contacts = Contacts(scenario, reference);
  ASSERT_FALSE(simulated_contacts.empty());

  // Safety is asserted; convergence is recorded: a pressed cluster of four
  // sometimes still creeps at max_time_s (H rising ~1e-5 per s; issue 13).
  const nlohmann::json summary = Launch(scenario, "bodies", 70, /*converge=*/false);
  EXPECT_EQ(summary["overlaps"], 0);
  EXPECT_GE(summary["min_separation_m"].get<double>(), 0.0);
  EXPECT_FALSE(summary["contacts"].empty());
  const std::vector<Vec2> launched = Finals(summary);
  const double tolerance_m = scenario.controller.tolerance * scenario.region.Diameter();
  const test::JointKkt kkt =
      test::CheckJointKkt(scenario, launched, TouchingGap_m(scenario), 10.0 * tolerance_m);
  RecordProperty("outcome", summary["outcome"].get<std::string>());
  RecordProperty("joint_kkt", kkt.kkt ? "yes" : "no");
  if (summary["outcome"] == "converged") {
    EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
  }
  // Which KKT point, against umbra simulate's (a cluster that must push moves
  // more cautiously over a lossy network, so the two need not agree).
  RecordProperty("from_simulate_m",
                 std::to_string(MatchedDistance(launched, reference.positions())));
  RecordProperty("contacts_as_simulate",
                 Pairs(summary["contacts"]) == simulated_contacts ? "yes" : "no");
}

// Where umbra simulate ends from `scenario` and from kNudges starts, each
// robot moved by up to kNudge_m on each axis (a fixed seed), as distinct
// configurations (apart by more than `same_m`).
// The same mission with point robots: simulate stops it as singular, and so
// must launch, naming the robots that met, instead of running to max_time_s.
TEST(Bodies, LaunchOfPointRobotsThatMeetStopsAsSingularWithExit3AndNamesThem) {
  Scenario points = PileUpMission();
  points.hardware.cmd_loss = points.hardware.pose_loss = 0.0;
  points.robot_radius_m = 0.0;
  for (RobotSpec& robot : points.robots) robot.radius_m.reset();
  const std::filesystem::path dir = TestDir("point-pile-up");
  std::ofstream(dir / "mission.yaml") << ScenarioToYaml(points);
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", (dir / "mission.yaml").string(), "--out",
       (dir / "run").string(), "--domain", "192", "--quiet", "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(300s);
  ASSERT_TRUE(status.has_value()) << "umbra launch did not finish";
  EXPECT_EQ(*status, 3) << "see " << (dir / "launch.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary.value("outcome", ""), "singular");
  ASSERT_TRUE(summary.contains("coincident") && !summary["coincident"].empty());
  EXPECT_LT(summary.value("singular_time_s", 1e9), points.controller.max_time_s);
  std::map<int, Vec2> final_m;
  for (const auto& agent : summary["agents"])
    final_m[agent["id"].get<int>()] = Vec2(agent["final"][0], agent["final"][1]);
  std::string named;
  for (const auto& [a, b] : Pairs(summary["coincident"])) {
    ASSERT_TRUE(final_m.count(a) && final_m.count(b));
    EXPECT_LE((final_m[a] - final_m[b]).norm(), 1e-4 * points.region.Diameter())
        << "robots " << a << " and " << b << " are reported as met";
    named += (named.empty() ? "robots " : ", ") + std::to_string(a) + " and " + std::to_string(b);
  }
  EXPECT_THAT(Slurp(dir / "launch.log"), ::testing::HasSubstr("singular: " + named + " met"));
}

constexpr int kNudges = 30;
constexpr double kNudge_m = 0.01;

struct SimulatedEnd {
  std::vector<Vec2> positions;
  double h = 0.0;
};

std::vector<SimulatedEnd> SimulatedEndsNear(const Scenario& scenario, double same_m) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> nudge(-kNudge_m, kNudge_m);
  std::vector<SimulatedEnd> ends;
  for (int trial = 0; trial <= kNudges; ++trial) {
    Scenario nudged = scenario;
    for (RobotSpec& robot : nudged.robots) {
      if (trial > 0) robot.start += Vec2(nudge(rng), nudge(rng));
    }
    Simulation sim(nudged);
    while (sim.time_s() < nudged.controller.max_time_s && sim.Step()) {
    }
    EXPECT_TRUE(sim.converged()) << "simulate, nudge " << trial;
    const bool known = std::any_of(ends.begin(), ends.end(), [&](const SimulatedEnd& end) {
      return MatchedDistance(end.positions, sim.positions()) <= same_m;
    });
    if (!known) ends.push_back({sim.positions(), sim.evaluation().H});
  }
  return ends;
}

// The default mission's robots start 20 cm apart, where the closing bounds
// of contact_safety.h act on all of them at once: which peak each robot takes
// then depends on centimetres (30 starts within 1 cm of it reach three
// configurations in umbra simulate), and launch's timing is noise of that
// size. So launch must end where simulate ends from one of those starts.
TEST(Bodies, LaunchOfTheDefaultMissionEndsWhereSimulateEndsFromAStartWithinACentimetre) {
  const Scenario scenario = LoadScenario(SourceDir() / "scenarios/default.yaml");
  ASSERT_GT(scenario.robot_radius_m, 0.0);
  const double same_m = 1e-3 * scenario.region.Diameter();
  const std::vector<SimulatedEnd> ends = SimulatedEndsNear(scenario, same_m);
  const nlohmann::json summary = Launch(scenario, "bodies-default", 71);
  EXPECT_EQ(summary["outcome"], "converged");
  EXPECT_EQ(summary["overlaps"], 0);
  // The same configuration (robots may swap roles), within 1e-3 of the diameter.
  double nearest_m = std::numeric_limits<double>::infinity();
  std::size_t nearest = 0;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const double distance_m = MatchedDistance(Finals(summary), ends[k].positions);
    if (distance_m < nearest_m) nearest_m = distance_m, nearest = k;
  }
  EXPECT_LE(nearest_m, same_m) << "launch ended " << nearest_m << " m from the nearest of "
                               << ends.size() << " ends of simulate, H " << summary["H_final"];
  std::string simulated_h;
  for (const SimulatedEnd& end : ends) simulated_h += std::to_string(end.h) + " ";
  RecordProperty("simulate_end_H", simulated_h);
  RecordProperty("launch_H", std::to_string(summary["H_final"].get<double>()));
  RecordProperty("launch_end", nearest == 0 ? "the unnudged start's" : "a nudged start's");
}

// Seed 42: eight robots that end in five contacts (three clusters). Over the
// network its pushing clusters used to creep until max_time_s; now launch
// ends where simulate does (docs/paper.md, "Agents on random missions").
constexpr std::uint64_t kContactsSeed = 42;

TEST(Bodies, LaunchOfARandomMissionWithContactsEndsAtSimulatesConfigurationContactsIncluded) {
  const Scenario scenario = RandomMission(kContactsSeed, RandomMissionOptions{});
  Simulation reference(scenario);
  while (reference.time_s() < scenario.controller.max_time_s && reference.Step()) {
  }
  ASSERT_TRUE(reference.converged());
  const std::set<std::pair<int, int>> simulated_contacts = Contacts(scenario, reference);
  ASSERT_GE(simulated_contacts.size(), 3u) << "the mission no longer ends pressed together";
  const nlohmann::json summary = Launch(scenario, "bodies-contacts", 72);
  EXPECT_EQ(summary["outcome"], "converged");
  EXPECT_EQ(summary["overlaps"], 0);
  EXPECT_GE(summary["min_separation_m"].get<double>(), 0.0);
  const double distance_m = MatchedDistance(Finals(summary), reference.positions());
  EXPECT_LE(distance_m, 1e-3 * scenario.region.Diameter())
      << "H " << summary["H_final"] << " against " << reference.evaluation().H;
  EXPECT_EQ(Pairs(summary["contacts"]), simulated_contacts);
  RecordProperty("from_simulate_m", std::to_string(distance_m));
}

}  // namespace
}  // namespace umbra::testing
