// DDS Security through real processes (domains 131-133, 135-137): `umbra keys` outputs
// that OpenSSL accepts, a secure team that converges where simulate ends and
// ignores an uncredentialed outsider, and identities that must be refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <atomic>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime_support.h"
#include "umbra/core/simulation.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/participant.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

struct Ran {
  int status = -1;
  std::string log;
};

// Runs argv to its end (at most `deadline`), its output in DIR/LOG.
Ran RunToEnd(const std::vector<std::string>& argv, const fs::path& log,
             std::chrono::seconds deadline = 60s) {
  supervisor::ChildProcess child(argv, log);
  const std::optional<int> status = child.WaitFor(deadline);
  return {status.value_or(-1), Slurp(log)};
}

Ran Umbra(std::vector<std::string> args, const fs::path& log, std::chrono::seconds deadline = 60s) {
  args.insert(args.begin(), (BinDir() / "umbra").string());
  return RunToEnd(args, log, deadline);
}

std::vector<std::string> Dds(int domain, std::vector<std::string> args) {
  for (const std::string& a : DdsArgs(domain)) args.push_back(a);
  return args;
}

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    keys_ = dir_ / "keys";
    ASSERT_EQ(Umbra({"keys", "init", keys_.string()}, dir_ / "init.log").status, 0);
    ASSERT_EQ(Umbra({"keys", "issue", keys_.string(), "--robots", "1-2", "--supervisor", "--bridge",
                     "--monitor"},
                    dir_ / "issue.log")
                  .status,
              0);
  }
  fs::path Identity(const std::string& name) const { return keys_ / "identities" / name; }
  fs::path Public(const std::string& file) const { return keys_ / "public" / file; }

  fs::path dir_, keys_;
};

TEST_F(Security, KeysOutputsVerifyWithOpenssl) {
  const fs::path ca = Public("ca.cert.pem");
  EXPECT_EQ(
      RunToEnd({"/usr/bin/openssl", "verify", "-CAfile", ca.string(), "-crl_check", "-CRLfile",
                Public("crl.pem").string(), Identity("robot-1/cert.pem").string()},
               dir_ / "verify.log")
          .status,
      0);
  for (const fs::path& signed_doc :
       {Public("governance.p7s"), Identity("robot-1/permissions.p7s")}) {
    const Ran smime = RunToEnd({"/usr/bin/openssl", "smime", "-verify", "-in", signed_doc.string(),
                                "-CAfile", ca.string(), "-out", (dir_ / "content.xml").string()},
                               dir_ / "smime.log");
    EXPECT_EQ(smime.status, 0) << smime.log;
  }
  EXPECT_THAT(Slurp(dir_ / "content.xml"),
              ::testing::HasSubstr("<subject_name>CN=robot-1,O=Umbra</subject_name>"));
  struct stat key {};
  ASSERT_EQ(::stat(Identity("robot-1/key.pem").c_str(), &key), 0);
  EXPECT_EQ(key.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat((keys_ / "private/ca.key.pem").c_str(), &key), 0);
  EXPECT_EQ(key.st_mode & 0777, 0600u);
  // An export carries no CA key, and checks as the keystore does.
  ASSERT_EQ(Umbra({"keys", "export", keys_.string(), "robot-2", (dir_ / "bundle").string()},
                  dir_ / "export.log")
                .status,
            0);
  EXPECT_FALSE(fs::exists(dir_ / "bundle/private"));
  EXPECT_EQ(
      Umbra({"keys", "check", (dir_ / "bundle").string(), "robot-2"}, dir_ / "check-bundle.log")
          .status,
      0);
}

TEST_F(Security, FaultyIdentitiesAreRefusedNamingTheFile) {
  // Tampered grant: robot-1 gives itself the supervisor's topics.
  const fs::path grant = Identity("robot-1/permissions.p7s");
  std::string text = Slurp(grant);
  const std::size_t at = text.find("<topic>umbra_agent_state</topic>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 32, "<topic>umbra_mission____</topic>");
  std::ofstream(grant) << text;
  Ran check = Umbra({"keys", "check", keys_.string(), "robot-1"}, dir_ / "tampered.log");
  EXPECT_EQ(check.status, 2);
  EXPECT_THAT(check.log, ::testing::HasSubstr("robot-1/permissions.p7s"));

  // Revoked: the CRL refuses it, and so does an agent started with it.
  ASSERT_EQ(Umbra({"keys", "revoke", keys_.string(), "robot-2"}, dir_ / "revoke.log").status, 0);
  check = Umbra({"keys", "check", keys_.string(), "robot-2"}, dir_ / "revoked.log");
  EXPECT_EQ(check.status, 2);
  EXPECT_THAT(check.log, ::testing::HasSubstr("revoked"));
  const Ran agent = RunToEnd(
      Dds(131, {(BinDir() / "umbra-agent").string(), "--id", "2", "--secure", keys_.string()}),
      dir_ / "agent-revoked.log");
  EXPECT_EQ(agent.status, 2);
  EXPECT_THAT(agent.log, ::testing::HasSubstr("revoked"));

  // Same name from another CA.
  const fs::path other = dir_ / "other";
  ASSERT_EQ(Umbra({"keys", "init", other.string()}, dir_ / "init-other.log").status, 0);
  ASSERT_EQ(Umbra({"keys", "issue", other.string(), "--bridge"}, dir_ / "issue-other.log").status,
            0);
  fs::copy(other / "identities/bridge", Identity("bridge"),
           fs::copy_options::overwrite_existing | fs::copy_options::recursive);
  check = Umbra({"keys", "check", keys_.string(), "bridge"}, dir_ / "foreign.log");
  EXPECT_EQ(check.status, 2);
  EXPECT_THAT(check.log, ::testing::HasSubstr("bridge/cert.pem: does not verify against the CA"));

  // A launch whose identities would expire during the run, or do not exist.
  Scenario long_mission = LoadScenario(SourceDir() / "scenarios/two-robots.yaml");
  long_mission.controller.max_time_s = 2 * 365 * 86400.0;
  std::ofstream(dir_ / "long.yaml") << ScenarioToYaml(long_mission);
  fs::remove_all(Identity("robot-1"));
  const Ran launch =
      Umbra(Dds(131, {"launch", (dir_ / "long.yaml").string(), "--out", (dir_ / "run").string(),
                      "--secure", keys_.string(), "--quiet"}),
            dir_ / "launch.log");
  EXPECT_EQ(launch.status, 2);
  EXPECT_THAT(launch.log, ::testing::HasSubstr("robot-1: " + Identity("robot-1/cert.pem").string() +
                                               ": missing"));
  EXPECT_THAT(launch.log, ::testing::HasSubstr("supervisor: "));
  EXPECT_THAT(launch.log, ::testing::HasSubstr("within the"));
}

transport::ParticipantOptions As(const fs::path& keys, security::IdentityName identity,
                                 int domain) {
  transport::ParticipantOptions options;
  options.domain_id = domain;
  options.name = "test-" + identity.ToString();
  options.profile = "umbra_local";
  options.profiles_file = ProfilesFile();
  options.secure_dir = keys;
  options.identity = identity;
  return options;
}

TEST_F(Security, EachRoleWritesOnlyItsOwnTopics) {
  transport::Participant robot(As(keys_, {security::Role::kRobot, 1}, 133));
  EXPECT_THROW(robot.CreateWriter<msg::Mission>(), std::runtime_error);
  EXPECT_THROW(robot.CreateWriter<msg::SupervisorCommand>(), std::runtime_error);
  EXPECT_THROW(robot.CreateWriter<msg::Pose>(), std::runtime_error);
  EXPECT_NE(robot.CreateWriter<msg::AgentState>(), nullptr);
  transport::Participant monitor(As(keys_, {security::Role::kMonitor, 0}, 133));
  EXPECT_THROW(monitor.CreateWriter<msg::AgentState>(), std::runtime_error);
  EXPECT_THROW(monitor.CreateWriter<msg::SupervisorCommand>(), std::runtime_error);
  transport::Participant bridge(As(keys_, {security::Role::kBridge, 0}, 133));
  EXPECT_THROW(bridge.CreateWriter<msg::VelocityCommand>(), std::runtime_error);
  EXPECT_NE(bridge.CreateWriter<msg::Pose>(), nullptr);
}

// What a reader heard, per robot id, and which writers' samples it dropped, why.
template <class Msg>
struct Heard {
  std::mutex mutex;
  std::map<std::uint32_t, int> delivered;
  std::vector<std::string> rejected;
  std::map<std::string, int> rejected_by_writer;

  transport::ReaderCallbacks<Msg> Callbacks() {
    transport::ReaderCallbacks<Msg> callbacks;
    callbacks.on_data = [this](const transport::SampleOf<Msg>& sample,
                               const transport::SampleMeta&) {
      std::lock_guard lock(mutex);
      ++delivered[sample.id.value()];
    };
    callbacks.on_rejected = [this](const std::string& why, const transport::SampleMeta& meta) {
      std::lock_guard lock(mutex);
      rejected.push_back(why);
      ++rejected_by_writer[meta.writer_guid];
    };
    return callbacks;
  }
  int Of(std::uint32_t id) {
    std::lock_guard lock(mutex);
    return delivered[id];
  }
  std::vector<std::string> Rejected() {
    std::lock_guard lock(mutex);
    return rejected;
  }
  std::map<std::string, int> RejectedByWriter() {
    std::lock_guard lock(mutex);
    return rejected_by_writer;
  }
};

msg::AgentState StateOf(std::uint32_t id) {
  msg::AgentState state;
  state.id(id);
  state.stamp_ns(transport::NowNs());
  return state;
}

msg::VelocityCommand CommandOf(std::uint32_t id) {
  msg::VelocityCommand command;
  command.id(id);
  command.vx(0.5);
  command.stamp_ns(transport::NowNs());
  return command;
}

// Robot 2 holds a valid credential and uses it to speak for robot 1: access
// control refuses it robot 1's identity partition, and readers drop what it
// writes in robot 1's name, naming the writer's robot; its own samples, and
// robot 1's, get through (domain 135).
TEST_F(Security, ARobotSpeaksOnlyForItself) {
  transport::Participant robot1(As(keys_, {security::Role::kRobot, 1}, 135));
  transport::Participant robot2(As(keys_, {security::Role::kRobot, 2}, 135));
  transport::Participant bridge(As(keys_, {security::Role::kBridge, 0}, 135));
  EXPECT_THROW(robot2.CreateWriter<msg::AgentState>({security::IdentityPartition(1)}),
               std::runtime_error);
  Heard<msg::AgentState> states;
  Heard<msg::VelocityCommand> commands;
  const auto state_reader = robot1.CreateReader<msg::AgentState>(states.Callbacks());
  const auto command_reader = bridge.CreateReader<msg::VelocityCommand>(commands.Callbacks());
  const auto forged_state = robot2.CreateWriter<msg::AgentState>();
  const auto own_command = robot1.CreateWriter<msg::VelocityCommand>();
  const auto forged_command = robot2.CreateWriter<msg::VelocityCommand>();
  // Best effort: write until robot 2's own samples and robot 1's have come
  // through (each round also forges robot 1's).
  const bool through = WaitUntil(
      [&] {
        forged_state->Write(StateOf(1));
        forged_state->Write(StateOf(2));
        forged_command->Write(CommandOf(1));
        forged_command->Write(CommandOf(2));
        own_command->Write(CommandOf(1));
        return states.Of(2) >= 5 && commands.Of(2) >= 5 && commands.Of(1) >= 5;
      },
      60s);
  ASSERT_TRUE(through) << "robot 2's own samples did not arrive";
  // A writer moved into robot 1's identity partition after discovery stays
  // matched (Fast DDS 2.9 only logs it), but keeps the identity it was
  // discovered with.
  const auto moved = robot2.CreateWriter<msg::AgentState>({"umbra_tile_1_1"});
  std::string moved_guid;
  ASSERT_TRUE(WaitUntil(
      [&] {
        moved->Write(StateOf(1));
        for (const auto& [guid, count] : states.RejectedByWriter()) {
          if (robot1.RemoteWriterPartitions(guid) ==
              transport::Partitions{"umbra_tile_1_1", security::IdentityPartition(2)}) {
            moved_guid = guid;
          }
        }
        return !moved_guid.empty();
      },
      60s));
  moved->SetPartitions({security::IdentityPartition(1)});
  ASSERT_TRUE(WaitUntil(
      [&] {
        const std::optional<transport::Partitions> now = robot1.RemoteWriterPartitions(moved_guid);
        return now && now->front() == security::IdentityPartition(1);
      },
      60s))
      << "robot 1 never heard of the move";
  const int before = states.RejectedByWriter()[moved_guid];
  ASSERT_TRUE(WaitUntil(
      [&] {
        moved->Write(StateOf(1));
        return states.RejectedByWriter()[moved_guid] >= before + 5;
      },
      60s));
  // Robot 1 never hears a state in its own name.
  EXPECT_EQ(states.Of(1), 0);
  EXPECT_THAT(states.Rejected(),
              ::testing::Contains(::testing::HasSubstr("a sample of robot 1 from writer")));
  EXPECT_THAT(states.Rejected(), ::testing::Each(::testing::HasSubstr("of robot-2")));
  // Commands for robot 1: only robot 1's get through.
  const std::vector<std::string> dropped = commands.Rejected();
  EXPECT_THAT(dropped,
              ::testing::Contains(::testing::HasSubstr("a sample of robot 1 from writer")));
  EXPECT_THAT(dropped, ::testing::Each(::testing::HasSubstr("of robot-2")));
}

// Split CAs (`umbra keys init --split-ca`): Fast DDS authenticates with the
// identity CA and checks governance and grants against the permissions CA.
// Each CA's signatures verify with OpenSSL against it and not the other; a
// bundle's robots talk and the roles hold (domain 137).
TEST(SecuritySplitCa, IdentitiesAndPermissionsFromTwoCasWork) {
  const fs::path dir = TestDir("split-ca");
  const fs::path keys = dir / "keys";
  ASSERT_EQ(Umbra({"keys", "init", keys.string(), "--split-ca"}, dir / "init.log").status, 0);
  ASSERT_EQ(Umbra({"keys", "issue", keys.string(), "--robots", "1-2"}, dir / "issue.log").status,
            0);
  const fs::path identity_ca = keys / "public/ca.cert.pem";
  const fs::path permissions_ca = keys / "public/permissions-ca.cert.pem";
  const fs::path grant = keys / "identities/robot-1/permissions.p7s";
  const auto smime = [&](const fs::path& ca) {
    return RunToEnd({"/usr/bin/openssl", "smime", "-verify", "-in", grant.string(), "-CAfile",
                     ca.string(), "-out", (dir / "grant.xml").string()},
                    dir / "smime.log")
        .status;
  };
  EXPECT_EQ(smime(permissions_ca), 0);
  EXPECT_NE(smime(identity_ca), 0) << "the identity CA signed a grant";
  const auto verify = [&](const fs::path& ca) {
    return RunToEnd({"/usr/bin/openssl", "verify", "-CAfile", ca.string(),
                     (keys / "identities/robot-1/cert.pem").string()},
                    dir / "verify.log")
        .status;
  };
  EXPECT_EQ(verify(identity_ca), 0);
  EXPECT_NE(verify(permissions_ca), 0) << "the permissions CA signed a certificate";
  for (const char* robot : {"robot-1", "robot-2"}) {
    ASSERT_EQ(
        Umbra({"keys", "export", keys.string(), robot, (dir / robot).string()}, dir / "export.log")
            .status,
        0);
    EXPECT_EQ(Umbra({"keys", "check", (dir / robot).string(), robot}, dir / "check.log").status, 0)
        << Slurp(dir / "check.log");
  }
  transport::Participant robot1(As(dir / "robot-1", {security::Role::kRobot, 1}, 137));
  transport::Participant robot2(As(dir / "robot-2", {security::Role::kRobot, 2}, 137));
  EXPECT_THROW(robot1.CreateWriter<msg::Mission>(), std::runtime_error);
  Heard<msg::AgentState> states;
  const auto reader = robot2.CreateReader<msg::AgentState>(states.Callbacks());
  const auto writer = robot1.CreateWriter<msg::AgentState>();
  EXPECT_TRUE(WaitUntil(
      [&] {
        writer->Write(StateOf(1));
        return states.Of(1) >= 3;
      },
      60s))
      << "robot 2 never heard robot 1 through the split CAs";
}

// An identity whose certificate has expired (issued with --valid-from in
// the past): `keys check` and umbra-agent refuse it by name, and a
// participant that uses it anyway is refused by Fast DDS (domain 136).
TEST_F(Security, AnExpiredIdentityIsRefusedByCheckByItsAgentAndByFastDds) {
  const Ran issued = Umbra({"keys", "issue", keys_.string(), "--robot", "3", "--valid-from",
                            "2020-01-01", "--days", "1"},
                           dir_ / "issue-expired.log");
  ASSERT_EQ(issued.status, 0);
  EXPECT_THAT(issued.log, ::testing::HasSubstr("already expired"));
  const Ran check = Umbra({"keys", "check", keys_.string(), "robot-3"}, dir_ / "check-expired.log");
  EXPECT_EQ(check.status, 2);
  EXPECT_THAT(check.log,
              ::testing::HasSubstr(
                  "robot-3/cert.pem: does not verify against the CA: certificate has expired"));
  const Ran agent = RunToEnd(
      Dds(136, {(BinDir() / "umbra-agent").string(), "--id", "3", "--secure", keys_.string()}),
      dir_ / "agent-expired.log");
  EXPECT_EQ(agent.status, 2);
  EXPECT_THAT(agent.log, ::testing::HasSubstr("certificate has expired"));

  // Without Umbra's check in the way, Fast DDS itself refuses to create the
  // participant (validate_local_identity): it never reaches a handshake.
  EXPECT_THROW(transport::Participant(As(keys_, {security::Role::kRobot, 3}, 136)),
               std::runtime_error);
}

TEST_F(Security, ASecureTeamConvergesAndAnOutsiderCanNeitherStopNorReadIt) {
  const Scenario scenario = LoadScenario(SourceDir() / "scenarios/two-robots.yaml");
  Simulation reference(scenario);
  while (reference.time_s() < scenario.controller.max_time_s && reference.Step()) {
  }
  ASSERT_TRUE(reference.converged());
  ASSERT_EQ(Umbra({"keys", "export", keys_.string(), "monitor", (dir_ / "monitor").string()},
                  dir_ / "export.log")
                .status,
            0);

  const fs::path run = dir_ / "run";
  supervisor::ChildProcess launch(
      Dds(132, {(BinDir() / "umbra").string(), "launch",
                (SourceDir() / "scenarios/two-robots.yaml").string(), "--out", run.string(),
                "--secure", keys_.string(), "--quiet"}),
      dir_ / "launch.log");
  ASSERT_TRUE(WaitUntil(
      [&] { return Slurp(dir_ / "launch.log").find("heard after") != std::string::npos; }, 60s))
      << Slurp(dir_ / "launch.log");
  // The monitor's identity reads the team; it may not stop it.
  const Ran status = Umbra(Dds(132, {"status", "--once", "--secure", (dir_ / "monitor").string()}),
                           dir_ / "status.log");
  EXPECT_EQ(status.status, 0) << status.log;
  const Ran monitor_stop =
      Umbra(Dds(132, {"stop", "--secure", (dir_ / "monitor").string()}), dir_ / "monitor-stop.log");
  EXPECT_EQ(monitor_stop.status, 2);
  EXPECT_THAT(monitor_stop.log, ::testing::HasSubstr("identity supervisor"));
  // No credentials: its forged mission (another region, the largest
  // version) reaches nobody, its reader gets no state, nobody answers its
  // stop, and it hears no agent.
  transport::ParticipantOptions plain = As(keys_, {security::Role::kMonitor, 0}, 132);
  plain.secure_dir.reset();
  transport::Participant outsider(plain);
  std::atomic<int> states_heard{0};
  transport::ReaderCallbacks<msg::AgentState> on_state;
  on_state.on_data = [&](const transport::AgentStateSample&, const transport::SampleMeta&) {
    ++states_heard;
  };
  const auto state_reader = outsider.CreateReader<msg::AgentState>(std::move(on_state));
  Scenario forged = scenario;
  std::vector<Vec2> half = scenario.region.vertices();
  for (Vec2& vertex : half) vertex *= 0.5;
  forged.region = ConvexPolygon::FromVertices(half);
  for (RobotSpec& robot : forged.robots) robot.start *= 0.5;
  const auto mission_writer = outsider.CreateWriter<msg::Mission>();
  ASSERT_TRUE(mission_writer->Write(
      transport::ToMessage(forged, std::numeric_limits<std::uint32_t>::max())));
  const Ran outsider_stop = Umbra(Dds(132, {"stop"}), dir_ / "outsider-stop.log");
  EXPECT_EQ(outsider_stop.status, 1);
  EXPECT_THAT(outsider_stop.log, ::testing::HasSubstr("no agent or bridge answered"));
  const Ran outsider_status = Umbra(Dds(132, {"status", "--once"}), dir_ / "outsider-status.log");
  EXPECT_EQ(outsider_status.status, 1) << outsider_status.log;

  const std::optional<int> launched = launch.WaitFor(180s);
  ASSERT_TRUE(launched.has_value());
  EXPECT_EQ(*launched, 0) << Slurp(dir_ / "launch.log");
  nlohmann::json summary;
  std::ifstream(run / "summary.json") >> summary;
  EXPECT_EQ(summary["outcome"], "converged");
  std::vector<Vec2> finals;
  for (const auto& agent : summary["agents"])
    finals.emplace_back(agent["final"][0].get<double>(), agent["final"][1].get<double>());
  EXPECT_LE(MatchedDistance(finals, reference.positions()), 1e-3 * scenario.region.Diameter());
  EXPECT_EQ(states_heard.load(), 0);
}

}  // namespace
}  // namespace umbra::testing
