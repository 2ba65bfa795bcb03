// Reliability with real processes: a fault schedule under umbra launch, a
// killed supervisor, a duplicate id and a misbehaving peer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runtime_support.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/participant.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

constexpr const char* kSchedule = R"(faults:
  - {at_s: 2, loss: {cmd: 0.3, pose: 0.1}}
  - {at_s: 3, pause: 2, for_s: 2}
  - {at_s: 10, kill: 3}
  - {at_s: 18, restart: 3}
  - {at_s: 26, kill_sim: true}
  - {at_s: 28, restart_sim: true}
)";

std::filesystem::path WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream all;
  all << in.rdbuf();
  return all.str();
}

// t, id and position of one row of trajectory.csv or states.csv.
struct Row {
  double t_s = 0.0;
  int id = 0;
  Vec2 xy = Vec2::Zero();
};

// Every row of a CSV whose first four columns are t,id,x,y; fails the test on
// a malformed or non-finite cell of any of the `columns`.
std::vector<Row> ReadRows(const std::filesystem::path& path, std::size_t columns) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) {
      std::size_t used = 0;
      double value = std::nan("");
      try {
        value = std::stod(cell, &used);
      } catch (const std::exception&) {
      }
      EXPECT_TRUE(used == cell.size() && std::isfinite(value)) << path.filename() << ": " << line;
      cells.push_back(value);
    }
    EXPECT_EQ(cells.size(), columns) << path.filename() << ": " << line;
    if (cells.size() < 4) continue;
    rows.push_back({cells[0], static_cast<int>(cells[1]), Vec2(cells[2], cells[3])});
  }
  return rows;
}

int Count(const std::vector<Row>& rows, int id, double from_s, double to_s) {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [&](const Row& r) {
    return r.id == id && r.t_s > from_s && r.t_s < to_s;
  }));
}

std::vector<Row> Between(const std::vector<Row>& rows, int id, double from_s, double to_s) {
  std::vector<Row> out;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(out),
               [&](const Row& r) { return r.id == id && r.t_s > from_s && r.t_s < to_s; });
  return out;
}

// When events.csv says the fault described by `what` ran.
double FaultTime(const std::filesystem::path& events, const std::string& what) {
  std::ifstream in(events);
  for (std::string line; std::getline(in, line);) {
    if (line.find(",fault,") != std::string::npos && line.find(what) != std::string::npos) {
      return std::stod(line.substr(0, line.find(',')));
    }
  }
  ADD_FAILURE() << "no fault '" << what << "' in " << events;
  return std::nan("");
}

TEST(Faults, LaunchExecutesTheScheduleAndTheTeamRecoversFromEachFault) {
  const std::filesystem::path dir = TestDir("schedule");
  const auto scenario_file = WriteFile(dir / "faults.yaml", std::string(kFourRobots) + kSchedule);
  supervisor::ChildProcess launch({(BinDir() / "umbra").string(), "launch", scenario_file.string(),
                                   "--out", (dir / "run").string(), "--domain", "64", "--quiet",
                                   "--hold", "1.5", "--profiles", ProfilesFile()},
                                  dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(240s);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << ReadText(dir / "launch.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  ASSERT_EQ(summary["faults"].size(), 6u);
  for (const auto& fault : summary["faults"]) {
    EXPECT_FALSE(fault["recovery_s"].is_null()) << fault.dump();
  }
  const std::string events = ReadText(dir / "run/events.csv");
  for (const char* kind :
       {"loss", "pause", "kill robot 3", "restart robot 3", "kill_sim", "restart_sim"}) {
    EXPECT_THAT(events, HasSubstr(kind));
  }
  // Robots stayed in E and nothing recorded is NaN.
  const Scenario scenario = ParseScenario(kFourRobots, "faults");
  const std::vector<Row> poses = ReadRows(dir / "run/trajectory.csv", 4);
  ASSERT_GT(poses.size(), 1000u);
  for (const Row& r : poses)
    ASSERT_TRUE(scenario.region.Contains(r.xy, 1e-9)) << r.t_s << " robot " << r.id;
  const std::vector<Row> states = ReadRows(dir / "run/states.csv", 12);
  // Each fault did what it says, seen in what the supervisor recorded.
  const auto at = [&](const std::string& what) { return FaultTime(dir / "run/events.csv", what); };
  const double pause_s = at("pause robot 2"), kill_s = at("kill robot 3"),
               restart_s = at("restart robot 3");
  const double kill_sim_s = at("kill_sim"), restart_sim_s = at("restart_sim");
  EXPECT_EQ(Count(states, 2, pause_s + 0.5, pause_s + 1.9), 0) << "paused agent 2 published";
  // Deadlines, not timing goals: resuming and rejoining at all is the behaviour
  // (how fast is the fault summary's recovery_s, a measurement).
  const double end_s = std::numeric_limits<double>::infinity();
  EXPECT_GT(Count(states, 2, pause_s + 2.5, end_s), 0) << "agent 2 did not resume";
  EXPECT_EQ(Count(states, 3, kill_s + 0.5, restart_s), 0) << "killed agent 3 published";
  EXPECT_GT(Count(states, 3, restart_s, end_s), 0) << "restarted agent 3 not heard";
  const std::vector<Row> idle = Between(poses, 3, kill_s + 1.5, restart_s);
  ASSERT_FALSE(idle.empty());
  EXPECT_LT((idle.back().xy - idle.front().xy).norm(), 1e-9)
      << "the bridge's watchdog did not stop robot 3";
  for (int id = 1; id <= 4; ++id) {
    EXPECT_EQ(Count(poses, id, kill_sim_s + 0.3, restart_sim_s), 0)
        << "poses of robot " << id << " without a bridge";
    const std::vector<Row> before = Between(poses, id, kill_sim_s - 1.0, kill_sim_s);
    const std::vector<Row> after = Between(poses, id, restart_sim_s, restart_sim_s + 10.0);
    ASSERT_FALSE(before.empty() || after.empty()) << "robot " << id;
    // Robots move at most 1 m/s while the bridge dies: ~2 cm between poses.
    EXPECT_LT((after.front().xy - before.back().xy).norm(), 0.05)
        << "robot " << id << " did not resume where it stood";
  }
}

// Starts the bridge and agents without a launcher (they outlive supervisors).
struct Crew {
  Crew(int domain, const std::filesystem::path& dir) : domain(domain), dir(dir) {
    sim = Start("umbra-sim", {}, "sim");
  }
  std::unique_ptr<supervisor::ChildProcess> Start(const std::string& program,
                                                  std::vector<std::string> args,
                                                  const std::string& log) {
    args.insert(args.begin(), (BinDir() / program).string());
    for (const std::string& a : DdsArgs(domain)) args.push_back(a);
    return std::make_unique<supervisor::ChildProcess>(args, dir / (log + ".log"));
  }
  int domain;
  std::filesystem::path dir;
  std::unique_ptr<supervisor::ChildProcess> sim;
  std::vector<std::unique_ptr<supervisor::ChildProcess>> agents;
};

transport::ParticipantOptions Observer(int domain) {
  return MonitorOptions(domain, "test-observer");
}

// An agent process that comes up but is never heard (seen at 100 agents: the
// participant discovered nothing) is replaced by the launcher.
TEST(Faults, LaunchRestartsAnAgentThatIsNeverHeard) {
  const std::filesystem::path dir = TestDir("silent");
  const std::filesystem::path marker = dir / "robot-2-was-silent";
  std::filesystem::remove(marker);
  // Robot 2's first process only sleeps; its second one is the real agent.
  const auto wrapper = WriteFile(dir / "agent.sh",
                                 "#!/bin/sh\n"
                                 "if [ \"$2\" = 2 ] && [ ! -e '" +
                                     marker.string() +
                                     "' ]; then\n"
                                     "  touch '" +
                                     marker.string() +
                                     "'; exec sleep 600\n"
                                     "fi\n"
                                     "exec '" +
                                     (BinDir() / "umbra-agent").string() + "' \"$@\"\n");
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  setenv("UMBRA_AGENT_BIN", wrapper.c_str(), 1);
  const std::string scenario_file = (SourceDir() / "scenarios/two-robots.yaml").string();
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", scenario_file, "--out", (dir / "run").string(),
       "--domain", "68", "--quiet", "--start-delay", "0.5", "--restart-silent-after", "3",
       "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(180s);
  unsetenv("UMBRA_AGENT_BIN");
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << ReadText(dir / "launch.log");
  EXPECT_TRUE(std::filesystem::exists(marker)) << "the silent first start did not happen";
  EXPECT_THAT(ReadText(dir / "run/events.csv"), HasSubstr(",restart_silent,2,"));
  EXPECT_THAT(ReadText(dir / "run/events.csv"), ::testing::Not(HasSubstr(",restart_silent,1,")));
}

// A launcher that hears nothing for --rejoin-deaf-after leaves the domain and
// joins again: here because the bridge is dead for 6 s (the agents hold
// without poses, so nobody publishes). Joined again, it hears the team, and
// the run converges and shuts the team down as usual.
TEST(Faults, LaunchRejoinsTheDomainWhenItHearsNothingAndFinishesTheRun) {
  const std::filesystem::path dir = TestDir("deaf");
  const std::string scenario = ReadText(SourceDir() / "scenarios/two-robots.yaml") +
                               "faults:\n"
                               "  - {at_s: 1, kill_sim: true}\n"
                               "  - {at_s: 7, restart_sim: true}\n";
  const auto scenario_file = WriteFile(dir / "deaf.yaml", scenario);
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", scenario_file.string(), "--out",
       (dir / "run").string(), "--domain", "229", "--quiet", "--hold", "1", "--rejoin-deaf-after",
       "3", "--profiles", ProfilesFile()},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(180s);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << ReadText(dir / "launch.log");
  const std::string events = ReadText(dir / "run/events.csv");
  EXPECT_THAT(events, HasSubstr(",launcher_rejoin,0,heard nothing for "));
  EXPECT_THAT(ReadText(dir / "launch.log"), HasSubstr("joined again as"));
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary["outcome"], "converged") << summary.dump();
}

TEST(Faults, KilledSupervisorLeavesTheTeamRunningAndANewSuperviseTakesOver) {
  const std::filesystem::path dir = TestDir("supervisor");
  const auto scenario_file = WriteFile(dir / "team.yaml", kFourRobots);
  Crew crew(65, dir);
  for (int id = 1; id <= 4; ++id)
    crew.agents.push_back(
        crew.Start("umbra-agent", {"--id", std::to_string(id)}, "agent-" + std::to_string(id)));
  auto first = crew.Start(
      "umbra", {"supervise", scenario_file.string(), "--quiet", "--hold", "1000"}, "supervise-1");
  // The supervise args go before the DDS flags: CLI11 takes them in any order.
  supervisor::TeamMonitor observer(Observer(65));
  ASSERT_TRUE(WaitUntil([&] { return observer.Agents().size() == 4; }, 30s)) << "logs in " << dir;
  first->Signal(SIGKILL);
  ASSERT_TRUE(first->WaitFor(5s).has_value());
  // Agents and bridge keep running on the last mission: their states keep coming.
  std::map<RobotId, std::uint64_t> seq_at_kill;
  for (const auto& [id, r] : observer.Agents()) seq_at_kill[id] = r.seq;
  EXPECT_TRUE(WaitUntil(
      [&] {
        const auto agents = observer.Agents();
        for (const auto& [id, seq] : seq_at_kill)
          if (agents.at(id).seq < seq + 40) return false;
        return true;
      },
      20s))
      << "the team stopped when its supervisor died";
  auto second = crew.Start("umbra",
                           {"supervise", scenario_file.string(), "--quiet", "--hold", "1", "--out",
                            (dir / "run").string()},
                           "supervise-2");
  const std::optional<int> status = second->WaitFor(150s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << ReadText(dir / "supervise-2.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_TRUE(summary["converged"].get<bool>());
}

// `umbra supervise --watch`: an edit of the scenario file becomes the next
// mission version, a broken edit is reported and skipped, and the team ends
// where `umbra simulate` of the recorded mission (starts where the robots
// were at the change) ends.
TEST(Supervise, WatchTakesAnEditedScenarioFileAndSkipsABrokenOne) {
  const std::filesystem::path dir = TestDir("watch");
  const auto scenario_file = WriteFile(dir / "team.yaml", kFourRobots);
  Crew crew(178, dir);
  for (int id = 1; id <= 4; ++id)
    crew.agents.push_back(
        crew.Start("umbra-agent", {"--id", std::to_string(id)}, "agent-" + std::to_string(id)));
  auto supervise = crew.Start("umbra",
                              {"supervise", scenario_file.string(), "--watch", "--quiet", "--hold",
                               "1", "--out", (dir / "run").string()},
                              "supervise");
  supervisor::TeamMonitor observer(Observer(178));
  const auto versions = [&] {
    std::set<std::uint32_t> seen;
    for (const auto& [id, r] : observer.Agents()) seen.insert(r.mission_version);
    return observer.Agents().size() == 4 ? seen : std::set<std::uint32_t>{};
  };
  ASSERT_TRUE(WaitUntil([&] { return versions().size() == 1; }, 60s)) << "logs in " << dir;
  const std::uint32_t first = *versions().begin();
  std::string broken = kFourRobots;
  broken.replace(broken.find("k2: 1.0"), 7, "k2: -1.0");
  WriteFile(dir / "team.yaml", broken);
  ASSERT_TRUE(WaitUntil(
      [&] { return ReadText(dir / "supervise.log").find("was not taken") != std::string::npos; },
      30s));
  EXPECT_THAT(ReadText(dir / "supervise.log"), HasSubstr("k2"));
  EXPECT_EQ(versions(), std::set<std::uint32_t>{first}) << "a broken file was published";
  const Scenario original = ParseScenario(kFourRobots, "watch");
  const auto moved_m = [&] {
    double most = 0.0;
    for (const auto& [id, r] : observer.Agents())
      most = std::max(most, (r.position - original.robots[id.value() - 1].start).norm());
    return most;
  };
  ASSERT_TRUE(WaitUntil([&] { return moved_m() > 0.2; }, 30s)) << "the team did not start";
  std::string moved = kFourRobots;
  moved.replace(moved.find("mean: [3.0, 3.0]"), 16, "mean: [3.4, 3.3]");
  WriteFile(dir / "team.yaml", moved);
  EXPECT_TRUE(WaitUntil([&] { return versions() == std::set<std::uint32_t>{first + 1}; }, 30s))
      << "the agents did not all take the edited mission";
  const std::optional<int> status = supervise->WaitFor(150s);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << ReadText(dir / "supervise.log");
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  ASSERT_EQ(summary["missions"].size(), 2u) << summary["missions"].dump();
  const std::filesystem::path recorded =
      dir / "run" / summary["missions"][1]["file"].get<std::string>();
  const Scenario taken = ParseScenario(ReadText(recorded), "recorded");
  EXPECT_NEAR((taken.avoid.components.at(0).mean - Vec2(3.4, 3.3)).norm(), 0.0, 1e-12);
  double restarted_m = 0.0;  // the new mission starts where the robots were
  for (std::size_t i = 0; i < 4; ++i)
    restarted_m = std::max(restarted_m, (taken.robots[i].start - original.robots[i].start).norm());
  EXPECT_GT(restarted_m, 0.2);
  supervisor::ChildProcess simulate({(BinDir() / "umbra").string(), "simulate", recorded.string(),
                                     "--out", (dir / "sim").string(), "--quiet"},
                                    dir / "simulate.log");
  ASSERT_EQ(simulate.WaitFor(60s), std::optional<int>(0)) << ReadText(dir / "simulate.log");
  nlohmann::json simulated;
  std::ifstream(dir / "sim/summary.json") >> simulated;
  std::vector<Vec2> team, reference;
  for (const auto& a : summary["agents"])
    team.emplace_back(a["final"][0].get<double>(), a["final"][1].get<double>());
  for (const auto& a : simulated["agents"])
    reference.emplace_back(a["final"][0].get<double>(), a["final"][1].get<double>());
  const double diameter_m = 6.0 * std::sqrt(2.0);
  EXPECT_LT(MatchedDistance(team, reference), 1e-3 * diameter_m);
}

TEST(Faults, SecondAgentWithTheSameIdRefusesToRun) {
  const std::filesystem::path dir = TestDir("duplicate");
  const Scenario scenario = ParseScenario(kFourRobots, "faults");
  ManualTeam team(scenario, 66, dir);
  team.StartAgent(RobotId(1));
  ASSERT_TRUE(team.WaitHeard({RobotId(1)})) << "logs in " << dir;
  ASSERT_TRUE(WaitUntil([&] { return team.monitor().Agents().at(RobotId(1)).seq > 60; }, 20s));
  Crew crew(66, dir);
  auto twin = crew.Start("umbra-agent", {"--id", "1"}, "twin");
  const std::optional<int> status = twin->WaitFor(30s);
  ASSERT_TRUE(status.has_value()) << "the twin kept running";
  EXPECT_EQ(*status, 2);
  EXPECT_THAT(ReadText(dir / "twin.log"), HasSubstr("already runs as robot 1"));
  EXPECT_TRUE(team.agent(RobotId(1)).running());
}

TEST(Faults, MisbehavingPeerSamplesAreIgnoredWithoutCrashOrNaN) {
  const std::filesystem::path dir = TestDir("hostile");
  const Scenario scenario = ParseScenario(kFourRobots, "faults");
  ManualTeam team(scenario, 67, dir);
  const std::vector<RobotId> ids{RobotId(1), RobotId(2), RobotId(3), RobotId(4)};
  for (RobotId id : ids) team.StartAgent(id);
  ASSERT_TRUE(team.WaitConverged(ids, 90s)) << "logs in " << dir;
  const std::vector<Vec2> before = team.Positions(ids);
  // The agents' own writers and sequence numbers, before the rogue speaks.
  std::map<RobotId, std::pair<std::string, std::uint64_t>> legit;
  for (const auto& [id, r] : team.monitor().Agents()) legit[id] = {r.writer_guid, r.seq};
  transport::Participant rogue(Observer(67));
  auto states = rogue.CreateWriter<msg::AgentState>();
  auto missions = rogue.CreateWriter<msg::Mission>();
  ASSERT_TRUE(states->WaitForReaders(4, 10000ms));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Bad {
    std::int32_t id;
    double x, y;
    std::uint64_t seq;
    std::uint32_t version;
  };
  const std::vector<Bad> bad{
      {2, nan, 1.0, 1u << 30, 7},  // NaN position
      {3, 1.0, std::numeric_limits<double>::infinity(), 1u << 30, 7},
      {2, 5e7, 5e7, 1u << 30, 7},  // huge position
      {1, 3.0, 3.0, 1u << 30, 7},  // claims agent 1's own id
      {4, 3.0, 3.0, 1, 3},         // a mission version from the past
      {3, 3.0, 3.0, 2, 7},         // an out-of-order sequence number
  };
  // Rounds are paced by the team's own progress (every agent publishes two
  // more states between rounds): its readers keep the last sample per robot,
  // and an agent slowed down (a sanitizer, a loaded CI host) would otherwise
  // see one burst as its last round alone, and no repeat as out of order.
  // (The monitor may hold a forged state for a moment: only the real
  // writers' sequence numbers count.)
  std::map<RobotId, std::uint64_t> real_seq;
  for (const auto& [id, writer_and_seq] : legit) real_seq[id] = writer_and_seq.second;
  const auto seqs = [&] {
    for (const auto& [id, r] : team.monitor().Agents()) {
      if (legit.contains(id) && r.writer_guid == legit.at(id).first)
        real_seq[id] = std::max(real_seq[id], r.seq);
    }
    return real_seq;
  };
  // How far the real robots moved, from what they publish (their own writers).
  double moved_m = 0.0;
  const auto track_moves = [&] {
    const auto agents = team.monitor().Agents();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto& r = agents.at(ids[i]);
      if (r.writer_guid == legit.at(ids[i]).first)
        moved_m = std::max(moved_m, (r.position - before[i]).norm());
    }
  };
  for (int round = 0; round < 20; ++round) {
    const std::map<RobotId, std::uint64_t> at_round = seqs();
    ASSERT_TRUE(WaitUntil(
        [&] {
          track_moves();
          const auto now = seqs();
          return std::all_of(ids.begin(), ids.end(),
                             [&](RobotId id) { return now.at(id) >= at_round.at(id) + 2; });
        },
        10s))
        << "the team stopped publishing in round " << round;
    for (const Bad& b : bad) {
      msg::AgentState s;
      s.id(b.id);
      s.x(b.x);
      s.y(b.y);
      s.seq(b.seq);
      s.mission_version(b.version);
      s.stamp_ns(transport::NowNs());
      states->Write(s);
    }
  }
  missions->Write(transport::ToMessage(scenario, 3));  // older than the team's version 7
  // Every agent keeps running (its own writer's sequence goes on), keeps its
  // place during the attack and stays converged.
  for (const auto& [id, seq] : seqs()) legit.at(id).second = seq;
  ASSERT_TRUE(WaitUntil(
      [&] {
        const auto agents = team.monitor().Agents();
        bool all_went_on = true;
        for (std::size_t i = 0; i < ids.size(); ++i) {
          const auto& r = agents.at(ids[i]);
          all_went_on = all_went_on && r.writer_guid == legit.at(ids[i]).first &&
                        r.seq >= legit.at(ids[i]).second + 40;
        }
        track_moves();
        return all_went_on;
      },
      20s));
  // Plain DDS authenticates nobody: a forged in-region state is taken for a
  // period, until the real robot's next one (DDS Security binds ids).
  EXPECT_LT(moved_m, 5e-2) << "an agent was moved during the attack";
  RecordProperty("moved_during_attack_m", std::to_string(moved_m));
  for (RobotId id : ids) EXPECT_TRUE(team.agent(id).running()) << "agent " << id.value() << " died";
  EXPECT_TRUE(team.WaitConverged(ids, 10s));
  const std::vector<Vec2> after = team.Positions(ids);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_TRUE(after[i].allFinite());
    EXPECT_LT((after[i] - before[i]).norm(), 1e-2) << "agent " << ids[i].value() << " was moved";
  }
  // The forged states were delivered and refused for what they are (every
  // forged position but the non-finite and huge ones lies inside each
  // agent's neighbourhood, (3, 3) being the cells' common corner). With the
  // rounds paced, an agent sees all 20 (measured: exactly the upper bounds
  // below); best effort may still lose a few, hence the lower bounds of 1.
  std::map<int, nlohmann::json> rejected;
  for (RobotId id : ids) {
    ASSERT_EQ(team.agent(id).Terminate(10s), 0)
        << "agent " << id.value() << " did not shut down cleanly";
    nlohmann::json stats;
    std::ifstream(team.StatsFile(id)) >> stats;
    rejected[id.value()] = stats.at("peer_rejections");
    RecordProperty("agent_" + id.ToString() + "_rejections", rejected[id.value()].dump());
  }
  for (int id : {1, 3, 4}) {
    EXPECT_GE(rejected[id]["own_id"].get<int>(), 1) << "agent " << id;
    EXPECT_LE(rejected[id]["own_id"].get<int>(), 20)
        << "agent " << id << ": its own states counted";
  }
  EXPECT_EQ(rejected[2]["own_id"].get<int>(), 0) << "nobody forged robot 2 in range";
  for (int id : {1, 2, 3}) EXPECT_GE(rejected[id]["old_mission"].get<int>(), 1) << "agent " << id;
  EXPECT_EQ(rejected[4]["old_mission"].get<int>(), 0) << "agent 4 refuses its own id first";
  for (int id : {1, 2, 4}) EXPECT_GE(rejected[id]["out_of_order"].get<int>(), 1) << "agent " << id;
  // Sequence numbers count per writer: only the rogue's own repeats of robots
  // 1 and 3 (19 each) are out of order, never the real robots' states, which
  // the rogue's seq 2^30 for robot 1 used to block until it timed out.
  for (const auto& [id, most] : std::map<int, int>{{1, 19}, {2, 38}, {3, 19}, {4, 38}}) {
    EXPECT_LE(rejected[id]["out_of_order"].get<int>(), most)
        << "agent " << id << " refused real states";
  }
  for (int id : {1, 2, 3, 4})
    EXPECT_LE(rejected[id]["not_finite"].get<int>(), 40) << "agent " << id;
}

}  // namespace
}  // namespace umbra::testing
