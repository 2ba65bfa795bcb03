// A run directory, written as the run goes so that a killed run leaves
// readable data: CSV rows are flushed, whole files are replaced atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/report/run_summary.h"

namespace umbra::report {

/// A CSV file whose header is written at once and whose rows reach the OS on Flush().
class CsvLog {
 public:
  /// Truncates `file` and writes `header`. Throws std::runtime_error naming the file.
  CsvLog(const std::filesystem::path& file, const std::string& header);
  /// Writes rows not yet flushed (the observer is not told).
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  /// One row; the caller formats the comma-separated cells.
  std::ostream& row() { return pending_; }
  /// Writes the rows since the last Flush to the file and to the observer.
  void Flush();
  /// Runs on Flush for every row written since the previous one (without its
  /// newline), after it reached the file: a live view of the log.
  void OnRows(std::function<void(const std::string& row)> observer) {
    observer_ = std::move(observer);
  }

 private:
  std::ofstream out_;
  std::ostringstream pending_;
  std::function<void(const std::string&)> observer_;
};

/// One agent's published state, as states.csv records it.
struct AgentStateRow {
  RobotId id;
  Vec2 position = Vec2::Zero();      ///< m
  Vec2 velocity_mps = Vec2::Zero();  ///< commanded
  double mass1 = 0.0;
  double mass2 = 0.0;
  double direction_m = 0.0;  ///< |d_i|, m
  bool converged = false;
  bool kkt = false;
  std::uint64_t seq = 0;
};

/// The files of one run: trajectory.csv, objective.csv, summary.json, figure.svg
/// (and, for distributed runs, states.csv).
class RunDirectory {
 public:
  /// Creates `dir` and its parents and opens the CSV logs with their headers.
  /// Throws std::runtime_error naming the path when it cannot be written.
  explicit RunDirectory(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }

  /// One trajectory row `t,id,x,y` (seconds, metres).
  void AppendPose(double t_s, RobotId id, const Vec2& position);
  /// One objective row `t,H,coverage,exposure,exposure_rate,J`: exposure_rate
  /// is Σ_i φ2(x_i) (PathExposure), J = H - k3·exposure_rate.
  void AppendObjective(double t_s, double h, double coverage, double exposure, double exposure_rate,
                       double j);
  /// Appends a row to states.csv (opened on the first one):
  /// `t,id,x,y,vx,vy,mass1,mass2,direction_m,converged,kkt,seq`.
  void AppendState(double t_s, const AgentStateRow& state);
  /// Pushes buffered rows to the OS (call once per recorded step).
  void Flush();

  /// Writes `name` in the directory atomically (temporary file, then rename).
  void WriteFileAtomically(const std::string& name, const std::string& content) const;
  /// summary.json, pretty-printed, atomically.
  void WriteSummary(const RunSummary& summary) const;
  /// A mission version the team ran from t_s on: missions/v<version>.yaml
  /// (the YAML, atomically) and a row `t,version,file` of missions/missions.csv.
  void RecordMission(std::uint32_t version, double t_s, const std::string& yaml);

 private:
  std::filesystem::path dir_;
  CsvLog trajectory_;
  CsvLog objective_;
  std::unique_ptr<CsvLog> states_;
  std::unique_ptr<CsvLog> missions_;
};

}  // namespace umbra::report
