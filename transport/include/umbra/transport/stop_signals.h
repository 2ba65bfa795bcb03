// SIGINT and SIGTERM, taken by one thread and passed to whatever is running.
#pragma once

#include <functional>

namespace umbra::transport {

/// Blocks SIGINT and SIGTERM in this thread (and the threads it creates
/// afterwards) and starts, once per process, the thread that waits for them.
/// Call first in main, before any DDS entity exists, so that no DDS thread
/// takes a signal. Idempotent.
void WatchStopSignals();

/// While it exists, every SIGINT or SIGTERM calls `stop(signal)` on the
/// signal thread (so it may log or lock, which a handler may not). A signal
/// that came before it was made calls `stop` at once, in the constructor.
/// The destructor waits for a call in progress to return, so the object that
/// `stop` reaches may be destroyed right after it. `stop` must not wait for
/// the thread that destroys a StopTarget. Calls WatchStopSignals().
class StopTarget {
 public:
  explicit StopTarget(std::function<void(int signal)> stop);
  ~StopTarget();
  StopTarget(const StopTarget&) = delete;
  StopTarget& operator=(const StopTarget&) = delete;

 private:
  int key_;
};

/// The last stop signal received, 0 while none has come.
int StopSignalReceived();

}  // namespace umbra::transport
