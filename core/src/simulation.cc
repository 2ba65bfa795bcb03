#include "umbra/core/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "umbra/core/contact_safety.h"
#include "umbra/core/unicycle.h"

namespace umbra {
namespace {

// Halvings before a step is abandoned (the team then holds for one period).
constexpr int kMaxHalvings = 30;

}  // namespace

CoverageProblem MakeProblem(const Scenario& scenario) {
  return {scenario.region,
          PreparedMixture::From(scenario.interest),
          PreparedMixture::From(scenario.avoid),
          scenario.k1,
          scenario.k2,
          scenario.controller.path_exposure_weight,
          scenario.controller.transit_exposure_weight,
          0.1 * scenario.region.Diameter()};
}

double SmallestGapAlong(const Vec2& a0, const Vec2& a1, double radius_a_m, const Vec2& b0,
                        const Vec2& b1, double radius_b_m) {
  const Vec2 start = b0 - a0;
  const Vec2 change = (b1 - a1) - start;
  double t = 0.0;
  if (change.squaredNorm() > 0.0)
    t = std::clamp(-start.dot(change) / change.squaredNorm(), 0.0, 1.0);
  return (start + t * change).norm() - radius_a_m - radius_b_m;
}

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      problem_(MakeProblem(scenario)),
      radii_(scenario.Radii()),
      min_separation_m_(std::numeric_limits<double>::infinity()) {
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    positions_.push_back(scenario.robots[i].start);
    headings_rad_.push_back(scenario.robots[i].heading_rad);
    max_speeds_mps_.push_back(scenario.MaxSpeedOf(i));
    dampings_.emplace_back();
    speeds_mps_.push_back(0.0);
  }
  // The clearance the agents keep (contact_safety.h): both runs end in one place.
  keeping_ = ContactKeepingFor(scenario);
  double largest_radius_m = 0.0, top_speed_mps = 0.0;
  for (std::size_t i = 0; i < radii_.size(); ++i) {
    largest_radius_m = std::max(largest_radius_m, radii_[i]);
    top_speed_mps = std::max(top_speed_mps, max_speeds_mps_[i]);
  }
  range_m_ = SafetyRange_m(2.0 * largest_radius_m, top_speed_mps, SafetyOptionsFor(scenario),
                           SafetyOptionsFor(scenario).min_neighbour_age_s);
  in_transit_.assign(positions_.size(), problem_.k3_transit > 0.0);
  evaluation_ = Evaluate(problem_, positions_);
  RecordSeparations(positions_);
  Refresh();
}

std::vector<TeamMemberState> Simulation::Team() {
  std::vector<TeamMemberState> team;
  ascent_.clear();
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    AgentTerms terms = evaluation_.agents[i];
    if (in_transit_[i]) ApplyTransit(problem_, terms);
    team.push_back(MakeMemberState(problem_, terms, positions_[i], radii_[i], max_speeds_mps_[i]));
    team.back().step_metric = dampings_[i].metric;
    ascent_.push_back(terms.gradient);
  }
  return team;
}

void Simulation::Refresh() {
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (in_transit_[i] && ArrivedFromTransit(problem_, evaluation_.agents[i]))
      in_transit_[i] = false;
  }
  std::vector<TeamMemberState> team = Team();
  const std::vector<AgentControl> previous = std::move(controls_);
  controls_ =
      ComputeTeamControls(problem_.region, team, scenario_.controller, std::nullopt, keeping_);
  // Stalled on the way (its transit direction vanished): transit ends there,
  // so a robot never counts as converged at a point that is not J's.
  bool stalled = false;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (!in_transit_[i] || !controls_[i].projection.kkt) continue;
    in_transit_[i] = false;
    stalled = true;
  }
  if (stalled) {
    team = Team();
    controls_ =
        ComputeTeamControls(problem_.region, team, scenario_.controller, std::nullopt, keeping_);
  }
  if (previous.size() != controls_.size()) return;
  // A robot whose direction turned back overshot: damp it (and only it).
  bool changed = false;
  for (std::size_t i = 0; i < controls_.size(); ++i) {
    const StepDamping next = NextStepDamping(dampings_[i], previous[i].projection.direction,
                                             controls_[i].projection.direction);
    changed = changed || (next.metric - dampings_[i].metric).norm() > 0.0;
    dampings_[i] = next;
  }
  if (changed) {
    for (std::size_t i = 0; i < positions_.size(); ++i) team[i].step_metric = dampings_[i].metric;
    controls_ =
        ComputeTeamControls(problem_.region, team, scenario_.controller, std::nullopt, keeping_);
  }
  if (keeping_.standoff_m > 0.0) KeepClear();
}

void Simulation::KeepClear() {
  // Fresh information here: the bounds take the design ages, as the agents' do.
  // They keep the acceleration limit's reach (no OwnSpeedHistory): with the
  // agents' looser one, seed 8 of the sweep took 446 s, not 211 (docs/paper.md).
  const SafetyOptions options = SafetyOptionsFor(scenario_);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    AgentControl& c = controls_[i];
    if (c.displacement_m) continue;  // in a cluster: the joint step keeps it clear
    std::vector<NeighbourMotion> others;
    for (std::size_t j = 0; j < positions_.size(); ++j) {
      // Only neighbours that can bind within the next second (SafetyRange_m).
      if (j == i || (positions_[j] - positions_[i]).norm() > range_m_) continue;
      others.push_back({positions_[j], radii_[j], 0.0, speeds_mps_[j], max_speeds_mps_[j]});
    }
    OwnMotion self{positions_[i], radii_[i], 0.0, speeds_mps_[i], max_speeds_mps_[i], {}, {}};
    for (std::size_t k = 0; k < problem_.region.size(); ++k) {
      self.walls.push_back(BodyHalfPlane(problem_.region, k, radii_[i]));
    }
    const Vec2 wanted_mps = c.velocity_mps;
    c.velocity_mps = LimitApproach(self, wanted_mps, others, options).velocity_mps;
    // Turned against its gradient (off a wall it presses, away from a
    // neighbour): a safe share of what it wanted, so that H still rises.
    if (ascent_[i].dot(c.velocity_mps) < 0.0)
      c.velocity_mps = LargestSafeShare(self, wanted_mps, others, options);
  }
}

std::vector<double> Simulation::UnicycleFractions(double duration_s,
                                                  std::vector<double>& headings_rad) const {
  const HardwareOptions& hw = scenario_.hardware;
  const double dt_s = scenario_.controller.period_s();
  // As umbra-sim integrates: at hardware.rate_hz.
  const int substeps = std::max(1, static_cast<int>(std::lround(hw.rate_hz * duration_s)));
  std::vector<double> fractions(positions_.size(), 1.0);
  std::vector<bool> done(positions_.size(), false);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (done[i]) continue;
    std::vector<int> group = controls_[i].cluster;
    if (group.empty()) group = {static_cast<int>(i)};
    std::vector<double> headings;
    std::vector<Vec2> velocities;
    for (int j : group) {
      const AgentControl& c = controls_[j];
      headings.push_back(headings_rad_[j]);
      velocities.push_back(c.displacement_m ? Vec2(*c.displacement_m / dt_s) : c.velocity_mps);
    }
    const UnicycleGroupMotion motion = AdvanceUnicycleGroup(
        headings, velocities, duration_s, substeps, hw.lookahead_m, hw.max_turn_rate_rps);
    for (std::size_t k = 0; k < group.size(); ++k) {
      fractions[group[k]] = motion.fraction;
      headings_rad[group[k]] = motion.headings_rad[k];
      done[group[k]] = true;
    }
  }
  return fractions;
}

std::vector<Vec2> Simulation::Candidate(double fraction, std::vector<double>& headings_rad) const {
  const double dt_s = scenario_.controller.period_s();
  headings_rad = headings_rad_;
  std::vector<double> moved(positions_.size(), fraction);
  if (scenario_.hardware.model == DriveModel::kUnicycle) {
    moved = UnicycleFractions(fraction * dt_s, headings_rad);
    for (double& m : moved) m *= fraction;
  }
  std::vector<Vec2> next(positions_.size());
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const AgentControl& c = controls_[i];
    if (c.displacement_m) {
      next[i] = positions_[i] + moved[i] * *c.displacement_m;
      continue;
    }
    // It slides along the active edges its velocity does not leave (the
    // closing-speed bounds may turn it off a wall: that is not undone).
    const std::vector<int> sliding =
        SlidingEdges(problem_.region, c.projection.active_edges, c.velocity_mps);
    next[i] = StepInside(problem_.region, positions_[i], c.velocity_mps, moved[i] * dt_s, sliding,
                         radii_[i]);
  }
  return next;
}

void Simulation::RecordSeparations(const std::vector<Vec2>& before) {
  const double coincide_m = ActiveTolerance(problem_.region);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    for (std::size_t j = i + 1; j < positions_.size(); ++j) {
      const double gap = SmallestGapAlong(before[i], positions_[i], radii_[i], before[j],
                                          positions_[j], radii_[j]);
      min_separation_m_ = std::min(min_separation_m_, gap);
      if (gap < -coincide_m) ++overlaps_;
      // Point robots meet when they pass through one point, also between steps.
      const bool points = radii_[i] + radii_[j] <= 0.0;
      if (points && gap <= coincide_m) {
        coincident_.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  if (!coincident_.empty()) singular_time_s_ = time_s_;
}

bool Simulation::Step() {
  if (converged() || singular()) return false;
  const double dt_s = scenario_.controller.period_s();
  // J (H when k3 = 0) is a sum of integrals of size ~|J|; below this a change is round-off.
  const double roundoff = 1e-12 * std::max(1.0, std::abs(evaluation_.J));
  last_halvings_ = 0;
  const std::vector<Vec2> before = positions_;
  for (double fraction = 1.0; last_halvings_ <= kMaxHalvings; fraction *= 0.5) {
    std::vector<double> headings_rad;
    std::vector<Vec2> next = Candidate(fraction, headings_rad);
    Evaluation candidate = Evaluate(problem_, next);
    if (candidate.J >= evaluation_.J - roundoff) {
      positions_ = std::move(next);
      headings_rad_ = std::move(headings_rad);
      evaluation_ = std::move(candidate);
      break;
    }
    ++last_halvings_;
  }
  // Bends in transit raise J only robot by robot; where the team's step
  // cannot, transit ends and the team follows J.
  if (last_halvings_ > kMaxHalvings) in_transit_.assign(in_transit_.size(), false);
  time_s_ += dt_s;
  ++steps_;
  for (std::size_t i = 0; i < positions_.size(); ++i)
    speeds_mps_[i] = (positions_[i] - before[i]).norm() / dt_s;
  RecordSeparations(before);
  Refresh();
  return true;
}

bool Simulation::converged() const {
  return !singular() && std::all_of(controls_.begin(), controls_.end(),
                                    [](const AgentControl& c) { return c.projection.kkt; });
}

double Simulation::max_normalized_direction_m() const {
  double largest = 0.0;
  for (const AgentControl& c : controls_) largest = std::max(largest, c.normalized_direction_m);
  return largest;
}

}  // namespace umbra
