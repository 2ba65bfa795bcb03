// `umbra simulate SCENARIO.yaml --out DIR`: the single-process reference run.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"
#include "umbra/report/replay_html.h"
#include "umbra/report/run_directory.h"
#include "umbra/report/simulation_record.h"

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

// Appends the current step to the record and to the run's CSVs.
void Record(const Simulation& sim, report::SimulationRecord& record, report::RunDirectory& run) {
  record.Append(sim);
  record.WriteRows(run, record.frames() - 1);
  run.Flush();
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
  report::SimulationRecord record(scenario);
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const bool live = !options.quiet && ::isatty(STDERR_FILENO);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Record(sim, record, run);
  run.WriteSummary(report::SimulationSummary(scenario, sim, record, 0.0, false));
  double last_progress_s = 0.0;
  while (!g_interrupted && sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
    Record(sim, record, run);
    if (live && wall_s() - last_progress_s > 0.2) {
      ShowProgress(sim, false);
      last_progress_s = wall_s();
    }
  }
  if (live) ShowProgress(sim, true);
  run.WriteFileAtomically("figure.svg",
                          report::SimulationFigure(scenario, sim, record, options.shading_cells));
  report::WriteReplay(run, scenario);
  const report::RunSummary summary =
      report::SimulationSummary(scenario, sim, record, wall_s(), g_interrupted != 0);
  run.WriteSummary(summary);
  if (sim.singular()) {
    std::fprintf(stderr, "umbra simulate: singular: %s\n",
                 report::SingularMessage(summary.coincident, sim.singular_time_s()).c_str());
  }
  const std::string& outcome = summary.outcome;
  std::printf(
      "%s: %s after %d steps (%.2f s simulated, %.2f s wall), H %.10g -> %.10g, min separation "
      "%.4g m; "
      "wrote %s\n",
      scenario.name.c_str(), outcome.c_str(), sim.steps(), sim.time_s(), wall_s(),
      record.h().front(), sim.evaluation().H, sim.min_separation_m(), out.c_str());
  if (sim.singular()) return kSingular;
  return sim.converged() ? kConverged : kNotConverged;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sim = app.add_subcommand("simulate", "Run the controller in one process (no DDS)");
  sim->add_option("scenario", options->scenario, "Scenario YAML")->required();
  sim->add_option("--out", options->out, "Run directory (default runs/<scenario name>)");
  sim->add_option("--shade", options->shading_cells,
                  "Shade k1·φ1 - k2·φ2 on N×N cells in figure.svg")
      ->check(CLI::Range(0, 400));
  sim->add_flag("--quiet", options->quiet, "No live progress line");
  sim->callback([options, exit_code] {
    report::RunVerb("simulate", exit_code, [&] { return RunSimulate(*options); });
  });
}

}  // namespace umbra::cli
