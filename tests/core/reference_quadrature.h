// Reference integrals for the tests, written independently of core/src/cell_integrals.cc:
// adaptive Gauss–Kronrod quadrature over triangles, and exact erf formulas for rectangles.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra::reference {

/// ∫ g(q)·w·N(q; mean, cov) dq over a region for g = 1, q and |q - p|².
struct Moments {
  double mass = 0.0;
  Vec2 first_moment = Vec2::Zero();
  double second_moment = 0.0;
};

/// Nested adaptive Gauss–Kronrod (G7/K15) quadrature over a convex polygon
/// (counter-clockwise vertices). The polygon is fanned into triangles from
/// the point of the polygon where the density peaks (the mean when inside,
/// else the Mahalanobis-nearest boundary point), and each triangle is mapped
/// to the unit square by q = apex + s·(a - apex + t·(b - a)), so the peak sits
/// on the s = 0 side. Subdivision stops when the estimated absolute error
/// is below `tolerance`·w·scale^k (k = 0, 1, 2 for the three moments) where
/// scale = max(polygon diameter, |vertex|, |vertex - p|). Works for any σ.
Moments IntegrateByQuadrature(const std::vector<Vec2>& ccw_vertices, const Vec2& mean,
                              const Eigen::Matrix2d& covariance, double weight, const Vec2& p,
                              double tolerance = 1e-15);

/// Exact moments of w·N over the rectangle centre + R·([x0,x1]×[y0,y1]) for a
/// Gaussian whose covariance is R·diag(σx², σy²)·Rᵀ with R the rotation by
/// `angle_rad` and mean centre + R·mean_local: a product of 1-D erf formulas.
struct RotatedRectangleCase {
  Vec2 centre = Vec2::Zero();
  double angle_rad = 0.0;
  Vec2 lo_local = Vec2(-1.0, -1.0);
  Vec2 hi_local = Vec2(1.0, 1.0);
  Vec2 mean_local = Vec2::Zero();
  double sigma_x = 1.0;
  double sigma_y = 1.0;
  double weight = 1.0;
  Vec2 p = Vec2::Zero();

  std::vector<Vec2> Vertices() const;  ///< counter-clockwise, world frame
  Vec2 Mean() const;                   ///< world frame
  Eigen::Matrix2d Covariance() const;  ///< world frame
};
Moments IntegrateRectangleExactly(const RotatedRectangleCase& c);

}  // namespace umbra::reference
