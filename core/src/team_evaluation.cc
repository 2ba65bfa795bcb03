#include "umbra/core/team_evaluation.h"

#include <map>
#include <stdexcept>

#include "umbra/core/controller.h"
#include "umbra/core/joint_projection.h"
#include "umbra/core/simulation.h"

namespace umbra {
namespace {

// Scenario index of every placed robot.
std::vector<std::size_t> IndicesOf(const Scenario& scenario, const TeamPlacement& placement,
                                   const std::string& source) {
  if (placement.ids.size() != placement.positions.size()) {
    throw std::invalid_argument(source + ": " + std::to_string(placement.ids.size()) + " ids but " +
                                std::to_string(placement.positions.size()) + " positions");
  }
  std::map<RobotId, std::size_t> index;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) index[scenario.robots[i].id] = i;
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < placement.ids.size(); ++i) {
    const auto found = index.find(placement.ids[i]);
    if (found == index.end()) {
      throw std::invalid_argument(source + ": id " + placement.ids[i].ToString() +
                                  " is not a robot of the mission");
    }
    if (!placement.positions[i].allFinite() ||
        !scenario.region.Contains(placement.positions[i], ActiveTolerance(scenario.region))) {
      throw std::invalid_argument(source + ": robot " + placement.ids[i].ToString() +
                                  " is outside the region");
    }
    indices.push_back(found->second);
  }
  return indices;
}

// Bodies inside the region and apart (ComputeTeamControls' preconditions).
void CheckBodies(const Scenario& scenario, const TeamPlacement& team,
                 const std::vector<double>& radii_m, const std::string& source) {
  const double tolerance_m = ActiveTolerance(scenario.region);
  for (std::size_t i = 0; i < team.ids.size(); ++i) {
    for (std::size_t k = 0; k < scenario.region.size(); ++k) {
      if (BodyHalfPlane(scenario.region, k, radii_m[i]).Slack(team.positions[i]) < -tolerance_m) {
        throw std::invalid_argument(source + ": robot " + team.ids[i].ToString() + " (radius " +
                                    std::to_string(radii_m[i]) +
                                    " m) reaches outside region edge " + std::to_string(k));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (team.ids[i] == team.ids[j]) {
        throw std::invalid_argument(source + ": robot " + team.ids[i].ToString() +
                                    " is listed twice");
      }
      const double gap = BodyGap(team.positions[i], radii_m[i], team.positions[j], radii_m[j]);
      if (gap < -tolerance_m) {
        throw std::invalid_argument(source + ": robots " + team.ids[j].ToString() + " and " +
                                    team.ids[i].ToString() + " overlap by " + std::to_string(-gap) +
                                    " m");
      }
    }
  }
}

}  // namespace

TeamPlacement StartPlacement(const Scenario& scenario) {
  TeamPlacement placement;
  for (const RobotSpec& robot : scenario.robots) {
    placement.ids.push_back(robot.id);
    placement.positions.push_back(robot.start);
  }
  return placement;
}

TeamEvaluation EvaluateTeam(const Scenario& scenario, const TeamPlacement& placement,
                            const std::string& source) {
  const std::vector<std::size_t> indices = IndicesOf(scenario, placement, source);
  std::vector<double> radii_m;
  for (std::size_t index : indices) radii_m.push_back(scenario.RadiusOf(index));
  CheckBodies(scenario, placement, radii_m, source);
  const CoverageProblem problem = MakeProblem(scenario);
  TeamEvaluation out{placement, Evaluate(problem, placement.positions), {}};
  std::vector<TeamMemberState> members;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    members.push_back(MakeMemberState(problem, out.evaluation.agents[i], placement.positions[i],
                                      radii_m[i], scenario.MaxSpeedOf(indices[i])));
  }
  out.controls = ComputeTeamControls(problem.region, members, scenario.controller);
  return out;
}

}  // namespace umbra
