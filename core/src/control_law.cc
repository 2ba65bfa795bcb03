#include "umbra/core/control_law.h"

namespace umbra {

AgentControl ComputeAgentControl(const CoverageProblem& problem, const AgentTerms& terms,
                                 const Vec2& x, const ControllerOptions& options,
                                 double max_speed_mps) {
  AgentControl control;
  const ConvexPolygon& region = problem.region;
  control.gradient_scale =
      GradientScale(problem.k1, terms.interest.mass, problem.k2, terms.avoid.mass);
  // A robot whose cell carries no density has a zero gradient and nothing to do.
  const double zero_threshold =
      options.tolerance * region.Diameter() * std::max(control.gradient_scale, 0.0);
  const std::vector<int> active = FindActiveEdges(region, x, ActiveTolerance(region));
  control.projection = ProjectGradient(region, active, terms.gradient, zero_threshold);
  if (control.gradient_scale > 0.0) {
    control.normalized_direction_m = control.projection.direction.norm() / control.gradient_scale;
  }
  control.velocity_mps = CommandVelocity(control.projection.direction, control.gradient_scale,
                                         options.gain_per_s, max_speed_mps);
  return control;
}

}  // namespace umbra
