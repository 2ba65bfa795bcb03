// ChildProcess (supervisor/child_process.h): a child's priority and log, and
// stopping many children together.
#include "umbra/supervisor/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace umbra::supervisor {
namespace {

// Each test's logs go to a directory of its own, removed after it.
class ChildProcessTest : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path Log(const std::string& name) const { return dir_ / name; }

  // `nice` without arguments prints the niceness it runs at.
  int NicenessOfAChild(int nice_increment) const {
    const std::filesystem::path log = Log("nice" + std::to_string(nice_increment) + ".log");
    ChildProcess child({"/usr/bin/nice"}, log, "", nice_increment);
    EXPECT_EQ(child.WaitFor(std::chrono::seconds(10)), 0);
    std::ifstream in(log);
    int niceness = -100;
    in >> niceness;
    return niceness;
  }

 private:
  std::filesystem::path dir_ = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("umbra_child_process_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
};

TEST_F(ChildProcessTest, RunsTheChildThatMuchNicer) {
  const int own = getpriority(PRIO_PROCESS, 0);
  EXPECT_EQ(NicenessOfAChild(0), own);
  EXPECT_EQ(NicenessOfAChild(7), std::min(19, own + 7));
}

TEST_F(ChildProcessTest, RejectsANiceIncrementOutOfRange) {
  for (int increment : {-1, 20}) {
    try {
      ChildProcess child({"/usr/bin/true"}, Log("range.log"), "", increment);
      ADD_FAILURE() << "no error for " << increment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(increment)), std::string::npos)
          << e.what();
    }
  }
}

// Children that ignore SIGTERM (as an agent stuck in Fast DDS's teardown
// may): each one, on SIGTERM, counts the siblings still running. Stopped
// together, every one of them sees all of its siblings alive, because no
// SIGKILL goes out before every SIGTERM has. One by one (Terminate in a
// loop, as Fleet::StopAll did), the later ones would see the earlier ones
// killed already.
TEST_F(ChildProcessTest, StopsChildrenThatIgnoreSigtermTogether) {
  constexpr int kChildren = 4;
  const std::string marker = "umbra-stop-together-" + std::to_string(getpid());
  const std::filesystem::path counts = Log("counts.txt");
  const std::string script = "trap 'pgrep -c -f " + marker + " >> " + counts.string() +
                             "' TERM; echo ready; while :; do sleep 0.02; done";
  std::vector<std::unique_ptr<ChildProcess>> owned;
  std::vector<ChildProcess*> children;
  for (int k = 0; k < kChildren; ++k) {
    owned.push_back(
        std::make_unique<ChildProcess>(std::vector<std::string>{"/bin/sh", "-c", script, marker},
                                       Log("child" + std::to_string(k) + ".log")));
    children.push_back(owned.back().get());
  }
  // Wait (with a deadline) until every child has set its trap.
  const auto ready = [&] {
    for (int k = 0; k < kChildren; ++k) {
      std::ifstream in(Log("child" + std::to_string(k) + ".log"));
      std::string word;
      if (!(in >> word) || word != "ready") return false;
    }
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(ready());

  StopTogether(children, std::chrono::milliseconds(100), std::chrono::seconds(1));

  for (ChildProcess* child : children) EXPECT_EQ(child->Poll(), 128 + SIGKILL);
  std::ifstream in(counts);
  std::vector<int> seen;
  for (int n = 0; in >> n;) seen.push_back(n);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(kChildren));
  for (int n : seen) EXPECT_GE(n, kChildren) << "a sibling was killed before this one got SIGTERM";
}

}  // namespace
}  // namespace umbra::supervisor
