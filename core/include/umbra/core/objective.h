// The objective H (Eq. 1 and 3), its gradient (Eq. 7) and the Eq. 8 residual.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "umbra/core/cell_integrals.h"
#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"

namespace umbra {

/// The fixed data of a mission: region, prepared densities and weights.
struct CoverageProblem {
  ConvexPolygon region;
  PreparedMixture interest;  ///< φ1
  PreparedMixture avoid;     ///< φ2
  double k1 = 1.0;
  double k2 = 1.0;
};

/// One robot's terms, all from its own cell.
struct AgentTerms {
  ConvexPolygon cell;          ///< V_i ∩ E, counter-clockwise
  CellIntegrals interest;      ///< of φ1, second moment about x_i
  CellIntegrals avoid;         ///< of φ2, second moment about x_i
  Vec2 gradient = Vec2::Zero();  ///< ∇_i H, Eq. 7
  /// ζ_i = k2·A2 / (k1·A1) (Eq. 9); nullopt when A1 = 0.
  std::optional<double> zeta;
  /// CM1 - x_i - ζ_i (CM2 - x_i) (Eq. 8), zero at a critical point; nullopt when A1 = 0
  /// (A2 = 0 makes the CM2 term vanish).
  std::optional<Vec2> residual;

  double coverage() const { return -interest.second_moment; }
  double exposure() const { return -avoid.second_moment; }
};

/// H = k1·coverage - k2·exposure with coverage = -Σ∫|q-x_i|²φ1 and exposure = -Σ∫|q-x_i|²φ2.
struct Evaluation {
  double H = 0.0;
  double coverage = 0.0;
  double exposure = 0.0;
  std::vector<AgentTerms> agents;  ///< in position order
};

/// Terms of the robot at x with the given cell.
AgentTerms EvaluateAgent(const CoverageProblem& problem, const Vec2& x, ConvexPolygon cell);

/// Cells, integrals, H and all gradients for a configuration. O(n log n + n·m·g).
Evaluation Evaluate(const CoverageProblem& problem, std::span<const Vec2> positions);

}  // namespace umbra
