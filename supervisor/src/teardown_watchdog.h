// Ends the process with a known exit code if tearing down DDS hangs.
//
// Fast DDS 2.9.1 with DDS Security can deadlock while it removes remote
// participants (its event thread in check_remote_participant_liveliness waits
// for the SecurityManager's lock, held by a receive thread that waits for the
// event thread to unregister a timer). Seen at the end of a 25-agent secure
// launch, after every output had been written. The run's result must not be
// lost to a library deadlock: once armed, a watchdog that is not disarmed in
// time flushes stdout and _exits with the run's code.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace umbra::supervisor {

class TeardownWatchdog {
 public:
  TeardownWatchdog() = default;
  ~TeardownWatchdog();  ///< Disarms (teardown finished) and joins.
  TeardownWatchdog(const TeardownWatchdog&) = delete;
  TeardownWatchdog& operator=(const TeardownWatchdog&) = delete;

  /// From now on, the process has `grace` to reach this object's destructor;
  /// otherwise it exits with `exit_code`. Returns exit_code, for `return Arm(...)`.
  int Arm(int exit_code, std::chrono::seconds grace);

 private:
  std::mutex mutex_;
  std::condition_variable disarmed_cv_;
  bool disarmed_ = false;
  std::thread thread_;
};

}  // namespace umbra::supervisor
