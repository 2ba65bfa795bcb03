// Shared random geometry and densities for the core tests. Deterministic: every
// generator is seeded by the test.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"

namespace umbra::test {

using Rng = std::mt19937_64;

inline double Uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Vec2 UniformIn(Rng& rng, const Box& box) {
  return Vec2(Uniform(rng, box.lo.x(), box.hi.x()), Uniform(rng, box.lo.y(), box.hi.y()));
}

/// The axis-aligned square [0, side]², counter-clockwise from the origin.
inline ConvexPolygon Square(double side) {
  return ConvexPolygon::FromVertices({{0.0, 0.0}, {side, 0.0}, {side, side}, {0.0, side}});
}

/// The regular hexagon of circumradius `radius` about `centre`.
inline ConvexPolygon Hexagon(double radius, const Vec2& centre = Vec2::Zero()) {
  std::vector<Vec2> v;
  for (int k = 0; k < 6; ++k) {
    const double angle = M_PI / 3.0 * k;
    v.push_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return ConvexPolygon::FromVertices(std::move(v));
}

/// Convex hull (Andrew's monotone chain), counter-clockwise, no collinear points.
inline std::vector<Vec2> ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = k;
    for (const Vec2& q : points) {
      while (k >= start + 2 && Cross(hull[k - 1] - hull[k - 2], q - hull[k - 2]) <= 0.0) --k;
      hull[k++] = q;
    }
    --k;  // the last point starts the other chain
    std::reverse(points.begin(), points.end());
  }
  hull.resize(k);
  return hull;
}

/// The hull of `count` uniform points in a disc of `radius` about `centre`
/// (retried until it has at least 3 vertices).
inline ConvexPolygon RandomConvexPolygon(Rng& rng, int count, double radius, const Vec2& centre) {
  while (true) {
    std::vector<Vec2> points;
    for (int i = 0; i < count; ++i) {
      const double r = radius * std::sqrt(Uniform(rng, 0.0, 1.0));
      const double angle = Uniform(rng, 0.0, 2.0 * M_PI);
      points.push_back(centre + r * Vec2(std::cos(angle), std::sin(angle)));
    }
    std::vector<Vec2> hull = ConvexHull(points);
    if (hull.size() >= 3) return ConvexPolygon::FromVertices(std::move(hull));
  }
}

/// R·diag(σ², σ²/κ)·Rᵀ with a random rotation and κ log-uniform in [1, max_condition].
inline Eigen::Matrix2d RandomCovariance(Rng& rng, double sigma, double max_condition) {
  const double condition = std::exp(Uniform(rng, 0.0, std::log(max_condition)));
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(Uniform(rng, 0.0, M_PI)).toRotationMatrix();
  const Eigen::Vector2d eigen(sigma * sigma, sigma * sigma / condition);
  return r * eigen.asDiagonal() * r.transpose();
}

/// `count` components with means uniform in `box`, σ² uniform in [lo, hi] per
/// axis, a random correlation and weights in [0.5, 2].
inline GaussianMixture RandomMixture(Rng& rng, int count, const Box& box, double sigma2_lo,
                                     double sigma2_hi, double floor = 0.0) {
  GaussianMixture mixture;
  mixture.floor = floor;
  for (int j = 0; j < count; ++j) {
    GaussianComponent c;
    c.mean = UniformIn(rng, box);
    const double sxx = Uniform(rng, sigma2_lo, sigma2_hi);
    const double syy = Uniform(rng, sigma2_lo, sigma2_hi);
    const double sxy = Uniform(rng, -0.5, 0.5) * std::sqrt(sxx * syy);
    c.covariance << sxx, sxy, sxy, syy;
    c.weight = Uniform(rng, 0.5, 2.0);
    mixture.components.push_back(c);
  }
  mixture.Validate();
  return mixture;
}

/// Largest amount by which a vertex of either polygon lies outside an edge line
/// of the other: zero iff each contains the other, and close to their
/// Hausdorff distance when they nearly coincide.
inline double PolygonMismatch(const ConvexPolygon& a, const ConvexPolygon& b) {
  if (a.empty() || b.empty()) return (a.empty() && b.empty()) ? 0.0 : HUGE_VAL;
  double worst = 0.0;
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    for (const Vec2& v : from->vertices()) {
      for (std::size_t k = 0; k < to->size(); ++k) {
        worst = std::max(worst, -to->EdgeHalfPlane(k).Slack(v));
      }
    }
  }
  return worst;
}

}  // namespace umbra::test
