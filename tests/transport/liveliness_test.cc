// A peer in another process stops (SIGSTOP), resumes (SIGCONT) and exits
// (SIGTERM); the reader reports the robot lost, then back, then unmatched.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <string>

#include "dds_test_util.h"

extern char** environ;

namespace umbra::transport {
namespace {

using test_util::Collector;
using test_util::kDeadline;
using test_util::LocalOptions;
using ::testing::ElementsAre;

constexpr int kDomain = 50;
constexpr int kRobot = 9;

// A child process, killed (and reaped) if the test leaves early.
class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~ChildProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  bool Signal(int signal) const { return pid_ > 0 && kill(pid_, signal) == 0; }
  // Waits for the child to exit; returns its exit status (or -1).
  int Wait() {
    int status = 0;
    if (pid_ <= 0 || waitpid(pid_, &status, 0) != pid_) return -1;
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

TEST(Liveliness, StoppedPeerIsLostThenBackThenUnmatched) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 0);  // inherited by the child
  Participant observer(LocalOptions(kDomain, "observer"));
  Collector<msg::IdClaim> states;
  auto reader = observer.CreateReader<msg::IdClaim>(states.callbacks());

  ChildProcess peer({UMBRA_TRANSPORT_PEER, std::to_string(kDomain), std::to_string(kRobot)});
  ASSERT_GT(peer.pid(), 0) << "cannot start " << UMBRA_TRANSPORT_PEER;
  ASSERT_TRUE(states.WaitUntil([](const auto& c) { return !c.samples().empty(); }));
  EXPECT_EQ(states.SamplesCopy().front().id.value(), kRobot);

  // Frozen: the participant stops asserting liveliness; about one lease later
  // the reader reports robot 9 lost.
  ASSERT_TRUE(peer.Signal(SIGSTOP));
  const auto stopped = std::chrono::steady_clock::now();
  ASSERT_TRUE(states.WaitUntil([](const auto& c) { return !c.losses().empty(); }));
  const double lost_after_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  std::vector<WriterLoss> losses = states.LossesCopy();
  ASSERT_EQ(losses.size(), 1u);
  EXPECT_EQ(losses[0].reason, LossReason::kLivelinessLost);
  EXPECT_THAT(losses[0].ids, ElementsAre(RobotId(kRobot)));
  // Not before the lease (1 s) could have run out; how soon after is a
  // measurement, bounded here only by WaitUntil's deadline.
  EXPECT_GT(lost_after_s, 0.3);

  // Thawed: it sends again.
  const std::size_t before = states.SamplesCopy().size();
  ASSERT_TRUE(peer.Signal(SIGCONT));
  ASSERT_TRUE(states.WaitUntil([&](const auto& c) { return c.samples().size() > before + 2; }));

  // Stopped for good, cleanly: unmatched, reported once more.
  ASSERT_TRUE(peer.Signal(SIGTERM));
  EXPECT_EQ(peer.Wait(), 0);
  ASSERT_TRUE(states.WaitUntil([](const auto& c) { return c.losses().size() >= 2; }));
  losses = states.LossesCopy();
  ASSERT_EQ(losses.size(), 2u);
  EXPECT_EQ(losses[1].reason, LossReason::kUnmatched);
  EXPECT_THAT(losses[1].ids, ElementsAre(RobotId(kRobot)));
  EXPECT_TRUE(reader->WaitForWriters(0, kDeadline));
}

}  // namespace
}  // namespace umbra::transport
