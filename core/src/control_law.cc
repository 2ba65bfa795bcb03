#include "umbra/core/control_law.h"

#include <algorithm>

namespace umbra {
namespace {

// The paper's law for a robot alone: projection onto its active edges.
AgentControl ControlAlone(const ConvexPolygon& region, const TeamMemberState& robot,
                          const ControllerOptions& options) {
  AgentControl control;
  control.gradient_scale = robot.gradient_scale;
  // A robot whose cell carries no density has a zero gradient and nothing to do.
  const double zero_threshold = options.tolerance * region.Diameter() * std::max(control.gradient_scale, 0.0);
  const std::vector<int> active = FindActiveEdges(region, robot.position, ActiveTolerance(region), robot.radius_m);
  control.projection = ProjectGradient(region, active, robot.gradient, zero_threshold);
  if (control.gradient_scale > 0.0) {
    control.normalized_direction_m = control.projection.direction.norm() / control.gradient_scale;
  }
  control.velocity_mps = CommandVelocity(control.projection.direction, control.gradient_scale,
                                         options.gain_per_s * robot.step_factor, robot.max_speed_mps);
  const Projection& p = control.projection;
  for (std::size_t e = 0; e < p.active_edges.size(); ++e) {
    const double slack = BodyHalfPlane(region, p.active_edges[e], robot.radius_m).Slack(robot.position);
    control.constraints.push_back({{ConstraintRef::Kind::kEdge, p.active_edges[e]}, p.multipliers[e], slack});
  }
  return control;
}

// The controls of one contact cluster (team indices `members`).
void ControlCluster(const ConvexPolygon& region, std::span<const TeamMemberState> team, const std::vector<int>& members,
                    const ControllerOptions& options, std::vector<AgentControl>& out) {
  std::vector<ClusterMember> cluster;
  for (int i : members) {
    const TeamMemberState& t = team[i];
    cluster.push_back({t.position, t.radius_m, t.gradient, t.gradient_scale, t.max_speed_mps, t.step_factor});
  }
  const double contact_m = ContactTolerance(region, options);
  const ClusterStep step =
      SolveClusterStep(region, cluster, {options.period_s(), options.gain_per_s, contact_m});
  const double converged_m = options.tolerance * region.Diameter();
  for (std::size_t c = 0; c < members.size(); ++c) {
    const MemberStep& s = step.members[c];
    AgentControl& control = out[members[c]];
    control.gradient_scale = team[members[c]].gradient_scale;
    control.normalized_direction_m = s.normalized_direction_m;
    control.displacement_m = s.displacement_m;
    control.velocity_mps = s.displacement_m / options.period_s();
    control.cluster_size = members.size();
    control.projection.direction = s.direction;
    control.projection.kkt = step.solved && s.normalized_direction_m <= converged_m;
    for (ActiveConstraint a : s.constraints) {
      if (a.ref.kind == ConstraintRef::Kind::kEdge) {
        control.projection.active_edges.push_back(a.ref.index);
        control.projection.multipliers.push_back(a.multiplier);
      } else {
        a.ref.index = members[a.ref.index];
        if (a.gap_m <= contact_m) control.contacts.push_back(a.ref.index);
      }
      control.constraints.push_back(a);
    }
  }
}

}  // namespace

TeamMemberState MakeMemberState(const CoverageProblem& problem, const AgentTerms& terms, const Vec2& x,
                                double radius_m, double max_speed_mps) {
  return {x, radius_m, max_speed_mps, terms.gradient,
          GradientScale(problem.k1, terms.interest.mass, problem.k2, terms.avoid.mass)};
}

double NextStepFactor(double factor, const Vec2& previous, const Vec2& current) {
  if (previous.dot(current) < 0.0) return std::max(factor * 0.5, 1.0 / 64.0);
  return std::min(1.0, factor * 1.25);
}

double ContactTolerance(const ConvexPolygon& region, const ControllerOptions& options) {
  return options.tolerance * region.Diameter();
}

AgentControl ComputeAgentControl(const CoverageProblem& problem, const AgentTerms& terms, const Vec2& x,
                                 const ControllerOptions& options, double max_speed_mps, double radius_m) {
  return ControlAlone(problem.region, MakeMemberState(problem, terms, x, radius_m, max_speed_mps), options);
}

std::vector<AgentControl> ComputeTeamControls(const ConvexPolygon& region, std::span<const TeamMemberState> team,
                                              const ControllerOptions& options, std::optional<std::size_t> only) {
  std::vector<Vec2> positions;
  std::vector<double> radii, reach;
  for (const TeamMemberState& t : team) {
    positions.push_back(t.position);
    radii.push_back(t.radius_m);
    reach.push_back(t.max_speed_mps * options.period_s());
  }
  std::vector<AgentControl> out(team.size());
  for (const std::vector<int>& members : FindContactClusters(positions, radii, reach)) {
    if (only && std::find(members.begin(), members.end(), static_cast<int>(*only)) == members.end()) continue;
    if (members.size() == 1) {
      out[members[0]] = ControlAlone(region, team[members[0]], options);
    } else {
      ControlCluster(region, team, members, options, out);
    }
  }
  return out;
}

}  // namespace umbra
