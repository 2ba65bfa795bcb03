#include "umbra/report/simulation_record.h"

#include "umbra/report/json_encoding.h"
#include "umbra/report/replay_html.h"
#include "umbra/report/svg_figure.h"

namespace umbra::report {
namespace {

// Robot id pairs of index pairs.
std::vector<std::pair<RobotId, RobotId>> IdPairs(const Scenario& scenario,
                                                 const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::pair<RobotId, RobotId>> out;
  for (const auto& [a, b] : pairs) out.emplace_back(scenario.robots[a].id, scenario.robots[b].id);
  return out;
}

// Pairs of robots touching at the end, by index.
std::vector<std::pair<int, int>> FinalContacts(const Simulation& sim) {
  std::vector<std::pair<int, int>> contacts;
  for (std::size_t i = 0; i < sim.controls().size(); ++i) {
    for (int j : sim.controls()[i].contacts) {
      if (static_cast<int>(i) < j) contacts.emplace_back(static_cast<int>(i), j);
    }
  }
  return contacts;
}

std::vector<AgentRunSummary> AgentSummaries(const Scenario& scenario, const Simulation& sim,
                                            const PathExposure& exposure) {
  std::vector<RobotId> ids;
  for (const RobotSpec& robot : scenario.robots) ids.push_back(robot.id);
  std::vector<AgentRunSummary> agents;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const AgentControl& c = sim.controls()[i];
    AgentRunSummary a;
    a.id = scenario.robots[i].id;
    a.radius_m = sim.radii()[i];
    a.start = scenario.robots[i].start;
    a.final_position = sim.positions()[i];
    a.kkt = c.projection.kkt;
    a.active_edges = c.projection.active_edges;
    a.multipliers = c.projection.multipliers;
    for (int j : c.contacts) a.contacts.push_back(ids[j]);
    a.constraints = ConstraintsToJson(c.constraints, ids);
    a.normalized_direction_m = c.normalized_direction_m;
    a.cumulative_exposure = exposure.cumulative(i);
    agents.push_back(std::move(a));
  }
  return agents;
}

}  // namespace

SimulationRecord::SimulationRecord(const Scenario& scenario)
    : scenario_(&scenario),
      robots_(scenario.robots.size()),
      path_exposure_(PreparedMixture::From(scenario.avoid), scenario.robots.size()) {}

void SimulationRecord::Append(const Simulation& sim) {
  const Evaluation& e = sim.evaluation();
  times_s_.push_back(sim.time_s());
  for (std::size_t i = 0; i < robots_; ++i) {
    positions_m_.push_back(sim.positions()[i].x());
    positions_m_.push_back(sim.positions()[i].y());
    path_exposure_.SampleValue(i, sim.time_s(), e.agents[i].point_exposure);
  }
  h_.push_back(e.H);
  coverage_.push_back(e.coverage);
  exposure_.push_back(e.exposure);
  exposure_rate_.push_back(e.point_exposure);
  j_.push_back(e.J);
}

void SimulationRecord::WriteRows(RunDirectory& run, std::size_t first) const {
  for (std::size_t f = first; f < frames(); ++f) {
    for (std::size_t i = 0; i < robots_; ++i) {
      const double* p = &positions_m_[(f * robots_ + i) * 2];
      run.AppendPose(times_s_[f], scenario_->robots[i].id, Vec2(p[0], p[1]));
    }
    run.AppendObjective(times_s_[f], h_[f], coverage_[f], exposure_[f], exposure_rate_[f], j_[f]);
  }
}

std::string SimulationOutcome(const Simulation& sim) {
  if (sim.singular()) return "singular";
  return sim.converged() ? "converged" : "not_converged";
}

RunSummary SimulationSummary(const Scenario& scenario, const Simulation& sim,
                             const SimulationRecord& record, double wall_s, bool interrupted) {
  RunSummary summary;
  summary.scenario = scenario.name;
  summary.mode = "simulate";
  summary.outcome = SimulationOutcome(sim);
  summary.converged = sim.converged();
  summary.interrupted = interrupted;
  summary.time_s = sim.time_s();
  summary.steps = sim.steps();
  summary.wall_time_s = wall_s;
  summary.h_initial = record.h().front();
  summary.h_final = sim.evaluation().H;
  summary.path_exposure_weight = scenario.controller.path_exposure_weight;
  summary.j_initial = record.j().front();
  summary.j_final = sim.evaluation().J;
  summary.cumulative_exposure = record.path_exposure().team_cumulative();
  summary.min_separation_m = sim.min_separation_m();
  summary.overlaps = sim.overlaps();
  summary.contacts = IdPairs(scenario, FinalContacts(sim));
  summary.agents = AgentSummaries(scenario, sim, record.path_exposure());
  if (sim.singular()) {
    summary.coincident = IdPairs(scenario, sim.coincident_pairs());
    summary.singular_time_s = sim.singular_time_s();
  }
  return summary;
}

std::string SimulationFigure(const Scenario& scenario, const Simulation& sim,
                             const SimulationRecord& record, int shading_cells) {
  std::vector<RobotTrack> tracks;
  for (std::size_t i = 0; i < record.robots(); ++i) {
    RobotTrack track{scenario.robots[i].id, {}};
    for (std::size_t f = 0; f < record.frames(); ++f) {
      const double* p = &record.positions_m()[(f * record.robots() + i) * 2];
      track.path.emplace_back(p[0], p[1]);
    }
    tracks.push_back(std::move(track));
  }
  std::vector<ConvexPolygon> cells;
  for (const AgentTerms& a : sim.evaluation().agents) cells.push_back(a.cell);
  FigureOptions figure;
  figure.shading_cells = shading_cells;
  figure.title = scenario.name;
  figure.note = RunNote(scenario, sim.evaluation().H, sim.evaluation().J,
                        record.path_exposure().team_cumulative());
  return RenderFigure(scenario, cells, tracks, figure);
}

void WriteSimulationRun(const std::filesystem::path& dir, const Scenario& scenario,
                        const SimulationRecord& record, const std::string& figure_svg,
                        const RunSummary& summary) {
  RunDirectory run(dir);
  record.WriteRows(run, 0);
  run.Flush();
  run.WriteFileAtomically("figure.svg", figure_svg);
  WriteReplay(run, scenario);
  run.WriteSummary(summary);
}

}  // namespace umbra::report
