// How umbra-ros2-bridge reaches each robot of a ROS 2 fleet: the scenario's
// `hardware.ros2` section (docs/ros2.md). Plain data and name rules, no DDS.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra {

/// Where a robot's pose comes from.
enum class Ros2PoseSource {
  kOdometry,     ///< nav_msgs/Odometry (a wheeled robot's `odom`)
  kPoseStamped,  ///< geometry_msgs/PoseStamped (motion capture)
};

/// What a robot takes as its velocity command.
enum class Ros2CommandSink {
  kTwist,         ///< geometry_msgs/Twist (`cmd_vel`)
  kTwistStamped,  ///< geometry_msgs/TwistStamped
};

/// The QoS of the ROS 2 topics.
enum class Ros2Qos {
  kDefault,     ///< ROS 2's default: reliable, volatile, keep last 10
  kSensorData,  ///< rmw_qos_profile_sensor_data: best effort, keep last 5
};

/// "odometry" / "pose_stamped", "twist" / "twist_stamped", "default" / "sensor_data".
const char* ToString(Ros2PoseSource source);
const char* ToString(Ros2CommandSink sink);
const char* ToString(Ros2Qos qos);

/// A rigid 2-D transform: the robot's own frame (its odometry or motion
/// capture frame) placed in the mission frame. mission = R(yaw)·own + (x, y).
struct PlanarTransform {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Vec2 Apply(const Vec2& point_own_m) const;
  /// The inverse's rotation applied to a mission-frame vector.
  Vec2 RotateToOwn(const Vec2& vector_mission) const;
};

/// One robot's ROS 2 endpoints (hardware.ros2.robots[i]).
struct Ros2RobotLink {
  RobotId id;
  /// Absolute ROS namespace, e.g. "/tb3_1"; default "/robot<id>".
  std::string ros_namespace;
  Ros2PoseSource pose_source = Ros2PoseSource::kOdometry;
  /// Relative to the namespace; default "odom" (Odometry) or "pose" (PoseStamped).
  std::string pose_topic;
  Ros2CommandSink command_sink = Ros2CommandSink::kTwist;
  std::string command_topic = "cmd_vel";
  PlanarTransform frame;

  /// The DDS topic names ROS 2 uses: "rt" + namespace + "/" + topic.
  std::string PoseTopicDds() const;
  std::string CommandTopicDds() const;
};

/// The whole `hardware.ros2` section.
struct Ros2Links {
  /// The ROS 2 side's DDS domain (ROS_DOMAIN_ID); default: Umbra's own.
  std::optional<int> domain_id;
  Ros2Qos pose_qos = Ros2Qos::kDefault;
  /// A robot whose pose is older than this gets a zero Twist, s (> 0).
  double pose_timeout_s = 0.5;
  /// Robots listed here; every other robot of the mission gets the defaults.
  std::vector<Ros2RobotLink> robots;

  /// Robot `id`'s link: its entry, else the defaults for that id.
  Ros2RobotLink LinkOf(RobotId id) const;
};

/// Why `name` is not an absolute ROS 2 namespace ("/a/b_1"), or nullopt.
std::optional<std::string> Ros2NamespaceProblem(std::string_view name);
/// Why `name` is not a relative ROS 2 topic name ("odom", "a/b"), or nullopt.
std::optional<std::string> Ros2TopicProblem(std::string_view name);

}  // namespace umbra
