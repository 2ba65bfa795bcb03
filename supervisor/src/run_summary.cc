#include "run_summary.h"

#include <fstream>
#include <numeric>

#include "umbra/core/contact_safety.h"
#include "umbra/core/control_law.h"
#include "umbra/report/json_encoding.h"
#include "umbra/report/replay_html.h"

namespace umbra::supervisor {
namespace {

// Pairs of bodies (by index) within the contact tolerance at the last poses.
std::vector<std::pair<int, int>> FinalContacts(const Scenario& scenario,
                                               const SupervisionResult& result) {
  const double touching_m = TouchingGap_m(scenario);
  std::vector<std::pair<int, int>> contacts;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const auto a = result.final_positions.find(scenario.robots[i].id);
    for (std::size_t j = i + 1; j < scenario.robots.size() && a != result.final_positions.end();
         ++j) {
      const auto b = result.final_positions.find(scenario.robots[j].id);
      const double radii = scenario.RadiusOf(i) + scenario.RadiusOf(j);
      if (b == result.final_positions.end() || radii <= 0.0) continue;
      if (BodyGap(a->second, scenario.RadiusOf(i), b->second, scenario.RadiusOf(j)) <= touching_m) {
        contacts.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  return contacts;
}

// Σ_i X_i of the robots of the mission.
double TeamCumulativeExposure(const SupervisionResult& result) {
  return std::accumulate(result.cumulative_exposure.begin(), result.cumulative_exposure.end(), 0.0);
}

}  // namespace

void AddBridgeSeparations(const std::filesystem::path& logs, double supervised_since_unix_s,
                          report::CsvLog& events, nlohmann::json& summary) {
  std::ifstream state_file(logs / "sim-state.json");
  const nlohmann::json state = nlohmann::json::parse(state_file, nullptr, false);
  if (state.is_object() && state.contains("min_separation_m") &&
      state["min_separation_m"].is_number()) {
    summary["min_separation_m"] = state["min_separation_m"];
    summary["overlaps"] = state.value("overlaps", 0);
  }
  std::ifstream overlaps(logs / "sim-events.csv");
  double unix_s = 0.0, gap_m = 0.0;
  int a = 0, b = 0;
  char comma = 0;
  while (overlaps >> unix_s >> comma >> a >> comma >> b >> comma >> gap_m) {
    events.row() << unix_s - supervised_since_unix_s << ",overlap," << a << '-' << b << ",gap "
                 << gap_m << " m\n";
  }
  events.Flush();
}

nlohmann::json RunSummary(const Scenario& scenario, const std::string& mode,
                          const SupervisionResult& result, const std::map<RobotId, pid_t>& pids) {
  nlohmann::json agents = nlohmann::json::array();
  std::uint64_t steps = 0;
  for (const RobotSpec& robot : scenario.robots) {
    nlohmann::json entry = {{"id", robot.id.value()},
                            {"radius_m", scenario.RadiusOf(agents.size())},
                            {"start", report::ToJson(robot.start)}};
    const std::size_t index = agents.size();
    if (index < result.cumulative_exposure.size())
      entry["cumulative_exposure"] = result.cumulative_exposure[index];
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
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& [i, j] : FinalContacts(scenario, result)) {
    const std::int32_t a = scenario.robots[i].id.value(), b = scenario.robots[j].id.value();
    contacts.push_back({a, b});
    agents[i]["contacts"].push_back(b);
    agents[j]["contacts"].push_back(a);
  }
  for (nlohmann::json& entry : agents) {
    if (!entry.contains("contacts")) entry["contacts"] = nlohmann::json::array();
  }
  nlohmann::json missions = nlohmann::json::array();
  for (const auto& [t_s, version] : result.missions) {
    missions.push_back({{"t", t_s},
                        {"version", version},
                        {"file", "missions/v" + std::to_string(version) + ".yaml"}});
  }
  return {{"scenario", scenario.name},
          {"mode", mode},
          {"missions", missions},
          {"outcome", result.converged ? "converged" : "not_converged"},
          {"converged", result.converged},
          {"interrupted", result.interrupted},
          {"time_s", result.time_s},
          {"startup_s", result.startup_s},
          {"steps", steps},
          {"H_initial", result.h_initial},
          {"H_final", result.h_final},
          {"path_exposure_weight", scenario.controller.path_exposure_weight},
          {"J_initial", result.j_initial},
          {"J_final", result.j_final},
          {"cumulative_exposure", TeamCumulativeExposure(result)},
          {"contacts", contacts},
          {"agents", agents}};
}

void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const nlohmann::json& summary) {
  run.WriteSummary(summary);
  report::FigureOptions figure;
  figure.title = scenario.name;
  figure.note =
      report::RunNote(scenario, result.h_final, result.j_final, TeamCumulativeExposure(result));
  std::vector<report::RobotTrack> tracks;
  for (const report::RobotTrack& t : result.tracks) {
    if (!t.path.empty()) tracks.push_back(t);
  }
  run.WriteFileAtomically("figure.svg",
                          report::RenderFigure(scenario, result.final_cells, tracks, figure));
  report::WriteReplay(run, scenario);
}

}  // namespace umbra::supervisor
