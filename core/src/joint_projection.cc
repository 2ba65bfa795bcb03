#include "umbra/core/joint_projection.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "nonnegative_qp.h"
#include "umbra/core/controller.h"

namespace umbra {
namespace {

// One linearised constraint n·Δ_a - n·Δ_b <= bound (b < 0: an edge of a).
struct Row {
  int a = 0;
  int b = -1;
  Vec2 normal = Vec2::Zero();
  double bound_m = 0.0;  ///< the current slack (clamped at 0) or gap
  double gap_m = 0.0;    ///< the same, unclamped
  ConstraintRef ref;     ///< as seen from a (for b: the pair's other end is a)
};

std::vector<Row> BuildRows(const ConvexPolygon& region, std::span<const ClusterMember> m,
                           const ClusterOptions& options) {
  const double period_s = options.period_s, standoff_m = options.standoff_m;
  // The share of its gap a pair may close in one step.
  const double closing_share =
      options.closing_rate_per_s > 0.0 ? std::min(1.0, options.closing_rate_per_s * period_s) : 1.0;
  std::vector<Row> rows;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t k = 0; k < region.size(); ++k) {
      const HalfPlane h = BodyHalfPlane(region, k, m[i].radius_m);
      const double slack = h.Slack(m[i].position);
      rows.push_back({static_cast<int>(i),
                      -1,
                      h.normal,
                      std::max(0.0, slack),
                      slack,
                      {ConstraintRef::Kind::kEdge, static_cast<int>(k)}});
    }
  }
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = i + 1; j < m.size(); ++j) {
      const double radii = m[i].radius_m + m[j].radius_m;
      const Vec2 apart = m[j].position - m[i].position;
      const double gap = apart.norm() - radii;
      const double reach = (m[i].max_speed_mps + m[j].max_speed_mps) * period_s;
      if (radii <= 0.0 || gap - standoff_m > reach || apart.norm() <= 0.0) continue;
      // Closer than the standoff (or overlapping by round-off) is a negative
      // bound: the step undoes it.
      const double beyond_m = gap - standoff_m;
      rows.push_back({static_cast<int>(i),
                      static_cast<int>(j),
                      apart.normalized(),
                      beyond_m > 0.0 ? closing_share * beyond_m : beyond_m,
                      gap,
                      {ConstraintRef::Kind::kRobot, static_cast<int>(j)}});
    }
  }
  return rows;
}

// A row this close is a contact of the joint problem (a pair beyond the
// standoff), m.
double TouchingDistance(const Row& row, const ClusterOptions& options) {
  return options.contact_tolerance_m + (row.b >= 0 ? options.standoff_m : 0.0);
}

// a_r·Δ for the stacked displacements.
double RowDot(const Row& row, const std::vector<Vec2>& delta) {
  double value = row.normal.dot(delta[row.a]);
  if (row.b >= 0) value -= row.normal.dot(delta[row.b]);
  return value;
}

// Each member's stiffness k_i = s_i/τ_i, with τ_i <= gain·Δt the largest
// step size at which its free step (τ_i·W_i·∇_iH/s_i) stays within its reach:
// the Lloyd-like step of a robot alone, clamped to its speed like
// CommandVelocity. Members without density (s_i = 0, nothing to do) are
// given the smallest stiffness of the others, so that they can be pushed.
constexpr double kPassive = 1e-5;

std::vector<double> Stiffness(std::span<const ClusterMember> m, const ClusterOptions& o) {
  const double tau = o.gain_per_s * o.period_s;
  std::vector<double> k(m.size(), 0.0);
  for (std::size_t i = 0; i < m.size(); ++i) {
    // Undamped: the damping W then shortens a step clamped to the reach too.
    const double pull = m[i].gradient.norm();
    const double reach = m[i].max_speed_mps * o.period_s;
    if (m[i].gradient_scale > 0.0) k[i] = std::max(m[i].gradient_scale / tau, pull / reach);
  }
  double smallest = 0.0, largest = 0.0;
  for (double v : k) {
    if (v > 0.0) smallest = smallest > 0.0 ? std::min(smallest, v) : v;
    largest = std::max(largest, v);
  }
  // Wider spans cost the dual its accuracy (a violated row stops the step):
  // a member whose cell holds under 1e-5 of the others' density is passive.
  for (double& v : k) v = std::max(v > 0.0 ? v : smallest, kPassive * largest);
  return k;
}

}  // namespace

double BodyGap(const Vec2& a, double radius_a_m, const Vec2& b, double radius_b_m) {
  return (a - b).norm() - radius_a_m - radius_b_m;
}

ClusterStep SolveClusterStep(const ConvexPolygon& region, std::span<const ClusterMember> m,
                             const ClusterOptions& options) {
  ClusterStep out;
  out.members.resize(m.size());
  double largest_scale = 0.0;
  for (const ClusterMember& member : m)
    largest_scale = std::max(largest_scale, member.gradient_scale);
  if (!(largest_scale > 0.0)) {  // no density anywhere in the cluster: nothing to do
    out.solved = true;
    return out;
  }
  const std::vector<double> stiffness = Stiffness(m, options);
  out.step_size_s = options.gain_per_s * options.period_s;
  const std::vector<Row> rows = BuildRows(region, m, options);
  // Dual of min Σ ½Δ_iᵀM_iΔ_i - g·Δ s.t. AΔ <= b: Q = A M⁻¹ Aᵀ, c = A M⁻¹ g - b.
  const auto n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd c(n);
  // M_i⁻¹ = W_i/k_i, the members' blocks of the inverse metric.
  std::vector<Eigen::Matrix2d> inverse_metric;
  for (std::size_t i = 0; i < m.size(); ++i)
    inverse_metric.push_back(m[i].step_metric / stiffness[i]);
  std::vector<Vec2> free_step(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) free_step[i] = inverse_metric[i] * m[i].gradient;
  for (Eigen::Index r = 0; r < n; ++r) {
    c(r) = RowDot(rows[r], free_step) - rows[r].bound_m;
    for (Eigen::Index s = 0; s < n; ++s) {
      double dot = 0.0;
      for (int i : {rows[r].a, rows[r].b}) {
        if (i < 0) continue;
        const double sign_r = i == rows[r].a ? 1.0 : -1.0;
        const double sign_s = i == rows[s].a ? 1.0 : (i == rows[s].b ? -1.0 : 0.0);
        dot += sign_r * sign_s * rows[r].normal.dot(inverse_metric[i] * rows[s].normal);
      }
      q(r, s) = dot;
    }
  }
  const double tolerance_m = 1e-14 * std::max(1.0, region.Diameter());
  const internal::NonnegativeQpResult dual =
      internal::SolveNonnegativeQp(q, c, tolerance_m, 50 * static_cast<int>(n) + 50);
  out.solved = dual.converged;

  // Δ = M⁻¹(g - Aᵀν); d_i = M_iΔ_i = g_i - (Aᵀν)_i.
  std::vector<Vec2> push(m.size(), Vec2::Zero());
  // The part of it from constraints not yet within touching distance: a pair
  // closing under its closing-rate bound, an edge the step has not reached.
  std::vector<Vec2> loose_push(m.size(), Vec2::Zero());
  std::vector<double> pressed(m.size(), 0.0);  // Σ ν over the member's rows
  for (Eigen::Index r = 0; r < n; ++r) {
    const Row& row = rows[r];
    const bool loose = row.gap_m > TouchingDistance(row, options);
    push[row.a] += dual.nu(r) * row.normal;
    if (loose) loose_push[row.a] += dual.nu(r) * row.normal;
    pressed[row.a] += dual.nu(r);
    if (row.b >= 0) {
      push[row.b] -= dual.nu(r) * row.normal;
      if (loose) loose_push[row.b] -= dual.nu(r) * row.normal;
      pressed[row.b] += dual.nu(r);
    }
  }
  std::vector<Vec2> delta(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    out.members[i].direction = m[i].gradient - push[i];
    delta[i] = inverse_metric[i] * out.members[i].direction;
    // Judged as for a robot alone, |d_i|/s_i undamped, but never in finer
    // units than the cluster's: a member whose cell holds (almost) no density
    // still stands in a chain of pushes, and what they leave unbalanced on it
    // is weighed against 1e-5 of the cluster's largest s (as joint_kkt.h
    // does), not divided by its own vanishing s_i. A d_i at the round-off of
    // the pushes that cancel in it is zero.
    // Convergence is judged with the loose constraints released: a bound
    // that is not a contact of the joint problem only slows the approach,
    // and a KKT point has no multiplier on it.
    const double noise = 1e-10 * (m[i].gradient.norm() + push[i].norm() + pressed[i]);
    const double d_i = (out.members[i].direction + loose_push[i]).norm();
    const double judged_scale = std::max(m[i].gradient_scale, kPassive * largest_scale);
    out.members[i].normalized_direction_m = d_i > noise ? d_i / judged_scale : 0.0;
  }
  // The trust region, and any row the solver left violated beyond round-off:
  // shrink the whole step (Δ = 0 is feasible and the feasible set convex, so
  // any fraction of it stays feasible).
  double largest_step_m = 0.0;
  for (const Vec2& d : delta) largest_step_m = std::max(largest_step_m, d.norm());
  // Violations below this are round-off: edges are pinned below, and a pair's
  // is undone by the next step (its bound is then negative).
  const double roundoff_m = 100.0 * tolerance_m + 1e-8 * largest_step_m;
  double fraction = 1.0;
  for (const Row& row : rows) {
    const double rate = RowDot(row, delta);
    if (row.bound_m >= 0.0 && rate > row.bound_m + roundoff_m)
      fraction = std::min(fraction, row.bound_m / rate);
  }
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double reach = m[i].max_speed_mps * options.period_s;
    if (delta[i].norm() > reach) fraction = std::min(fraction, reach / delta[i].norm());
  }
  for (std::size_t i = 0; i < m.size(); ++i) {
    Vec2 step = fraction * delta[i];
    // Land exactly on the edges it reaches: round-off must not carry a body out.
    for (std::size_t k = 0; k < region.size(); ++k) {
      const HalfPlane h = BodyHalfPlane(region, k, m[i].radius_m);
      const double slack = h.Slack(m[i].position + step);
      if (slack < 0.0) step += slack * h.normal;
    }
    out.members[i].displacement_m = step;
  }
  for (Eigen::Index r = 0; r < n; ++r) {
    const Row& row = rows[r];
    if (dual.nu(r) <= 0.0 && row.gap_m > TouchingDistance(row, options)) continue;
    out.members[row.a].constraints.push_back({row.ref, -dual.nu(r), row.gap_m});
    if (row.b >= 0) {
      out.members[row.b].constraints.push_back(
          {{ConstraintRef::Kind::kRobot, row.a}, -dual.nu(r), row.gap_m});
    }
  }
  return out;
}

std::vector<std::vector<int>> FindContactClusters(std::span<const Vec2> positions,
                                                  std::span<const double> radii_m,
                                                  std::span<const double> max_step_m,
                                                  double standoff_m) {
  std::vector<int> parent(positions.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      const double radii = radii_m[i] + radii_m[j];
      if (radii <= 0.0) continue;
      const double gap = BodyGap(positions[i], radii_m[i], positions[j], radii_m[j]);
      if (gap - standoff_m > max_step_m[i] + max_step_m[j]) continue;
      parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
    }
  }
  std::vector<std::vector<int>> clusters;
  std::vector<int> cluster_of(positions.size(), -1);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int r = root(static_cast<int>(i));
    if (cluster_of[r] < 0) {
      cluster_of[r] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of[r]].push_back(static_cast<int>(i));
  }
  return clusters;
}

}  // namespace umbra
