// Between a ROS 2 robot's own frames and Umbra's, checked against motion
// integrated here: what the bridge reports and commands must be what a robot
// that obeys the Twist does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "umbra/ros2/robot_frames.h"

namespace umbra::ros2 {
namespace {

constexpr double kPi = std::numbers::pi;

// A robot's pose after obeying `twist` for dt_s (exact for a unicycle arc up to O(dt²)).
MeasuredPose Obey(const MeasuredPose& start, const BodyTwist& twist, double dt_s) {
  MeasuredPose next = start;
  const double mid_yaw = start.yaw_rad + 0.5 * twist.angular_z_rps * dt_s;
  const Vec2 forward(std::cos(mid_yaw), std::sin(mid_yaw)), left(-forward.y(), forward.x());
  next.base_m += (twist.linear_x_mps * forward + twist.linear_y_mps * left) * dt_s;
  next.yaw_rad += twist.angular_z_rps * dt_s;
  return next;
}

HardwareOptions Unicycle() {
  HardwareOptions hw;
  hw.model = DriveModel::kUnicycle;
  hw.lookahead_m = 0.1;
  hw.max_turn_rate_rps = 100.0;  // never binds here
  return hw;
}

TEST(RobotFrames, YawOfAQuaternionAboutZ) {
  for (double yaw : {-3.0, -0.4, 0.0, 1.2, 3.1}) {
    EXPECT_NEAR(YawOf(0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)), yaw, 1e-12);
  }
}

TEST(RobotFrames, AUnicyclesPositionIsThePointAheadOfItsAxisInTheMissionFrame) {
  const PlanarTransform frame{1.0, 2.0, kPi / 2};
  MeasuredPose measured;
  measured.base_m = Vec2(1.0, 0.0);  // the frame's +x is the mission's +y
  measured.yaw_rad = 0.0;
  const MissionPose pose = ToMission(measured, frame, DriveModel::kUnicycle, 0.1);
  EXPECT_NEAR(pose.heading_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(pose.position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(pose.position_m.y(), 3.1, 1e-12);
  EXPECT_FALSE(pose.velocity_mps.has_value());  // PoseStamped carries none
}

TEST(RobotFrames, ReportedVelocityIsHowFastTheControlledPointMoves) {
  const PlanarTransform frame{-0.5, 0.3, 0.8};
  const HardwareOptions hw = Unicycle();
  MeasuredPose measured;
  measured.base_m = Vec2(0.2, -0.4);
  measured.yaw_rad = 0.3;
  const BodyTwist twist{0.25, 0.0, 0.9};
  measured.body_velocity_mps = Vec2(twist.linear_x_mps, 0.0);
  measured.yaw_rate_rps = twist.angular_z_rps;
  const double dt_s = 1e-6;
  const Vec2 before = ToMission(measured, frame, hw.model, hw.lookahead_m).position_m;
  const Vec2 after =
      ToMission(Obey(measured, twist, dt_s), frame, hw.model, hw.lookahead_m).position_m;
  const Vec2 reported = *ToMission(measured, frame, hw.model, hw.lookahead_m).velocity_mps;
  EXPECT_NEAR(reported.x(), (after - before).x() / dt_s, 1e-6);
  EXPECT_NEAR(reported.y(), (after - before).y() / dt_s, 1e-6);
}

TEST(RobotFrames, AUnicycleObeyingTheTwistMovesItsPointAtTheCommandedVelocity) {
  const PlanarTransform frame{2.0, 1.0, -2.0};
  const HardwareOptions hw = Unicycle();
  MeasuredPose measured;
  measured.yaw_rad = 1.1;
  const double dt_s = 1e-6;
  for (const Vec2& u : {Vec2(0.3, 0.0), Vec2(-0.1, 0.2), Vec2(0.0, -0.4)}) {
    const MissionPose pose = ToMission(measured, frame, hw.model, hw.lookahead_m);
    const BodyTwist twist = ToBodyTwist(u, pose.heading_rad, hw);
    EXPECT_EQ(twist.linear_y_mps, 0.0);  // a differential drive cannot go sideways
    const Vec2 moved =
        ToMission(Obey(measured, twist, dt_s), frame, hw.model, hw.lookahead_m).position_m;
    EXPECT_NEAR((moved - pose.position_m).x() / dt_s, u.x(), 1e-5) << u.transpose();
    EXPECT_NEAR((moved - pose.position_m).y() / dt_s, u.y(), 1e-5) << u.transpose();
  }
}

TEST(RobotFrames, WhereTheTurnRateBindsThePointStillMovesAlongTheCommand) {
  HardwareOptions hw = Unicycle();
  hw.max_turn_rate_rps = 0.5;
  const BodyTwist twist = ToBodyTwist(Vec2(0.0, 1.0), 0.0, hw);  // straight to the side: all turn
  EXPECT_NEAR(std::abs(twist.angular_z_rps), 0.5, 1e-12);
  MeasuredPose measured;
  const double dt_s = 1e-6;
  const Vec2 start = ToMission(measured, {}, hw.model, hw.lookahead_m).position_m;
  const Vec2 step =
      ToMission(Obey(measured, twist, dt_s), {}, hw.model, hw.lookahead_m).position_m - start;
  EXPECT_NEAR(step.x() / dt_s, 0.0, 1e-5);
  EXPECT_GT(step.y(), 0.0);
}

TEST(RobotFrames, AHolonomicRobotTakesTheVelocityInItsBodyFrame) {
  HardwareOptions hw;  // single integrator
  const PlanarTransform frame{0.0, 0.0, 0.7};
  MeasuredPose measured;
  measured.yaw_rad = -1.9;
  const double dt_s = 1e-6;
  const Vec2 u(0.2, -0.3);
  const MissionPose pose = ToMission(measured, frame, hw.model, hw.lookahead_m);
  const BodyTwist twist = ToBodyTwist(u, pose.heading_rad, hw);
  EXPECT_EQ(twist.angular_z_rps, 0.0);
  const Vec2 moved =
      ToMission(Obey(measured, twist, dt_s), frame, hw.model, hw.lookahead_m).position_m;
  EXPECT_NEAR((moved - pose.position_m).x() / dt_s, u.x(), 1e-6);
  EXPECT_NEAR((moved - pose.position_m).y() / dt_s, u.y(), 1e-6);
}

}  // namespace
}  // namespace umbra::ros2
