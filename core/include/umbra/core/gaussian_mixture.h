// Densities φ(q) = floor + Σ_j w_j N(q; μ_j, Σ_j) over the region (Sec. III).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// One weighted bivariate normal component w·N(q; mean, covariance).
struct GaussianComponent {
  Vec2 mean = Vec2::Zero();                                  ///< metres
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m², symmetric positive definite
  double weight = 1.0;                                       ///< > 0

  /// Throws std::invalid_argument naming the field (mean, cov, weight) and value.
  void Validate() const;
};

/// φ(q) = floor + Σ components. Mixtures in Umbra are always validated at the boundary.
struct GaussianMixture {
  double floor = 0.0;  ///< constant added over E, >= 0
  std::vector<GaussianComponent> components;

  void Validate() const;
  /// φ(q), the density's value at q.
  double Evaluate(const Vec2& q) const;
};

/// A component prepared for repeated integration: whitening factors and the
/// cut-off beyond which its contribution underflows.
struct WhitenedGaussian {
  Vec2 mean = Vec2::Zero();
  Eigen::Matrix2d chol_lower = Eigen::Matrix2d::Identity();  ///< L with L·Lᵀ = Σ
  Eigen::Matrix2d whiten = Eigen::Matrix2d::Identity();      ///< L⁻¹
  Eigen::Matrix2d metric = Eigen::Matrix2d::Identity();      ///< LᵀL, for ∫|q-p|²
  double weight = 1.0;
  /// A cell whose bounding box is farther than this from `mean` (metres)
  /// receives less than 1e-18·weight of mass and is skipped.
  double cutoff_radius_m = 0.0;
};

/// A validated mixture with every component whitened once.
struct PreparedMixture {
  double floor = 0.0;
  std::vector<WhitenedGaussian> components;

  /// Precondition: mixture.Validate() passed.
  static PreparedMixture From(const GaussianMixture& mixture);

  /// φ(q), the density at q (the floor included).
  double Value(const Vec2& q) const;
  /// ∇φ(q) = -Σ_j w_j N_j(q) Σ_j⁻¹(q - μ_j), density units per metre.
  Vec2 Gradient(const Vec2& q) const;

  /// Both at once, from one exp per component.
  struct ValueAndGradient {
    double value = 0.0;
    Vec2 gradient = Vec2::Zero();
  };
  ValueAndGradient At(const Vec2& q) const;
};

}  // namespace umbra
