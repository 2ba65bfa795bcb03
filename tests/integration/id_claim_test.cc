// umbra-agent without --id: agents started together claim distinct robot ids
// over DDS, and one too many exits with a clear message. Real processes on the
// loopback-only profile, domains 101 and 102.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "runtime_support.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 101;
constexpr int kNoSimDomain = 102;
constexpr int kAgents = 10;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The id an agent's log says it claimed, if it says so.
std::optional<int> ClaimedId(const std::filesystem::path& log) {
  static const std::regex kClaimed(R"(claimed robot (\d+) of mission)");
  std::smatch match;
  const std::string text = ReadFile(log);
  if (!std::regex_search(text, match, kClaimed)) return std::nullopt;
  return std::stoi(match[1]);
}

std::unique_ptr<supervisor::ChildProcess> StartAgentWithoutId(const std::filesystem::path& log,
                                                              int domain = kDomain,
                                                              std::vector<std::string> args = {}) {
  args.insert(args.begin(), (BinDir() / "umbra-agent").string());
  for (const std::string& a : DdsArgs(domain)) args.push_back(a);
  return std::make_unique<supervisor::ChildProcess>(args, log);
}

// True once the agent's log says its AgentApp (which republishes the claim) runs.
bool AppStarted(const std::filesystem::path& log) {
  return ReadFile(log).find("] umbra-agent ") != std::string::npos;
}

TEST(IdClaim, TenAgentsStartedTogetherClaimTenDistinctIdsAndAnEleventhExits) {
  const Scenario scenario = LoadScenario(SourceDir() / "scenarios/default.yaml");
  ASSERT_EQ(scenario.robots.size(), static_cast<std::size_t>(kAgents));
  const std::filesystem::path dir = TestDir("id-claim");
  ManualTeam team(scenario, kDomain, dir);
  std::vector<std::unique_ptr<supervisor::ChildProcess>> agents;
  for (int i = 0; i < kAgents; ++i) {
    agents.push_back(StartAgentWithoutId(dir / ("agent-" + std::to_string(i) + ".log")));
  }

  // Every robot of the mission reports a state, from ten different writers.
  const bool all_heard = WaitUntil(
      [&] {
        std::size_t alive = 0;
        for (const auto& [id, record] : team.monitor().Agents()) alive += record.alive;
        return alive == static_cast<std::size_t>(kAgents);
      },
      120s);
  ASSERT_TRUE(all_heard) << team.monitor().Agents().size() << " agents heard; logs in " << dir;
  std::set<std::string> writers;
  for (const auto& [id, record] : team.monitor().Agents()) writers.insert(record.writer_guid);
  EXPECT_EQ(writers.size(), static_cast<std::size_t>(kAgents));

  // Each process claimed its own id, and none of them gave up or clashed.
  std::set<int> claimed;
  for (int i = 0; i < kAgents; ++i) {
    const std::filesystem::path log = dir / ("agent-" + std::to_string(i) + ".log");
    EXPECT_TRUE(agents[i]->running()) << "agent " << i << " exited; see " << log;
    const std::optional<int> id = ClaimedId(log);
    ASSERT_TRUE(id.has_value()) << "no claim in " << log;
    claimed.insert(*id);
  }
  std::set<int> mission_ids;
  for (const RobotSpec& robot : scenario.robots) mission_ids.insert(robot.id.value());
  EXPECT_EQ(claimed, mission_ids);

  // One more finds every id taken and says so.
  const std::filesystem::path extra_log = dir / "agent-extra.log";
  const auto extra = StartAgentWithoutId(extra_log);
  const std::optional<int> status = extra->WaitFor(60s);
  ASSERT_TRUE(status.has_value()) << "the eleventh agent did not exit; see " << extra_log;
  EXPECT_EQ(*status, 2);
  EXPECT_THAT(ReadFile(extra_log), ::testing::HasSubstr("no free robot id"));
  EXPECT_THAT(ReadFile(extra_log), ::testing::HasSubstr("lists 10 robots"));
  for (int i = 0; i < kAgents; ++i) EXPECT_TRUE(agents[i]->running()) << "agent " << i;

  for (auto& agent : agents) EXPECT_EQ(agent->Terminate(5s), 0);
}

// Without a simulator nobody gets a pose, so no agent publishes a state: only
// the claims, republished by the running agents, keep the ids taken. The
// agents hold without rejoining (a rejoin would hand the claim over to a new
// participant, a case of its own).
TEST(IdClaim, RunningAgentsKeepTheirClaimsVisible) {
  const Scenario scenario = LoadScenario(SourceDir() / "scenarios/two-robots.yaml");
  ASSERT_EQ(scenario.robots.size(), 2u);
  const std::filesystem::path dir = TestDir("id-claim-kept");
  supervisor::TeamMonitor monitor(MonitorOptions(kNoSimDomain));
  monitor.PublishMission(scenario, 3);
  const std::filesystem::path log_a = dir / "agent-a.log", log_b = dir / "agent-b.log";
  const std::vector<std::string> hold{"--rejoin-after", "0"};
  const auto a = StartAgentWithoutId(log_a, kNoSimDomain, hold);
  const auto b = StartAgentWithoutId(log_b, kNoSimDomain, hold);
  ASSERT_TRUE(WaitUntil([&] { return AppStarted(log_a) && AppStarted(log_b); }, 60s))
      << "logs in " << dir;
  const std::optional<int> id_a = ClaimedId(log_a), id_b = ClaimedId(log_b);
  ASSERT_TRUE(id_a && id_b);
  EXPECT_NE(*id_a, *id_b);
  EXPECT_TRUE(monitor.Agents().empty()) << "an agent published a state without a pose";

  const std::filesystem::path log_c = dir / "agent-c.log";
  const auto c = StartAgentWithoutId(log_c, kNoSimDomain);
  const std::optional<int> status = c->WaitFor(60s);
  ASSERT_TRUE(status.has_value()) << "the third agent did not exit; see " << log_c;
  EXPECT_EQ(*status, 2);
  EXPECT_THAT(ReadFile(log_c), ::testing::HasSubstr("no free robot id"));
  EXPECT_TRUE(a->running());
  EXPECT_TRUE(b->running());
  EXPECT_EQ(a->Terminate(5s), 0);
  EXPECT_EQ(b->Terminate(5s), 0);
}

}  // namespace
}  // namespace umbra::testing
