// A scenario's `faults:` list, executed by `umbra launch` (docs/scenario.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "umbra/core/robot_id.h"

namespace umbra {

struct RobotSpec;

enum class FaultKind {
  kKill,        ///< SIGKILL an agent
  kRestart,     ///< start a killed agent again
  kPause,       ///< SIGSTOP an agent, SIGCONT it for_s later
  kLoss,        ///< set the bridge's command and pose loss
  kKillSim,     ///< SIGKILL the bridge
  kRestartSim,  ///< start the bridge again
};

/// The YAML key of a kind ("kill", "restart", ...).
const char* ToString(FaultKind kind);

struct Fault {
  double at_s = 0.0;  ///< seconds after the launch, >= 0
  FaultKind kind = FaultKind::kKill;
  RobotId robot;           ///< kill, restart, pause
  double for_s = 0.0;      ///< pause: > 0
  double cmd_loss = 0.0;   ///< loss: in [0, 1)
  double pose_loss = 0.0;  ///< loss: in [0, 1)

  /// e.g. "kill robot 3", "loss cmd 0.3 pose 0.1".
  std::string Describe() const;
};

/// What is wrong with a schedule: the first faulty entry and why.
struct FaultProblem {
  std::size_t index = 0;  ///< into the schedule
  std::string message;    ///< e.g. "robot 3 is not running then"
  /// "faults[<index>]: <message>".
  std::string Describe() const;
};

/// Checks a schedule against the mission's robots: times finite, >= 0 and in
/// order; ids known; a robot killed only while it runs and restarted only
/// after a kill; pauses of running robots with for_s > 0; losses in [0, 1);
/// the bridge killed only while up and restarted only when down. Returns the
/// first problem, or nullopt.
std::optional<FaultProblem> FindFaultProblem(const std::vector<Fault>& faults,
                                             const std::vector<RobotSpec>& robots);
/// Throws std::invalid_argument(FindFaultProblem(...)->Describe()) if there is one.
void ValidateFaults(const std::vector<Fault>& faults, const std::vector<RobotSpec>& robots);

}  // namespace umbra
