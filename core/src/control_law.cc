#include "umbra/core/control_law.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace umbra {
namespace {

// The paper's law for a robot alone: projection onto its active edges.
AgentControl ControlAlone(const ConvexPolygon& region, const TeamMemberState& robot,
                          const ControllerOptions& options) {
  AgentControl control;
  control.gradient_scale = robot.gradient_scale;
  // A robot whose cell carries no density has a zero gradient and nothing to do.
  const double zero_threshold =
      options.tolerance * region.Diameter() * std::max(control.gradient_scale, 0.0);
  const std::vector<int> active =
      FindActiveEdges(region, robot.position, ActiveTolerance(region), robot.radius_m);
  control.projection = ProjectGradient(region, active, robot.gradient, zero_threshold);
  if (control.gradient_scale > 0.0) {
    control.normalized_direction_m = control.projection.direction.norm() / control.gradient_scale;
  }
  // The damped command, kept tangent to the active edges: P·W·u for u the
  // speed-limited command along d, an ascent direction whenever d is
  // (∇H·PWPd = dᵀWd >= 0). Damped after the speed limit, so that a robot
  // whose command saturates slows down where it overshot.
  Eigen::Matrix2d tangent = Eigen::Matrix2d::Identity();
  for (int k : control.projection.active_edges) {
    const Vec2 n = region.EdgeHalfPlane(k).normal;
    tangent -= n * n.transpose();
  }
  if (control.projection.active_edges.size() >= 2) tangent.setZero();
  const Vec2 command = CommandVelocity(control.projection.direction, control.gradient_scale,
                                       options.gain_per_s, robot.max_speed_mps);
  control.velocity_mps = tangent * (robot.step_metric * command);
  const Projection& p = control.projection;
  for (std::size_t e = 0; e < p.active_edges.size(); ++e) {
    const double slack =
        BodyHalfPlane(region, p.active_edges[e], robot.radius_m).Slack(robot.position);
    control.constraints.push_back(
        {{ConstraintRef::Kind::kEdge, p.active_edges[e]}, p.multipliers[e], slack});
  }
  return control;
}

// The controls of one contact cluster (team indices `members`).
void ControlCluster(const ConvexPolygon& region, std::span<const TeamMemberState> team,
                    const std::vector<int>& members, const ControllerOptions& options,
                    const ContactKeeping& keeping, std::vector<AgentControl>& out) {
  const double standoff_m = keeping.standoff_m;
  std::vector<ClusterMember> cluster;
  for (int i : members) {
    const TeamMemberState& t = team[i];
    cluster.push_back(
        {t.position, t.radius_m, t.gradient, t.gradient_scale, t.max_speed_mps, t.step_metric});
  }
  const double contact_m = ContactTolerance(region, options);
  const ClusterStep step = SolveClusterStep(
      region, cluster,
      {options.period_s(), options.gain_per_s, contact_m, standoff_m, keeping.closing_rate_per_s});
  const double converged_m = options.tolerance * region.Diameter();
  for (std::size_t c = 0; c < members.size(); ++c) {
    const MemberStep& s = step.members[c];
    AgentControl& control = out[members[c]];
    control.gradient_scale = team[members[c]].gradient_scale;
    control.normalized_direction_m = s.normalized_direction_m;
    control.displacement_m = s.displacement_m;
    control.velocity_mps = s.displacement_m / options.period_s();
    control.cluster_size = members.size();
    control.cluster = members;
    control.projection.direction = s.direction;
    control.projection.kkt = step.solved && s.normalized_direction_m <= converged_m;
    for (ActiveConstraint a : s.constraints) {
      if (a.ref.kind == ConstraintRef::Kind::kEdge) {
        control.projection.active_edges.push_back(a.ref.index);
        control.projection.multipliers.push_back(a.multiplier);
      } else {
        a.ref.index = members[a.ref.index];
        if (a.gap_m <= contact_m + standoff_m) control.contacts.push_back(a.ref.index);
      }
      control.constraints.push_back(a);
    }
  }
}

}  // namespace

TeamMemberState MakeMemberState(const CoverageProblem& problem, const AgentTerms& terms,
                                const Vec2& x, double radius_m, double max_speed_mps) {
  return {x, radius_m, max_speed_mps, terms.gradient,
          GradientScale(problem.k1, terms.interest.mass, problem.k2, terms.avoid.mass)};
}

StepDamping NextStepDamping(const StepDamping& damping, const Vec2& previous, const Vec2& current) {
  StepDamping next = damping;
  const Vec2 flip = current - previous;
  if (previous.dot(current) < 0.0 && flip.norm() > 0.0) {
    const Vec2 w = flip.normalized();
    next.metric -= 0.5 * (w.dot(damping.metric * w)) * w * w.transpose();
    next.calm_steps = 0;
  } else if (++next.calm_steps > kCalmStepsBeforeRecovery) {
    next.metric += 0.25 * (Eigen::Matrix2d::Identity() - damping.metric);
  }
  // Keep it symmetric with eigenvalues in [1/64, 1].
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(
      0.5 * (next.metric + next.metric.transpose()));
  const Eigen::Vector2d values = eigen.eigenvalues().cwiseMax(1.0 / 64.0).cwiseMin(1.0);
  next.metric = eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
  return next;
}

double ContactTolerance(const ConvexPolygon& region, const ControllerOptions& options) {
  return options.tolerance * region.Diameter();
}

AgentControl ComputeAgentControl(const CoverageProblem& problem, const AgentTerms& terms,
                                 const Vec2& x, const ControllerOptions& options,
                                 double max_speed_mps, double radius_m) {
  return ControlAlone(problem.region, MakeMemberState(problem, terms, x, radius_m, max_speed_mps),
                      options);
}

std::vector<AgentControl> ComputeTeamControls(const ConvexPolygon& region,
                                              std::span<const TeamMemberState> team,
                                              const ControllerOptions& options,
                                              std::optional<std::size_t> only,
                                              const ContactKeeping& keeping) {
  std::vector<Vec2> positions;
  std::vector<double> radii, reach;
  for (const TeamMemberState& t : team) {
    positions.push_back(t.position);
    radii.push_back(t.radius_m);
    reach.push_back(t.max_speed_mps * options.period_s());
  }
  std::vector<AgentControl> out(team.size());
  for (const std::vector<int>& members :
       FindContactClusters(positions, radii, reach, keeping.standoff_m)) {
    if (only && std::find(members.begin(), members.end(), static_cast<int>(*only)) == members.end())
      continue;
    if (members.size() == 1) {
      out[members[0]] = ControlAlone(region, team[members[0]], options);
    } else {
      ControlCluster(region, team, members, options, keeping, out);
    }
  }
  return out;
}

}  // namespace umbra
