// replay.html's renderer: the page around the frames (replay_frames.cc).
#include "umbra/report/replay_html.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "markup.h"
#include "replay_page.h"
#include "seen_scale.h"
#include "umbra/core/contact_safety.h"
#include "umbra/report/map_script.h"

namespace umbra::report {
namespace {

// Rounds to `digits` significant digits, so the embedded JSON stays small.
double RoundSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double magnitude = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
  return std::round(v * magnitude) / magnitude;
}

// Rounds to a fixed quantum (metres for positions).
double RoundTo(double v, double quantum) { return std::round(v / quantum) * quantum; }

using internal::EscapeMarkup;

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

}  // namespace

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

void WriteReplay(const RunDirectory& run, const Scenario& scenario, const ReplayOptions& options) {
  run.WriteFileAtomically("replay.html",
                          RenderReplay(scenario, ReadReplayInput(run.path()), options));
}

}  // namespace umbra::report
