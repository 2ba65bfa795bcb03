// One evaluation of a team at given positions, as `umbra eval` reports it:
// the objective's terms (Eq. 1, 3, 7) and every robot's control (Sec. V, with
// bodies), for the whole mission or a sub-team.
#pragma once

#include <string>
#include <vector>

#include "umbra/core/control_law.h"
#include "umbra/core/objective.h"
#include "umbra/core/robot_id.h"
#include "umbra/core/scenario.h"

namespace umbra {

/// Some robots of a mission and where they are (metres).
struct TeamPlacement {
  std::vector<RobotId> ids;
  std::vector<Vec2> positions;
};

/// Every robot of the mission at its start.
TeamPlacement StartPlacement(const Scenario& scenario);

/// The team's objective terms and controls; controls[i] and
/// evaluation.agents[i] belong to placement.ids[i].
struct TeamEvaluation {
  TeamPlacement placement;
  Evaluation evaluation;
  std::vector<AgentControl> controls;
};

/// Evaluates `placement` on the mission as `umbra eval` does. Throws
/// std::invalid_argument, naming `source` and the robot, when an id is not a
/// robot of the mission or is listed twice, a robot is outside the region,
/// its body reaches outside it, or two bodies overlap.
/// Precondition: scenario validated.
TeamEvaluation EvaluateTeam(const Scenario& scenario, const TeamPlacement& placement,
                            const std::string& source);

}  // namespace umbra
