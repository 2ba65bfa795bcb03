#include "umbra/core/simulation.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <string>

#include "test_support.h"
#include "umbra/core/path_exposure.h"

namespace umbra {
namespace {

// H may drop by this much per step (round-off of a sum of integrals), relative to max(1, |H|).
constexpr double kHRoundoff = 1e-12;
// Robots stay inside E to this fraction of its diameter.
constexpr double kInsideTolerance = 1e-12;
// The controller's convergence tolerance (|d̂| <= tolerance · diameter).
constexpr double kControllerTolerance = 1e-4;

GaussianComponent Isotropic(const Vec2& mean, double sigma2, double weight = 1.0) {
  return {mean, sigma2 * Eigen::Matrix2d::Identity(), weight};
}

Scenario MakeScenario(std::string name, double k2, std::vector<GaussianComponent> interest,
                      std::vector<GaussianComponent> avoid, const std::vector<Vec2>& starts) {
  Scenario s;
  s.name = std::move(name);
  s.region = test::Square(10.0);
  s.k1 = 1.0;
  s.k2 = k2;
  s.interest.components = std::move(interest);
  s.avoid.components = std::move(avoid);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    s.robots.push_back(
        {RobotId(static_cast<std::int32_t>(i + 1)), starts[i], std::nullopt, std::nullopt});
  }
  s.controller.gain_per_s = 2.0;
  s.controller.rate_hz = 10.0;
  s.controller.tolerance = kControllerTolerance;
  s.controller.max_time_s = 400.0;
  s.hardware.max_speed_mps = 2.0;
  s.Validate();
  return s;
}

// Σ_i ∇_iH(x)·(y_i - x_i), from a fresh Evaluate at x.
double DirectionalRise(const CoverageProblem& problem, const std::vector<Vec2>& x,
                       const std::vector<Vec2>& y) {
  const Evaluation eval = Evaluate(problem, x);
  double rise = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) rise += eval.agents[i].gradient.dot(y[i] - x[i]);
  return rise;
}

// Runs to convergence, checking at every step, by independent Evaluates and
// not by the simulator's own acceptance rule: each move is an ascent direction
// (Σ∇_iJ·Δx_i >= 0), J rises along it as that first-order rise predicts (a
// step of 1e-4 of the move, against the gradient), J does not decrease, and
// every robot is inside E. J = H - k3·Σφ2(x_i) is H unless
// path_exposure_weight is set.
void RunChecked(const Scenario& scenario, Simulation& sim) {
  const CoverageProblem problem = MakeProblem(scenario);
  const double inside = kInsideTolerance * scenario.region.Diameter();
  const int max_steps =
      static_cast<int>(scenario.controller.max_time_s * scenario.controller.rate_hz);
  double previous_h = Evaluate(problem, sim.positions()).J;
  int checked_rises = 0;
  while (sim.steps() < max_steps) {
    const std::vector<Vec2> before = sim.positions();
    if (!sim.Step()) break;
    const std::vector<Vec2>& after = sim.positions();
    const double roundoff = kHRoundoff * std::max(1.0, std::abs(previous_h));
    const double rise = DirectionalRise(problem, before, after);
    ASSERT_GE(rise, -roundoff) << "step " << sim.steps() << " moves downhill";
    constexpr double kSmall = 1e-4;
    if (rise > 1e3 * roundoff / kSmall) {
      std::vector<Vec2> nudged = before;
      for (std::size_t i = 0; i < before.size(); ++i) nudged[i] += kSmall * (after[i] - before[i]);
      const double small_step_rise = (Evaluate(problem, nudged).J - previous_h) / kSmall;
      EXPECT_NEAR(small_step_rise, rise, 1e-2 * rise) << "step " << sim.steps();
      ++checked_rises;
    }
    const double h = Evaluate(problem, after).J;
    ASSERT_GE(h, previous_h - roundoff) << "step " << sim.steps();
    for (std::size_t i = 0; i < after.size(); ++i) {
      ASSERT_TRUE(scenario.region.Contains(after[i], inside))
          << "robot " << i << " at " << after[i].transpose() << ", step " << sim.steps();
    }
    previous_h = h;
  }
  EXPECT_GT(checked_rises, sim.steps() / 4) << "too few steps with a measurable rise to check";
  EXPECT_TRUE(sim.converged()) << "after " << sim.steps() << " steps, max |d| "
                               << sim.max_normalized_direction_m();
}

// Independent first-order optimality check of the final state: from a fresh
// Evaluate, ∇_iH/scale must lie (within tolerance·diameter) in the normal cone
// of the edges the robot touches — zero for an interior robot.
void ExpectKkt(const Scenario& scenario, const Simulation& sim) {
  const CoverageProblem problem = MakeProblem(scenario);
  const Evaluation eval = Evaluate(problem, sim.positions());
  const ConvexPolygon& region = scenario.region;
  const double tol = kControllerTolerance * region.Diameter();
  for (std::size_t i = 0; i < sim.positions().size(); ++i) {
    const AgentControl& control = sim.controls()[i];
    EXPECT_TRUE(control.projection.kkt) << "robot " << i;
    ASSERT_GT(control.gradient_scale, 0.0) << "robot " << i << " has an empty cell";
    for (double lambda : control.projection.multipliers) {
      EXPECT_LE(lambda / control.gradient_scale, tol) << "robot " << i;
    }
    const AgentTerms& a = eval.agents[i];
    const double scale = 2.0 * (problem.k1 * a.interest.mass + problem.k2 * a.avoid.mass);
    const Vec2 g = a.gradient / scale;  // metres
    std::vector<Vec2> normals;
    for (std::size_t k = 0; k < region.size(); ++k) {
      const HalfPlane h = region.EdgeHalfPlane(k);
      if (h.Slack(sim.positions()[i]) <= 1e-9 * region.Diameter()) normals.push_back(h.normal);
    }
    if (normals.empty()) {
      EXPECT_LE(g.norm(), tol) << "interior robot " << i;
    } else if (normals.size() == 1) {
      EXPECT_LE(std::abs(Cross(normals[0], g)), tol) << "edge robot " << i;  // no tangent part
      EXPECT_GE(normals[0].dot(g), -tol) << "edge robot " << i;              // pushes outward
    } else {
      Eigen::Matrix2d n;
      n << normals[0], normals[1];
      EXPECT_GE((n.inverse() * g).minCoeff(), -tol) << "vertex robot " << i;
    }
  }
}

TEST(Simulation, CoverageRunRaisesHStaysInsideAndConvergesToAKktPoint) {
  const Scenario s = MakeScenario(
      "coverage", 0.5,
      {Isotropic({2.5, 7.0}, 0.8, 2.0), Isotropic({7.5, 6.5}, 1.2), Isotropic({5.0, 2.0}, 1.5)},
      {Isotropic({5.0, 5.0}, 0.3), Isotropic({8.0, 2.0}, 0.5)},
      {{1.0, 1.0}, {2.0, 1.5}, {1.5, 3.0}, {3.0, 2.5}, {4.0, 1.0}});
  Simulation sim(s);
  RunChecked(s, sim);
  ExpectKkt(s, sim);
}

// Beyond the paper: robots ascend J = H - k3·Σφ2(x_i). The run is checked
// against J, ends at a KKT point of J, and ends less seen than the paper's.
TEST(Simulation, PathExposureWeightAscendsJToAKktPointOfJLessSeenThanThePaper) {
  // An observer beside the interest peak: the paper's robot sits in its view.
  Scenario s = MakeScenario("observer-beside-peak", 0.5,
                            {Isotropic({5.0, 5.0}, 1.0, 2.0), Isotropic({2.0, 8.0}, 1.0)},
                            {Isotropic({5.8, 5.0}, 0.3)}, {{1.0, 1.0}, {2.0, 1.5}, {8.0, 2.0}});
  Simulation paper(s);
  while (paper.Step()) {
  }
  ASSERT_TRUE(paper.converged());
  s.controller.path_exposure_weight = 5.0;
  Simulation sim(s);
  RunChecked(s, sim);
  ExpectKkt(s, sim);
  const Evaluation end = Evaluate(MakeProblem(s), sim.positions());
  EXPECT_LT(end.point_exposure, 0.9 * paper.evaluation().point_exposure);
  EXPECT_LT(end.H, paper.evaluation().H);  // the price, in H
}

TEST(Simulation, StrongAvoidanceDrivesARobotToAVertexWhereItStops) {
  // One robot, φ1 and φ2 centred: with k2·A2 > k1·A1 the gradient points away
  // from the centre, so the robot runs to the right edge, slides up and stops
  // in the corner (the paper's Fig. 3(c), robot 1).
  const Scenario s = MakeScenario("corner", 8.0, {Isotropic({5.0, 5.0}, 2.0)},
                                  {Isotropic({5.0, 5.0}, 1.0)}, {{6.0, 5.5}});
  Simulation sim(s);
  RunChecked(s, sim);
  ExpectKkt(s, sim);
  const Projection& p = sim.controls()[0].projection;
  EXPECT_EQ(p.active_edges, (std::vector<int>{1, 2}));
  for (double lambda : p.multipliers) EXPECT_LT(lambda, 0.0);
  EXPECT_LE((sim.positions()[0] - Vec2(10.0, 10.0)).norm(), kInsideTolerance * 10.0);
}

TEST(Simulation, RobotPushedNormallyAtAnEdgeStopsOnTheEdge) {
  // On the symmetry line y = 5 the push is normal to the right edge: the
  // projection vanishes there (the paper's Fig. 3(c), robot 2).
  const Scenario s = MakeScenario("edge", 8.0, {Isotropic({5.0, 5.0}, 2.0)},
                                  {Isotropic({5.0, 5.0}, 1.0)}, {{7.0, 5.0}});
  Simulation sim(s);
  RunChecked(s, sim);
  ExpectKkt(s, sim);
  const Projection& p = sim.controls()[0].projection;
  EXPECT_EQ(p.active_edges, (std::vector<int>{1}));
  ASSERT_EQ(p.multipliers.size(), 1u);
  EXPECT_LT(p.multipliers[0], 0.0);
  EXPECT_NEAR(sim.positions()[0].x(), 10.0, kInsideTolerance * 10.0);
}

TEST(Simulation, TeamUnderStrongAvoidanceEndsWithBoundaryRobotsAtKktPoints) {
  // The avoid peak below the interest peaks pushes part of the team onto the top edge.
  const Scenario s =
      MakeScenario("team", 8.0, {Isotropic({2.5, 7.5}, 0.8, 3.0), Isotropic({7.5, 7.5}, 0.8, 3.0)},
                   {Isotropic({5.0, 2.0}, 0.6, 0.3)}, {{2.0, 6.0}, {8.0, 6.0}, {5.5, 3.0}});
  Simulation sim(s);
  RunChecked(s, sim);
  ExpectKkt(s, sim);
  int on_boundary = 0;
  for (const AgentControl& c : sim.controls()) {
    if (c.projection.active_edges.empty()) continue;
    ++on_boundary;
    for (double lambda : c.projection.multipliers) EXPECT_LT(lambda, 0.0);
  }
  EXPECT_GE(on_boundary, 1);
  EXPECT_LT(on_boundary, 3);
  // The robots end apart (Eq. 1 does not keep configurations non-singular in general).
  const std::vector<Vec2>& x = sim.positions();
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) EXPECT_GT((x[i] - x[j]).norm(), 0.5);
  }
}

// The run's cumulative exposure Σ_i ∫ φ2(x_i(t)) dt, from its own steps.
double RunToEnd(const Scenario& scenario, Simulation& sim) {
  PathExposure exposure(MakeProblem(scenario).avoid, scenario.robots.size());
  const auto sample = [&] {
    for (std::size_t i = 0; i < sim.positions().size(); ++i)
      exposure.Sample(i, sim.time_s(), sim.positions()[i]);
  };
  sample();
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) sample();
  return exposure.team_cumulative();
}

// scenarios/detour.yaml: an observer on the straight routes. In transit the
// robots bend around it, are seen much less, and end where the paper's end.
TEST(SimulationPathExposure, DetourScenarioBendsAroundTheObserverAndEndsAtTheSameKktPoint) {
  const Scenario bent =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/detour.yaml");
  ASSERT_GT(bent.controller.transit_exposure_weight, 0.0);
  Scenario straight = bent;
  straight.controller.transit_exposure_weight = 0.0;
  Simulation paper(straight);
  const double seen_straight = RunToEnd(straight, paper);
  Simulation sim(bent);
  const double seen_bent = RunToEnd(bent, sim);
  ASSERT_TRUE(paper.converged());
  ASSERT_TRUE(sim.converged());
  EXPECT_LE(seen_bent, 0.7 * seen_straight);
  EXPECT_NEAR(sim.evaluation().H, paper.evaluation().H, 0.05 * std::abs(paper.evaluation().H));
  for (std::size_t i = 0; i < bent.robots.size(); ++i)
    EXPECT_FALSE(sim.in_transit(i)) << "robot " << i;
  ExpectKkt(bent, sim);
}

TEST(SimulationPathExposure, BentRunStillRaisesJEveryStepAndStaysInside) {
  const Scenario bent =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/detour.yaml");
  Simulation sim(bent);
  RunChecked(bent, sim);
}

// Without exposure weights the controller is the paper's, unchanged: the run
// of scenarios/two-robots.yaml as the code before them (90d3c85) made it.
TEST(SimulationPathExposure, WithoutExposureWeightsTheRunIsTheOneBeforeThem) {
  const Scenario s =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/two-robots.yaml");
  ASSERT_EQ(s.controller.path_exposure_weight, 0.0);
  ASSERT_EQ(s.controller.transit_exposure_weight, 0.0);
  Simulation sim(s);
  while (sim.time_s() < s.controller.max_time_s && sim.Step()) {
  }
  EXPECT_EQ(sim.steps(), 748);
  const double close_m = 1e-12 * s.region.Diameter();
  EXPECT_LE((sim.positions()[0] - Vec2(2.1422051630690664, 2.6929682170678158)).norm(), close_m);
  EXPECT_LE((sim.positions()[1] - Vec2(3.0971339952285732, 3.5130416134064846)).norm(), close_m);
  EXPECT_NEAR(sim.evaluation().H, -0.1814843319103867, 1e-12);
}

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

// The default mission on differential drives: the turn-rate limit holds at
// every step, it changes the paths, and the run still raises H and converges
// with no body overlapping another.
TEST(SimulationUnicycle, DefaultMissionTurnsWithinTheLimitRaisesHAndConverges) {
  Scenario holonomic =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/default.yaml");
  Scenario unicycle = holonomic;
  unicycle.hardware.model = DriveModel::kUnicycle;
  for (std::size_t i = 0; i < unicycle.robots.size(); ++i)
    unicycle.robots[i].heading_rad = 0.5 * static_cast<double>(i);
  unicycle.Validate();
  Simulation sim(unicycle);
  const double max_turn_rad = unicycle.hardware.max_turn_rate_rps * unicycle.controller.period_s();
  double previous_h = sim.evaluation().H, largest_turn_rad = 0.0;
  while (sim.time_s() < unicycle.controller.max_time_s) {
    const std::vector<double> before = sim.headings_rad();
    if (!sim.Step()) break;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double turn_rad =
          std::abs(std::remainder(sim.headings_rad()[i] - before[i], 2.0 * M_PI));
      ASSERT_LE(turn_rad, max_turn_rad * (1 + 1e-12))
          << "robot " << i << " at step " << sim.steps();
      largest_turn_rad = std::max(largest_turn_rad, turn_rad);
    }
    ASSERT_GE(sim.evaluation().H, previous_h - 1e-12 * std::max(1.0, std::abs(previous_h)))
        << "step " << sim.steps();
    previous_h = sim.evaluation().H;
  }
  EXPECT_TRUE(sim.converged());
  EXPECT_EQ(sim.overlaps(), 0);
  EXPECT_NEAR(largest_turn_rad, max_turn_rad, 1e-9) << "the limit bound somewhere";
  Simulation reference(holonomic);
  while (reference.Step()) {
  }
  double moved_apart_m = 0.0;
  for (std::size_t i = 0; i < sim.positions().size(); ++i) {
    moved_apart_m = std::max(moved_apart_m, (sim.positions()[i] - reference.positions()[i]).norm());
  }
  EXPECT_GT(moved_apart_m, 1e-3) << "the unicycle run is the holonomic one";
}

}  // namespace
}  // namespace umbra
