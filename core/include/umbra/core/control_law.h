// One robot's control step: Eq. 7 gradient → Sec. V.A projection → velocity.
// Shared by `umbra simulate` and `umbra-agent`, so both run the same law.
#pragma once

#include "umbra/core/controller.h"
#include "umbra/core/objective.h"

namespace umbra {

/// What a robot decides from its own cell.
struct AgentControl {
  Projection projection;          ///< d_i, active set, multipliers, KKT flag
  double gradient_scale = 0.0;    ///< 2(k1·A1 + k2·A2), gradient units per metre
  /// |d_i| / gradient_scale, metres: the displacement the direction asks for.
  double normalized_direction_m = 0.0;
  Vec2 velocity_mps = Vec2::Zero();  ///< clamp(gain·d_i/scale, max_speed)
};

/// The control law for the robot at x. The robot has converged when
/// `projection.kkt`: |d_i|/scale <= tolerance·diameter(E) and every λ <= 0.
/// Preconditions: options validated, max_speed_mps > 0.
AgentControl ComputeAgentControl(const CoverageProblem& problem, const AgentTerms& terms,
                                 const Vec2& x, const ControllerOptions& options,
                                 double max_speed_mps);

}  // namespace umbra
