// The simulated robots behind the bridge: first-order kinematics with speed
// and acceleration limits, a command watchdog, seeded packet loss, and a hard
// guarantee that no robot leaves the region.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include "umbra/core/robot_id.h"
#include "umbra/core/scenario.h"
#include "umbra/sim/separation_monitor.h"

namespace umbra::sim {

/// One simulated robot.
struct SimRobot {
  RobotId id;
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< applied, m/s (a unicycle's: of its controlled point)
  double heading_rad = 0.0;      ///< a unicycle's heading (hardware.model), rad
  Vec2 setpoint = Vec2::Zero();  ///< last accepted command, m/s
  double max_speed_mps = 0.0;
  double radius_m = 0.0;             ///< Scenario::RadiusOf; this disc stays inside the region
  double last_command_s = -1e300;    ///< when the last command was accepted
  double command_expires_s = 1e300;  ///< the last command's valid_for_s runs out then
};

/// Counters of what the bridge did, for logs and tests.
struct HardwareCounters {
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_dropped = 0;  ///< by cmd_loss
  std::uint64_t commands_unknown = 0;  ///< for an id not in the mission
  std::uint64_t poses_dropped = 0;     ///< by pose_loss
  std::uint64_t watchdog_stops = 0;    ///< robots zeroed for lack of commands
};

class HardwareModel {
 public:
  /// Precondition: scenario validated. `seed` fixes the loss draws.
  HardwareModel(const Scenario& scenario, std::uint64_t seed);

  /// A new mission: robots already simulated keep their positions (a restart
  /// resumes from where the robots are), new ones appear at their starts,
  /// robots no longer listed are removed. Limits and loss rates are taken over.
  void ApplyMission(const Scenario& scenario);

  /// Offers a velocity command, valid for `valid_for_s` (0: until the
  /// watchdog). Returns false when it is dropped (cmd_loss) or names an
  /// unknown robot. Non-finite commands are refused and count as unknown.
  bool OfferCommand(RobotId id, const Vec2& velocity_mps, double now_s, double valid_for_s = 0.0);

  /// Advances every robot by dt_s: watchdog (setpoint zeroed after
  /// cmd_timeout_s without commands, or once the last command expired),
  /// acceleration limit, speed limit, then integration that stops where the
  /// body meets the region's boundary. A unicycle (hardware.model) takes the
  /// velocity as wheel speeds by the near-identity transform, slowed where
  /// the turn-rate limit binds (unicycle.h). Then checks every pair of bodies.
  void Step(double now_s, double dt_s);

  /// Overlaps found since the last call.
  std::vector<OverlapEvent> DrainOverlaps() { return separations_.Drain(); }
  const SeparationRecord& separations() const { return separations_.record(); }
  /// Continues a record kept before a restart.
  void RestoreSeparations(const SeparationRecord& record) { separations_.Restore(record); }

  /// Draws whether the next pose is lost (pose_loss).
  bool DropPose();

  /// Moves robots to known positions and, for those, headings (a restarted
  /// bridge resuming where the robots stand and how they face, rad).
  /// Positions where the body does not fit in the region are ignored, and so
  /// are non-finite headings; a robot without a heading keeps its own.
  void RestorePoses(const std::map<RobotId, Vec2>& positions_m,
                    const std::map<RobotId, double>& headings_rad = {});

  /// Overrides the loss probabilities (fault injection). Each in [0, 1).
  void SetLoss(double cmd_loss, double pose_loss);

  const std::vector<SimRobot>& robots() const { return robots_; }
  const HardwareCounters& counters() const { return counters_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  SimRobot* Find(RobotId id);
  void CheckSeparations(double now_s);

  Scenario scenario_;
  std::vector<SimRobot> robots_;
  HardwareCounters counters_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double cmd_loss_ = 0.0;
  double pose_loss_ = 0.0;
  SeparationMonitor separations_;
};

}  // namespace umbra::sim
