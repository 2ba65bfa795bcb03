// TeamMonitor::Rejoin on a real DDS domain (loopback only): the launcher
// leaves and joins again as a new participant, hears the team afterwards,
// offers the mission again to whoever joins later, keeps what it heard, and
// other threads may send commands meanwhile.
#include "umbra/supervisor/team_monitor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "../transport/dds_test_util.h"
#include "fleet_fake.h"
#include "umbra/transport/convert.h"

namespace umbra::supervisor {
namespace {

using transport::test_util::Collector;
using transport::test_util::kDeadline;
using transport::test_util::LocalOptions;

constexpr int kDomain = 227;

// Writes poses of robot `id` until the monitor has heard one after `after_s`.
bool HeardAPoseAfter(TeamMonitor& monitor, transport::Writer<msg::Pose>& poses, double after_s,
                     int id) {
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < deadline) {
    poses.Write(transport::ToMessage(transport::PoseSample{RobotId(id), Vec2(1.0, 2.0)}));
    const std::optional<double> heard_s = monitor.LastHeardS();
    if (heard_s && *heard_s > after_s) return true;
    poses.WaitForReaders(1000, std::chrono::milliseconds(20));  // a pacing wait, not a sync
  }
  return false;
}

TEST(TeamMonitorRejoin, JoinsAsANewParticipantHearsTheTeamAndOffersTheMissionAgain) {
  TeamMonitor monitor(LocalOptions(kDomain, "test-launcher"));
  EXPECT_FALSE(monitor.LastHeardS());
  Scenario scenario = test::FourRobots();
  monitor.PublishMission(scenario, 7);
  transport::Participant bridge(LocalOptions(kDomain, "test-bridge"));
  auto poses = bridge.CreateWriter<msg::Pose>();
  ASSERT_TRUE(HeardAPoseAfter(monitor, *poses, -1.0, 1));

  const std::string before = monitor.guid();
  monitor.Rejoin();
  EXPECT_NE(monitor.guid(), before);
  // Only the new participant's writer can offer it to a reader that comes now.
  Collector<msg::Mission> missions;
  auto mission_reader = bridge.CreateReader<msg::Mission>(missions.callbacks());
  ASSERT_TRUE(missions.WaitUntil([](const auto& c) { return !c.samples().empty(); }));
  EXPECT_EQ(missions.SamplesCopy().front().version, 7u);
  EXPECT_EQ(missions.SamplesCopy().front().scenario.robots.size(), 4u);

  const double rejoined_s = monitor.NowS();
  ASSERT_TRUE(HeardAPoseAfter(monitor, *poses, rejoined_s, 2));
  const std::map<RobotId, Vec2> latest = monitor.LatestPoses();
  EXPECT_TRUE(latest.contains(RobotId(1))) << "what was heard before stays";
  EXPECT_TRUE(latest.contains(RobotId(2)));
}

TEST(TeamMonitorRejoin, CommandsSentFromAnotherThreadMeanwhileReachTheTeamAfterwards) {
  TeamMonitor monitor(LocalOptions(kDomain + 1, "test-launcher"));
  transport::Participant agent(LocalOptions(kDomain + 1, "test-agent"));
  Collector<msg::SupervisorCommand> commands;
  auto reader = agent.CreateReader<msg::SupervisorCommand>(commands.callbacks());
  std::atomic<bool> done{false};
  std::thread dashboard([&] {
    while (!done)
      monitor.SendCommand(transport::CommandKind::kPause, 0, std::chrono::milliseconds(5));
  });
  for (int k = 0; k < 3; ++k) monitor.Rejoin();
  const std::string last = monitor.guid();
  std::size_t before = commands.SamplesCopy().size();
  // Commands keep arriving, now from the last participant's writer.
  EXPECT_TRUE(commands.WaitUntil([&](const auto& c) { return c.samples().size() > before + 3; }));
  done = true;
  dashboard.join();
  const std::vector<transport::SampleMeta> metas = commands.MetasCopy();
  ASSERT_FALSE(metas.empty());
  // A writer's GUID starts with its participant's prefix (12 bytes).
  EXPECT_EQ(metas.back().writer_guid.substr(0, 12 * 3 - 1), last.substr(0, 12 * 3 - 1))
      << metas.back().writer_guid << " vs " << last;
}

}  // namespace
}  // namespace umbra::supervisor
