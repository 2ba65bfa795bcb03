// ChildProcess (supervisor/child_process.h): a child's priority and log.
#include "umbra/supervisor/child_process.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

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

}  // namespace
}  // namespace umbra::supervisor
