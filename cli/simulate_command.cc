// `umbra simulate SCENARIO.yaml --out DIR`: the single-process reference run.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "commands.h"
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
            std::vector<report::RobotTrack>& tracks) {
  for (std::size_t i = 0; i < sim.positions().size(); ++i) {
    run.AppendPose(sim.time_s(), scenario.robots[i].id, sim.positions()[i]);
    tracks[i].path.push_back(sim.positions()[i]);
  }
  const Evaluation& e = sim.evaluation();
  run.AppendObjective(sim.time_s(), e.H, e.coverage, e.exposure);
  run.Flush();
}

nlohmann::json Summary(const Scenario& scenario, const Simulation& sim, double h_initial,
                       double wall_s, bool interrupted) {
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const Projection& p = sim.controls()[i].projection;
    agents.push_back({{"id", scenario.robots[i].id.value()},
                      {"start", report::ToJson(scenario.robots[i].start)},
                      {"final", report::ToJson(sim.positions()[i])},
                      {"kkt", p.kkt},
                      {"active_edges", p.active_edges},
                      {"multipliers", p.multipliers},
                      {"normalized_direction_m", sim.controls()[i].normalized_direction_m}});
  }
  return {{"scenario", scenario.name},   {"mode", "simulate"},
          {"converged", sim.converged()}, {"interrupted", interrupted},
          {"time_s", sim.time_s()},       {"steps", sim.steps()},
          {"wall_time_s", wall_s},        {"H_initial", h_initial},
          {"H_final", sim.evaluation().H}, {"agents", agents}};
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
  const double h_initial = sim.evaluation().H;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const bool live = !options.quiet && ::isatty(STDERR_FILENO);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Record(sim, scenario, run, tracks);
  run.WriteSummary(Summary(scenario, sim, h_initial, 0.0, false));
  double last_progress_s = 0.0;
  while (!g_interrupted && sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
    Record(sim, scenario, run, tracks);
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
  run.WriteFileAtomically("figure.svg", report::RenderFigure(scenario, cells, tracks, figure));
  report::WriteReplay(run, scenario);
  run.WriteSummary(Summary(scenario, sim, h_initial, wall_s(), g_interrupted != 0));
  std::printf("%s: %s after %d steps (%.2f s simulated, %.2f s wall), H %.10g -> %.10g; wrote %s\n",
              scenario.name.c_str(), sim.converged() ? "converged" : "not converged", sim.steps(),
              sim.time_s(), wall_s(), h_initial, sim.evaluation().H, out.c_str());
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
