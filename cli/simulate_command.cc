// `umbra simulate SCENARIO.yaml --out DIR`: the single-process reference run.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "umbra/core/path_exposure.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"
#include "umbra/report/json_encoding.h"
#include "umbra/report/replay_html.h"
#include "umbra/report/run_directory.h"
#include "umbra/report/svg_figure.h"

namespace umbra::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }

struct SimulateOptions {
  std::string scenario;
  std::string out;
  int shading_cells = 0;
  bool quiet = false;
};

void Record(const Simulation& sim, const Scenario& scenario, report::RunDirectory& run,
            std::vector<report::RobotTrack>& tracks, PathExposure& exposure) {
  const Evaluation& e = sim.evaluation();
  for (std::size_t i = 0; i < sim.positions().size(); ++i) {
    run.AppendPose(sim.time_s(), scenario.robots[i].id, sim.positions()[i]);
    tracks[i].path.push_back(sim.positions()[i]);
    exposure.SampleValue(i, sim.time_s(), e.agents[i].point_exposure);
  }
  run.AppendObjective(sim.time_s(), e.H, e.coverage, e.exposure, e.point_exposure, e.J);
  run.Flush();
}

std::string Outcome(const Simulation& sim) {
  if (sim.singular()) return "singular";
  return sim.converged() ? "converged" : "not_converged";
}

// Robot id pairs, [[i, j], ...].
nlohmann::json IdPairs(const Scenario& scenario, const std::vector<std::pair<int, int>>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [a, b] : pairs) out.push_back({scenario.robots[a].id.value(), scenario.robots[b].id.value()});
  return out;
}

// Pairs of robots touching at the end, by id.
std::vector<std::pair<int, int>> FinalContacts(const Simulation& sim) {
  std::vector<std::pair<int, int>> contacts;
  for (std::size_t i = 0; i < sim.controls().size(); ++i) {
    for (int j : sim.controls()[i].contacts) {
      if (static_cast<int>(i) < j) contacts.emplace_back(static_cast<int>(i), j);
    }
  }
  return contacts;
}

nlohmann::json Summary(const Scenario& scenario, const Simulation& sim, const Evaluation& initial,
                       const PathExposure& exposure, double wall_s, bool interrupted) {
  std::vector<RobotId> ids;
  for (const RobotSpec& robot : scenario.robots) ids.push_back(robot.id);
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const AgentControl& c = sim.controls()[i];
    agents.push_back({{"id", scenario.robots[i].id.value()},
                      {"radius_m", sim.radii()[i]},
                      {"start", report::ToJson(scenario.robots[i].start)},
                      {"final", report::ToJson(sim.positions()[i])},
                      {"kkt", c.projection.kkt},
                      {"active_edges", c.projection.active_edges},
                      {"multipliers", c.projection.multipliers},
                      {"contacts", report::ContactIds(c.contacts, ids)},
                      {"constraints", report::ConstraintsToJson(c.constraints, ids)},
                      {"normalized_direction_m", c.normalized_direction_m},
                      {"cumulative_exposure", exposure.cumulative(i)}});
  }
  nlohmann::json summary = {{"scenario", scenario.name},   {"mode", "simulate"},
                            {"outcome", Outcome(sim)},     {"converged", sim.converged()},
                            {"interrupted", interrupted},  {"time_s", sim.time_s()},
                            {"steps", sim.steps()},        {"wall_time_s", wall_s},
                            {"H_initial", initial.H},      {"H_final", sim.evaluation().H},
                            {"path_exposure_weight", scenario.controller.path_exposure_weight},
                            {"J_initial", initial.J},      {"J_final", sim.evaluation().J},
                            {"cumulative_exposure", exposure.team_cumulative()},
                            {"min_separation_m", sim.min_separation_m()},
                            {"overlaps", sim.overlaps()},
                            {"contacts", IdPairs(scenario, FinalContacts(sim))},
                            {"agents", agents}};
  if (sim.singular()) {
    summary["coincident"] = IdPairs(scenario, sim.coincident_pairs());
    summary["singular_time_s"] = sim.singular_time_s();
  }
  return summary;
}

// "robots 2 and 7, 3 and 4"
std::string DescribePairs(const Scenario& scenario, const std::vector<std::pair<int, int>>& pairs) {
  std::string text;
  for (const auto& [a, b] : pairs) {
    text += (text.empty() ? "" : ", ") + scenario.robots[a].id.ToString() + " and " + scenario.robots[b].id.ToString();
  }
  return "robots " + text;
}

void ShowProgress(const Simulation& sim, bool final_line) {
  std::fprintf(stderr, "\r[simulate] step %6d  t %8.2f s  H %.10g  max|d| %.3e m%s", sim.steps(),
               sim.time_s(), sim.evaluation().H, sim.max_normalized_direction_m(),
               final_line ? "\n" : "");
}

int RunSimulate(const SimulateOptions& options) {
  const Scenario scenario = LoadScenario(options.scenario);
  const std::string out = options.out.empty() ? "runs/" + scenario.name : options.out;
  report::RunDirectory run(out);
  Simulation sim(scenario);
  std::vector<report::RobotTrack> tracks;
  for (const RobotSpec& robot : scenario.robots) tracks.push_back({robot.id, {}});
  const Evaluation initial = sim.evaluation();
  const double h_initial = initial.H;
  PathExposure exposure(PreparedMixture::From(scenario.avoid), scenario.robots.size());
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const bool live = !options.quiet && ::isatty(STDERR_FILENO);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Record(sim, scenario, run, tracks, exposure);
  run.WriteSummary(Summary(scenario, sim, initial, exposure, 0.0, false));
  double last_progress_s = 0.0;
  while (!g_interrupted && sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
    Record(sim, scenario, run, tracks, exposure);
    if (live && wall_s() - last_progress_s > 0.2) {
      ShowProgress(sim, false);
      last_progress_s = wall_s();
    }
  }
  if (live) ShowProgress(sim, true);
  std::vector<ConvexPolygon> cells;
  for (const AgentTerms& a : sim.evaluation().agents) cells.push_back(a.cell);
  report::FigureOptions figure;
  figure.shading_cells = options.shading_cells;
  figure.title = scenario.name;
  figure.note = report::RunNote(scenario, sim.evaluation().H, sim.evaluation().J, exposure.team_cumulative());
  run.WriteFileAtomically("figure.svg", report::RenderFigure(scenario, cells, tracks, figure));
  report::WriteReplay(run, scenario);
  run.WriteSummary(Summary(scenario, sim, initial, exposure, wall_s(), g_interrupted != 0));
  if (sim.singular()) {
    std::fprintf(stderr,
                 "umbra simulate: singular: %s met on one point at t = %.2f s (point robots, radius 0: the "
                 "paper's flow may bring robots together, Sec. VII); give the robots a body with robot_radius_m "
                 "or radius_m to prevent it\n",
                 DescribePairs(scenario, sim.coincident_pairs()).c_str(), sim.singular_time_s());
  }
  std::printf("%s: %s after %d steps (%.2f s simulated, %.2f s wall), H %.10g -> %.10g, min separation %.4g m; "
              "wrote %s\n",
              scenario.name.c_str(), Outcome(sim).c_str(), sim.steps(), sim.time_s(), wall_s(), h_initial,
              sim.evaluation().H, sim.min_separation_m(), out.c_str());
  if (sim.singular()) return kSingular;
  return sim.converged() ? kConverged : kNotConverged;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sim = app.add_subcommand("simulate", "Run the controller in one process (no DDS)");
  sim->add_option("scenario", options->scenario, "Scenario YAML")->required();
  sim->add_option("--out", options->out, "Run directory (default runs/<scenario name>)");
  sim->add_option("--shade", options->shading_cells, "Shade k1·φ1 - k2·φ2 on N×N cells in figure.svg")
      ->check(CLI::Range(0, 400));
  sim->add_flag("--quiet", options->quiet, "No live progress line");
  sim->callback([options, exit_code] {
    try {
      *exit_code = RunSimulate(*options);
    } catch (const std::exception& e) {
      std::cerr << "umbra simulate: error: " << e.what() << '\n';
      *exit_code = kBadInput;
    }
  });
}

}  // namespace umbra::cli
