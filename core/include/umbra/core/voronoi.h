// Voronoi cells of the robots clipped to the region E.
#pragma once

#include <span>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// Bisector half-plane {q : |q - site| <= |q - other|}. Precondition: site != other.
HalfPlane BisectorHalfPlane(const Vec2& site, const Vec2& other);

/// The Voronoi cells V_i ∩ E of all sites, in site order, through a Delaunay
/// triangulation (CGAL): O(n log n). Of coincident sites one keeps the cell and
/// the others get empty cells; sites outside E may get empty cells.
std::vector<ConvexPolygon> ComputeVoronoiCells(const ConvexPolygon& region,
                                               std::span<const Vec2> sites);

/// The cell of `site` given the other sites it knows of (an agent's view):
/// E clipped by every bisector. Others equal to `site` are ignored.
ConvexPolygon ComputeVoronoiCell(const ConvexPolygon& region, const Vec2& site,
                                 std::span<const Vec2> others);

/// Radius about `site` that certifies its cell: any site farther than this
/// cannot change the cell. Twice the farthest cell vertex distance. Zero for
/// an empty cell.
double CertificateRadius(const ConvexPolygon& cell, const Vec2& site);

}  // namespace umbra
