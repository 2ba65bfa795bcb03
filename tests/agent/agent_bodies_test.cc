// Agents with bodies (AgentCore, no DDS), stepped together on one-period-old
// states of each other, driving the simulated hardware (umbra-sim's
// HardwareModel: acceleration limits, expiring commands, walls): on a mission
// whose point robots pile up, they converge without any overlap to a KKT
// point of the joint problem.
#include <gtest/gtest.h>

#include "../support/joint_kkt.h"
#include "../support/lockstep_team.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/random_mission.h"
#include "umbra/core/simulation.h"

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
    const test::JointKkt reference =
        test::CheckJointKkt(scenario, expected, TouchingGap_m(scenario),
                            10.0 * scenario.controller.tolerance * scenario.region.Diameter());
    EXPECT_TRUE(reference.kkt) << "simulate's end: worst residual " << reference.worst_residual_m
                               << " m";
  }
  const test::LockstepResult run = test::RunLockstepTeam(scenario);
  EXPECT_TRUE(run.converged) << "the agents did not converge";
  EXPECT_EQ(run.separations.overlaps, 0u);
  EXPECT_GE(run.separations.min_separation_m, 0.0);
  const std::vector<Vec2>& final_positions = run.positions;
  double from_simulate_m = 0.0;
  for (std::size_t i = 0; i < final_positions.size(); ++i) {
    from_simulate_m = std::max(from_simulate_m, (final_positions[i] - expected[i]).norm());
  }
  const double tolerance_m = scenario.controller.tolerance * scenario.region.Diameter();
  const test::JointKkt kkt =
      test::CheckJointKkt(scenario, final_positions, TouchingGap_m(scenario), 10.0 * tolerance_m);
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
  EXPECT_GT(kkt.constraints, 0);  // it ends pressed together
  // Which optimum it reached, against umbra simulate's (the agents' paths
  // differ, so they need not agree).
  RecordProperty("from_simulate_m", std::to_string(from_simulate_m));
}

// A robot whose agent never ran (crashed at start-up, never matched) still
// has a body where it started: the others, who never hear it, must not drive
// into it. Each robot of the pile-up mission in turn is the dead one.
TEST(AgentBodies, NoRobotDrivesIntoOneWhoseAgentNeverRan) {
  Scenario scenario = RandomMission(kPileUpSeed, RandomMissionOptions{});
  scenario.controller.max_time_s = 60.0;
  for (std::size_t dead = 0; dead < scenario.robots.size(); ++dead) {
    bool reported = false;  // the agents say whom they keep clear of
    const auto observe = [&](double, std::size_t, const StepOutput& out) {
      for (RobotId id : out.unheard) reported = reported || id == scenario.robots[dead].id;
    };
    const test::LockstepResult run =
        test::RunLockstepTeam(scenario, 0.0, 1, observe, {{dead, 0.0}});
    EXPECT_TRUE(reported) << "robot " << scenario.robots[dead].id.value() << " dead";
    EXPECT_EQ(run.separations.overlaps, 0u)
        << "robot " << scenario.robots[dead].id.value() << " dead";
    EXPECT_GE(run.separations.min_separation_m, 0.0)
        << "robot " << scenario.robots[dead].id.value() << " dead";
    double moved_m = 0.0;  // the live ones still cover: they are not frozen
    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      if (i != dead)
        moved_m = std::max(moved_m, (run.positions[i] - scenario.robots[i].start).norm());
    }
    EXPECT_GT(moved_m, 0.1) << "robot " << scenario.robots[dead].id.value() << " dead";
  }
}

// An agent that dies while its robot moves: the bridge stops the robot, and
// the others, who stop hearing it, must not drive into it either.
TEST(AgentBodies, NoRobotDrivesIntoOneWhoseAgentDied) {
  Scenario scenario = RandomMission(kPileUpSeed, RandomMissionOptions{});
  scenario.controller.max_time_s = 60.0;
  for (std::size_t dead = 0; dead < scenario.robots.size(); ++dead) {
    for (const double death_s : {1.0, 3.0, 6.0}) {
      const test::LockstepResult run =
          test::RunLockstepTeam(scenario, 0.0, 1, {}, {{dead, death_s}});
      EXPECT_EQ(run.separations.overlaps, 0u)
          << "robot " << scenario.robots[dead].id.value() << " dead at " << death_s;
      // Touching is allowed (the bridge's overlap is a gap below -1e-9·diameter).
      EXPECT_GE(run.separations.min_separation_m, -1e-9 * scenario.region.Diameter())
          << "robot " << scenario.robots[dead].id.value() << " dead at " << death_s;
    }
  }
}

}  // namespace
}  // namespace umbra::agent
