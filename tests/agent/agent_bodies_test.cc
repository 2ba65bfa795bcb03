// Agents with bodies (AgentCore, no DDS), stepped together on one-period-old
// states of each other, driving the simulated hardware (umbra-sim's
// HardwareModel: acceleration limits, expiring commands, walls): on a mission
// whose point robots pile up, they converge without any overlap to a KKT
// point of the joint problem.
#include <gtest/gtest.h>

#include "umbra/agent/agent_core.h"
#include "umbra/core/random_mission.h"
#include "umbra/core/simulation.h"
#include "umbra/sim/hardware_model.h"
#include "../support/joint_kkt.h"
#include "umbra/core/contact_safety.h"

namespace umbra::agent {
namespace {

// A mission drawn by RandomMission whose point robots meet within seconds.
constexpr std::uint64_t kPileUpSeed = 5;

Scenario PointRobots(Scenario scenario) {
  scenario.robot_radius_m = 0.0;
  for (RobotSpec& robot : scenario.robots) robot.radius_m.reset();
  return scenario;
}

std::vector<Vec2> SimulatedFinal(const Scenario& scenario) {
  Simulation sim(scenario);
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
  }
  EXPECT_TRUE(sim.converged());
  return sim.positions();
}

struct Published {
  Vec2 position;
  PeerMotion motion;
};

TEST(AgentBodies, PileUpMissionConvergesWithoutOverlapToAJointKktPoint) {
  const Scenario scenario = RandomMission(kPileUpSeed, RandomMissionOptions{});
  {
    Simulation points(PointRobots(scenario));
    while (points.time_s() < 60.0 && points.Step()) {
    }
    ASSERT_TRUE(points.singular()) << "the mission no longer piles up point robots";
  }
  const std::vector<Vec2> expected = SimulatedFinal(scenario);
  {
    const test::JointKkt reference = test::CheckJointKkt(scenario, expected, TouchingGap_m(scenario),
                                                         10.0 * scenario.controller.tolerance * scenario.region.Diameter());
    EXPECT_TRUE(reference.kkt) << "simulate's end: worst residual " << reference.worst_residual_m << " m";
  }
  const double dt_s = scenario.controller.period_s();
  const std::size_t n = scenario.robots.size();
  sim::HardwareModel bridge(scenario, 1);
  std::vector<AgentCore> agents;
  std::vector<Published> published;
  for (const RobotSpec& robot : scenario.robots) {
    agents.emplace_back(robot.id);
    ASSERT_TRUE(agents.back().SetMission(scenario, 1, 0.0));
    published.push_back({robot.start, {}});
  }
  int converged_steps = 0;
  const int substeps = static_cast<int>(std::round(scenario.hardware.rate_hz * dt_s));
  for (int step = 1; step <= static_cast<int>(scenario.controller.max_time_s / dt_s) && converged_steps < 20; ++step) {
    const double now_s = step * dt_s;
    std::vector<Published> next = published;
    bool all_converged = true;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        PeerMotion motion = published[j].motion;
        motion.age_when_heard_s = dt_s;
        agents[i].peers().Update(scenario.robots[j].id, published[j].position, step, 1, 1, false, now_s, motion);
      }
      const sim::SimRobot& robot = bridge.robots()[i];
      agents[i].SetPose(robot.position, now_s, robot.velocity.norm(), 0.0);
      const std::optional<StepOutput> out = agents[i].Step(now_s, 10.0);
      ASSERT_TRUE(out.has_value());
      all_converged = all_converged && out->control.projection.kkt && out->certified && out->released;
      bridge.OfferCommand(robot.id, out->velocity_mps, now_s, out->command_valid_s);
      next[i] = {robot.position, {out->terms.gradient, out->control.gradient_scale, robot.velocity.norm(), 0.0}};
    }
    published = next;
    for (int k = 1; k <= substeps; ++k) bridge.Step(now_s + k * dt_s / substeps, dt_s / substeps);
    converged_steps = all_converged ? converged_steps + 1 : 0;
  }
  EXPECT_EQ(converged_steps, 20) << "the agents did not converge";
  EXPECT_EQ(bridge.separations().overlaps, 0u);
  EXPECT_GE(bridge.separations().min_separation_m, 0.0);
  std::vector<Vec2> final_positions;
  double from_simulate_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    final_positions.push_back(bridge.robots()[i].position);
    from_simulate_m = std::max(from_simulate_m, (final_positions[i] - expected[i]).norm());
  }
  const double tolerance_m = scenario.controller.tolerance * scenario.region.Diameter();
  const test::JointKkt kkt = test::CheckJointKkt(scenario, final_positions, TouchingGap_m(scenario), 10.0 * tolerance_m);
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
  EXPECT_GT(kkt.constraints, 0);  // it ends pressed together
  // Which optimum it reached, against umbra simulate's (pushing clusters move
  // more cautiously here, so they need not agree).
  RecordProperty("from_simulate_m", std::to_string(from_simulate_m));
}

}  // namespace
}  // namespace umbra::agent
