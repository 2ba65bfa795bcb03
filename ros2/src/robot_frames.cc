#include "umbra/ros2/robot_frames.h"

#include <cmath>
#include <numbers>

#include "umbra/core/unicycle.h"

namespace umbra::ros2 {

double YawOf(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

MissionPose ToMission(const MeasuredPose& measured, const PlanarTransform& frame, DriveModel model,
                      double lookahead_m) {
  MissionPose pose;
  pose.heading_rad = std::remainder(measured.yaw_rad + frame.yaw_rad, 2.0 * std::numbers::pi);
  const Vec2 heading = HeadingVector(pose.heading_rad);
  const Vec2 left(-heading.y(), heading.x());
  const Vec2 base = frame.Apply(measured.base_m);
  const double ahead_m = model == DriveModel::kUnicycle ? lookahead_m : 0.0;
  pose.position_m = base + ahead_m * heading;
  if (measured.body_velocity_mps) {
    // The body frame's velocity, plus the point's turn about the base.
    const Vec2& v = *measured.body_velocity_mps;
    pose.velocity_mps = v.x() * heading + (v.y() + ahead_m * measured.yaw_rate_rps) * left;
  }
  return pose;
}

BodyTwist ToBodyTwist(const Vec2& velocity_mps, double heading_rad,
                      const HardwareOptions& hardware) {
  if (hardware.model == DriveModel::kUnicycle) {
    const UnicycleCommand wheels =
        ToUnicycle(velocity_mps, heading_rad, hardware.lookahead_m, hardware.max_turn_rate_rps);
    return {wheels.forward_mps, 0.0, wheels.turn_rps};
  }
  const Vec2 heading = HeadingVector(heading_rad);
  return {heading.dot(velocity_mps),
          heading.x() * velocity_mps.y() - heading.y() * velocity_mps.x(), 0.0};
}

}  // namespace umbra::ros2
