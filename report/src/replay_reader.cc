// replay.html's reader: a run directory's trajectory.csv and objective.csv.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "umbra/report/replay_html.h"

namespace umbra::report {
namespace {

// Opens a CSV whose header starts with `first_columns`; returns its column count.
std::size_t OpenCsv(const std::filesystem::path& file, const std::string& first_columns,
                    std::ifstream* in) {
  in->open(file);
  std::string header;
  if (!*in || !std::getline(*in, header)) throw std::runtime_error("cannot read " + file.string());
  if (header.rfind(first_columns, 0) != 0) {
    throw std::runtime_error(file.string() + ": unexpected header '" + header + "'");
  }
  return static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

// Splits a row into exactly `count` finite numbers; false otherwise (a row cut
// short by a killed run, say).
bool ParseCells(const std::string& line, std::size_t count, std::vector<double>* cells) {
  cells->clear();
  std::istringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    std::size_t used = 0;
    try {
      cells->push_back(std::stod(cell, &used));
    } catch (const std::exception&) {
      return false;
    }
    if (used != cell.size() || !std::isfinite(cells->back())) return false;
  }
  return cells->size() == count;
}

}  // namespace

ReplayInput ReadReplayInput(const std::filesystem::path& run_dir) {
  ReplayInput input;
  std::vector<double> cells;
  std::string line;
  std::ifstream trajectory, objective;
  const std::size_t pose_columns = OpenCsv(run_dir / "trajectory.csv", "t,id,x,y", &trajectory);
  while (std::getline(trajectory, line)) {
    if (!ParseCells(line, pose_columns, &cells)) continue;
    if (!(cells[1] >= 1.0 && cells[1] <= 2147483647.0 && cells[1] == std::floor(cells[1])))
      continue;
    input.poses.push_back(
        {cells[0], RobotId(static_cast<std::int32_t>(cells[1])), Vec2(cells[2], cells[3])});
  }
  const std::size_t objective_columns = OpenCsv(run_dir / "objective.csv", "t,H", &objective);
  while (std::getline(objective, line)) {
    if (ParseCells(line, objective_columns, &cells))
      input.objective.push_back({cells[0], cells[1]});
  }
  return input;
}

}  // namespace umbra::report
