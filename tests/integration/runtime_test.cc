// The distributed runtime against the reference simulation, with real
// processes: umbra launch, late joiners and agents that leave.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "runtime_support.h"
#include "umbra/core/simulation.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;

// The acceptance bound: launch and simulate agree within 1e-3 of the diameter.
constexpr double kAgreement = 1e-3;

// Every robot of the configuration at a KKT point, with `slack` times the tolerance.
bool IsKktPoint(const Scenario& scenario, const std::vector<Vec2>& x, double slack) {
  const CoverageProblem problem = MakeProblem(scenario);
  const Evaluation e = Evaluate(problem, x);
  ControllerOptions loose = scenario.controller;
  loose.tolerance *= slack;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!ComputeAgentControl(problem, e.agents[i], x[i], loose, 1.0).projection.kkt) return false;
  }
  return true;
}

std::vector<Vec2> Simulate(const Scenario& scenario) {
  Simulation sim(scenario);
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
  }
  EXPECT_TRUE(sim.converged());
  return sim.positions();
}

TEST(Runtime, LaunchReachesTheConfigurationOfSimulate) {
  const std::filesystem::path dir = TestDir("launch");
  const std::string scenario_file = (SourceDir() / "scenarios/two-robots.yaml").string();
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", scenario_file, "--out", (dir / "run").string(),
       "--domain", "61", "--quiet", "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(180s);
  ASSERT_TRUE(status.has_value()) << "umbra launch did not finish";
  ASSERT_EQ(*status, 0) << "see " << (dir / "launch.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary["mode"], "launch");
  const Scenario scenario = LoadScenario(scenario_file);
  std::vector<Vec2> launched;
  for (const auto& agent : summary["agents"]) {
    EXPECT_TRUE(agent["kkt"].get<bool>()) << agent.dump();
    EXPECT_GT(agent["pid"].get<int>(), 0);
    EXPECT_THAT(agent["guid"].get<std::string>(), ::testing::HasSubstr("|"));
    launched.emplace_back(agent["final"][0].get<double>(), agent["final"][1].get<double>());
  }
  const std::vector<Vec2> simulated = Simulate(scenario);
  const double diameter = scenario.region.Diameter();
  const double labelled = MatchedDistance({launched[0]}, {simulated[0]});
  const double matched = MatchedDistance(launched, simulated);
  // Both ends are KKT points in every case; which case this is, is recorded.
  EXPECT_TRUE(IsKktPoint(scenario, launched, 10.0));
  EXPECT_TRUE(IsKktPoint(scenario, simulated, 1.0));
  RecordProperty("case", matched <= kAgreement * diameter
                             ? (labelled <= kAgreement * diameter ? "same optimum"
                                                                  : "same optimum, relabelled")
                             : "another local optimum");
  EXPECT_LE(matched, kAgreement * diameter) << "launch and simulate picked different optima";
}

std::size_t LineCount(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

// Something else ends the team (`umbra stop` from another terminal): the
// launcher notices at once, says which processes exited after whose command,
// and stops instead of running on to max_time_s.
TEST(Runtime, LaunchStopsAndSaysWhyWhenSomeoneElseShutsTheTeamDown) {
  const std::filesystem::path dir = TestDir("outside-stop");
  const std::string scenario_file = (SourceDir() / "scenarios/two-robots.yaml").string();
  // A hold longer than the budget: this run cannot end by converging.
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", scenario_file, "--out", (dir / "run").string(),
       "--domain", "166", "--quiet", "--hold", "1000", "--profiles", ProfilesFile()},
      dir / "launch.log");
  ASSERT_TRUE(WaitUntil([&] { return LineCount(dir / "run/states.csv") > 10; }, 90s))
      << "the team never ran; see " << (dir / "launch.log");
  supervisor::ChildProcess stop(
      {(BinDir() / "umbra").string(), "stop", "--domain", "166", "--profiles", ProfilesFile()},
      dir / "stop.log");
  ASSERT_EQ(stop.WaitFor(60s).value_or(-1), 0) << "see " << (dir / "stop.log");
  const std::optional<int> status = launch.WaitFor(60s);
  ASSERT_TRUE(status.has_value()) << "umbra launch ran on after its team was shut down";
  EXPECT_EQ(*status, 1);
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  const std::string why = summary.value("stopped_because", "");
  // The bridge, or every agent, went (whichever heard the command first).
  EXPECT_THAT(why, ::testing::AnyOf(::testing::HasSubstr("the bridge umbra-sim"),
                                    ::testing::HasSubstr("every agent")));
  EXPECT_THAT(why, ::testing::HasSubstr("shutdown requested by writer"));
  EXPECT_LT(summary["time_s"].get<double>(), LoadScenario(scenario_file).controller.max_time_s);
  const auto text = [](const std::filesystem::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string events = text(dir / "run/events.csv");
  // Every process the command reached is named. (One that discovered `umbra
  // stop` too late to hear it gets the launcher's own shutdown later, from
  // another writer.)
  const std::string from = "shutdown requested by writer ";
  ASSERT_NE(why.find(from), std::string::npos);
  const std::string outsider =
      why.substr(why.find(from), why.find(' ', why.find(from) + from.size()) - why.find(from));
  int reached = 0;
  for (const auto& [name, log] : {std::pair{"umbra-sim", "sim.log"},
                                  {"agent-1", "agent-1.log"},
                                  {"agent-2", "agent-2.log"}}) {
    if (text(dir / "run/logs" / log).find(outsider) == std::string::npos) continue;
    ++reached;
    EXPECT_THAT(events, ::testing::HasSubstr(std::string(",exited,") + name + ",status 0 after a " +
                                             outsider));
  }
  EXPECT_GE(reached, 1);
}

TEST(Runtime, LateAgentJoinsAndTheTeamConvergesAgain) {
  const Scenario scenario = ParseScenario(kFourRobots, "four-robots");
  const std::filesystem::path dir = TestDir("late");
  ManualTeam team(scenario, 62, dir);
  const std::vector<RobotId> first{RobotId(1), RobotId(2), RobotId(3)};
  for (RobotId id : first) team.StartAgent(id);
  ASSERT_TRUE(team.WaitConverged(first, 90s)) << "three agents did not converge; logs in " << dir;
  const std::vector<Vec2> before = team.Positions(first);
  team.StartAgent(RobotId(4));
  const std::vector<RobotId> all{RobotId(1), RobotId(2), RobotId(3), RobotId(4)};
  ASSERT_TRUE(team.WaitHeard(all)) << "the late agent never reported";
  ASSERT_TRUE(team.WaitConverged(all, 90s)) << "four agents did not converge; logs in " << dir;
  const std::vector<Vec2> after = team.Positions(all);
  EXPECT_TRUE(IsKktPoint(scenario, after, 10.0));
  // The newcomer took a share: the old three moved.
  EXPECT_GT(MatchedDistance(before, {after[0], after[1], after[2]}), 0.05);
}

// The supervisor changes the mission of a running team (version 7 -> 8: the
// observer moves onto the lower-left peak and that peak goes): every agent
// adopts it and the team re-deploys to a KKT point of the new mission. A
// mission older than the one running (version 5) changes nothing.
TEST(Runtime, ANewMissionVersionRedeploysARunningTeamAndAnOlderOneIsIgnored) {
  const Scenario scenario = ParseScenario(kFourRobots, "four-robots");
  const std::filesystem::path dir = TestDir("mission-update");
  ManualTeam team(scenario, 162, dir);
  const std::vector<RobotId> all{RobotId(1), RobotId(2), RobotId(3), RobotId(4)};
  ASSERT_TRUE(team.StartConverged(all, 90s)) << "logs in " << dir;
  const std::vector<Vec2> before = team.Positions(all);

  Scenario moved = scenario;
  moved.interest.components.erase(moved.interest.components.begin());
  moved.avoid.components.front().mean = Vec2(1.5, 1.5);
  moved.avoid.components.front().weight = 1.0;
  moved.Validate();
  team.PublishMission(moved, 8);
  ASSERT_TRUE(WaitUntil(
      [&] {
        for (const auto& [id, r] : team.monitor().Agents()) {
          if (r.mission_version != 8) return false;
        }
        return true;
      },
      20s))
      << "not every agent adopted version 8";
  ASSERT_TRUE(team.WaitConverged(all, 120s)) << "no convergence on version 8; logs in " << dir;
  const std::vector<Vec2> after = team.Positions(all);
  EXPECT_TRUE(IsKktPoint(moved, after, 10.0));
  EXPECT_FALSE(IsKktPoint(scenario, after, 10.0))
      << "the team still sits where the old mission wanted it";
  EXPECT_GT(MatchedDistance(before, after), 0.3);

  team.PublishMission(scenario, 5);
  const bool adopted_old = WaitUntil(
      [&] {
        for (const auto& [id, r] : team.monitor().Agents()) {
          if (r.mission_version != 8) return true;
        }
        return false;
      },
      3s);
  EXPECT_FALSE(adopted_old) << "an agent went back to an older mission";
  EXPECT_LT(MatchedDistance(after, team.Positions(all)), 1e-2);
}

TEST(Runtime, AgentStoppedWithSigtermLeavesAndNeighboursTakeOver) {
  const Scenario scenario = ParseScenario(kFourRobots, "four-robots");
  const std::filesystem::path dir = TestDir("leave");
  ManualTeam team(scenario, 63, dir);
  const std::vector<RobotId> all{RobotId(1), RobotId(2), RobotId(3), RobotId(4)};
  ASSERT_TRUE(team.StartConverged(all, 90s)) << "logs in " << dir;
  team.agent(RobotId(2)).Signal(SIGTERM);
  ASSERT_EQ(team.agent(RobotId(2)).WaitFor(10s).value_or(-1), 0) << "agent 2 did not exit cleanly";
  const std::vector<RobotId> rest{RobotId(1), RobotId(3), RobotId(4)};
  ASSERT_TRUE(WaitUntil([&] { return !team.monitor().Agents().at(RobotId(2)).alive; }, 10s))
      << "nobody noticed agent 2 leave";
  const std::vector<Vec2> at_leave = team.Positions(rest);
  ASSERT_TRUE(team.WaitConverged(rest, 90s)) << "logs in " << dir;
  const std::vector<Vec2> after = team.Positions(rest);
  EXPECT_TRUE(IsKktPoint(scenario, after, 10.0));
  // The smaller team simulated from where it was when 2 left: with three robots
  // for four peaks, asynchrony may pick another optimum; both must be KKT points.
  Scenario smaller = scenario;
  smaller.robots = {scenario.robots[0], scenario.robots[2], scenario.robots[3]};
  for (std::size_t i = 0; i < 3; ++i) smaller.robots[i].start = at_leave[i];
  const std::vector<Vec2> simulated = Simulate(smaller);
  EXPECT_TRUE(IsKktPoint(smaller, simulated, 1.0));
  RecordProperty("case",
                 MatchedDistance(after, simulated) <= kAgreement * scenario.region.Diameter()
                     ? "same optimum as simulate"
                     : "another local optimum than simulate");
  EXPECT_GT(MatchedDistance(at_leave, after), 0.05) << "the neighbours did not move into the gap";
}

// The participant GUIDs an agent's log names, in order ("... on domain D as GUID").
std::vector<std::string> ParticipantGuids(const std::string& log) {
  std::vector<std::string> guids;
  const std::string marker = " as ";
  for (std::size_t at = log.find("] umbra-agent "); at != std::string::npos;
       at = log.find("] umbra-agent ", at + 1)) {
    const std::size_t line_end = log.find('\n', at);
    const std::string line = log.substr(at, line_end - at);
    if (const std::size_t as = line.rfind(marker);
        as != std::string::npos && line.find(" on domain ") != std::string::npos)
      guids.push_back(line.substr(as + marker.size()));
  }
  return guids;
}

std::string Prefix(const std::string& guid) { return guid.substr(0, guid.find('|')); }

// Fast DDS 2.9.1 can leave two secure participants discovered but deaf to
// each other (the container test saw an agent that never heard its bridge):
// an agent that holds a mission and hears no pose joins again as a new
// participant, waiting twice as long each time, and runs once poses come.
TEST(Runtime, AnAgentThatHearsNoPoseJoinsAgainAsANewParticipant) {
  const Scenario scenario = ParseScenario(kFourRobots, "four-robots");
  const std::filesystem::path dir = TestDir("rejoin");
  constexpr int kDomain = 189;
  supervisor::TeamMonitor monitor(MonitorOptions(kDomain));
  monitor.PublishMission(scenario, 3);
  std::vector<std::string> agent_args{
      (BinDir() / "umbra-agent").string(), "--id", "1", "--rejoin-after", "1", "--stats",
      (dir / "agent.stats.json").string()};
  for (const std::string& a : DdsArgs(kDomain)) agent_args.push_back(a);
  supervisor::ChildProcess agent(agent_args, dir / "agent.log");
  // No bridge yet: the agent leaves after 1 s without a pose, then after 2 s.
  const auto rejoins = [&] {
    const std::string log = Slurp(dir / "agent.log");
    std::size_t count = 0;
    for (std::size_t at = log.find("join again as a new participant"); at != std::string::npos;
         at = log.find("join again as a new participant", at + 1))
      ++count;
    return count;
  };
  ASSERT_TRUE(WaitUntil([&] { return rejoins() >= 2; }, 30s)) << "logs in " << dir;
  std::vector<std::string> sim_args{(BinDir() / "umbra-sim").string()};
  for (const std::string& a : DdsArgs(kDomain)) sim_args.push_back(a);
  supervisor::ChildProcess sim(sim_args, dir / "sim.log");
  ASSERT_TRUE(WaitUntil(
      [&] {
        const auto agents = monitor.Agents();
        return agents.count(RobotId(1)) > 0 && agents.at(RobotId(1)).alive;
      },
      30s))
      << "the rejoined agent was never heard; logs in " << dir;
  const std::string heard_writer = monitor.Agents().at(RobotId(1)).writer_guid;
  const std::vector<std::string> guids = ParticipantGuids(Slurp(dir / "agent.log"));
  ASSERT_GE(guids.size(), 3u) << "one participant per join";
  EXPECT_EQ(std::set<std::string>(guids.begin(), guids.end()).size(), guids.size())
      << "a rejoin reused a participant GUID";
  EXPECT_EQ(Prefix(heard_writer), Prefix(guids.back())) << "heard from an old participant";
  agent.Signal(SIGTERM);
  ASSERT_EQ(agent.WaitFor(10s).value_or(-1), 0);
  nlohmann::json stats;
  std::ifstream(dir / "agent.stats.json") >> stats;
  EXPECT_EQ(stats.value("rejoins", -1), static_cast<int>(guids.size()) - 1);
}

}  // namespace
}  // namespace umbra::testing
