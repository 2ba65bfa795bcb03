// Between a ROS 2 robot's own view (its odometry or motion-capture frame, its
// base frame at the wheel axis, Twist in the body frame) and Umbra's (the
// mission frame; a unicycle's position is the point lookahead_m ahead of the
// axis, its velocity that point's). Pure geometry, no DDS.
#pragma once

#include <optional>

#include "umbra/core/geometry.h"
#include "umbra/core/ros2_links.h"
#include "umbra/core/scenario.h"

namespace umbra::ros2 {

/// A pose as the robot reports it, in its own frame.
struct MeasuredPose {
  Vec2 base_m = Vec2::Zero();  ///< the base frame's origin (a unicycle's wheel axis centre)
  double yaw_rad = 0.0;
  /// Odometry's twist: linear (x forward, y left) in the body frame, m/s.
  /// PoseStamped has none.
  std::optional<Vec2> body_velocity_mps;
  double yaw_rate_rps = 0.0;  ///< Odometry's twist.angular.z
};

/// The same robot as Umbra sees it.
struct MissionPose {
  Vec2 position_m = Vec2::Zero();    ///< the controlled point, mission frame
  double heading_rad = 0.0;          ///< mission frame
  std::optional<Vec2> velocity_mps;  ///< of the controlled point, mission frame
};

/// The yaw of a unit quaternion (ZYX convention), rad.
double YawOf(double qx, double qy, double qz, double qw);

/// Precondition: lookahead_m > 0 for a unicycle.
MissionPose ToMission(const MeasuredPose& measured, const PlanarTransform& frame, DriveModel model,
                      double lookahead_m);

/// A geometry_msgs/Twist in the body frame (linear x, y; angular z).
struct BodyTwist {
  double linear_x_mps = 0.0;
  double linear_y_mps = 0.0;
  double angular_z_rps = 0.0;
};

/// The Twist that moves the controlled point at `velocity_mps` (mission
/// frame). A unicycle takes the near-identity transform (core/unicycle.h,
/// slowed where the turn rate binds); a holonomic robot the velocity turned
/// into its body frame. Preconditions as core's ToUnicycle.
BodyTwist ToBodyTwist(const Vec2& velocity_mps, double heading_rad,
                      const HardwareOptions& hardware);

}  // namespace umbra::ros2
