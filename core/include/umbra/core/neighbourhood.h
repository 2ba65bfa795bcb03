// Which other robots an agent must hear to know its Voronoi cell exactly.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// The box that holds every point; an agent listens this wide when it cannot
/// yet certify its cell (at start). Finite, so it can be printed as a filter.
inline constexpr double kUnboundedBox_m = 1e9;
Box UnboundedBox();

/// The square [center - half_width_m, center + half_width_m]². Precondition:
/// half_width_m >= 0.
Box SquareAround(const Vec2& center, double half_width_m);

/// Whether `inner` lies inside `outer` (boundaries included).
bool Contains(const Box& outer, const Box& inner);
bool Contains(const Box& box, const Vec2& point);

/// The common part of two boxes; it may be empty (lo > hi on an axis), and an
/// empty box contains nothing.
Box Intersection(const Box& a, const Box& b);

/// Whether the two boxes share a point (boundaries included).
bool Overlap(const Box& a, const Box& b);

/// The smallest box that holds both.
Box Hull(const Box& a, const Box& b);

/// The box whose robots can change `cell`. `cell` is the cell computed from
/// the robots the agent knows (a superset of its true cell): only a robot
/// nearer than `site` to a vertex of it can cut it, so hearing every robot in
/// the bounding box of the discs about its vertices through `site` certifies
/// that the cell is exact. It lies inside the square of half-width
/// CertificateRadius(cell, site) about `site`, and is much smaller for a site
/// off its cell's centre (a robot at the rim of a team).
Box CertificateBox(const ConvexPolygon& cell, const Vec2& site);

/// `box` grown by `margin_m` on every side. Precondition: margin_m >= 0.
Box Grown(const Box& box, double margin_m);

/// One square of a TileGrid: it covers [ix, ix + 1) x [iy, iy + 1) tile sides
/// from the grid's origin.
struct Tile {
  long long ix = 0;
  long long iy = 0;
  friend bool operator==(const Tile&, const Tile&) = default;
};

/// Square tiles over the plane, to sort robots by place (spatial DDS
/// partitions: a robot publishes in its tile, a reader listens to the tiles
/// its box meets).
struct TileGrid {
  Vec2 origin = Vec2::Zero();
  double side_m = 1.0;  ///< > 0

  /// About one Voronoi cell per tile: side sqrt(area / robots), origin at the
  /// region's lower-left corner. Every agent of a mission derives the same
  /// grid. Preconditions: region not empty, robots >= 1.
  static TileGrid For(const ConvexPolygon& region, std::size_t robots);
  /// The tile that holds `point`.
  Tile TileOf(const Vec2& point) const;
  /// The area a tile covers.
  Box Bounds(const Tile& tile) const;
  /// The tiles that meet `box`, row by row, or nullopt when there are more
  /// than `max_tiles` (a box that is practically unbounded).
  std::optional<std::vector<Tile>> TilesMeeting(const Box& box, std::size_t max_tiles) const;
};

}  // namespace umbra
