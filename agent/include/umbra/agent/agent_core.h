// One agent's decision logic, free of DDS so it can be tested directly.
#pragma once

#include <cstdint>
#include <optional>

#include "umbra/agent/peer_table.h"
#include "umbra/core/control_law.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"

namespace umbra::agent {

/// What one control step produces.
struct StepOutput {
  Vec2 position = Vec2::Zero();      ///< the pose used, m
  Vec2 velocity_mps = Vec2::Zero();  ///< the command to send
  AgentTerms terms;                  ///< cell, integrals, gradient
  AgentControl control;              ///< projection, KKT, scaled direction
  double h_i = 0.0;                  ///< this cell's share of H
};

enum class RunMode { kRunning, kPaused, kStopped };

class AgentCore {
 public:
  explicit AgentCore(RobotId self) : self_(self), peers_(self) {}

  RobotId id() const { return self_; }

  /// Takes a mission. Returns false (and keeps the current one) when its
  /// version is not newer or it does not list this robot. A new mission
  /// restarts the controller from the current pose and clears the peers.
  bool SetMission(const Scenario& scenario, std::uint32_t version);
  bool has_mission() const { return scenario_.has_value(); }
  std::uint32_t mission_version() const { return mission_version_; }
  const Scenario* scenario() const { return scenario_ ? &*scenario_ : nullptr; }

  /// The robot's measured position.
  void SetPose(const Vec2& position, double now_s);
  std::optional<Vec2> pose() const { return pose_; }
  double pose_heard_s() const { return pose_heard_s_; }

  PeerTable& peers() { return peers_; }
  void set_mode(RunMode mode) { mode_ = mode; }
  RunMode mode() const { return mode_; }

  /// One control step from the freshest pose and the peers heard within
  /// `peer_timeout_s`. nullopt without a mission or a pose. Paused or stopped
  /// agents command zero velocity but still report their cell.
  std::optional<StepOutput> Step(double now_s, double peer_timeout_s);

 private:
  RobotId self_;
  PeerTable peers_;
  std::optional<Scenario> scenario_;
  std::optional<CoverageProblem> problem_;
  std::uint32_t mission_version_ = 0;
  double max_speed_mps_ = 0.0;
  std::optional<Vec2> pose_;
  double pose_heard_s_ = 0.0;
  RunMode mode_ = RunMode::kRunning;
};

}  // namespace umbra::agent
