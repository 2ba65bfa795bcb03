#include "umbra/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace umbra {
namespace {

std::string Describe(const Vec2& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << "]";
  return out.str();
}

bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) &&
         ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         !(d1 == 0 && d2 == 0);  // collinear overlap is reported as collinear instead
}

// Throws when two non-adjacent edges of the ring touch or cross.
void CheckSimple(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (SegmentsCross(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        throw std::invalid_argument("region is self-intersecting: edge " + std::to_string(i) +
                                    " crosses edge " + std::to_string(j));
      }
    }
  }
}

double SignedArea2(const std::vector<Vec2>& v) {
  double twice = 0.0;
  // The wrap by a compare, not %: this runs on every clip of every cell.
  for (std::size_t k = 0; k < v.size(); ++k) twice += Cross(v[k], v[k + 1 == v.size() ? 0 : k + 1]);
  return twice;
}

}  // namespace

ConvexPolygon ConvexPolygon::FromVertices(std::vector<Vec2> v) {
  if (v.size() < 3) {
    throw std::invalid_argument("region needs at least 3 vertices, got " +
                                std::to_string(v.size()));
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].allFinite()) {
      throw std::invalid_argument("region vertex " + std::to_string(k) + " is not finite");
    }
  }
  double scale = 0.0;
  for (const Vec2& p : v) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  scale = std::max(scale, 1.0);
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    if ((v[(k + 1) % n] - v[k]).norm() <= 1e-12 * scale) {
      throw std::invalid_argument("region vertex " + Describe(v[k]) + " is repeated");
    }
  }
  CheckSimple(v);
  if (SignedArea2(v) < 0.0) std::reverse(v.begin(), v.end());
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = v[k];
    const Vec2& b = v[(k + 1) % n];
    const Vec2& c = v[(k + 2) % n];
    const double turn = Cross(b - a, c - b);
    const double tol = 1e-12 * (b - a).norm() * (c - b).norm();
    if (std::abs(turn) <= tol) {
      throw std::invalid_argument("region vertices " + Describe(a) + ", " + Describe(b) + ", " +
                                  Describe(c) + " are collinear");
    }
    if (turn < 0.0) {
      throw std::invalid_argument("region is not convex at vertex " + Describe(b));
    }
  }
  return ConvexPolygon(std::move(v));
}

ConvexPolygon ConvexPolygon::FromCcwUnchecked(std::vector<Vec2> vertices) {
  return ConvexPolygon(std::move(vertices));
}

HalfPlane ConvexPolygon::EdgeHalfPlane(std::size_t k) const {
  const Vec2& a = vertices_[k];
  const Vec2& b = vertices_[(k + 1) % vertices_.size()];
  const Vec2 t = (b - a).normalized();
  const Vec2 outward(t.y(), -t.x());
  return {outward, outward.dot(a)};
}

double ConvexPolygon::Area() const { return empty() ? 0.0 : 0.5 * SignedArea2(vertices_); }

Vec2 ConvexPolygon::Centroid() const {
  return ComputeUniformMoments(*this, vertices_.front()).first_moment / Area();
}

double ConvexPolygon::Diameter() const {
  double d2 = 0.0;
  for (const Vec2& a : vertices_) {
    for (const Vec2& b : vertices_) d2 = std::max(d2, (a - b).squaredNorm());
  }
  return std::sqrt(d2);
}

Box ConvexPolygon::BoundingBox() const {
  Box box{vertices_.front(), vertices_.front()};
  for (const Vec2& p : vertices_) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

bool ConvexPolygon::Contains(const Vec2& q, double tolerance_m) const {
  if (empty()) return false;
  for (std::size_t k = 0; k < size(); ++k) {
    if (EdgeHalfPlane(k).Slack(q) < -tolerance_m) return false;
  }
  return true;
}

namespace {

// Sutherland-Hodgman: `ring` clipped by h into `out` (cleared first), without
// the repeated points produced when the line passes through a vertex. False
// when nothing of positive area is left.
bool ClipRing(const std::vector<Vec2>& ring, const HalfPlane& h, std::vector<Vec2>& out) {
  out.clear();
  const auto keep = [&out](const Vec2& p) {
    if (out.empty() || (p - out.back()).squaredNorm() > 0.0) out.push_back(p);
  };
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[k + 1 == n ? 0 : k + 1];
    const double sa = h.Slack(a);
    const double sb = h.Slack(b);
    if (sa >= 0.0) keep(a);
    if ((sa >= 0.0) != (sb >= 0.0)) {
      const double t = sa / (sa - sb);
      keep(a + t * (b - a));
    }
  }
  while (out.size() > 1 && (out.front() - out.back()).squaredNorm() == 0.0) out.pop_back();
  return out.size() >= 3 && SignedArea2(out) > 0.0;
}

}  // namespace

ConvexPolygon ConvexPolygon::ClipBy(const HalfPlane& h) const {
  if (empty()) return {};
  std::vector<Vec2> ring;
  ring.reserve(size() + 1);
  if (!ClipRing(vertices_, h, ring)) return {};
  return ConvexPolygon(std::move(ring));
}

ConvexPolygon ConvexPolygon::ClipByAll(std::span<const HalfPlane> half_planes) const {
  if (empty()) return {};
  std::vector<Vec2> current = vertices_, next;
  current.reserve(size() + half_planes.size());
  next.reserve(size() + half_planes.size());
  for (const HalfPlane& h : half_planes) {
    if (!ClipRing(current, h, next)) return {};
    std::swap(current, next);
  }
  return ConvexPolygon(std::move(current));
}

ConvexPolygon ConvexPolygon::Eroded(double margin_m) const {
  ConvexPolygon eroded = *this;
  if (margin_m <= 0.0) return eroded;
  for (std::size_t k = 0; k < size() && !eroded.empty(); ++k) {
    HalfPlane shifted = EdgeHalfPlane(k);
    shifted.offset -= margin_m;
    eroded = eroded.ClipBy(shifted);
  }
  return eroded;
}

UniformMoments ComputeUniformMoments(const ConvexPolygon& polygon, const Vec2& p) {
  UniformMoments m;
  if (polygon.empty()) return m;
  const auto& v = polygon.vertices();
  Vec2 first_about_p = Vec2::Zero();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k] - p;
    const Vec2 b = v[k + 1 == v.size() ? 0 : k + 1] - p;
    const double cross = Cross(a, b);
    m.area_m2 += 0.5 * cross;
    first_about_p += cross * (a + b) / 6.0;
    m.second_moment += cross * (a.squaredNorm() + a.dot(b) + b.squaredNorm()) / 12.0;
  }
  m.first_moment = first_about_p + m.area_m2 * p;
  return m;
}

}  // namespace umbra
