// The simulated robots behind the bridge (sim/hardware_model.h): speed and
// acceleration limits, the command watchdog, walls, seeded loss, overlaps,
// missions and restored positions. The model takes its clock from the caller,
// so every test here runs on a fake clock.
#include "umbra/sim/hardware_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "umbra/core/controller.h"

namespace umbra::sim {
namespace {

constexpr double kDt_s = 0.01;

// A 10 m square, three robots of radius 0.2 m, 1 m/s and 2 m/s².
Scenario ThreeRobots() {
  Scenario scenario;
  scenario.name = "bridge";
  scenario.region = ConvexPolygon::FromVertices({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  scenario.interest.components.push_back({Vec2(5, 5), Eigen::Matrix2d::Identity(), 1.0});
  scenario.avoid.components.push_back({Vec2(1, 1), Eigen::Matrix2d::Identity(), 0.5});
  scenario.robots.push_back({RobotId(1), Vec2(2, 2), {}, {}});
  scenario.robots.push_back({RobotId(2), Vec2(8, 2), {}, {}});
  scenario.robots.push_back({RobotId(3), Vec2(5, 8), {}, {}});
  scenario.robot_radius_m = 0.2;
  scenario.hardware.max_speed_mps = 1.0;
  scenario.hardware.max_accel_mps2 = 2.0;
  scenario.hardware.cmd_timeout_s = 0.5;
  scenario.Validate();
  return scenario;
}

const SimRobot& Robot(const HardwareModel& model, int id) {
  for (const SimRobot& robot : model.robots()) {
    if (robot.id == RobotId(id)) return robot;
  }
  throw std::out_of_range("no robot " + std::to_string(id));
}

// Steps from t_s to t_s + duration_s; returns the new clock.
double Advance(HardwareModel* model, double t_s, double duration_s) {
  const int steps = static_cast<int>(std::lround(duration_s / kDt_s));
  for (int k = 0; k < steps; ++k) {
    t_s += kDt_s;
    model->Step(t_s, kDt_s);
  }
  return t_s;
}

// Commands `velocity_mps` to robot `id` every 0.1 s (inside the watchdog) for
// duration_s; returns the new clock.
double Drive(HardwareModel* model, int id, const Vec2& velocity_mps, double t_s,
             double duration_s) {
  const int periods = static_cast<int>(std::lround(duration_s / 0.1));
  for (int k = 0; k < periods; ++k) {
    model->OfferCommand(RobotId(id), velocity_mps, t_s);
    t_s = Advance(model, t_s, 0.1);
  }
  return t_s;
}

TEST(HardwareModel, NeverExceedsItsSpeedOrAccelerationWhateverItIsCommanded) {
  Scenario scenario = ThreeRobots();
  // Far from every wall: only the limits shape the velocity.
  scenario.region = ConvexPolygon::FromVertices({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}});
  scenario.robots[0].start = Vec2(500, 500);
  scenario.Validate();
  HardwareModel model(scenario, 1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> command(-20.0, 20.0);
  const double max_dv = 2.0 * kDt_s;
  double t_s = 0.0;
  double fastest_mps = 0.0;
  Vec2 wild = Vec2::Zero();
  for (int k = 0; k < 2000; ++k) {
    // A new wild command every second (jumps of up to 28 m/s), repeated every 0.1 s.
    if (k % 100 == 0) wild = Vec2(command(rng), command(rng));
    if (k % 10 == 0) model.OfferCommand(RobotId(1), wild, t_s);
    const Vec2 before = Robot(model, 1).velocity;
    t_s += kDt_s;
    model.Step(t_s, kDt_s);
    const Vec2 after = Robot(model, 1).velocity;
    ASSERT_LE(after.norm(), 1.0 + 1e-12) << "at step " << k;
    ASSERT_LE((after - before).norm(), max_dv + 1e-12) << "at step " << k;
    fastest_mps = std::max(fastest_mps, after.norm());
  }
  EXPECT_NEAR(fastest_mps, 1.0, 1e-9) << "the speed limit clips; it does not stop the robot";
}

// A unicycle (hardware.model) in the middle of a large square.
Scenario OneUnicycle(double heading_rad) {
  Scenario scenario = ThreeRobots();
  scenario.region = ConvexPolygon::FromVertices({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}});
  scenario.robots[0].start = Vec2(500, 500);
  scenario.robots[0].heading_rad = heading_rad;
  scenario.hardware.model = DriveModel::kUnicycle;
  scenario.hardware.max_turn_rate_rps = 2.0;
  scenario.hardware.lookahead_m = 0.05;
  scenario.Validate();
  return scenario;
}

TEST(HardwareModel, AUnicycleNeverTurnsFasterThanItsLimitWhateverItIsCommanded) {
  HardwareModel model(OneUnicycle(0.3), 1);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> command(-20.0, 20.0);
  double t_s = 0.0, fastest_turn_rps = 0.0;
  Vec2 wild = Vec2::Zero();
  for (int k = 0; k < 2000; ++k) {
    if (k % 100 == 0) wild = Vec2(command(rng), command(rng));
    if (k % 10 == 0) model.OfferCommand(RobotId(1), wild, t_s);
    const double before_rad = Robot(model, 1).heading_rad;
    t_s += kDt_s;
    model.Step(t_s, kDt_s);
    const double turn_rps =
        std::abs(std::remainder(Robot(model, 1).heading_rad - before_rad, 2 * M_PI)) / kDt_s;
    ASSERT_LE(turn_rps, 2.0 * (1 + 1e-12)) << "at step " << k;
    ASSERT_LE(Robot(model, 1).velocity.norm(), 1.0 + 1e-12) << "at step " << k;
    fastest_turn_rps = std::max(fastest_turn_rps, turn_rps);
  }
  EXPECT_NEAR(fastest_turn_rps, 2.0, 1e-9) << "the limit clips the turn; it does not stop it";
}

TEST(HardwareModel, AUnicycleCommandedSidewaysTurnsWhileItsPointMovesOnlyAlongTheCommand) {
  HardwareModel model(OneUnicycle(0.0), 1);  // facing east, told to go north
  const double t_s = Drive(&model, 1, Vec2(0, 0.5), 0.0, 1.0);
  const SimRobot& robot = Robot(model, 1);
  EXPECT_EQ(robot.position.x(), 500.0);  // never off the commanded line
  EXPECT_GT(robot.position.y(), 500.0);
  // At 2 rad/s it needs 0.68 s to face the command closely enough to follow it.
  EXPECT_GT(robot.heading_rad, 1.4);
  EXPECT_LT(robot.heading_rad, M_PI / 2);
  Drive(&model, 1, Vec2(0, 0.5), t_s, 1.0);
  EXPECT_NEAR(Robot(model, 1).velocity.y(), 0.5, 1e-3);
}

TEST(HardwareModel, AUnicycleFacingAwayReversesInsteadOfTurning) {
  HardwareModel model(OneUnicycle(M_PI), 1);
  Scenario holonomic = OneUnicycle(M_PI);
  holonomic.hardware.model = DriveModel::kSingleIntegrator;
  HardwareModel reference(holonomic, 1);
  Drive(&model, 1, Vec2(0.5, 0), 0.0, 1.0);
  Drive(&reference, 1, Vec2(0.5, 0), 0.0, 1.0);
  EXPECT_NEAR(std::abs(Robot(model, 1).heading_rad), M_PI, 1e-12);
  EXPECT_GT(Robot(model, 1).position.x(), 500.4);
  EXPECT_EQ(Robot(model, 1).position, Robot(reference, 1).position);
}

TEST(HardwareModel, AccelerationLimitShapesAFreeStartAndStop) {
  HardwareModel model(ThreeRobots(), 1);
  double t_s = 0.0;
  for (int k = 1; k <= 50; ++k) {
    ASSERT_TRUE(model.OfferCommand(RobotId(3), Vec2(0.0, -1.0), t_s));
    t_s = Advance(&model, t_s, kDt_s);
    EXPECT_NEAR(Robot(model, 3).velocity.norm(), std::min(1.0, 2.0 * k * kDt_s), 1e-12)
        << "step " << k;
  }
  // 0.5 s to reach 1 m/s at 2 m/s²: travelled a·t²/2 = 0.25 m, give or take one step.
  EXPECT_NEAR(Robot(model, 3).position.y(), 8.0 - 0.25, 2.0 * kDt_s * 1.0);
}

TEST(HardwareModel, WatchdogZeroesASilentRobotAndDeceleratesIt) {
  HardwareModel model(ThreeRobots(), 1);
  ASSERT_TRUE(model.OfferCommand(RobotId(1), Vec2(1.0, 0.0), 0.0));
  double t_s = Advance(&model, 0.0, 0.49);
  EXPECT_EQ(Robot(model, 1).setpoint, Vec2(1.0, 0.0)) << "still inside cmd_timeout_s";
  EXPECT_EQ(model.counters().watchdog_stops, 0u);
  t_s = Advance(&model, t_s, 0.03);
  EXPECT_EQ(Robot(model, 1).setpoint, Vec2::Zero());
  EXPECT_EQ(model.counters().watchdog_stops, 1u);
  const double speed_at_stop = Robot(model, 1).velocity.norm();
  EXPECT_GT(speed_at_stop, 0.9)
      << "the watchdog stops the robot under the acceleration limit, not at once";
  t_s = Advance(&model, t_s, 0.2);
  EXPECT_NEAR(Robot(model, 1).velocity.norm(), std::max(0.0, speed_at_stop - 2.0 * 0.2), 1e-9);
  Advance(&model, t_s, 1.0);
  EXPECT_EQ(Robot(model, 1).velocity, Vec2::Zero());
  EXPECT_EQ(model.counters().watchdog_stops, 1u) << "a robot already stopped is not counted again";
}

TEST(HardwareModel, ACommandStopsWhenItsValidityRunsOutBeforeTheWatchdog) {
  HardwareModel model(ThreeRobots(), 1);
  ASSERT_TRUE(model.OfferCommand(RobotId(2), Vec2(0.0, 0.5), 0.0, 0.15));
  double t_s = Advance(&model, 0.0, 0.14);
  EXPECT_EQ(Robot(model, 2).setpoint, Vec2(0.0, 0.5));
  Advance(&model, t_s, 0.02);
  EXPECT_EQ(Robot(model, 2).setpoint, Vec2::Zero())
      << "expired at 0.15 s, well before cmd_timeout_s = 0.5 s";
}

TEST(HardwareModel, BodiesNeverLeaveTheRegionAndSlideAlongItsWalls) {
  Scenario scenario = ThreeRobots();
  HardwareModel model(scenario, 3);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  double t_s = 0.0;
  for (int k = 0; k < 5000; ++k) {
    if (k % 25 == 0) {
      for (int id = 1; id <= 3; ++id) {
        const double a = angle(rng);
        model.OfferCommand(RobotId(id), 5.0 * Vec2(std::cos(a), std::sin(a)), t_s);
      }
    }
    t_s += kDt_s;
    model.Step(t_s, kDt_s);
    for (const SimRobot& robot : model.robots()) {
      for (std::size_t e = 0; e < scenario.region.size(); ++e) {
        ASSERT_GE(BodyHalfPlane(scenario.region, e, robot.radius_m).Slack(robot.position), -1e-9)
            << "robot " << robot.id.value() << " past edge " << e << " at step " << k;
      }
    }
  }
  // Pressed into the lower wall at 45°, a robot keeps its tangential motion.
  HardwareModel wall(scenario, 3);
  Drive(&wall, 1, Vec2(1.0, -1.0), 0.0, 3.0);
  EXPECT_NEAR(Robot(wall, 1).position.y(), 0.2, 1e-9);
  EXPECT_GT(Robot(wall, 1).position.x(), 3.0);
}

TEST(HardwareModel, LossRatesStayWithinABinomialBoundForAFixedSeed) {
  Scenario scenario = ThreeRobots();
  scenario.hardware.cmd_loss = 0.1;
  scenario.hardware.pose_loss = 0.3;
  HardwareModel model(scenario, 42);
  constexpr int kDraws = 20000;
  int accepted = 0;
  int poses_dropped = 0;
  for (int k = 0; k < kDraws; ++k) {
    accepted += model.OfferCommand(RobotId(1 + k % 3), Vec2(0.1, 0.0), k * kDt_s) ? 1 : 0;
    poses_dropped += model.DropPose() ? 1 : 0;
  }
  const auto within_4_sigma = [](int count, double p) {
    return std::abs(count - kDraws * p) <= 4.0 * std::sqrt(kDraws * p * (1.0 - p));
  };
  EXPECT_TRUE(within_4_sigma(kDraws - accepted, 0.1)) << kDraws - accepted << " commands dropped";
  EXPECT_TRUE(within_4_sigma(poses_dropped, 0.3)) << poses_dropped << " poses dropped";
  EXPECT_EQ(model.counters().commands_dropped, static_cast<std::uint64_t>(kDraws - accepted));
  EXPECT_EQ(model.counters().commands_accepted, static_cast<std::uint64_t>(accepted));
  EXPECT_EQ(model.counters().poses_dropped, static_cast<std::uint64_t>(poses_dropped));

  // The same seed draws the same losses; fault injection overrides the rates.
  HardwareModel again(scenario, 42);
  int accepted_again = 0;
  for (int k = 0; k < kDraws; ++k) {
    accepted_again += again.OfferCommand(RobotId(1 + k % 3), Vec2(0.1, 0.0), k * kDt_s) ? 1 : 0;
    again.DropPose();
  }
  EXPECT_EQ(accepted_again, accepted);
  again.SetLoss(0.0, 0.0);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(again.OfferCommand(RobotId(2), Vec2(0.1, 0.0), 0.0));
  EXPECT_THROW(again.SetLoss(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(again.SetLoss(0.0, -0.1), std::invalid_argument);
  EXPECT_THROW(again.SetLoss(std::nan(""), 0.0), std::invalid_argument);
}

TEST(HardwareModel, RefusesCommandsForUnknownRobotsAndNonFiniteVelocities) {
  HardwareModel model(ThreeRobots(), 1);
  EXPECT_FALSE(model.OfferCommand(RobotId(9), Vec2(0.1, 0.0), 0.0));
  EXPECT_FALSE(model.OfferCommand(RobotId(1), Vec2(std::nan(""), 0.0), 0.0));
  EXPECT_FALSE(model.OfferCommand(RobotId(1), Vec2(INFINITY, 0.0), 0.0));
  EXPECT_EQ(model.counters().commands_unknown, 3u);
  EXPECT_EQ(Robot(model, 1).setpoint, Vec2::Zero());
  Advance(&model, 0.0, 0.1);
  EXPECT_EQ(Robot(model, 1).position, Vec2(2, 2));
}

TEST(HardwareModel, CountsEachOverlapEpisodeOnceAndRecordsTheSmallestGap) {
  Scenario scenario = ThreeRobots();
  scenario.robots[1].start = Vec2(3, 2);  // 1 m from robot 1: a 0.6 m gap
  scenario.Validate();
  HardwareModel model(scenario, 1);
  // Drive robot 2 into robot 1: the bridge is ground truth, it does not prevent it.
  double t_s = 0.0;
  t_s = Drive(&model, 2, Vec2(-1.0, 0.0), t_s, 1.0);
  const std::vector<OverlapEvent> first = model.DrainOverlaps();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].a, RobotId(1));
  EXPECT_EQ(first[0].b, RobotId(2));
  EXPECT_LT(first[0].gap_m, 0.0);
  EXPECT_GT(first[0].t_s, 0.6) << "the gap of 0.6 m closes after about 0.85 s";
  EXPECT_EQ(model.separations().overlaps, 1u);
  EXPECT_LT(model.separations().min_separation_m, -0.1) << "driven 0.75 m into a 0.6 m gap";
  EXPECT_TRUE(model.DrainOverlaps().empty()) << "drained";
  // Apart, then together again: a second episode.
  t_s = Drive(&model, 2, Vec2(1.0, 0.0), t_s, 2.0);
  Drive(&model, 2, Vec2(-1.0, 0.0), t_s, 2.0);
  EXPECT_EQ(model.DrainOverlaps().size(), 1u);
  EXPECT_EQ(model.separations().overlaps, 2u);
}

TEST(HardwareModel, PointRobotsThatMeetAreNoOverlap) {
  Scenario scenario = ThreeRobots();
  scenario.robot_radius_m = 0.0;
  scenario.robots[1].start = Vec2(3, 2);
  scenario.Validate();
  HardwareModel model(scenario, 1);
  Drive(&model, 2, Vec2(-1.0, 0.0), 0.0, 2.0);
  EXPECT_EQ(model.separations().overlaps, 0u);
  EXPECT_LT(model.separations().min_separation_m, 0.01) << "they passed through each other";
}

TEST(HardwareModel, ANewMissionKeepsPositionsAddsAndRemovesRobotsAndBringsBodiesInside) {
  HardwareModel model(ThreeRobots(), 1);
  model.OfferCommand(RobotId(1), Vec2(1.0, 0.0), 0.0);
  Advance(&model, 0.0, 0.3);
  const Vec2 moved = Robot(model, 1).position;
  ASSERT_GT(moved.x(), 2.05);

  Scenario next = ThreeRobots();
  next.region = ConvexPolygon::FromVertices(
      {{0, 0}, {6, 0}, {6, 10}, {0, 10}});     // robot 2 at x = 8 is outside
  next.robots.erase(next.robots.begin() + 2);  // robot 3 leaves
  next.robots[1].start = Vec2(4, 4);
  next.robots.push_back({RobotId(4), Vec2(1, 9), {}, 0.3});  // robot 4 joins
  next.hardware.max_speed_mps = 0.25;
  next.Validate();
  model.ApplyMission(next);

  ASSERT_EQ(model.robots().size(), 3u);
  EXPECT_EQ(Robot(model, 1).position, moved) << "a restart resumes where the robot is";
  EXPECT_THROW(Robot(model, 3), std::out_of_range);
  EXPECT_EQ(Robot(model, 4).position, Vec2(1, 9));
  EXPECT_DOUBLE_EQ(Robot(model, 4).radius_m, 0.3);
  const SimRobot& carried = Robot(model, 2);
  EXPECT_TRUE(next.region.Eroded(carried.radius_m).Contains(carried.position, 1e-9))
      << "robot 2 at " << carried.position.transpose();
  EXPECT_EQ(carried.velocity, Vec2::Zero());
  // The new limits hold at once.
  Drive(&model, 1, Vec2(0.0, 1.0), 0.3, 1.0);
  EXPECT_NEAR(Robot(model, 1).velocity.norm(), 0.25, 1e-12);
}

TEST(HardwareModel, RestoresOnlyPositionsWhereTheBodyFits) {
  HardwareModel model(ThreeRobots(), 1);
  model.OfferCommand(RobotId(1), Vec2(1.0, 0.0), 0.0);
  Advance(&model, 0.0, 0.2);
  const double heading_2 = Robot(model, 2).heading_rad;
  model.RestorePoses({{RobotId(1), Vec2(4, 4)},
                      {RobotId(2), Vec2(9.9, 5)},  // its body would cross x = 10
                      {RobotId(3), Vec2(std::nan(""), 1)},
                      {RobotId(7), Vec2(5, 5)}},
                     {{RobotId(1), 7.0}, {RobotId(2), 1.0}});
  EXPECT_EQ(Robot(model, 1).position, Vec2(4, 4));
  EXPECT_EQ(Robot(model, 1).velocity, Vec2::Zero()) << "a restored robot stands still";
  EXPECT_EQ(Robot(model, 1).setpoint, Vec2::Zero());
  EXPECT_EQ(Robot(model, 2).position, Vec2(8, 2));
  EXPECT_EQ(Robot(model, 3).position, Vec2(5, 8));
  EXPECT_EQ(model.robots().size(), 3u);
  EXPECT_NEAR(Robot(model, 1).heading_rad, 7.0 - 2.0 * std::numbers::pi, 1e-15) << "in (-pi, pi]";
  EXPECT_EQ(Robot(model, 2).heading_rad, heading_2) << "a heading without its position";
}

TEST(HardwareModel, ARobotWithoutARestoredHeadingOrWithANonFiniteOneKeepsItsOwn) {
  HardwareModel model(ThreeRobots(), 1);
  const double heading_1 = Robot(model, 1).heading_rad;
  model.RestorePoses({{RobotId(1), Vec2(4, 4)}, {RobotId(3), Vec2(5, 5)}},
                     {{RobotId(1), std::nan("")}, {RobotId(3), -0.5}});
  EXPECT_EQ(Robot(model, 1).heading_rad, heading_1);
  EXPECT_EQ(Robot(model, 3).heading_rad, -0.5);
}

}  // namespace
}  // namespace umbra::sim
