#include "umbra/core/voronoi.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>

namespace umbra {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

}  // namespace

HalfPlane BisectorHalfPlane(const Vec2& site, const Vec2& other) {
  // |q - s|² <= |q - o|²  <=>  2(o - s)·q <= |o|² - |s|².
  const Vec2 delta = other - site;
  const double length = delta.norm();
  const Vec2 normal = delta / length;
  const Vec2 midpoint = 0.5 * (site + other);
  return {normal, normal.dot(midpoint)};
}

std::vector<ConvexPolygon> ComputeVoronoiCells(const ConvexPolygon& region,
                                               std::span<const Vec2> sites) {
  std::vector<ConvexPolygon> cells(sites.size());
  if (sites.empty()) return cells;
  std::vector<std::pair<Kernel::Point_2, std::size_t>> points;
  points.reserve(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    points.emplace_back(Kernel::Point_2(sites[i].x(), sites[i].y()), i);
  }
  // CGAL keeps one vertex of coincident points; the others keep empty cells.
  Delaunay dt;
  dt.insert(points.begin(), points.end());
  if (dt.dimension() < 2) {
    // Collinear sites: the triangulation has no faces to circulate; clip by all.
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const auto earlier = std::find(sites.begin(), sites.begin() + i, sites[i]);
      if (earlier == sites.begin() + i) cells[i] = ComputeVoronoiCell(region, sites[i], sites);
    }
    return cells;
  }
  std::vector<HalfPlane> bisectors;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    const std::size_t i = v->info();
    bisectors.clear();
    auto circulator = dt.incident_vertices(v);
    const auto start = circulator;
    if (circulator != nullptr) {
      do {
        if (!dt.is_infinite(circulator))
          bisectors.push_back(BisectorHalfPlane(sites[i], sites[circulator->info()]));
      } while (++circulator != start);
    }
    cells[i] = region.ClipByAll(bisectors);
  }
  return cells;
}

ConvexPolygon ComputeVoronoiCell(const ConvexPolygon& region, const Vec2& site,
                                 std::span<const Vec2> others) {
  std::vector<HalfPlane> bisectors;
  bisectors.reserve(others.size());
  for (const Vec2& other : others) {
    if (other != site) bisectors.push_back(BisectorHalfPlane(site, other));
  }
  return region.ClipByAll(bisectors);
}

double CertificateRadius(const ConvexPolygon& cell, const Vec2& site) {
  double farthest = 0.0;
  for (const Vec2& v : cell.vertices()) farthest = std::max(farthest, (v - site).norm());
  return 2.0 * farthest;
}

}  // namespace umbra
