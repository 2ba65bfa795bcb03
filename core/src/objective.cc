#include "umbra/core/objective.h"

#include <cmath>

#include "umbra/core/voronoi.h"

namespace umbra {
namespace {

// How far a robot in transit may turn from J's gradient: 30° keeps 87% of its pace
// towards its goal (60° sent robots into the walls, where others took their cells).
constexpr double kMaxTransitBend_rad = M_PI / 6.0;

}  // namespace

AgentTerms EvaluateAgent(const CoverageProblem& problem, const Vec2& x, ConvexPolygon cell) {
  AgentTerms terms;
  terms.interest = IntegrateMixture(cell, problem.interest, x);
  terms.avoid = IntegrateMixture(cell, problem.avoid, x);
  terms.cell = std::move(cell);
  // Eq. 7 written with first moments, so an empty cell gives a zero gradient:
  // 2k1(∫qφ1 - x·A1) - 2k2(∫qφ2 - x·A2).
  const Vec2 pull = terms.interest.first_moment - terms.interest.mass * x;
  const Vec2 push = terms.avoid.first_moment - terms.avoid.mass * x;
  terms.gradient = 2.0 * problem.k1 * pull - 2.0 * problem.k2 * push;
  const PreparedMixture::ValueAndGradient exposure_at_x = problem.avoid.At(x);
  terms.point_exposure = exposure_at_x.value;
  terms.point_exposure_gradient = exposure_at_x.gradient;
  // Eq. 8 and 9 stay the paper's: the k3 term enters only the controller's gradient.
  const Vec2 paper_gradient = terms.gradient;
  if (problem.k3 > 0.0) terms.gradient -= problem.k3 * terms.point_exposure_gradient;
  if (terms.interest.mass > 0.0) {
    // Eq. 8 and 9: the residual is ∇_iH / (2 k1 A1).
    terms.zeta = problem.k2 * terms.avoid.mass / (problem.k1 * terms.interest.mass);
    terms.residual = paper_gradient / (2.0 * problem.k1 * terms.interest.mass);
  }
  return terms;
}

bool ArrivedFromTransit(const CoverageProblem& problem, const AgentTerms& terms) {
  const double scale = 2.0 * (problem.k1 * terms.interest.mass + problem.k2 * terms.avoid.mass);
  return !(scale > 0.0) || terms.gradient.norm() <= problem.transit_fade_m * scale;
}

void ApplyTransit(const CoverageProblem& problem, AgentTerms& terms) {
  // Only the part of -∇φ2 across J's gradient: it bends the path around an
  // observer, never pushes the robot back (J still rises at first order).
  const double norm = terms.gradient.norm();
  if (!(norm > 0.0)) return;
  const Vec2 along = terms.gradient / norm;
  const Vec2 away = -terms.point_exposure_gradient;
  Vec2 bend = problem.k3_transit * (away - away.dot(along) * along);
  // At most kMaxTransitBend off J's gradient: the robot keeps going towards
  // its goal and cannot circle an observer for ever.
  const double largest = std::tan(kMaxTransitBend_rad) * norm;
  if (bend.norm() > largest) bend *= largest / bend.norm();
  terms.gradient += bend;
}

Evaluation Evaluate(const CoverageProblem& problem, std::span<const Vec2> positions) {
  Evaluation eval;
  std::vector<ConvexPolygon> cells = ComputeVoronoiCells(problem.region, positions);
  eval.agents.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    eval.agents.push_back(EvaluateAgent(problem, positions[i], std::move(cells[i])));
    const AgentTerms& a = eval.agents.back();
    eval.coverage += a.coverage();
    eval.exposure += a.exposure();
    eval.point_exposure += a.point_exposure;
  }
  eval.H = problem.k1 * eval.coverage - problem.k2 * eval.exposure;
  eval.J = problem.k3 > 0.0 ? eval.H - problem.k3 * eval.point_exposure : eval.H;
  return eval;
}

}  // namespace umbra
