// CleanZombieShmFiles removes exactly the files no live process holds.
#include "umbra/transport/shm_cleanup.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace umbra::transport {
namespace {

namespace fs = std::filesystem;

class ShmCleanup : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("umbra-shm-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Touch(const std::string& name) { std::ofstream(dir_ / name) << "x"; }
  bool Exists(const std::string& name) const { return fs::exists(dir_ / name); }
  fs::path dir_;
};

TEST_F(ShmCleanup, RemovesSegmentsAndPortsWhoseLocksNobodyHolds) {
  Touch("fastrtps_0123456789abcdef");
  Touch("fastrtps_0123456789abcdef_el");
  Touch("fastrtps_port7411");
  Touch("fastrtps_port7411_el");
  Touch("sem.fastrtps_port7411_mutex");
  const ShmCleanReport report = CleanZombieShmFiles(dir_);
  EXPECT_EQ(report.segments_removed, 1);
  EXPECT_EQ(report.ports_removed, 1);
  EXPECT_FALSE(Exists("fastrtps_0123456789abcdef"));
  EXPECT_FALSE(Exists("fastrtps_0123456789abcdef_el"));
  EXPECT_FALSE(Exists("fastrtps_port7411"));
  EXPECT_FALSE(Exists("sem.fastrtps_port7411_mutex"));
}

TEST_F(ShmCleanup, KeepsFilesWhoseLockIsHeld) {
  Touch("fastrtps_fedcba9876543210");
  Touch("fastrtps_fedcba9876543210_el");
  // Another open file description holding the flock stands for a live owner.
  const int fd = ::open((dir_ / "fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const ShmCleanReport report = CleanZombieShmFiles(dir_);
  EXPECT_EQ(report.segments_in_use, 1);
  EXPECT_EQ(report.segments_removed, 0);
  EXPECT_TRUE(Exists("fastrtps_fedcba9876543210"));
  ::close(fd);
}

TEST_F(ShmCleanup, LeavesOtherFilesAlone) {
  Touch("libpod_lock");
  Touch("fastrtps_notasegment_el");
  Touch("fastrtps_port7413");  // a port without a lock file: cannot tell, kept
  CleanZombieShmFiles(dir_);
  EXPECT_TRUE(Exists("libpod_lock"));
  EXPECT_TRUE(Exists("fastrtps_notasegment_el"));
  EXPECT_TRUE(Exists("fastrtps_port7413"));
}

}  // namespace
}  // namespace umbra::transport
