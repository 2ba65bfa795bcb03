// What `umbra simulate` records of a run, shared by the CLI and the Python
// package so that both write the same run directory.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "umbra/core/path_exposure.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"
#include "umbra/report/run_directory.h"
#include "umbra/report/run_summary.h"

namespace umbra::report {

/// Every recorded step of a simulation, in memory: its time, every robot's
/// position and the objective's terms, and each robot's cumulative exposure.
class SimulationRecord {
 public:
  /// Precondition: scenario validated; it outlives the record.
  explicit SimulationRecord(const Scenario& scenario);

  /// Appends the simulation's current step (a simulation of `scenario`).
  void Append(const Simulation& sim);
  /// Appends frames [first, frames()) to the run's trajectory.csv and objective.csv.
  void WriteRows(RunDirectory& run, std::size_t first) const;

  std::size_t frames() const { return times_s_.size(); }
  std::size_t robots() const { return robots_; }
  const std::vector<double>& times_s() const { return times_s_; }
  /// Frame f, robot i: x at [(f·robots() + i)·2], y after it; metres.
  const std::vector<double>& positions_m() const { return positions_m_; }
  const std::vector<double>& h() const { return h_; }
  const std::vector<double>& coverage() const { return coverage_; }
  const std::vector<double>& exposure() const { return exposure_; }
  /// Σ_i φ2(x_i) at each frame.
  const std::vector<double>& exposure_rate() const { return exposure_rate_; }
  const std::vector<double>& j() const { return j_; }
  const PathExposure& path_exposure() const { return path_exposure_; }

 private:
  const Scenario* scenario_;
  std::size_t robots_;
  std::vector<double> times_s_, positions_m_, h_, coverage_, exposure_, exposure_rate_, j_;
  PathExposure path_exposure_;
};

/// "converged", "not_converged" or "singular".
std::string SimulationOutcome(const Simulation& sim);

/// summary.json of `umbra simulate`. Precondition: record has a frame.
RunSummary SimulationSummary(const Scenario& scenario, const Simulation& sim,
                             const SimulationRecord& record, double wall_s, bool interrupted);

/// figure.svg of the run so far: final cells, paths, `shading_cells` (0: off).
std::string SimulationFigure(const Scenario& scenario, const Simulation& sim,
                             const SimulationRecord& record, int shading_cells);

/// A finished simulation's whole run directory at once: trajectory.csv,
/// objective.csv, figure.svg, replay.html and `summary`. Throws
/// std::runtime_error naming a path that cannot be written.
void WriteSimulationRun(const std::filesystem::path& dir, const Scenario& scenario,
                        const SimulationRecord& record, const std::string& figure_svg,
                        const RunSummary& summary);

}  // namespace umbra::report
