// Exact integrals of Gaussian-mixture densities over convex cells (no grid, no sampling).
#pragma once

#include <optional>

#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"

namespace umbra {

/// ∫_V φ, ∫_V q φ and ∫_V |q - p|² φ for one cell V, density φ and point p.
struct CellIntegrals {
  double mass = 0.0;                 ///< A_φ(V)
  Vec2 first_moment = Vec2::Zero();  ///< ∫ q φ dq, so CM_φ(V) = first_moment / mass
  double second_moment = 0.0;        ///< ∫ |q - p|² φ dq about the p given

  CellIntegrals& operator+=(const CellIntegrals& other);
  /// CM_φ(V), or nullopt when the mass is zero.
  std::optional<Vec2> Centroid() const;
};

/// Integrals of one component w·N(μ, Σ) over `cell`, in closed form:
/// the polygon is whitened, the mass is a sum of Owen's T terms over edges
/// and the moments become edge integrals (erf, exp) by the divergence theorem.
/// Accurate to about 1e-12·w for any mean (inside, on an edge or vertex, far
/// away) and any σ. Cells beyond the component's cut-off return zeros.
CellIntegrals IntegrateGaussian(const ConvexPolygon& cell, const WhitenedGaussian& gaussian,
                                const Vec2& p);

/// Sum over the mixture's components plus its constant floor.
CellIntegrals IntegrateMixture(const ConvexPolygon& cell, const PreparedMixture& mixture,
                               const Vec2& p);

}  // namespace umbra
