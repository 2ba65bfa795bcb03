// Planar convex geometry: half-planes and convex polygons (counter-clockwise).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace umbra {

/// A point or vector in the plane, metres.
using Vec2 = Eigen::Vector2d;

/// 2-D cross product a.x*b.y - a.y*b.x.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The closed half-plane {q : normal·q <= offset}; `normal` has unit length.
struct HalfPlane {
  Vec2 normal = Vec2::UnitX();
  double offset = 0.0;

  /// Signed distance of q inside the boundary line, metres (>= 0 inside).
  double Slack(const Vec2& q) const { return offset - normal.dot(q); }
};

/// Axis-aligned box [lo, hi].
struct Box {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
};

/// A convex polygon with counter-clockwise vertices. Edge k joins vertex k to
/// vertex k+1 (mod size). May be empty (a clipped cell can vanish).
class ConvexPolygon {
 public:
  ConvexPolygon() = default;

  /// Validates a user-supplied region: at least 3 finite vertices, no repeated
  /// or collinear consecutive vertices, convex and simple. A clockwise ring is
  /// reoriented. Throws std::invalid_argument naming the offending vertex.
  static ConvexPolygon FromVertices(std::vector<Vec2> vertices);

  /// Wraps vertices already known to be convex and counter-clockwise (e.g. a
  /// clipped Voronoi cell). No validation.
  static ConvexPolygon FromCcwUnchecked(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  bool empty() const { return vertices_.size() < 3; }
  const Vec2& vertex(std::size_t k) const { return vertices_[k]; }

  /// The outward half-plane of edge k. Precondition: k < size(), non-degenerate edge.
  HalfPlane EdgeHalfPlane(std::size_t k) const;

  /// Area, m². Zero when empty.
  double Area() const;
  /// Area centroid. Precondition: !empty().
  Vec2 Centroid() const;
  /// Largest vertex-to-vertex distance, metres.
  double Diameter() const;
  Box BoundingBox() const;
  /// True when every edge's slack is >= -tolerance_m.
  bool Contains(const Vec2& q, double tolerance_m = 0.0) const;

  /// The part of this polygon inside `half_plane` (Sutherland-Hodgman on a
  /// convex ring). Slivers thinner than round-off come back empty.
  ConvexPolygon ClipBy(const HalfPlane& half_plane) const;
  /// The part inside every half-plane: ClipBy one after the other, in order,
  /// with two buffers instead of a polygon per step (a Voronoi cell).
  ConvexPolygon ClipByAll(std::span<const HalfPlane> half_planes) const;

  /// The points at least `margin_m` inside every edge: where the centre of a
  /// disc of that radius may go. Edges can vanish, so the result's edges are
  /// not numbered like this polygon's; empty when nothing fits.
  /// Precondition: margin_m >= 0.
  ConvexPolygon Eroded(double margin_m) const;

 private:
  explicit ConvexPolygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {}
  std::vector<Vec2> vertices_;
};

/// Moments of the uniform density 1 over a polygon.
struct UniformMoments {
  double area_m2 = 0.0;              ///< ∫ dq
  Vec2 first_moment = Vec2::Zero();  ///< ∫ q dq
  double second_moment = 0.0;        ///< ∫ |q - p|² dq about the given p
};

/// Exact polygon moments (triangle fan about p, so no cancellation for small cells far from 0).
UniformMoments ComputeUniformMoments(const ConvexPolygon& polygon, const Vec2& p);

}  // namespace umbra
