// Two participants in one process exchange samples over the loopback profile.
// Every test uses its own DDS domain (40-59) so that parallel runs never meet.
#include <dirent.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <thread>

#include "dds_test_util.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/participant.h"

namespace umbra::transport {
namespace {

using test_util::Collector;
using test_util::kDeadline;
using test_util::LocalOptions;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// How long one write waits for its sample before the test writes again. Best
// effort samples sent while discovery is still completing can be lost.
constexpr std::chrono::milliseconds kRetry{200};

msg::Pose MakePose(std::int32_t id, double x, double y, std::uint64_t seq) {
  msg::Pose pose;
  pose.id(id);
  pose.x(x);
  pose.y(y);
  pose.seq(seq);
  pose.stamp_ns(NowNs());
  return pose;
}

msg::AgentState MakeState(std::int32_t id, double x, double y, std::uint64_t seq) {
  msg::AgentState state;
  state.id(id);
  state.x(x);
  state.y(y);
  state.seq(seq);
  state.stamp_ns(NowNs());
  return state;
}

// Writes `make()` until `done` holds, waiting kRetry between writes.
template <class Msg, class Make, class Done>
bool WriteUntil(Writer<Msg>& writer, Collector<Msg>& collector, Make make, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < deadline) {
    EXPECT_TRUE(writer.Write(make()));
    if (collector.WaitUntil(done, kRetry)) return true;
  }
  return false;
}

// Polls state that no callback reports until `condition` holds, for at most kDeadline.
bool Eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

TEST(PubSub, PoseReachesAReaderInAnotherParticipant) {
  Participant a(LocalOptions(41, "writer"));
  Participant b(LocalOptions(41, "reader"));
  EXPECT_NE(a.guid(), b.guid());
  Collector<msg::Pose> poses;
  auto reader = b.CreateReader<msg::Pose>(poses.callbacks());
  auto writer = a.CreateWriter<msg::Pose>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  ASSERT_TRUE(reader->WaitForWriters(1, kDeadline));

  std::uint64_t seq = 0;
  ASSERT_TRUE(WriteUntil(
      *writer, poses, [&] { return MakePose(3, 1.25, -2.5, ++seq); },
      [](const auto& c) { return !c.samples().empty(); }));
  const PoseSample got = poses.SamplesCopy().front();
  EXPECT_EQ(got.id, RobotId(3));
  EXPECT_EQ(got.position_m, Vec2(1.25, -2.5));
  EXPECT_GE(got.seq, 1u);
  EXPECT_FALSE(poses.metas().front().writer_guid.empty());
  EXPECT_GT(poses.metas().front().source_stamp_ns, 0);
}

TEST(PubSub, EveryRobotOfOneWriterArrives) {
  // More keys than Fast DDS's default max_instances (10).
  constexpr int kRobots = 40;
  Participant a(LocalOptions(42, "sim"));
  Participant b(LocalOptions(42, "agent"));
  Collector<msg::Pose> poses;
  auto reader = b.CreateReader<msg::Pose>(poses.callbacks());
  auto writer = a.CreateWriter<msg::Pose>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  ASSERT_TRUE(reader->WaitForWriters(1, kDeadline));

  const auto all_seen = [](const Collector<msg::Pose>& c) {
    std::set<std::int32_t> ids;
    for (const PoseSample& p : c.samples()) ids.insert(p.id.value());
    return ids.size() == kRobots;
  };
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  bool seen = false;
  for (std::uint64_t seq = 1; !seen && std::chrono::steady_clock::now() < deadline; ++seq) {
    for (int id = 1; id <= kRobots; ++id) ASSERT_TRUE(writer->Write(MakePose(id, id, 0, seq)));
    seen = poses.WaitUntil(all_seen, kRetry);
  }
  EXPECT_TRUE(seen);
}

TEST(PubSub, InvalidSamplesAreRejectedNotDelivered) {
  Participant a(LocalOptions(43, "writer"));
  Participant b(LocalOptions(43, "reader"));
  Collector<msg::Pose> poses;
  auto reader = b.CreateReader<msg::Pose>(poses.callbacks());
  auto writer = a.CreateWriter<msg::Pose>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  ASSERT_TRUE(reader->WaitForWriters(1, kDeadline));
  ASSERT_TRUE(WriteUntil(
      *writer, poses, [] { return MakePose(2, std::nan(""), 0, 1); },
      [](const auto& c) { return !c.rejected().empty(); }));
  EXPECT_THAT(poses.rejected().front(), HasSubstr("Pose.x = nan"));
  EXPECT_TRUE(poses.SamplesCopy().empty());
}

// A valid mission large enough to be fragmented (> 64 KiB): a 400-gon and
// 2500 robots on a grid.
Scenario LargeScenario() {
  Scenario s;
  s.name = "large";
  std::vector<Vec2> ring;
  for (int k = 0; k < 400; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 400.0;
    ring.emplace_back(100.0 * std::cos(a), 100.0 * std::sin(a));
  }
  s.region = ConvexPolygon::FromVertices(ring);
  GaussianComponent c;
  c.covariance << 100.0, 0.0, 0.0, 100.0;
  s.interest.components = {c};
  int id = 0;
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) {
      s.robots.push_back(RobotSpec{RobotId(++id), Vec2(-49.0 + 2 * i, -49.0 + 2 * j), {}, {}});
    }
  }
  s.Validate();
  return s;
}

TEST(PubSub, LateJoinerGetsTheMissionWrittenBeforeItExisted) {
  const Scenario scenario = LargeScenario();
  Participant supervisor(LocalOptions(44, "supervisor"));
  auto writer = supervisor.CreateWriter<msg::Mission>();
  ASSERT_TRUE(writer->Write(ToMessage(scenario, 1)));
  ASSERT_TRUE(writer->Write(ToMessage(scenario, 2)));  // KEEP_LAST 1: only this one is kept

  Participant agent(LocalOptions(44, "late agent"));
  Collector<msg::Mission> missions;
  auto reader = agent.CreateReader<msg::Mission>(missions.callbacks());
  ASSERT_TRUE(missions.WaitUntil([](const auto& c) { return !c.samples().empty(); }));
  const std::vector<MissionSample> got = missions.SamplesCopy();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].version, 2u);
  const Scenario& received = got[0].scenario;
  EXPECT_EQ(received.robots.size(), 2500u);
  EXPECT_EQ(received.region.size(), 400u);
  EXPECT_EQ(received.robots.back().start, scenario.robots.back().start);
}

TEST(PubSub, DestroyedWriterIsReportedUnmatchedWithItsRobots) {
  Participant observer(LocalOptions(45, "observer"));
  Collector<msg::AgentState> states;
  auto reader = observer.CreateReader<msg::AgentState>(states.callbacks());
  {
    Participant agent(LocalOptions(45, "agent 5"));
    auto writer = agent.CreateWriter<msg::AgentState>();
    ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
    // Best effort, like the agents' periodic states: write until one arrives.
    std::uint64_t seq = 0;
    ASSERT_TRUE(WriteUntil(
        *writer, states, [&] { return MakeState(5, 1, 1, ++seq); },
        [](const auto& c) { return !c.samples().empty(); }));
    EXPECT_TRUE(states.LossesCopy().empty());
  }
  ASSERT_TRUE(states.WaitUntil([](const auto& c) { return !c.losses().empty(); }));
  const std::vector<WriterLoss> losses = states.LossesCopy();
  ASSERT_EQ(losses.size(), 1u);
  EXPECT_EQ(losses[0].reason, LossReason::kUnmatched);
  EXPECT_THAT(losses[0].ids, ElementsAre(RobotId(5)));
  EXPECT_EQ(losses[0].writer_guid, states.metas().front().writer_guid);
  EXPECT_EQ(reader->matched_writers(), 0u);
}

// Writes states of robot 2 (outside the box) and robot 1 (inside) and moves
// the box onto robot 2, with the filter expression given.
void CheckBoxFilter(int domain, const std::string& expression) {
  Participant a(LocalOptions(domain, "agents"));
  Participant b(LocalOptions(domain, "neighbour"));
  const ContentFilter box{expression, {"0", "10", "0", "10"}};
  Collector<msg::AgentState> states;
  auto reader = b.CreateReader<msg::AgentState>(states.callbacks(), &box);
  auto writer = a.CreateWriter<msg::AgentState>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));

  // Best effort, in order on one socket: robot 2 (outside) and robot 1
  // (inside) are written in pairs until robot 1 arrives; robot 2 never may.
  std::uint64_t pair = 0;
  ASSERT_TRUE(WriteUntil(
      *writer, states,
      [&] {
        writer->Write(MakeState(2, 20, 5, ++pair));
        return MakeState(1, 5, 5, pair);
      },
      [](const auto& c) { return !c.samples().empty(); }));
  std::vector<AgentStateSample> got = states.SamplesCopy();
  ASSERT_FALSE(got.empty());
  EXPECT_TRUE(
      std::all_of(got.begin(), got.end(), [](const auto& s) { return s.id == RobotId(1); }));

  // Move the box onto robot 2. The writer may filter with the old box until
  // discovery tells it otherwise, so write until the new box lets robot 2 in.
  reader->SetFilterParameters({"10", "30", "0", "10"});
  std::uint64_t seq = 1;
  ASSERT_TRUE(WriteUntil(
      *writer, states, [&] { return MakeState(2, 20, 5, ++seq); },
      [](const auto& c) { return c.samples().back().id == RobotId(2); }));
}

TEST(PubSub, SqlContentFilterDeliversOnlyStatesInsideTheBox) {
  CheckBoxFilter(46, "x > %0 AND x < %1 AND y > %2 AND y < %3");
}

TEST(PubSub, UmbraBoxFilterDeliversOnlyStatesInsideTheBox) {
  CheckBoxFilter(51, kBoxFilterExpression);
}

// The agents move their box every few steps while states keep arriving; a
// DDS-SQL filter re-parameterised that way crashed an agent (Fast DDS 2.9
// replaces it in place, unguarded). Umbra's filter class must survive it.
TEST(PubSub, UmbraBoxFilterMovesWhileStatesArrive) {
  Participant a(LocalOptions(52, "agents"));
  Participant b(LocalOptions(52, "neighbour"));
  const ContentFilter box{kBoxFilterExpression, {"0", "10", "0", "10"}};
  Collector<msg::AgentState> states;
  auto reader = b.CreateReader<msg::AgentState>(states.callbacks(), &box);
  auto writer = a.CreateWriter<msg::AgentState>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  std::atomic<bool> done{false};
  std::thread flood([&] {
    for (std::uint64_t seq = 1; !done; ++seq) writer->Write(MakeState(1, 5, 5, seq));
  });
  for (int i = 0; i < 300; ++i) {
    const std::string hi = std::to_string(10 + i % 5);
    reader->SetFilterParameters({"0", hi, "0", hi});
  }
  // Still delivering after the moves.
  const std::size_t before = states.SamplesCopy().size();
  EXPECT_TRUE(states.WaitUntil([&](const auto& c) { return c.samples().size() > before + 10; }));
  done = true;
  flood.join();
}

// Spatial partitions (agent/spatial_partitions.h): a reader of tile "b" does
// not hear a writer in tile "a" until the writer moves to "b"; a reader
// without partitions hears it wherever it is; and a reader that moves to "a"
// hears it again. The box filter keeps working across the moves.
TEST(PubSub, PartitionsSelectWritersAndMoveAtRunTime) {
  Participant a(LocalOptions(53, "agent"));
  Participant b(LocalOptions(53, "neighbour"));
  Participant c(LocalOptions(53, "monitor"));
  const ContentFilter box{kBoxFilterExpression, {"0", "10", "0", "10"}};
  Collector<msg::AgentState> near;
  Collector<msg::AgentState> all;
  auto tile_reader = b.CreateReader<msg::AgentState>(near.callbacks(), &box, {"", "tile_b"});
  auto monitor = c.CreateReader<msg::AgentState>(all.callbacks());
  auto writer = a.CreateWriter<msg::AgentState>({"tile_a"});
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  ASSERT_TRUE(monitor->WaitForWriters(1, kDeadline));
  // Robot 1 in tile a: the monitor hears it, the tile-b reader must not.
  std::uint64_t seq = 0;
  ASSERT_TRUE(WriteUntil(
      *writer, all, [&] { return MakeState(1, 5, 5, ++seq); },
      [](const auto& got) { return got.samples().size() >= 3; }));
  EXPECT_EQ(tile_reader->matched_writers(), 0u);
  EXPECT_TRUE(near.SamplesCopy().empty());

  writer->SetPartitions({"tile_b"});
  ASSERT_TRUE(tile_reader->WaitForWriters(1, kDeadline));
  ASSERT_TRUE(WriteUntil(
      *writer, near, [&] { return MakeState(1, 5, 5, ++seq); },
      [](const auto& got) { return !got.samples().empty(); }));
  const std::size_t monitor_before = all.SamplesCopy().size();
  EXPECT_TRUE(WriteUntil(
      *writer, all, [&] { return MakeState(1, 5, 5, ++seq); },
      [&](const auto& got) { return got.samples().size() > monitor_before; }))
      << "the monitor lost the writer when it changed partition";

  // The reader leaves tile b for a wildcard of a tiles; the writer goes back.
  tile_reader->SetPartitions({"", "tile_?"});
  writer->SetPartitions({"tile_a"});
  const std::size_t near_before = near.SamplesCopy().size();
  ASSERT_TRUE(WriteUntil(
      *writer, near, [&] { return MakeState(1, 5, 5, ++seq); },
      [&](const auto& got) { return got.samples().size() > near_before; }));
  tile_reader->SetPartitions({"", "tile_b"});
  ASSERT_TRUE(near.WaitUntil([](const auto& got) { return !got.losses().empty(); }))
      << "a reader that left the writer's partition still matches it";
  EXPECT_EQ(near.LossesCopy().back().reason, LossReason::kUnmatched);
  EXPECT_THAT(near.LossesCopy().back().ids, ElementsAre(RobotId(1)));
  EXPECT_EQ(tile_reader->matched_writers(), 0u);
}

// A reader that changes its partitions must judge a writer by the partition
// the writer is in now, not by the one it was discovered in.
TEST(PubSub, AReaderThatMovesJudgesAMovedWriterByItsCurrentPartition) {
  Participant a(LocalOptions(55, "agent"));
  Participant b(LocalOptions(55, "neighbour"));
  const ContentFilter box{kBoxFilterExpression, {"0", "10", "0", "10"}};
  Collector<msg::AgentState> near;
  auto reader = b.CreateReader<msg::AgentState>(near.callbacks(), &box, {"tile_2"});
  auto writer = a.CreateWriter<msg::AgentState>({"tile_1"});
  writer->SetPartitions({"tile_2"});
  ASSERT_TRUE(reader->WaitForWriters(1, kDeadline));
  std::uint64_t seq = 0;
  ASSERT_TRUE(WriteUntil(
      *writer, near, [&] { return MakeState(1, 5, 5, ++seq); },
      [](const auto& got) { return !got.samples().empty(); }));
  reader->SetPartitions({"tile_2", "tile_3"});
  const std::size_t before = near.SamplesCopy().size();
  ASSERT_TRUE(WriteUntil(
      *writer, near, [&] { return MakeState(1, 5, 5, ++seq); },
      [&](const auto& got) { return got.samples().size() > before + 3; }));
  EXPECT_TRUE(near.LossesCopy().empty()) << "the reader unmatched a writer still in its partitions";
}

// A participant's discovery knows which partitions each remote writer is in
// (what its matching uses, agent/agent_core.h): it follows the writer's moves
// and forgets the writer with it.
TEST(PubSub, RemoteWriterPartitionsFollowTheWriter) {
  Participant a(LocalOptions(56, "agent"));
  Participant b(LocalOptions(56, "neighbour"));
  Collector<msg::AgentState> all;
  auto reader = b.CreateReader<msg::AgentState>(all.callbacks());
  auto writer = a.CreateWriter<msg::AgentState>({"tile_1"});
  std::uint64_t seq = 0;
  ASSERT_TRUE(WriteUntil(
      *writer, all, [&] { return MakeState(1, 5, 5, ++seq); },
      [](const auto& got) { return !got.samples().empty(); }));
  const std::string guid = all.MetasCopy().front().writer_guid;
  EXPECT_EQ(b.RemoteWriterPartitions(guid), Partitions{"tile_1"});
  EXPECT_EQ(b.RemoteWriterPartitions("01.02.03.04.05.06.07.08.09.0a.0b.0c|0.0.1.2"), std::nullopt);
  writer->SetPartitions({"tile_2", "tile_1"});
  EXPECT_TRUE(WriteUntil(
      *writer, all, [&] { return MakeState(1, 5, 5, ++seq); },
      [&](const auto&) {
        return b.RemoteWriterPartitions(guid) == Partitions{"tile_2", "tile_1"};
      }))
      << "discovery did not follow the writer's move";
  writer.reset();
  EXPECT_TRUE(Eventually([&] { return !b.RemoteWriterPartitions(guid).has_value(); }))
      << "a deleted writer is still known";
}

TEST(PubSub, EndpointsWithoutPartitionsRefuseToMove) {
  Participant a(LocalOptions(54, "plain"));
  Collector<msg::AgentState> states;
  auto reader = a.CreateReader<msg::AgentState>(states.callbacks());
  auto writer = a.CreateWriter<msg::AgentState>();
  EXPECT_THROW(reader->SetPartitions({"tile"}), std::logic_error);
  EXPECT_THROW(writer->SetPartitions({"tile"}), std::logic_error);
}

TEST(PubSub, MalformedFilterThrows) {
  Participant a(LocalOptions(47, "filter"));
  const ContentFilter bad{"x >>> %0", {"1"}};
  Collector<msg::AgentState> states;
  try {
    a.CreateReader<msg::AgentState>(states.callbacks(), &bad);
    FAIL() << "a malformed filter was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("content filtered topic"));
    EXPECT_THAT(e.what(), HasSubstr("x >>> %0"));
  }
  Collector<msg::Pose> poses;
  auto plain = a.CreateReader<msg::Pose>(poses.callbacks());
  EXPECT_THROW(plain->SetFilterParameters({"1"}), std::logic_error);
}

TEST(PubSub, SupervisorCommandsArriveInOrder) {
  Participant supervisor(LocalOptions(48, "supervisor"));
  Participant agent(LocalOptions(48, "agent"));
  Collector<msg::SupervisorCommand> commands;
  auto reader = agent.CreateReader<msg::SupervisorCommand>(commands.callbacks());
  auto writer = supervisor.CreateWriter<msg::SupervisorCommand>();
  ASSERT_TRUE(writer->WaitForReaders(1, kDeadline));
  ASSERT_TRUE(reader->WaitForWriters(1, kDeadline));
  const msg::CommandKind kinds[] = {msg::COMMAND_START, msg::COMMAND_PAUSE, msg::COMMAND_RESUME,
                                    msg::COMMAND_STOP, msg::COMMAND_SHUTDOWN};
  std::uint64_t seq = 0;
  for (const msg::CommandKind kind : kinds) {
    msg::SupervisorCommand command;
    command.kind(kind);
    command.target_id(0);
    command.seq(++seq);
    command.stamp_ns(NowNs());
    ASSERT_TRUE(writer->Write(command));
  }
  ASSERT_TRUE(commands.WaitUntil([](const auto& c) { return c.samples().size() == 5; }));
  const std::vector<SupervisorCommandSample> got = commands.SamplesCopy();
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(static_cast<int>(got[i].kind), static_cast<int>(kinds[i]));
    EXPECT_EQ(got[i].seq, i + 1);
  }
}

// The local ends of this process's UDP sockets, as "a.b.c.d:port".
std::vector<std::string> OwnUdpSockets() {
  std::set<std::string> inodes;
  if (DIR* dir = opendir("/proc/self/fd")) {
    while (dirent* entry = readdir(dir)) {
      char target[256] = {};
      const std::string path = std::string("/proc/self/fd/") + entry->d_name;
      const ssize_t n = readlink(path.c_str(), target, sizeof(target) - 1);
      const std::string link(target, n > 0 ? static_cast<std::size_t>(n) : 0);
      if (link.rfind("socket:[", 0) == 0) inodes.insert(link.substr(8, link.size() - 9));
    }
    closedir(dir);
  }
  std::vector<std::string> out;
  std::ifstream udp("/proc/self/net/udp");
  std::string line;
  std::getline(udp, line);  // header
  while (std::getline(udp, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >>
        timeout >> inode;
    if (inodes.count(inode) == 0) continue;
    const unsigned long address = std::stoul(local.substr(0, 8), nullptr, 16);  // little endian
    const unsigned long port = std::stoul(local.substr(9), nullptr, 16);
    std::ostringstream text;
    text << (address & 0xff) << '.' << ((address >> 8) & 0xff) << '.' << ((address >> 16) & 0xff)
         << '.' << ((address >> 24) & 0xff) << ':' << port;
    out.push_back(text.str());
  }
  return out;
}

TEST(PubSub, LoopbackProfileStaysOnThisHost) {
  Participant a(LocalOptions(49, "a"));
  Participant b(LocalOptions(49, "b"));
  ASSERT_TRUE(a.WaitForPeers(1, kDeadline));
  ASSERT_TRUE(b.WaitForPeers(1, kDeadline));
  const std::vector<PeerInfo> peers = a.peers();
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(peers[0].guid, b.guid());
  EXPECT_EQ(peers[0].name, "b");
  ASSERT_FALSE(peers[0].locators.empty());
  for (const std::string& locator : peers[0].locators) {
    const bool loopback = locator.rfind("UDPv4:[127.0.0.1]:", 0) == 0;
    const bool shm = locator.rfind("SHM:", 0) == 0;
    EXPECT_TRUE(loopback || shm) << "announced locator " << locator;
  }
  // What the kernel says: every UDP socket this process opened is bound to
  // 127.0.0.1 (a wildcard bind would receive from the real interface too).
  const std::vector<std::string> sockets = OwnUdpSockets();
  EXPECT_FALSE(sockets.empty());
  for (const std::string& socket : sockets) {
    EXPECT_EQ(socket.rfind("127.0.0.1:", 0), 0u) << "UDP socket bound to " << socket;
  }
}

TEST(Participant, EndpointsMayOutliveTheParticipantObject) {
  std::unique_ptr<Writer<msg::Pose>> writer;
  std::unique_ptr<Reader<msg::Pose>> reader;
  Collector<msg::Pose> poses;
  {
    Participant a(LocalOptions(40, "short-lived"));
    writer = a.CreateWriter<msg::Pose>();
    reader = a.CreateReader<msg::Pose>(poses.callbacks());
  }
  // Same participant: the reader matches the writer that outlived `a`.
  EXPECT_TRUE(reader->WaitForWriters(1, kDeadline));
  EXPECT_TRUE(writer->Write(MakePose(1, 0, 0, 1)));
  writer.reset();
  reader.reset();
}

TEST(Participant, ResolvesItsOptions) {
  Participant p(LocalOptions(40, "resolver"));
  EXPECT_EQ(p.domain_id(), 40);
  EXPECT_EQ(p.options().profile, kLocalProfile);
  EXPECT_THAT(p.options().profiles_file, HasSubstr("umbra_profiles.xml"));
  EXPECT_FALSE(p.guid().empty());
}

TEST(Participant, ThrowsForAnUnknownProfile) {
  ParticipantOptions options = LocalOptions(40, "nobody");
  options.profile = "no_such_profile";
  try {
    Participant p(options);
    FAIL() << "an unknown profile was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no participant profile 'no_such_profile'"));
  }
}

TEST(Participant, ThrowsForInvalidOptions) {
  ParticipantOptions options = LocalOptions(400, "nobody");
  EXPECT_THROW(Participant p(options), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::transport
