// StopTarget: stop signals reach what is running, and never what is gone.
#include "umbra/transport/stop_signals.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <memory>
#include <mutex>
#include <thread>

namespace umbra::transport {
namespace {

using namespace std::chrono_literals;

// A flag another thread sets, waited on with a deadline.
class Flag {
 public:
  void Set() {
    std::lock_guard<std::mutex> lock(mutex_);
    set_ = true;
    changed_.notify_all();
  }
  bool WaitFor(std::chrono::milliseconds deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, deadline, [&] { return set_; });
  }
  bool IsSet() {
    std::lock_guard<std::mutex> lock(mutex_);
    return set_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool set_ = false;
};

TEST(StopSignals, ASignalReachesALiveTargetWithItsNumber) {
  WatchStopSignals();
  std::atomic<int> got{0};
  Flag called;
  std::atomic<bool> armed{
      false};  // calls from the constructor (an earlier test's signal) do not count
  const StopTarget target([&](int signal) {
    if (!armed) return;
    got = signal;
    called.Set();
  });
  armed = true;
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
  ASSERT_TRUE(called.WaitFor(10s));
  EXPECT_EQ(got.load(), SIGTERM);
  EXPECT_EQ(StopSignalReceived(), SIGTERM);
}

TEST(StopSignals, ATargetMadeAfterASignalIsStoppedInItsConstructor) {
  WatchStopSignals();
  Flag first;
  {
    const StopTarget target([&](int signal) {
      if (signal == SIGINT) first.Set();
    });
    ASSERT_EQ(::kill(::getpid(), SIGINT), 0);
    ASSERT_TRUE(first.WaitFor(10s));
  }
  bool called_in_constructor = false;
  const StopTarget late([&](int signal) { called_in_constructor = signal == SIGINT; });
  EXPECT_TRUE(called_in_constructor);
}

TEST(StopSignals, DestroyingATargetWaitsForItsRunningCall) {
  WatchStopSignals();
  Flag entered, release, returned;
  std::atomic<bool> armed{false};
  auto target = std::make_unique<StopTarget>([&](int) {
    if (!armed) return;
    entered.Set();
    release.WaitFor(30s);
    returned.Set();
  });
  armed = true;
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
  ASSERT_TRUE(entered.WaitFor(10s));
  bool returned_before_destroyed = false;
  Flag destroyed;
  std::thread destroyer([&] {
    target.reset();
    returned_before_destroyed = returned.IsSet();
    destroyed.Set();
  });
  // While the call runs, the destructor must not finish (given 300 ms to do so wrongly).
  EXPECT_FALSE(destroyed.WaitFor(300ms)) << "the target was destroyed while its call still ran";
  release.Set();
  destroyer.join();
  EXPECT_TRUE(returned_before_destroyed);
}

}  // namespace
}  // namespace umbra::transport
