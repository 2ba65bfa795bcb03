#include "umbra/transport/stop_signals.h"

#include <pthread.h>

#include <atomic>
#include <csignal>
#include <map>
#include <mutex>
#include <thread>

namespace umbra::transport {
namespace {

struct Targets {
  std::mutex mutex;  // held while a target runs: ~StopTarget waits on it
  std::map<int, std::function<void(int)>> by_key;
  int next_key = 0;
  std::atomic<int> last_signal{0};
};

// Never destroyed: the detached signal thread may use it until the process ends.
Targets& TheTargets() {
  static Targets* targets = new Targets;
  return *targets;
}

}  // namespace

void WatchStopSignals() {
  static std::once_flag started;
  std::call_once(started, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int signal = 0;
      while (sigwait(&set, &signal) == 0) {
        Targets& targets = TheTargets();
        std::lock_guard<std::mutex> lock(targets.mutex);
        targets.last_signal = signal;
        for (auto& [key, stop] : targets.by_key) stop(signal);
      }
    }).detach();
  });
}

StopTarget::StopTarget(std::function<void(int signal)> stop) {
  WatchStopSignals();
  Targets& targets = TheTargets();
  std::lock_guard<std::mutex> lock(targets.mutex);
  if (const int signal = targets.last_signal.load(); signal != 0) stop(signal);
  key_ = targets.next_key++;
  targets.by_key.emplace(key_, std::move(stop));
}

StopTarget::~StopTarget() {
  Targets& targets = TheTargets();
  std::lock_guard<std::mutex> lock(targets.mutex);
  targets.by_key.erase(key_);
}

int StopSignalReceived() { return TheTargets().last_signal.load(); }

}  // namespace umbra::transport
