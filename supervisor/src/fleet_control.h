// What supervision does to the team's processes. Fleet is the real one; the
// unit tests drive the fault injector and the silent-agent restarter with a
// fake that records the calls.
#pragma once

#include <chrono>

#include "umbra/core/robot_id.h"

namespace umbra::supervisor {

class FleetControl {
 public:
  virtual ~FleetControl() = default;

  /// Sends `signal` to robot `id`'s current agent; nothing when it has none.
  virtual void SignalAgent(RobotId id, int signal) = 0;
  /// SIGTERM to robot `id`'s current agent, SIGKILL after `grace`.
  virtual void TerminateAgent(RobotId id, std::chrono::milliseconds grace) = 0;
  /// Starts a new agent for robot `id`; an earlier one is kept for reaping.
  virtual void StartAgent(RobotId id) = 0;
  /// Sends `signal` to the bridge; nothing when it has none.
  virtual void SignalSim(int signal) = 0;
  /// Starts a new bridge.
  virtual void StartSim() = 0;
};

}  // namespace umbra::supervisor
