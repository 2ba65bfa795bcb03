// The single-process reference run of the controller (`umbra simulate`).
#pragma once

#include <vector>

#include "umbra/core/control_law.h"
#include "umbra/core/objective.h"
#include "umbra/core/scenario.h"

namespace umbra {

/// Builds the problem data (region, prepared mixtures, weights) of a scenario.
CoverageProblem MakeProblem(const Scenario& scenario);

/// Synchronous discrete-time run: every robot applies the control law at once,
/// x ← x + Δt·u, with Δt = 1/controller.rate_hz.
///
/// Monotonicity: ∇H·u >= 0 for every robot (u is a positive multiple of the
/// projected gradient), so H rises to first order; a step that would still
/// lower H (too long for the local curvature) is halved until it does not.
/// H therefore never decreases beyond round-off.
class Simulation {
 public:
  /// Precondition: scenario validated.
  explicit Simulation(const Scenario& scenario);

  /// Advances one control period. Returns false once converged (no step taken).
  bool Step();

  double time_s() const { return time_s_; }
  int steps() const { return steps_; }
  const std::vector<Vec2>& positions() const { return positions_; }
  const Evaluation& evaluation() const { return evaluation_; }
  const std::vector<AgentControl>& controls() const { return controls_; }
  /// Every robot at a KKT point within tolerance (Sec. V.A).
  bool converged() const;
  /// Largest |d̂_i| over the team, metres.
  double max_normalized_direction_m() const;
  /// Step halvings the last Step() needed to keep H non-decreasing.
  int last_halvings() const { return last_halvings_; }

 private:
  void Refresh();

  Scenario scenario_;
  CoverageProblem problem_;
  std::vector<Vec2> positions_;
  Evaluation evaluation_;
  std::vector<AgentControl> controls_;
  double time_s_ = 0.0;
  int steps_ = 0;
  int last_halvings_ = 0;
};

}  // namespace umbra
