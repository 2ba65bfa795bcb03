#include "umbra/core/neighbourhood.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "umbra/core/voronoi.h"

namespace umbra {

Box UnboundedBox() {
  return {Vec2(-kUnboundedBox_m, -kUnboundedBox_m), Vec2(kUnboundedBox_m, kUnboundedBox_m)};
}

Box SquareAround(const Vec2& center, double half_width_m) {
  const Vec2 half(half_width_m, half_width_m);
  return {center - half, center + half};
}

bool Contains(const Box& outer, const Box& inner) {
  return outer.lo.x() <= inner.lo.x() && outer.lo.y() <= inner.lo.y() &&
         inner.hi.x() <= outer.hi.x() && inner.hi.y() <= outer.hi.y();
}

bool Contains(const Box& box, const Vec2& point) { return Contains(box, Box{point, point}); }

Box Intersection(const Box& a, const Box& b) { return {a.lo.cwiseMax(b.lo), a.hi.cwiseMin(b.hi)}; }

bool Overlap(const Box& a, const Box& b) {
  const Box common = Intersection(a, b);
  return common.lo.x() <= common.hi.x() && common.lo.y() <= common.hi.y();
}

Box Hull(const Box& a, const Box& b) { return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)}; }

Box CertificateBox(const ConvexPolygon& cell, const Vec2& site) {
  // A robot that cuts the cell is nearer than the site to one of its vertices
  // (its half-plane meets the convex cell, so it holds a vertex): it lies in
  // a disc about that vertex through the site.
  Box box{site, site};
  for (const Vec2& v : cell.vertices()) {
    const double radius_m = (v - site).norm();
    box = Hull(box, SquareAround(v, radius_m));
  }
  return box;
}

Box Grown(const Box& box, double margin_m) {
  const Vec2 margin(margin_m, margin_m);
  return {box.lo - margin, box.hi + margin};
}

TileGrid TileGrid::For(const ConvexPolygon& region, std::size_t robots) {
  const double area_m2 = region.Area();
  if (!(area_m2 > 0.0) || robots == 0) {
    throw std::invalid_argument("TileGrid::For: needs a region with area and robots, got area " +
                                std::to_string(area_m2) + " m2 and " + std::to_string(robots) +
                                " robots");
  }
  return {region.BoundingBox().lo, std::sqrt(area_m2 / static_cast<double>(robots))};
}

Tile TileGrid::TileOf(const Vec2& point) const {
  const Vec2 scaled = (point - origin) / side_m;
  return {static_cast<long long>(std::floor(scaled.x())),
          static_cast<long long>(std::floor(scaled.y()))};
}

Box TileGrid::Bounds(const Tile& tile) const {
  const Vec2 lo =
      origin + side_m * Vec2(static_cast<double>(tile.ix), static_cast<double>(tile.iy));
  return {lo, lo + Vec2(side_m, side_m)};
}

std::optional<std::vector<Tile>> TileGrid::TilesMeeting(const Box& box,
                                                        std::size_t max_tiles) const {
  // Counted in doubles first: an unbounded box spans ~1e9 tiles per axis.
  const Vec2 lo = ((box.lo - origin) / side_m).array().floor();
  const Vec2 hi = ((box.hi - origin) / side_m).array().floor();
  const Vec2 span = (hi - lo).cwiseMax(-1.0) + Vec2(1.0, 1.0);
  if (span.x() * span.y() > static_cast<double>(max_tiles)) return std::nullopt;
  std::vector<Tile> tiles;
  for (auto iy = static_cast<long long>(lo.y()); iy <= static_cast<long long>(hi.y()); ++iy) {
    for (auto ix = static_cast<long long>(lo.x()); ix <= static_cast<long long>(hi.x()); ++ix)
      tiles.push_back({ix, iy});
  }
  return tiles;
}

}  // namespace umbra
