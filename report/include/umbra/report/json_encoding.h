// JSON encodings shared by `umbra eval`, `umbra simulate` and the supervisor.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "umbra/core/control_law.h"
#include "umbra/core/objective.h"
#include "umbra/core/robot_id.h"

namespace umbra::report {

/// [x, y]
nlohmann::json ToJson(const Vec2& v);
/// [[x, y], ...], counter-clockwise
nlohmann::json ToJson(const ConvexPolygon& polygon);

/// Active constraints as [{"kind": "edge", "edge": k, "multiplier": λ,
/// "gap_m": g} or {"kind": "robot", "robot": id, ...}]; kRobot indices are
/// positions in `ids`.
nlohmann::json ConstraintsToJson(const std::vector<ActiveConstraint>& constraints,
                                 const std::vector<RobotId>& ids);
/// Team indices as robot ids.
nlohmann::json ContactIds(const std::vector<int>& contacts, const std::vector<RobotId>& ids);

/// The `umbra eval` object: H, coverage, exposure, point_exposure (Σ φ2(x_i)),
/// J, and one entry per agent with its cell, masses, centroids (null for zero
/// mass), gradient (Eq. 7, less k3·∇φ2(x_i) when k3 > 0), direction d_i,
/// active edges and their multipliers, contacts (robot ids), every active
/// constraint with its kind and multiplier, the size of its contact cluster,
/// kkt, ζ_i, the Eq. 8 residual, φ2(x_i) and ∇φ2(x_i).
/// Preconditions: ids, positions, evaluation.agents and controls have equal sizes.
nlohmann::json EvaluationToJson(const std::vector<RobotId>& ids, const std::vector<Vec2>& positions,
                                const Evaluation& evaluation,
                                const std::vector<AgentControl>& controls);

}  // namespace umbra::report
