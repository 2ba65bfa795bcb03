// Random scenes shared by the benchmarks. Deterministic (fixed seeds).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"

namespace umbra::bench {

using Rng = std::mt19937_64;

inline double Uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// The square [0, side]².
inline ConvexPolygon Square(double side) {
  return ConvexPolygon::FromVertices({{0.0, 0.0}, {side, 0.0}, {side, side}, {0.0, side}});
}

/// `count` components with means uniform in [0, side]², σ² uniform in
/// [0.3, 2] m² per axis, a random correlation and weights in [0.5, 2].
inline GaussianMixture RandomMixture(Rng& rng, int count, double side) {
  GaussianMixture mixture;
  for (int j = 0; j < count; ++j) {
    GaussianComponent c;
    c.mean = Vec2(Uniform(rng, 0.0, side), Uniform(rng, 0.0, side));
    const double sxx = Uniform(rng, 0.3, 2.0);
    const double syy = Uniform(rng, 0.3, 2.0);
    const double sxy = Uniform(rng, -0.5, 0.5) * std::sqrt(sxx * syy);
    c.covariance << sxx, sxy, sxy, syy;
    c.weight = Uniform(rng, 0.5, 2.0);
    mixture.components.push_back(c);
  }
  mixture.Validate();
  return mixture;
}

/// `count` points uniform in [0, side]².
inline std::vector<Vec2> RandomPoints(Rng& rng, int count, double side) {
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) {
    points.push_back(Vec2(Uniform(rng, 0.0, side), Uniform(rng, 0.0, side)));
  }
  return points;
}

}  // namespace umbra::bench
