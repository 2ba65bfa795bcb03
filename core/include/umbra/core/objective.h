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
  /// k3 (ControllerOptions::path_exposure_weight): the controller ascends
  /// J = H - k3·Σ_i φ2(x_i). 0: J = H, the paper.
  double k3 = 0.0;
  /// k3t (ControllerOptions::transit_exposure_weight): how hard a robot in
  /// transit bends around observers, until J's direction asks it for no more
  /// than transit_fade_m (0.1·diameter(E)).
  double k3_transit = 0.0;
  double transit_fade_m = 1.0;
};

/// One robot's terms, all from its own cell.
struct AgentTerms {
  ConvexPolygon cell;      ///< V_i ∩ E, counter-clockwise
  CellIntegrals interest;  ///< of φ1, second moment about x_i
  CellIntegrals avoid;     ///< of φ2, second moment about x_i
  /// ∇_i J = ∇_i H (Eq. 7) - k3·∇φ2(x_i): what the controller ascends.
  Vec2 gradient = Vec2::Zero();
  double point_exposure = 0.0;  ///< φ2(x_i): the observers' density where the robot is
  Vec2 point_exposure_gradient = Vec2::Zero();  ///< ∇φ2(x_i), per metre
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
  /// Σ_i φ2(x_i): how much the team is seen now (its integral over time is
  /// the cumulative exposure, PathExposure).
  double point_exposure = 0.0;
  /// J = H - k3·point_exposure, what the controller ascends (H when k3 = 0).
  double J = 0.0;
  std::vector<AgentTerms> agents;  ///< in position order
};

/// Terms of the robot at x with the given cell.
AgentTerms EvaluateAgent(const CoverageProblem& problem, const Vec2& x, ConvexPolygon cell);

/// Whether a robot in transit has arrived: J's direction (terms before
/// ApplyTransit) asks for at most problem.transit_fade_m, or its cell is empty.
bool ArrivedFromTransit(const CoverageProblem& problem, const AgentTerms& terms);

/// A robot in transit bends its gradient around observers: it adds
/// k3t·(-∇φ2(x_i)) across J's gradient, at most 30° off it.
void ApplyTransit(const CoverageProblem& problem, AgentTerms& terms);

/// Cells, integrals, H and all gradients for a configuration. O(n log n + n·m·g).
Evaluation Evaluate(const CoverageProblem& problem, std::span<const Vec2> positions);

}  // namespace umbra
