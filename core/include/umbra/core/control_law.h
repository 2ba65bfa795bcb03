// One robot's control step: Eq. 7 gradient → Sec. V.A projection → velocity,
// and for robots with bodies the joint projection over the robots they may
// touch (joint_projection.h). Shared by `umbra simulate` and `umbra-agent`,
// so both run the same law.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "umbra/core/controller.h"
#include "umbra/core/joint_projection.h"
#include "umbra/core/objective.h"

namespace umbra {

/// What a robot decides.
struct AgentControl {
  Projection projection;        ///< d_i, active edges and their λ, KKT flag
  double gradient_scale = 0.0;  ///< 2(k1·A1 + k2·A2), gradient units per metre
  /// |d_i| / gradient_scale, metres: the displacement the direction asks for.
  double normalized_direction_m = 0.0;
  Vec2 velocity_mps = Vec2::Zero();  ///< clamp(gain·d_i/scale, max_speed), or Δ_i/Δt
  /// Every active constraint with its λ: region edges, and (robots with
  /// bodies) the robots it touches; kRobot indices are team indices.
  std::vector<ActiveConstraint> constraints;
  /// Team indices of the robots whose bodies it touches.
  std::vector<int> contacts;
  /// For a robot that may touch another within the step: the joint step of
  /// its cluster for one period, m. Unset for a robot alone (it moves by
  /// StepInside along velocity_mps).
  std::optional<Vec2> displacement_m;
  std::size_t cluster_size = 1;  ///< robots in its contact cluster, itself included
  /// Team indices of its contact cluster's members (itself included), when
  /// it is in one; empty for a robot alone.
  std::vector<int> cluster;
};

/// The control law for the robot at x, alone (no body within reach): the
/// paper's projection onto its active edges. The robot has converged when
/// `projection.kkt`: |d_i|/scale <= tolerance·diameter(E) and every λ <= 0.
/// Preconditions: options validated, max_speed_mps > 0, radius_m >= 0.
AgentControl ComputeAgentControl(const CoverageProblem& problem, const AgentTerms& terms,
                                 const Vec2& x, const ControllerOptions& options,
                                 double max_speed_mps, double radius_m = 0.0);

/// One robot as the team's controller sees it.
struct TeamMemberState {
  Vec2 position = Vec2::Zero();  ///< m
  double radius_m = 0.0;         ///< >= 0
  double max_speed_mps = 1.0;    ///< > 0
  Vec2 gradient = Vec2::Zero();  ///< ∇_iH, Eq. 7
  double gradient_scale = 0.0;   ///< 2(k1·A1 + k2·A2)
  /// Damping of this robot's step (NextStepDamping); identity: the law as is.
  Eigen::Matrix2d step_metric = Eigen::Matrix2d::Identity();
};

/// A robot's step damping: W (symmetric, eigenvalues in [1/64, 1]; the step
/// is W times the law's) and the steps since its direction last turned back.
struct StepDamping {
  Eigen::Matrix2d metric = Eigen::Matrix2d::Identity();
  int calm_steps = 0;
};

/// Steps without a turn back before W grows back. Delays and acceleration
/// limits make robots on stiff missions flip every few steps: with a pause
/// this long they are damped further at every flip instead of recovering in
/// between (docs/paper.md, "Step damping").
inline constexpr int kCalmStepsBeforeRecovery = 10;

/// The damping after a step that changed the robot's direction from
/// `previous` to `current` (gradient units). When the direction turned back
/// on itself the robot overshot across a valley narrower than its step: W is
/// halved along the direction that flipped, (current - previous), and only
/// there, so the robot keeps its pace along the valley. After
/// kCalmStepsBeforeRecovery steps without a flip, W grows back by a quarter
/// of the way to the identity per step. Damping changes how fast a robot
/// moves, never where it stops: convergence is judged on the undamped
/// direction.
StepDamping NextStepDamping(const StepDamping& damping, const Vec2& previous, const Vec2& current);

/// The team member for robot x with its cell's terms.
TeamMemberState MakeMemberState(const CoverageProblem& problem, const AgentTerms& terms,
                                const Vec2& x, double radius_m, double max_speed_mps);

/// Robots this close count as touching (and a contact as active): the
/// convergence tolerance's scale, tolerance·diameter(E), m.
double ContactTolerance(const ConvexPolygon& region, const ControllerOptions& options);

/// The control of every robot (or, with `only`, of that robot alone; the
/// others are left default): robots alone by ComputeAgentControl's law,
/// robots in a contact cluster by the cluster's joint step (a robot is
/// converged when |Δ_i|/τ <= tolerance·diameter(E); its constraints' λ are
/// then <= 0 by construction). Preconditions: options validated, every body
/// inside the region and none overlapping.
/// `keeping` sets how bodies in a cluster keep apart (ClusterOptions).
std::vector<AgentControl> ComputeTeamControls(const ConvexPolygon& region,
                                              std::span<const TeamMemberState> team,
                                              const ControllerOptions& options,
                                              std::optional<std::size_t> only = std::nullopt,
                                              const ContactKeeping& keeping = {});

}  // namespace umbra
