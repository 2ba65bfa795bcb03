#include "teardown_watchdog.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace umbra::supervisor {

int TeardownWatchdog::Arm(int exit_code, std::chrono::seconds grace) {
  if (thread_.joinable()) return exit_code;
  thread_ = std::thread([this, exit_code, grace] {
    std::unique_lock lock(mutex_);
    if (disarmed_cv_.wait_for(lock, grace, [this] { return disarmed_; })) return;
    spdlog::warn(
        "DDS teardown still blocked after {} s (a Fast DDS 2.9 deadlock); outputs are written, "
        "exiting {}",
        grace.count(), exit_code);
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(exit_code);
  });
  return exit_code;
}

TeardownWatchdog::~TeardownWatchdog() {
  {
    std::lock_guard lock(mutex_);
    disarmed_ = true;
  }
  disarmed_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

}  // namespace umbra::supervisor
