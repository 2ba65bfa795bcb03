#include "umbra/report/replay_html.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "markup.h"
#include "replay_page.h"
#include "seen_scale.h"
#include "umbra/core/check.h"
#include "umbra/core/contact_safety.h"
#include "umbra/report/map_script.h"

namespace umbra::report {
namespace {

// Two frame times closer than this are the same sample, s.
constexpr double kSameTime_s = 1e-9;

// Rounds to `digits` significant digits, so the embedded JSON stays small.
double RoundSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double magnitude = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
  return std::round(v * magnitude) / magnitude;
}

// Rounds to a fixed quantum (metres for positions).
double RoundTo(double v, double quantum) { return std::round(v / quantum) * quantum; }

std::vector<double> SortedUnique(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (out.empty() || t - out.back() > kSameTime_s) out.push_back(t);
  }
  return out;
}

using internal::EscapeMarkup;
using internal::EvenIndices;

// JSON that can sit inside <script>: '<' only occurs in strings, where \u003c is the same.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

nlohmann::json Points(const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& p : points) out.push_back({p.x(), p.y()});
  return out;
}

nlohmann::json Means(const GaussianMixture& mixture) {
  std::vector<Vec2> means;
  for (const GaussianComponent& c : mixture.components) means.push_back(c.mean);
  return Points(means);
}

// φ2 at each robot in each frame, in the shades of figure.svg (seen_scale.h);
// empty when no observer sees a path.
nlohmann::json SeenLevels(const Scenario& scenario, const ReplayFrames& frames, double* largest) {
  std::vector<Vec2> points;
  for (const auto& row : frames.positions) {
    for (const std::optional<Vec2>& p : row) {
      if (p) points.push_back(*p);
    }
  }
  const detail::SeenScale scale(scenario.avoid, points);
  *largest = scale.largest();
  nlohmann::json levels = nlohmann::json::array();
  if (scale.empty()) return levels;
  for (const auto& row : frames.positions) {
    nlohmann::json frame = nlohmann::json::array();
    for (const std::optional<Vec2>& p : row) frame.push_back(p ? scale.Level(*p) : 0);
    levels.push_back(std::move(frame));
  }
  return levels;
}

nlohmann::json ReplayData(const Scenario& scenario, const ReplayFrames& frames) {
  const double quantum_m = std::pow(10.0, std::floor(std::log10(scenario.region.Diameter())) - 5);
  nlohmann::json ids = nlohmann::json::array(), t = nlohmann::json::array();
  nlohmann::json h = nlohmann::json::array(), rows = nlohmann::json::array();
  nlohmann::json radii = nlohmann::json::array();
  for (RobotId id : frames.ids) {
    ids.push_back(id.value());
    double radius_m = 0.0;
    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      if (scenario.robots[i].id == id) radius_m = scenario.RadiusOf(i);
    }
    radii.push_back(radius_m);
  }
  double seen_top = 0.0;
  const nlohmann::json seen = SeenLevels(scenario, frames, &seen_top);
  for (std::size_t f = 0; f < frames.t_s.size(); ++f) {
    t.push_back(RoundSignificant(frames.t_s[f], 9));
    h.push_back(frames.h[f] ? nlohmann::json(RoundSignificant(*frames.h[f], 9)) : nlohmann::json());
    nlohmann::json row = nlohmann::json::array();
    for (const std::optional<Vec2>& p : frames.positions[f]) {
      row.push_back(p ? nlohmann::json(RoundTo(p->x(), quantum_m)) : nlohmann::json());
      row.push_back(p ? nlohmann::json(RoundTo(p->y(), quantum_m)) : nlohmann::json());
    }
    rows.push_back(std::move(row));
  }
  return {{"name", scenario.name},
          {"region", Points(scenario.region.vertices())},
          {"interest", Means(scenario.interest)},
          {"avoid", Means(scenario.avoid)},
          {"ids", ids},
          {"radii", radii},
          {"touching", TouchingGap_m(scenario)},
          {"t", t},
          {"H", h},
          {"frames", rows},
          {"seen", seen},
          {"seen_top", seen_top}};
}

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

void ReplayOptions::Validate() const {
  ThrowUnless(max_frames >= 2, "ReplayOptions.max_frames", ">= 2", static_cast<double>(max_frames));
}

ReplayFrames ResampleFrames(const ReplayInput& input, std::size_t max_frames) {
  ReplayFrames frames;
  std::map<RobotId, std::vector<PoseRow>> tracks;
  for (const PoseRow& p : input.poses) tracks[p.id].push_back(p);
  std::vector<double> grid;
  for (const ObjectiveRow& o : input.objective) grid.push_back(o.t_s);
  double last_pose_s = -INFINITY;
  for (auto& [id, rows] : tracks) {
    frames.ids.push_back(id);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const PoseRow& a, const PoseRow& b) { return a.t_s < b.t_s; });
    last_pose_s = std::max(last_pose_s, rows.back().t_s);
    if (input.objective.empty()) {
      for (const PoseRow& p : rows) grid.push_back(p.t_s);
    }
  }
  grid = SortedUnique(std::move(grid));
  if (!tracks.empty() && (grid.empty() || last_pose_s > grid.back() + kSameTime_s))
    grid.push_back(last_pose_s);
  std::vector<ObjectiveRow> objective = input.objective;
  std::stable_sort(objective.begin(), objective.end(),
                   [](const ObjectiveRow& a, const ObjectiveRow& b) { return a.t_s < b.t_s; });
  std::vector<std::size_t> next(frames.ids.size(), 0);  // per robot: first row after the frame
  std::size_t next_objective = 0;
  for (std::size_t k : EvenIndices(grid.size(), max_frames)) {
    const double t = grid[k];
    frames.t_s.push_back(t);
    std::vector<std::optional<Vec2>> row;
    std::size_t r = 0;
    for (const auto& [id, rows] : tracks) {
      while (next[r] < rows.size() && rows[next[r]].t_s <= t + kSameTime_s) ++next[r];
      row.push_back(next[r] > 0 ? std::optional<Vec2>(rows[next[r] - 1].position) : std::nullopt);
      ++r;
    }
    frames.positions.push_back(std::move(row));
    while (next_objective < objective.size() && objective[next_objective].t_s <= t + kSameTime_s)
      ++next_objective;
    frames.h.push_back(next_objective > 0 ? std::optional<double>(objective[next_objective - 1].h)
                                          : std::nullopt);
  }
  return frames;
}

std::string RenderReplay(const Scenario& scenario, const ReplayInput& input,
                         const ReplayOptions& options) {
  options.Validate();
  const ReplayFrames frames = ResampleFrames(input, options.max_frames);
  const std::string title = EscapeMarkup(options.title.empty() ? scenario.name : options.title);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << title
      << " - Umbra replay</title>" << detail::kReplayMeta << "<style>\n"
      << assets::kReplayStyle << "</style>\n<script>\n"
      << kErrorCatcher << "</script>\n"
      << "</head>\n"
      << "<body data-robots=\"" << frames.ids.size() << "\" data-frames=\"" << frames.t_s.size()
      << "\" data-errors=\"\">\n<h1>" << title << "</h1>\n"
      << "<p class=\"info\"><span id=\"robot-count\"></span> robots, <span "
         "id=\"frame-count\"></span> "
         "frames; t = <span id=\"time-label\">-</span> s, H = <span id=\"h-label\">-</span>"
         " (red region, blue Voronoi cells, black paths, shaded red where an observer sees them,"
         " &#9661; interest, &#9651; avoid)<span id=\"seen-label\"></span></p>\n"
      << "<div class=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
         "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"time\">"
         "<select id=\"speed\" aria-label=\"speed\"><option value=\"0.25\">0.25x</option>"
         "<option value=\"0.5\">0.5x</option><option value=\"1\" selected>1x</option>"
         "<option value=\"2\">2x</option><option value=\"4\">4x</option></select></div>\n"
      << "<canvas id=\"map\"></canvas>\n<canvas id=\"plot\"></canvas>\n"
      << "<script type=\"application/json\" id=\"replay-data\">"
      << ScriptSafe(ReplayData(scenario, frames).dump()) << "</script>\n"
      << "<script>\n"
      << kMapScript << assets::kReplayScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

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

void WriteReplay(const RunDirectory& run, const Scenario& scenario, const ReplayOptions& options) {
  run.WriteFileAtomically("replay.html",
                          RenderReplay(scenario, ReadReplayInput(run.path()), options));
}

}  // namespace umbra::report
