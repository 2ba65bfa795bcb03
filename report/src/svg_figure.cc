#include "umbra/report/svg_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "markup.h"
#include "seen_scale.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/joint_projection.h"

namespace umbra::report {
namespace {

// Longest polyline drawn per robot; longer paths are decimated evenly.
constexpr std::size_t kMaxPathPoints = 1500;
// Height of the caption band under the drawing, px.
constexpr double kCaption_px = 18.0;

class Canvas {
 public:
  Canvas(const Box& box, int width_px, double caption_px) : box_(box) {
    const Vec2 size = box.hi - box.lo;
    scale_ = (width_px - 2.0 * kMargin) / size.x();
    width_ = width_px;
    plot_height_ = size.y() * scale_ + 2.0 * kMargin;
    height_ = static_cast<int>(std::ceil(plot_height_ + caption_px));
  }
  Vec2 Map(const Vec2& q) const {
    return {kMargin + (q.x() - box_.lo.x()) * scale_,
            plot_height_ - kMargin - (q.y() - box_.lo.y()) * scale_};
  }
  std::string Points(const std::vector<Vec2>& ring) const {
    std::ostringstream out;
    out.precision(6);
    for (const Vec2& q : ring) {
      const Vec2 p = Map(q);
      out << p.x() << ',' << p.y() << ' ';
    }
    return out.str();
  }
  double scale() const { return scale_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Height of the drawing above the caption, px.
  double plot_height() const { return plot_height_; }

 private:
  static constexpr double kMargin = 30.0;
  Box box_;
  double scale_ = 1.0;
  double plot_height_ = 0.0;
  int width_ = 0;
  int height_ = 0;
};

// "#rrggbb" of `rgb` mixed with white: share 0 is white, 1 the colour.
std::string Tint(const int (&rgb)[3], double share) {
  char text[8];
  int c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<int>(std::lround(255.0 - share * (255.0 - rgb[k])));
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c[0], c[1], c[2]);
  return text;
}

// k1·φ1 - k2·φ2 on a cells × cells grid over the region's box: green where
// coverage dominates, red where exposure does, in kTintLevels steps. Opaque
// tints on whole pixels, so neighbouring cells neither overlap nor leave seams;
// equal neighbours in a row are merged into one rectangle; clipped to the region.
void DrawShading(const Scenario& s, const Canvas& canvas, const Box& box, int cells,
                 std::ostringstream& out) {
  static constexpr int kGreen[3] = {46, 125, 50};
  static constexpr int kRed[3] = {198, 40, 40};
  constexpr double kStrongestTint = 0.45;
  constexpr int kTintLevels = 32;
  const Vec2 step = (box.hi - box.lo) / cells;
  std::vector<double> values;
  double peak = 0.0;
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells; ++ix) {
      const Vec2 q = box.lo + Vec2((ix + 0.5) * step.x(), (iy + 0.5) * step.y());
      values.push_back(s.k1 * s.interest.Evaluate(q) - s.k2 * s.avoid.Evaluate(q));
      peak = std::max(peak, std::abs(values.back()));
    }
  }
  if (peak <= 0.0) return;
  // Signed tint level of each cell, in [-kTintLevels, kTintLevels].
  std::vector<int> levels;
  for (double v : values) levels.push_back(static_cast<int>(std::lround(v / peak * kTintLevels)));
  out << "<clipPath id=\"region-clip\"><polygon points=\"" << canvas.Points(s.region.vertices())
      << "\"/></clipPath>\n<g id=\"shading\" clip-path=\"url(#region-clip)\" "
         "shape-rendering=\"crispEdges\">\n";
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells;) {
      const int level = levels[iy * cells + ix];
      int end = ix + 1;
      while (end < cells && levels[iy * cells + end] == level) ++end;
      if (level != 0) {
        const Vec2 a = canvas.Map(box.lo + Vec2(ix * step.x(), (iy + 1) * step.y()));
        const Vec2 b = canvas.Map(box.lo + Vec2(end * step.x(), iy * step.y()));
        const long x0 = std::lround(a.x()), y0 = std::lround(a.y());
        const long x1 = std::lround(b.x()), y1 = std::lround(b.y());
        if (x1 > x0 && y1 > y0) {
          out << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\""
              << y1 - y0 << "\" fill=\""
              << Tint(level > 0 ? kGreen : kRed, kStrongestTint * std::abs(level) / kTintLevels)
              << "\"/>\n";
        }
      }
      ix = end;
    }
  }
  out << "</g>\n";
}

void DrawMarker(const Canvas& canvas, const Vec2& q, bool pointing_down, std::ostringstream& out) {
  const Vec2 p = canvas.Map(q);
  const double r = 7.0;
  const double dir = pointing_down ? 1.0 : -1.0;
  out << "<path d=\"M" << p.x() - r << ',' << p.y() - dir * r * 0.6 << " L" << p.x() + r << ','
      << p.y() - dir * r * 0.6 << " L" << p.x() << ',' << p.y() + dir * r << " Z\" class=\""
      << (pointing_down ? "interest" : "avoid") << "\"/>\n";
}

using internal::EscapeMarkup;

std::vector<Vec2> Decimate(const std::vector<Vec2>& path) {
  std::vector<Vec2> out;
  for (std::size_t k : internal::EvenIndices(path.size(), kMaxPathPoints)) out.push_back(path[k]);
  return out;
}

// The path without points closer than kMinStep_px on screen to the last kept
// one (a converging robot's many tiny steps); the final point is always kept.
std::vector<Vec2> DropSubPixelSteps(const Canvas& canvas, const std::vector<Vec2>& path) {
  constexpr double kMinStep_px = 0.5;
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const bool last = k + 1 == path.size();
    if (out.empty() || last ||
        (canvas.Map(path[k]) - canvas.Map(out.back())).norm() >= kMinStep_px) {
      out.push_back(path[k]);
    }
  }
  return out;
}

// Path exposure (docs/paper.md, "Beyond the paper: cumulative exposure"):
// each path is overdrawn where an observer sees it, in kSeenLevels shades of
// red by φ2 at the segment, the darkest at the largest φ2 met on any path.
constexpr int kSeenRgb[3] = {198, 40, 40};
using detail::kSeenLevels;
using detail::SeenScale;

// Runs of segments at one level >= 1, one polyline each.
void DrawSeenPath(const Canvas& canvas, const SeenScale& scale, const std::vector<Vec2>& path,
                  std::ostringstream& out) {
  std::size_t k = 0;
  while (k + 1 < path.size()) {
    const int level = scale.Level(0.5 * (path[k] + path[k + 1]));
    std::size_t end = k + 1;
    while (end + 1 < path.size() && scale.Level(0.5 * (path[end] + path[end + 1])) == level) {
      ++end;
    }
    if (level >= 1) {
      const std::vector<Vec2> run(path.begin() + static_cast<std::ptrdiff_t>(k),
                                  path.begin() + static_cast<std::ptrdiff_t>(end) + 1);
      out << "<polyline class=\"seen\" stroke=\""
          << Tint(kSeenRgb, static_cast<double>(level) / kSeenLevels) << "\" points=\""
          << canvas.Points(run) << "\"/>\n";
    }
    k = end;
  }
}

// The shades and the φ2 they stand for, in the top margin.
void DrawSeenLegend(const Canvas& canvas, const SeenScale& scale, std::ostringstream& out) {
  const double x0 = canvas.width() - 30.0 - 10.0 * kSeenLevels - 210.0;
  for (int level = 1; level <= kSeenLevels; ++level) {
    out << "<rect x=\"" << x0 + 10.0 * (level - 1) << "\" y=\"9\" width=\"10\" height=\"8\" fill=\""
        << Tint(kSeenRgb, static_cast<double>(level) / kSeenLevels) << "\"/>\n";
  }
  out << "<text class=\"caption\" x=\"" << x0 + 10.0 * kSeenLevels + 4.0
      << "\" y=\"17\">seen: \u03c6\u2082 on the path, to " << scale.largest() << "</text>\n";
}

// Each robot's body at its final position, to scale, and a bar across every
// contact (bodies within TouchingGap_m).
void DrawBodies(const Scenario& scenario, const Canvas& canvas,
                const std::vector<RobotTrack>& tracks, std::ostringstream& out) {
  std::map<RobotId, double> radius;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    radius[scenario.robots[i].id] = scenario.RadiusOf(i);
  const double px_per_m = (canvas.Map(Vec2(1.0, 0.0)) - canvas.Map(Vec2::Zero())).norm();
  for (const RobotTrack& track : tracks) {
    const double r = radius.count(track.id) ? radius[track.id] : 0.0;
    if (r <= 0.0 || track.path.empty()) continue;
    const Vec2 end = canvas.Map(track.path.back());
    out << "<circle class=\"body\" cx=\"" << end.x() << "\" cy=\"" << end.y() << "\" r=\""
        << r * px_per_m << "\"/>\n";
  }
  const double touching_m = TouchingGap_m(scenario);
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    for (std::size_t b = a + 1; b < tracks.size(); ++b) {
      if (tracks[a].path.empty() || tracks[b].path.empty()) continue;
      const double ra = radius[tracks[a].id], rb = radius[tracks[b].id];
      const Vec2 pa = tracks[a].path.back(), pb = tracks[b].path.back();
      if (ra + rb <= 0.0 || BodyGap(pa, ra, pb, rb) > touching_m) continue;
      const Vec2 mid = canvas.Map(pa + (ra / (ra + rb)) * (pb - pa));
      const Vec2 along = (canvas.Map(pb) - canvas.Map(pa)).normalized();
      const Vec2 across(-along.y(), along.x());
      const Vec2 p = mid + 5.0 * across, q = mid - 5.0 * across;
      out << "<line class=\"contact\" x1=\"" << p.x() << "\" y1=\"" << p.y() << "\" x2=\"" << q.x()
          << "\" y2=\"" << q.y() << "\"/>\n";
    }
  }
}

}  // namespace

std::string RunNote(const Scenario& scenario, double h_final, double j_final,
                    double cumulative_exposure) {
  std::ostringstream note;
  note.precision(4);
  note << "H " << h_final;
  if (scenario.controller.path_exposure_weight > 0.0) note << ", J " << j_final;
  note << ", seen " << cumulative_exposure;
  return note.str();
}

std::string RenderFigure(const Scenario& scenario, const std::vector<ConvexPolygon>& final_cells,
                         const std::vector<RobotTrack>& tracks, const FigureOptions& options) {
  const Box box = scenario.region.BoundingBox();
  const Canvas canvas(box, options.width_px, options.title.empty() ? 0.0 : kCaption_px);
  std::ostringstream out;
  out.precision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width() << "\" height=\""
      << canvas.height() << "\" viewBox=\"0 0 " << canvas.width() << ' ' << canvas.height()
      << "\" font-family=\"sans-serif\">\n"
      << "<style>.region{fill:none;stroke:#d32f2f;stroke-width:2}"
         ".cell{fill:none;stroke:#1565c0;stroke-width:1.2}"
         ".track{fill:none;stroke:#000;stroke-width:1.2}"
         ".seen{fill:none;stroke-width:3;stroke-linecap:round;stroke-linejoin:round}"
         ".interest{fill:none;stroke:#000;stroke-width:1.4}"
         ".avoid{fill:none;stroke:#000;stroke-width:1.4}"
         ".start{fill:#fff;stroke:#000;stroke-width:1}"
         ".body{fill:none;stroke:#37474f;stroke-width:1.5}"
         ".contact{stroke:#e65100;stroke-width:3;stroke-linecap:round}"
         ".label{font-size:13px;fill:#000;paint-order:stroke;stroke:#fff;stroke-width:3px}"
         ".caption{font-size:12px;fill:#444}</style>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  if (!options.title.empty()) {
    out << "<title>" << EscapeMarkup(options.title) << "</title>\n";
  }
  if (options.shading_cells > 0) DrawShading(scenario, canvas, box, options.shading_cells, out);
  for (const ConvexPolygon& cell : final_cells) {
    if (!cell.empty())
      out << "<polygon class=\"cell\" points=\"" << canvas.Points(cell.vertices()) << "\"/>\n";
  }
  out << "<polygon class=\"region\" points=\"" << canvas.Points(scenario.region.vertices())
      << "\"/>\n";
  for (const GaussianComponent& c : scenario.interest.components)
    DrawMarker(canvas, c.mean, true, out);
  for (const GaussianComponent& c : scenario.avoid.components)
    DrawMarker(canvas, c.mean, false, out);
  const Vec2 centre = scenario.region.Centroid();
  std::vector<std::vector<Vec2>> drawn;
  for (const RobotTrack& track : tracks)
    drawn.push_back(DropSubPixelSteps(canvas, Decimate(track.path)));
  std::vector<Vec2> points;
  for (const std::vector<Vec2>& path : drawn) points.insert(points.end(), path.begin(), path.end());
  const SeenScale seen(scenario.avoid, points);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const Vec2 start = canvas.Map(tracks[t].path.front());
    out << "<polyline class=\"track\" points=\"" << canvas.Points(drawn[t]) << "\"/>\n";
    if (!seen.empty()) DrawSeenPath(canvas, seen, drawn[t], out);
    out << "<circle class=\"start\" cx=\"" << start.x() << "\" cy=\"" << start.y()
        << "\" r=\"2.5\"/>\n";
  }
  if (!seen.empty()) DrawSeenLegend(canvas, seen, out);
  DrawBodies(scenario, canvas, tracks, out);
  for (const RobotTrack& track : tracks) {
    const Vec2 end = canvas.Map(track.path.back());
    // Screen y grows downwards; the label sits on the side away from the centre.
    Vec2 away(track.path.back().x() - centre.x(), centre.y() - track.path.back().y());
    away = away.norm() > 1e-12 ? Vec2(away / away.norm()) : Vec2(0.7071, -0.7071);
    const Vec2 at = end + 11.0 * away;
    const char* anchor = away.x() > 0.35 ? "start" : (away.x() < -0.35 ? "end" : "middle");
    out << "<circle cx=\"" << end.x() << "\" cy=\"" << end.y() << "\" r=\"3\" fill=\"#000\"/>\n"
        << "<text class=\"label\" x=\"" << at.x() << "\" y=\"" << at.y() + 4.5
        << "\" text-anchor=\"" << anchor << "\">" << track.id.value() << "</text>\n";
  }
  if (!options.title.empty()) {
    out << "<text class=\"caption\" x=\"" << canvas.width() / 2 << "\" y=\""
        << canvas.plot_height() + 12 << "\" text-anchor=\"middle\">" << EscapeMarkup(options.title)
        << "  (k1 = " << scenario.k1 << ", k2 = " << scenario.k2 << ", " << tracks.size()
        << " robots)" << (options.note.empty() ? "" : "  " + EscapeMarkup(options.note))
        << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace umbra::report
