#include "run_summary.h"

#include "umbra/report/json_encoding.h"
#include "umbra/report/replay_html.h"

namespace umbra::supervisor {

nlohmann::json RunSummary(const Scenario& scenario, const std::string& mode,
                          const SupervisionResult& result, const std::map<RobotId, pid_t>& pids) {
  nlohmann::json agents = nlohmann::json::array();
  std::uint64_t steps = 0;
  for (const RobotSpec& robot : scenario.robots) {
    nlohmann::json entry = {{"id", robot.id.value()}, {"start", report::ToJson(robot.start)}};
    const auto pose = result.final_positions.find(robot.id);
    entry["final"] = pose != result.final_positions.end() ? report::ToJson(pose->second) : nullptr;
    const auto state = result.agents.find(robot.id);
    if (state != result.agents.end()) {
      const AgentRecord& r = state->second;
      entry["kkt"] = r.kkt;
      entry["converged"] = r.converged;
      entry["active_edges"] = r.active_edges;
      entry["guid"] = r.writer_guid;
      entry["alive"] = r.alive;
      entry["normalized_direction_m"] = r.direction_m;
      steps = std::max(steps, r.seq);
    } else {
      entry["kkt"] = false;
      entry["alive"] = false;
    }
    if (const auto pid = pids.find(robot.id); pid != pids.end()) entry["pid"] = pid->second;
    agents.push_back(entry);
  }
  return {{"scenario", scenario.name},         {"mode", mode},
          {"converged", result.converged},     {"interrupted", result.interrupted},
          {"time_s", result.time_s},           {"steps", steps},
          {"H_initial", result.h_initial},     {"H_final", result.h_final},
          {"agents", agents}};
}

void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const nlohmann::json& summary) {
  run.WriteSummary(summary);
  report::FigureOptions figure;
  figure.title = scenario.name;
  std::vector<report::RobotTrack> tracks;
  for (const report::RobotTrack& t : result.tracks) {
    if (!t.path.empty()) tracks.push_back(t);
  }
  run.WriteFileAtomically("figure.svg", report::RenderFigure(scenario, result.final_cells, tracks, figure));
  report::WriteReplay(run, scenario);
}

}  // namespace umbra::supervisor
