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
                          report::CsvLog& events, report::RunSummary& summary) {
  std::ifstream state_file(logs / "sim-state.json");
  const nlohmann::json state = nlohmann::json::parse(state_file, nullptr, false);
  if (state.is_object() && state.contains("min_separation_m") &&
      state["min_separation_m"].is_number()) {
    summary.min_separation_m = state["min_separation_m"].get<double>();
    summary.overlaps = state.value("overlaps", 0);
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

report::RunSummary RunSummary(const Scenario& scenario, const std::string& mode,
                              const SupervisionResult& result,
                              const std::map<RobotId, pid_t>& pids) {
  report::RunSummary summary;
  std::uint64_t steps = 0;
  for (std::size_t index = 0; index < scenario.robots.size(); ++index) {
    const RobotSpec& robot = scenario.robots[index];
    report::AgentRunSummary entry;
    entry.id = robot.id;
    entry.radius_m = scenario.RadiusOf(index);
    entry.start = robot.start;
    if (index < result.cumulative_exposure.size())
      entry.cumulative_exposure = result.cumulative_exposure[index];
    if (const auto pose = result.final_positions.find(robot.id);
        pose != result.final_positions.end())
      entry.final_position = pose->second;
    entry.alive = false;
    if (const auto state = result.agents.find(robot.id); state != result.agents.end()) {
      const AgentRecord& r = state->second;
      entry.kkt = r.kkt;
      entry.converged = r.converged;
      entry.active_edges = r.active_edges;
      entry.guid = r.writer_guid;
      entry.alive = r.alive;
      entry.normalized_direction_m = r.direction_m;
      steps = std::max(steps, r.seq);
    }
    if (const auto pid = pids.find(robot.id); pid != pids.end()) entry.pid = pid->second;
    summary.agents.push_back(std::move(entry));
  }
  for (const auto& [i, j] : FinalContacts(scenario, result)) {
    const RobotId a = scenario.robots[i].id, b = scenario.robots[j].id;
    summary.contacts.emplace_back(a, b);
    summary.agents[i].contacts.push_back(b);
    summary.agents[j].contacts.push_back(a);
  }
  summary.missions.emplace();
  for (const auto& [t_s, version] : result.missions) summary.missions->push_back({t_s, version});
  summary.scenario = scenario.name;
  summary.mode = mode;
  summary.outcome = result.converged             ? "converged"
                    : !result.coincident.empty() ? "singular"
                                                 : "not_converged";
  summary.coincident = result.coincident;
  summary.singular_time_s = result.singular_time_s;
  summary.converged = result.converged;
  summary.interrupted = result.interrupted;
  summary.time_s = result.time_s;
  summary.startup_s = result.startup_s;
  summary.steps = steps;
  summary.h_initial = result.h_initial;
  summary.h_final = result.h_final;
  summary.path_exposure_weight = scenario.controller.path_exposure_weight;
  summary.j_initial = result.j_initial;
  summary.j_final = result.j_final;
  summary.cumulative_exposure = TeamCumulativeExposure(result);
  return summary;
}

void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const report::RunSummary& summary) {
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
