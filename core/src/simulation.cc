#include "umbra/core/simulation.h"

#include <algorithm>
#include <cmath>

namespace umbra {
namespace {

// Halvings before a step is abandoned (the team then holds for one period).
constexpr int kMaxHalvings = 30;

}  // namespace

CoverageProblem MakeProblem(const Scenario& scenario) {
  return {scenario.region, PreparedMixture::From(scenario.interest),
          PreparedMixture::From(scenario.avoid), scenario.k1, scenario.k2};
}

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario), problem_(MakeProblem(scenario)) {
  for (const RobotSpec& robot : scenario.robots) positions_.push_back(robot.start);
  evaluation_ = Evaluate(problem_, positions_);
  Refresh();
}

void Simulation::Refresh() {
  controls_.clear();
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    controls_.push_back(ComputeAgentControl(problem_, evaluation_.agents[i], positions_[i],
                                            scenario_.controller, scenario_.MaxSpeedOf(i)));
  }
}

bool Simulation::Step() {
  if (converged()) return false;
  const double dt_s = scenario_.controller.period_s();
  // H is a sum of integrals of size ~|H|; below this a change is round-off.
  const double roundoff = 1e-12 * std::max(1.0, std::abs(evaluation_.H));
  last_halvings_ = 0;
  for (double fraction = 1.0; last_halvings_ <= kMaxHalvings; fraction *= 0.5) {
    std::vector<Vec2> next(positions_.size());
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      next[i] = StepInside(problem_.region, positions_[i], controls_[i].velocity_mps,
                           fraction * dt_s, controls_[i].projection.active_edges);
    }
    Evaluation candidate = Evaluate(problem_, next);
    if (candidate.H >= evaluation_.H - roundoff) {
      positions_ = std::move(next);
      evaluation_ = std::move(candidate);
      break;
    }
    ++last_halvings_;
  }
  time_s_ += dt_s;
  ++steps_;
  Refresh();
  return true;
}

bool Simulation::converged() const {
  return std::all_of(controls_.begin(), controls_.end(),
                     [](const AgentControl& c) { return c.projection.kkt; });
}

double Simulation::max_normalized_direction_m() const {
  double largest = 0.0;
  for (const AgentControl& c : controls_) largest = std::max(largest, c.normalized_direction_m);
  return largest;
}

}  // namespace umbra
