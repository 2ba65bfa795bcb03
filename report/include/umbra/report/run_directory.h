// A run directory, written as the run goes so that a killed run leaves
// readable data: CSV rows are flushed, whole files are replaced atomically.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::report {

/// The files of one run: trajectory.csv, objective.csv, summary.json, figure.svg.
class RunDirectory {
 public:
  /// Creates `dir` and its parents and opens the CSV logs with their headers.
  /// Throws std::runtime_error naming the path when it cannot be written.
  explicit RunDirectory(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }

  /// One trajectory row `t,id,x,y` (seconds, metres).
  void AppendPose(double t_s, RobotId id, const Vec2& position);
  /// One objective row `t,H,coverage,exposure`.
  void AppendObjective(double t_s, double h, double coverage, double exposure);
  /// Pushes buffered rows to the OS (call once per recorded step).
  void Flush();

  /// Writes `name` in the directory atomically (temporary file, then rename).
  void WriteFileAtomically(const std::string& name, const std::string& content) const;
  /// summary.json, pretty-printed, atomically.
  void WriteSummary(const nlohmann::json& summary) const;

 private:
  std::filesystem::path dir_;
  std::ofstream trajectory_;
  std::ofstream objective_;
};

}  // namespace umbra::report
