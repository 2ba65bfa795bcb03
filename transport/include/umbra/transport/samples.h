// What each DDS message carries, in core types: the value a Reader hands its
// callback (validated and converted once per sample) and the value a builder
// in convert.h turns into the message.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/core/scenario.h"
#include "umbra/idl/messages.h"
#include "umbra/transport/endpoint.h"

namespace umbra::transport {

/// msg::Mission: one version of the mission.
struct MissionSample {
  Scenario scenario;  ///< fully validated (FromMessage)
  std::uint32_t version = 0;
  /// Wall clock at which the team starts moving together, ns since the Unix
  /// epoch; 0: as soon as every robot is heard.
  std::int64_t start_ns = 0;
};

/// msg::AgentState: what an agent publishes every control step.
struct AgentStateSample {
  RobotId id;
  std::uint32_t mission_version = 0;
  Vec2 position_m = Vec2::Zero();
  Vec2 commanded_velocity_mps = Vec2::Zero();
  double mass1 = 0.0;  ///< A1(V_i), ∫ φ1 over the cell (≥ 0)
  double mass2 = 0.0;  ///< A2(V_i), ∫ φ2 over the cell (≥ 0)
  /// |d_i|: the length of the step the projected gradient asks for, m.
  double direction_m = 0.0;
  std::vector<int> active_edges;  ///< region edges active at the position
  bool converged = false;
  bool kkt = false;
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;              ///< when it was written, ns since the Unix epoch
  double radius_m = 0.0;                  ///< body radius
  Vec2 gradient = Vec2::Zero();           ///< ∇_iH (Eq. 7) of the cell, gradient units
  double gradient_scale = 0.0;            ///< 2(k1·A1 + k2·A2), gradient units per metre
  Vec2 pose_velocity_mps = Vec2::Zero();  ///< measured with the pose used
  std::int64_t pose_stamp_ns = 0;         ///< when the bridge measured that pose; 0: unknown
  std::vector<RobotId> contacts;          ///< robots whose bodies it touches
};

/// msg::Pose: a robot's measured position.
struct PoseSample {
  RobotId id;
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();  ///< measured
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;  ///< when the bridge measured it, ns since the Unix epoch
};

/// msg::VelocityCommand: a setpoint from an agent to its robot.
struct VelocityCommandSample {
  RobotId id;
  Vec2 velocity_mps = Vec2::Zero();
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  /// The bridge stops the robot once the command is this old, s; 0: only its watchdog.
  double valid_for_s = 0.0;
};

enum class CommandKind { kStart, kPause, kResume, kStop, kShutdown, kSetLoss };

/// msg::SupervisorCommand: a lifecycle command.
struct SupervisorCommandSample {
  CommandKind kind = CommandKind::kStart;
  std::optional<RobotId> target;  ///< nullopt: every agent
  double cmd_loss = 0.0;          ///< kSetLoss only: probabilities in [0, 1)
  double pose_loss = 0.0;
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;

  /// Whether robot `id` is addressed (the team, or it alone).
  bool Addresses(RobotId id) const { return !target || *target == id; }
};

/// msg::IdClaim: an agent's claim on a robot id.
struct IdClaimSample {
  RobotId id;
  std::string claimant;  ///< the claiming participant's GUID, not empty
  std::int64_t stamp_ns = 0;
};

template <>
struct SampleType<msg::Mission> {
  using type = MissionSample;
};
template <>
struct SampleType<msg::AgentState> {
  using type = AgentStateSample;
};
template <>
struct SampleType<msg::Pose> {
  using type = PoseSample;
};
template <>
struct SampleType<msg::VelocityCommand> {
  using type = VelocityCommandSample;
};
template <>
struct SampleType<msg::SupervisorCommand> {
  using type = SupervisorCommandSample;
};
template <>
struct SampleType<msg::IdClaim> {
  using type = IdClaimSample;
};

}  // namespace umbra::transport
