// When the supervisor calls a run singular: point robots whose poses met.
#include "umbra/supervisor/supervision.h"

#include <gtest/gtest.h>

#include "umbra/report/exit_codes.h"

namespace umbra::supervisor {
namespace {

// A 10 m square (diameter 14.14 m): robots 1-3 are points, 4 has a body.
Scenario FourRobots() {
  return ParseScenario(R"(
name: four
region: [[0, 0], [10, 0], [10, 10], [0, 10]]
interest:
  - {mean: [5, 5], sigma2: 1}
robots:
  - {id: 1, start: [1, 1]}
  - {id: 2, start: [2, 2]}
  - {id: 3, start: [3, 3]}
  - {id: 4, start: [6, 6], radius_m: 0.2}
)",
                       "four");
}

TEST(CoincidentPointRobots, PointRobotsWithinAMillionthOfTheDiameterHaveMet) {
  const Scenario scenario = FourRobots();
  const double close_m = 0.9e-6 * scenario.region.Diameter();
  const double apart_m = 1.1e-6 * scenario.region.Diameter();
  const std::map<RobotId, Vec2> poses{{RobotId(3), Vec2(5, 5)},
                                      {RobotId(1), Vec2(5 + close_m, 5)},
                                      {RobotId(2), Vec2(5, 5 - apart_m)}};
  const std::vector<std::pair<RobotId, RobotId>> expected{{RobotId(1), RobotId(3)}};
  EXPECT_EQ(CoincidentPointRobots(scenario, poses), expected);
}

TEST(CoincidentPointRobots, ARobotWithABodyOrWithoutAPoseNeverMeetsOne) {
  const Scenario scenario = FourRobots();
  EXPECT_TRUE(
      CoincidentPointRobots(scenario, {{RobotId(1), Vec2(6, 6)}, {RobotId(4), Vec2(6, 6)}}).empty())
      << "robot 4's body keeps contacts apart (the bridge counts overlaps)";
  EXPECT_TRUE(CoincidentPointRobots(scenario, {{RobotId(2), Vec2(6, 6)}}).empty());
}

TEST(RunExitCode, SingularOnlyWhenPointRobotsMetAndTheRunDidNotConverge) {
  SupervisionResult result;
  EXPECT_EQ(RunExitCode(result), report::kNotConverged);
  result.coincident = {{RobotId(1), RobotId(2)}};
  EXPECT_EQ(RunExitCode(result), report::kSingular);
  result.converged = true;
  EXPECT_EQ(RunExitCode(result), report::kConverged);
}

}  // namespace
}  // namespace umbra::supervisor
