// Which other robots an agent must hear to know its Voronoi cell exactly.
#pragma once

#include <limits>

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

/// The square about `site` whose robots can change `cell`. `cell` is the cell
/// computed from the robots the agent knows (a superset of its true cell):
/// a robot outside the disk of radius CertificateRadius(cell, site) cannot cut
/// it, so hearing every robot in this square certifies that the cell is exact.
Box CertificateBox(const ConvexPolygon& cell, const Vec2& site);

}  // namespace umbra
