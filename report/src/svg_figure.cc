#include "umbra/report/svg_figure.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace umbra::report {
namespace {

// Longest polyline drawn per robot; longer paths are decimated evenly.
constexpr std::size_t kMaxPathPoints = 1500;

class Canvas {
 public:
  Canvas(const Box& box, int width_px) : box_(box) {
    const Vec2 size = box.hi - box.lo;
    scale_ = (width_px - 2.0 * kMargin) / size.x();
    width_ = width_px;
    height_ = static_cast<int>(std::ceil(size.y() * scale_ + 2.0 * kMargin));
  }
  Vec2 Map(const Vec2& q) const {
    return {kMargin + (q.x() - box_.lo.x()) * scale_, height_ - kMargin - (q.y() - box_.lo.y()) * scale_};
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

 private:
  static constexpr double kMargin = 24.0;
  Box box_;
  double scale_ = 1.0;
  int width_ = 0;
  int height_ = 0;
};

void DrawShading(const Scenario& s, const Canvas& canvas, const Box& box, int cells,
                 std::ostringstream& out) {
  const Vec2 step = (box.hi - box.lo) / cells;
  std::vector<double> values;
  double peak = 0.0;
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells; ++ix) {
      const Vec2 q = box.lo + Vec2((ix + 0.5) * step.x(), (iy + 0.5) * step.y());
      const double v = s.region.Contains(q) ? s.k1 * s.interest.Evaluate(q) - s.k2 * s.avoid.Evaluate(q) : 0.0;
      values.push_back(v);
      peak = std::max(peak, std::abs(v));
    }
  }
  if (peak <= 0.0) return;
  out << "<g id=\"shading\" shape-rendering=\"crispEdges\">\n";
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells; ++ix) {
      const double v = values[iy * cells + ix] / peak;
      if (std::abs(v) < 0.02) continue;
      const Vec2 corner = canvas.Map(box.lo + Vec2(ix * step.x(), (iy + 1) * step.y()));
      out << "<rect x=\"" << corner.x() << "\" y=\"" << corner.y() << "\" width=\""
          << step.x() * canvas.scale() + 0.5 << "\" height=\"" << step.y() * canvas.scale() + 0.5
          << "\" fill=\"" << (v > 0 ? "#2e7d32" : "#c62828") << "\" fill-opacity=\""
          << 0.35 * std::abs(v) << "\"/>\n";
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

std::string EscapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<Vec2> Decimate(const std::vector<Vec2>& path) {
  if (path.size() <= kMaxPathPoints) return path;
  std::vector<Vec2> out;
  const double stride = static_cast<double>(path.size() - 1) / (kMaxPathPoints - 1);
  for (std::size_t k = 0; k < kMaxPathPoints; ++k) {
    out.push_back(path[static_cast<std::size_t>(std::llround(k * stride))]);
  }
  return out;
}

}  // namespace

std::string RenderFigure(const Scenario& scenario, const std::vector<ConvexPolygon>& final_cells,
                         const std::vector<RobotTrack>& tracks, const FigureOptions& options) {
  const Box box = scenario.region.BoundingBox();
  const Canvas canvas(box, options.width_px);
  std::ostringstream out;
  out.precision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width() << "\" height=\""
      << canvas.height() << "\" viewBox=\"0 0 " << canvas.width() << ' ' << canvas.height()
      << "\" font-family=\"sans-serif\">\n"
      << "<style>.region{fill:none;stroke:#d32f2f;stroke-width:2}"
         ".cell{fill:none;stroke:#1565c0;stroke-width:1.2}"
         ".track{fill:none;stroke:#000;stroke-width:1.2}"
         ".interest{fill:none;stroke:#000;stroke-width:1.4}"
         ".avoid{fill:none;stroke:#000;stroke-width:1.4}"
         ".label{font-size:13px;fill:#000}</style>\n";
  if (!options.title.empty()) {
    out << "<title>" << EscapeXml(options.title) << "</title>\n";
  }
  if (options.shading_cells > 0) DrawShading(scenario, canvas, box, options.shading_cells, out);
  for (const ConvexPolygon& cell : final_cells) {
    if (!cell.empty()) out << "<polygon class=\"cell\" points=\"" << canvas.Points(cell.vertices()) << "\"/>\n";
  }
  out << "<polygon class=\"region\" points=\"" << canvas.Points(scenario.region.vertices()) << "\"/>\n";
  for (const GaussianComponent& c : scenario.interest.components) DrawMarker(canvas, c.mean, true, out);
  for (const GaussianComponent& c : scenario.avoid.components) DrawMarker(canvas, c.mean, false, out);
  for (const RobotTrack& track : tracks) {
    out << "<polyline class=\"track\" points=\"" << canvas.Points(Decimate(track.path)) << "\"/>\n";
    const Vec2 end = canvas.Map(track.path.back());
    out << "<circle cx=\"" << end.x() << "\" cy=\"" << end.y() << "\" r=\"3\" fill=\"#000\"/>\n"
        << "<text class=\"label\" x=\"" << end.x() + 5 << "\" y=\"" << end.y() - 5 << "\">"
        << track.id.value() << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace umbra::report
