// `umbra eval --mission M.yaml [--positions P.csv] --json`
#include <cstdio>
#include <iostream>
#include <map>

#include "commands.h"
#include "positions_csv.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"
#include "umbra/report/json_encoding.h"

namespace umbra::cli {
namespace {

struct EvalOptions {
  std::string mission;
  std::string positions;
  bool json = false;
};

struct Team {
  std::vector<RobotId> ids;
  std::vector<Vec2> positions;
  std::vector<double> max_speeds_mps;
  std::vector<double> radii_m;
};

// The robots' start positions, or the sub-team a positions file names.
Team ChooseTeam(const Scenario& scenario, const std::string& positions_file) {
  Team team;
  std::map<RobotId, std::size_t> index;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) index[scenario.robots[i].id] = i;
  if (positions_file.empty()) {
    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      team.ids.push_back(scenario.robots[i].id);
      team.positions.push_back(scenario.robots[i].start);
      team.max_speeds_mps.push_back(scenario.MaxSpeedOf(i));
      team.radii_m.push_back(scenario.RadiusOf(i));
    }
    return team;
  }
  for (const RobotPosition& row : ReadPositionsCsv(positions_file)) {
    const auto found = index.find(row.id);
    if (found == index.end()) {
      throw std::runtime_error(positions_file + ": id " + row.id.ToString() +
                               " is not a robot of the mission");
    }
    if (!scenario.region.Contains(row.position, ActiveTolerance(scenario.region))) {
      throw std::runtime_error(positions_file + ": robot " + row.id.ToString() +
                               " is outside the region");
    }
    team.ids.push_back(row.id);
    team.positions.push_back(row.position);
    team.max_speeds_mps.push_back(scenario.MaxSpeedOf(found->second));
    team.radii_m.push_back(scenario.RadiusOf(found->second));
  }
  return team;
}

// Bodies inside the region and apart (ComputeTeamControls' preconditions).
void CheckBodies(const Scenario& scenario, const Team& team, const std::string& file) {
  const double tolerance_m = ActiveTolerance(scenario.region);
  for (std::size_t i = 0; i < team.ids.size(); ++i) {
    for (std::size_t k = 0; k < scenario.region.size(); ++k) {
      if (BodyHalfPlane(scenario.region, k, team.radii_m[i]).Slack(team.positions[i]) < -tolerance_m) {
        throw std::runtime_error(file + ": robot " + team.ids[i].ToString() + " (radius " +
                                 std::to_string(team.radii_m[i]) + " m) reaches outside region edge " +
                                 std::to_string(k));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double gap = BodyGap(team.positions[i], team.radii_m[i], team.positions[j], team.radii_m[j]);
      if (team.ids[i] == team.ids[j]) throw std::runtime_error(file + ": robot " + team.ids[i].ToString() + " is listed twice");
      if (gap < -tolerance_m) {
        throw std::runtime_error(file + ": robots " + team.ids[j].ToString() + " and " + team.ids[i].ToString() +
                                 " overlap by " + std::to_string(-gap) + " m");
      }
    }
  }
}

int RunEval(const EvalOptions& options) {
  const Scenario scenario = LoadScenario(options.mission);
  const Team team = ChooseTeam(scenario, options.positions);
  CheckBodies(scenario, team, options.positions.empty() ? options.mission : options.positions);
  const CoverageProblem problem = MakeProblem(scenario);
  const Evaluation evaluation = Evaluate(problem, team.positions);
  std::vector<TeamMemberState> members;
  for (std::size_t i = 0; i < team.ids.size(); ++i) {
    members.push_back(MakeMemberState(problem, evaluation.agents[i], team.positions[i], team.radii_m[i],
                                      team.max_speeds_mps[i]));
  }
  const std::vector<AgentControl> controls = ComputeTeamControls(problem.region, members, scenario.controller);
  const nlohmann::json out = report::EvaluationToJson(team.ids, team.positions, evaluation, controls);
  if (options.json) {
    std::cout << out.dump(2) << '\n';
    return kConverged;
  }
  std::printf("H = %.12g  (coverage %.12g, exposure %.12g)\n", evaluation.H, evaluation.coverage,
              evaluation.exposure);
  std::printf("point exposure sum phi2(x_i) = %.12g", evaluation.point_exposure);
  if (problem.k3 > 0.0) std::printf("  J = H - %g * sum = %.12g", problem.k3, evaluation.J);
  std::printf("\n");
  std::printf("%6s %12s %12s %12s %12s %6s\n", "id", "x", "y", "|grad|", "|d|/scale", "kkt");
  for (std::size_t i = 0; i < team.ids.size(); ++i) {
    std::printf("%6d %12.6f %12.6f %12.4e %12.4e %6s\n", team.ids[i].value(), team.positions[i].x(),
                team.positions[i].y(), evaluation.agents[i].gradient.norm(),
                controls[i].normalized_direction_m, controls[i].projection.kkt ? "yes" : "no");
  }
  return kConverged;
}

}  // namespace

void AddEvalCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Evaluate H, cells, gradients and KKT for positions");
  eval->add_option("--mission", options->mission, "Scenario YAML")->required();
  eval->add_option("--positions", options->positions, "CSV with header id,x,y (default: starts)");
  eval->add_flag("--json", options->json, "Print one JSON object");
  eval->callback([options, exit_code] {
    try {
      *exit_code = RunEval(*options);
    } catch (const std::exception& e) {
      std::cerr << "umbra eval: error: " << e.what() << '\n';
      *exit_code = kBadInput;
    }
  });
}

}  // namespace umbra::cli
