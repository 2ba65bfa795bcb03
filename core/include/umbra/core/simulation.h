// The single-process reference run of the controller (`umbra simulate`).
#pragma once

#include <utility>
#include <vector>

#include "umbra/core/control_law.h"
#include "umbra/core/objective.h"
#include "umbra/core/scenario.h"

namespace umbra {

/// Builds the problem data (region, prepared mixtures, weights) of a scenario.
CoverageProblem MakeProblem(const Scenario& scenario);

/// The closest two bodies came during one straight move of both, m: the
/// smallest |a(t) - b(t)| - ra - rb for a(t) = a0 + t·(a1 - a0) and b(t)
/// likewise, t in [0, 1] (negative: they overlapped).
double SmallestGapAlong(const Vec2& a0, const Vec2& a1, double radius_a_m, const Vec2& b0,
                        const Vec2& b1, double radius_b_m);

/// Synchronous discrete-time run: every robot applies the control law at once,
/// with Δt = 1/controller.rate_hz. A robot alone moves x ← x + Δt·u (stopped on
/// its eroded region's boundary); the robots of a contact cluster take the
/// cluster's joint step (joint_projection.h), which never lets bodies overlap
/// and keeps them the clearance apart that the agents keep
/// (ContactClearance_m), so that `umbra launch` ends where this run ends.
///
/// Monotonicity: ∇H·Δx >= 0 for every robot alone and every cluster, so H
/// rises to first order; a step that would still lower H (too long for the
/// local curvature) is halved until it does not. H therefore never decreases
/// beyond round-off; with path_exposure_weight k3 > 0 the same holds for
/// J = H - k3·Σφ2(x_i) (Evaluation::J), and the transit bend, orthogonal to
/// each robot's ∇J, keeps it so.
///
/// Point robots (radius 0) follow the paper's flow, which may bring two of
/// them onto one point (Sec. VII): once two come within 1e-9·diameter(E) of
/// each other (at a step or during the straight move between steps) the run
/// is singular and stops.
class Simulation {
 public:
  /// Precondition: scenario validated.
  explicit Simulation(const Scenario& scenario);

  /// Advances one control period. Returns false once converged or singular
  /// (no step taken).
  bool Step();

  double time_s() const { return time_s_; }
  int steps() const { return steps_; }
  const std::vector<Vec2>& positions() const { return positions_; }
  const std::vector<double>& radii() const { return radii_; }
  /// Each unicycle's heading, rad (hardware.model unicycle; else the starts').
  const std::vector<double>& headings_rad() const { return headings_rad_; }
  const Evaluation& evaluation() const { return evaluation_; }
  const std::vector<AgentControl>& controls() const { return controls_; }
  /// Every robot at a KKT point within tolerance (Sec. V.A; jointly for contacts).
  bool converged() const;
  /// Two point robots met (coincident_pairs() says which, singular_time_s() when).
  bool singular() const { return !coincident_.empty(); }
  /// Index pairs (i < j) of robots that met, in index order.
  const std::vector<std::pair<int, int>>& coincident_pairs() const { return coincident_; }
  double singular_time_s() const { return singular_time_s_; }
  /// Smallest gap |x_i - x_j| - r_i - r_j over every pair and every moment
  /// of the run so far (along the straight moves, not only at the steps), m.
  double min_separation_m() const { return min_separation_m_; }
  /// Pair-steps during which two bodies overlapped by more than round-off
  /// (1e-9·diameter(E)); zero by construction.
  int overlaps() const { return overlaps_; }
  /// Largest |d̂_i| over the team, metres.
  double max_normalized_direction_m() const;
  /// Step halvings the last Step() needed to keep J (H when k3 = 0) non-decreasing.
  int last_halvings() const { return last_halvings_; }
  /// Robot i is still in transit (transit_exposure_weight > 0; it has not yet
  /// come within 0.1·diameter(E) of its goal, stalled, or been in a team step
  /// that could not raise J).
  bool in_transit(std::size_t i) const { return in_transit_[i]; }

 private:
  void Refresh();
  /// The team as the controller sees it: dampings, and the transit bend for
  /// robots in transit (ascent_ follows).
  std::vector<TeamMemberState> Team();
  /// With bodies, a robot alone keeps the agents' closing-speed bounds
  /// (contact_safety.h) on information of their design ages, so that both
  /// runs take the same paths; a contact cluster's joint step is exact.
  void KeepClear();
  /// The positions after `fraction` of the step; a unicycle's headings go
  /// to `headings_rad` (the turn-rate limit may shorten its move).
  std::vector<Vec2> Candidate(double fraction, std::vector<double>& headings_rad) const;
  /// Unicycles: the fraction of its commanded move each robot makes in
  /// `duration_s`, and its heading after it. A contact cluster moves as one.
  std::vector<double> UnicycleFractions(double duration_s, std::vector<double>& headings_rad) const;
  void RecordSeparations(const std::vector<Vec2>& before);

  Scenario scenario_;
  CoverageProblem problem_;
  std::vector<Vec2> positions_;
  std::vector<double> headings_rad_;
  std::vector<double> radii_;
  std::vector<double> max_speeds_mps_;
  std::vector<StepDamping> dampings_;  ///< NextStepDamping per robot
  ContactKeeping keeping_;             ///< ContactKeepingFor
  double range_m_ = 0.0;               ///< SafetyRange_m: farther robots cannot bind
  std::vector<double> speeds_mps_;     ///< each robot's speed over the last step
  Evaluation evaluation_;
  std::vector<bool> in_transit_;
  std::vector<Vec2> ascent_;  ///< the gradient each robot ascends (bent in transit)
  std::vector<AgentControl> controls_;
  double time_s_ = 0.0;
  int steps_ = 0;
  int last_halvings_ = 0;
  std::vector<std::pair<int, int>> coincident_;
  double singular_time_s_ = 0.0;
  double min_separation_m_;
  int overlaps_ = 0;
};

}  // namespace umbra
