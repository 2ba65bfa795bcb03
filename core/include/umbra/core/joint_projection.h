// Robots with bodies (radius r_i): the constrained problem of the paper's
// Sec. VII remedy. Maximise H subject to n_k·x_i <= c_k - r_i (every body
// inside E) and |x_i - x_j| >= r_i + r_j (no two bodies overlap). A contact
// couples two robots, so the projection is joint: one multiplier per
// contact, shared by both robots. Robots that may touch within a step form a
// cluster, and each cluster takes one projected-gradient step, the solution
// of a small QP over its members' displacements.
#pragma once

#include <span>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// A constraint of the joint problem: a body inside region edge k, or a body
/// apart from another robot (an index into the team or cluster given).
struct ConstraintRef {
  enum class Kind { kEdge, kRobot };
  Kind kind = Kind::kEdge;
  int index = 0;
  friend bool operator==(const ConstraintRef&, const ConstraintRef&) = default;
};

/// An active constraint of one robot and its KKT multiplier.
struct ActiveConstraint {
  ConstraintRef ref;
  /// λ in the paper's sign convention (λ = -(AAᵀ)⁻¹A∇H): <= 0 where the
  /// constraint holds the robot back; gradient units.
  double multiplier = 0.0;
  /// Slack to the edge, or gap between the bodies (|x_i - x_j| - r_i - r_j), m.
  double gap_m = 0.0;
};

/// One robot of a cluster, as its controller sees it.
struct ClusterMember {
  Vec2 position = Vec2::Zero();  ///< m
  double radius_m = 0.0;         ///< >= 0
  Vec2 gradient = Vec2::Zero();  ///< ∇_iH (Eq. 7), gradient units
  /// s_i = 2(k1·A1 + k2·A2), gradient units per metre (GradientScale).
  double gradient_scale = 0.0;
  double max_speed_mps = 1.0;  ///< > 0
  /// Damping of its step (StepMetric): the QP's metric for it is (s_i/τ)·W⁻¹.
  Eigen::Matrix2d step_metric = Eigen::Matrix2d::Identity();
};

/// What one member does this period.
struct MemberStep {
  /// The step to take in one control period, m; |Δ_i| <= max_speed·Δt.
  Vec2 displacement_m = Vec2::Zero();
  /// d_i = s_i·Δ_i/τ, the projected gradient (gradient units); ∇_iH when no
  /// constraint binds.
  Vec2 direction = Vec2::Zero();
  /// |d_i|/max(s_i, 1e-5·the cluster's largest s), metres (|Δ_i|/τ for an
  /// undamped member with density), with the multipliers of constraints not
  /// yet within touching distance released (a pair still closing under its
  /// closing-rate bound has not converged): what convergence is judged on.
  double normalized_direction_m = 0.0;
  /// The member's constraints that bind (multiplier < 0) or are within the
  /// contact tolerance; kRobot indices are member indices.
  std::vector<ActiveConstraint> constraints;
};

struct ClusterOptions {
  double period_s = 0.05;   ///< Δt, > 0
  double gain_per_s = 1.0;  ///< > 0
  /// A constraint this close is reported as active (and a pair as touching,
  /// beyond the standoff), m.
  double contact_tolerance_m = 1e-9;
  /// Bodies are kept this much further apart than r_i + r_j, m (>= 0): the
  /// clearance the agents' buffered half-planes leave (ContactClearance_m).
  double standoff_m = 0.0;
  /// > 0: a pair may close at most closing_rate·Δt of its gap beyond the
  /// standoff in one step, so that it meets as the agents' closing-speed
  /// bounds let it (contact_safety.h), exponentially, and the pair's
  /// constraint binds, its push shared, while it closes; 0: the whole gap, 1/s.
  double closing_rate_per_s = 0.0;
};

/// How robots with bodies keep apart in the joint step (ClusterOptions).
struct ContactKeeping {
  double standoff_m = 0.0;          ///< >= 0, m
  double closing_rate_per_s = 0.0;  ///< >= 0, 1/s
};

struct ClusterStep {
  std::vector<MemberStep> members;  ///< in member order
  /// τ = gain·Δt; a member whose free step τ·∇_iH/s_i would exceed its reach
  /// max_speed·Δt takes a smaller one of its own (its speed clamped). Seconds.
  double step_size_s = 0.0;
  bool solved = false;  ///< the QP's active-set solver converged
};

/// Gap between two bodies, m: |a - b| - ra - rb (negative: they overlap).
double BodyGap(const Vec2& a, double radius_a_m, const Vec2& b, double radius_b_m);

/// The projected-gradient step of one cluster: Δ minimises
/// Σ_i (s_i/2τ_i)·Δ_iᵀW_i⁻¹Δ_i - ∇_iH·Δ_i (τ_i: see step_size_s; W_i the
/// member's step damping) subject to the constraints linearised at
/// the current positions (every member's edges; every pair with r_i + r_j > 0
/// whose gap is within both reaches). Its fixed points (Δ = 0) are exactly the
/// KKT points of the joint problem, with multipliers ν = -λ; H rises along Δ
/// (∇H·Δ >= ΔᵀMΔ); and x + Δ satisfies every linearised constraint,
/// so no two bodies overlap along the straight moves. Preconditions: members
/// inside the eroded region and not overlapping, options valid.
ClusterStep SolveClusterStep(const ConvexPolygon& region, std::span<const ClusterMember> members,
                             const ClusterOptions& options);

/// Groups of robots that can touch within one step: pairs with r_i + r_j > 0
/// whose gap, less `standoff_m`, is within their combined reach (max_step_m),
/// joined transitively. Every robot is in exactly one group (alone if it
/// touches nobody); groups and their members are in ascending index order.
std::vector<std::vector<int>> FindContactClusters(std::span<const Vec2> positions,
                                                  std::span<const double> radii_m,
                                                  std::span<const double> max_step_m,
                                                  double standoff_m = 0.0);

}  // namespace umbra
