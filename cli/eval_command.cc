// `umbra eval M.yaml [--positions P.csv] [--json]`
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "positions_csv.h"
#include "umbra/core/scenario.h"
#include "umbra/core/team_evaluation.h"
#include "umbra/report/json_encoding.h"

namespace umbra::cli {
namespace {

struct EvalOptions {
  std::string mission;
  std::string positions;
  bool json = false;
};

// The robots' start positions, or the sub-team a positions file names.
TeamPlacement ChooseTeam(const Scenario& scenario, const std::string& positions_file) {
  if (positions_file.empty()) return StartPlacement(scenario);
  TeamPlacement team;
  for (const RobotPosition& row : ReadPositionsCsv(positions_file)) {
    team.ids.push_back(row.id);
    team.positions.push_back(row.position);
  }
  return team;
}

int RunEval(const EvalOptions& options) {
  const Scenario scenario = LoadScenario(options.mission);
  const TeamEvaluation result =
      EvaluateTeam(scenario, ChooseTeam(scenario, options.positions),
                   options.positions.empty() ? options.mission : options.positions);
  const TeamPlacement& team = result.placement;
  const Evaluation& evaluation = result.evaluation;
  const std::vector<AgentControl>& controls = result.controls;
  const nlohmann::json out =
      report::EvaluationToJson(team.ids, team.positions, evaluation, controls);
  if (options.json) {
    std::cout << out.dump(2) << '\n';
    return kConverged;
  }
  std::printf("H = %.12g  (coverage %.12g, exposure %.12g)\n", evaluation.H, evaluation.coverage,
              evaluation.exposure);
  std::printf("point exposure sum phi2(x_i) = %.12g", evaluation.point_exposure);
  const double k3 = scenario.controller.path_exposure_weight;
  if (k3 > 0.0) std::printf("  J = H - %g * sum = %.12g", k3, evaluation.J);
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
  eval->add_option("mission,--mission", options->mission,
                   "Scenario YAML (--mission: the older spelling)")
      ->required();
  eval->add_option("--positions", options->positions, "CSV with header id,x,y (default: starts)");
  eval->add_flag("--json", options->json, "Print one JSON object");
  eval->callback([options, exit_code] {
    report::RunVerb("eval", exit_code, [&] { return RunEval(*options); });
  });
}

}  // namespace umbra::cli
