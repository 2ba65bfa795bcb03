// hardware.ros2: umbra-ros2-bridge's endpoints per robot, as the scenario
// reader takes them and refuses them.
#include "umbra/core/ros2_links.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "umbra/core/scenario.h"

namespace umbra {
namespace {

using ::testing::HasSubstr;

Scenario WithRos2(const std::string& ros2) {
  return ParseScenario(R"(
name: ros2
region: [[0, 0], [4, 0], [4, 4], [0, 4]]
interest: [{mean: [2, 2], sigma2: 1.0}]
robots:
  - {id: 1, start: [1, 1]}
  - {id: 2, start: [3, 3]}
  - {id: 7, start: [1, 3]}
hardware:
  ros2:
)" + ros2,
                       "r.yaml");
}

TEST(Ros2Links, RobotsNotListedGetTheDefaultNamespaceAndTopics) {
  const Ros2Links links = WithRos2("    qos: sensor_data\n").hardware.ros2;
  EXPECT_EQ(links.pose_qos, Ros2Qos::kSensorData);
  EXPECT_FALSE(links.domain_id.has_value());
  const Ros2RobotLink link = links.LinkOf(RobotId(7));
  EXPECT_EQ(link.PoseTopicDds(), "rt/robot7/odom");
  EXPECT_EQ(link.CommandTopicDds(), "rt/robot7/cmd_vel");
  EXPECT_EQ(link.pose_source, Ros2PoseSource::kOdometry);
}

TEST(Ros2Links, ReadsEveryFieldOfARobot) {
  const Ros2Links links = WithRos2(R"(    domain_id: 42
    pose_timeout_s: 0.25
    robots:
      - {id: 2, namespace: /lab/cf2, pose_source: pose_stamped, command_sink: twist_stamped,
         command_topic: ctrl/vel, frame: {x_m: 1.5, y_m: -2, yaw_rad: 0.5}}
)")
                              .hardware.ros2;
  EXPECT_EQ(links.domain_id, 42);
  EXPECT_DOUBLE_EQ(links.pose_timeout_s, 0.25);
  const Ros2RobotLink link = links.LinkOf(RobotId(2));
  EXPECT_EQ(link.PoseTopicDds(), "rt/lab/cf2/pose");  // the motion-capture default
  EXPECT_EQ(link.CommandTopicDds(), "rt/lab/cf2/ctrl/vel");
  EXPECT_EQ(link.command_sink, Ros2CommandSink::kTwistStamped);
  EXPECT_DOUBLE_EQ(link.frame.yaw_rad, 0.5);
  EXPECT_EQ(links.LinkOf(RobotId(1)).ros_namespace, "/robot1");
}

TEST(Ros2Links, SurviveWritingTheScenarioBack) {
  const Scenario s = WithRos2(R"(    domain_id: 3
    qos: sensor_data
    robots:
      - {id: 7, namespace: /cf7, pose_source: pose_stamped, command_sink: twist_stamped, frame: {x_m: 0.25, yaw_rad: -1}}
)");
  const Ros2Links again = ParseScenario(ScenarioToYaml(s), "written.yaml").hardware.ros2;
  EXPECT_EQ(again.domain_id, 3);
  EXPECT_EQ(again.pose_qos, Ros2Qos::kSensorData);
  ASSERT_EQ(again.robots.size(), 1u);
  const Ros2RobotLink& link = again.robots[0];
  EXPECT_EQ(link.PoseTopicDds(), "rt/cf7/pose");
  EXPECT_EQ(link.command_sink, Ros2CommandSink::kTwistStamped);
  EXPECT_DOUBLE_EQ(link.frame.x_m, 0.25);
  EXPECT_DOUBLE_EQ(link.frame.yaw_rad, -1.0);
  EXPECT_TRUE(ParseScenario(ScenarioToYaml(WithRos2("    qos: default\n")), "plain.yaml")
                  .hardware.ros2.robots.empty());
}

TEST(Ros2Links, FrameMapsOwnPointsIntoTheMissionAndVectorsBack) {
  const PlanarTransform frame{1.0, 2.0, std::numbers::pi / 2};
  const Vec2 p = frame.Apply(Vec2(1.0, 0.0));
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  const Vec2 own = frame.RotateToOwn(Vec2(0.0, 1.0));  // the mission's +y is the frame's +x
  EXPECT_NEAR(own.x(), 1.0, 1e-12);
  EXPECT_NEAR(own.y(), 0.0, 1e-12);
}

struct BadRos2 {
  std::string yaml;
  std::string problem;
};

void PrintTo(const BadRos2& c, std::ostream* os) { *os << c.problem; }

class Ros2LinksRefuse : public ::testing::TestWithParam<BadRos2> {};

TEST_P(Ros2LinksRefuse, NamingTheFieldAndWhy) {
  try {
    WithRos2(GetParam().yaml);
    FAIL() << "accepted:\n" << GetParam().yaml;
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr(GetParam().problem));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Ros2LinksRefuse,
    ::testing::Values(
        BadRos2{"    robots: [{id: 3}]\n",
                "hardware.ros2.robots[0].id (line 11): robot 3 is not in robots"},
        BadRos2{"    robots: [{id: 1}, {id: 1}]\n",
                "robots[1].id (line 11): robot 1 is listed twice"},
        BadRos2{"    robots: [{id: 1, namespace: tb1}]\n",
                "namespace (line 11): 'tb1' must be absolute"},
        BadRos2{"    robots: [{id: 1, namespace: /a//b}]\n", "has an empty token"},
        BadRos2{"    robots: [{id: 1, namespace: /1tb}]\n", "token '1tb' must start with a letter"},
        BadRos2{"    robots: [{id: 1, pose_topic: /odom}]\n",
                "pose_topic (line 11): '/odom' must be relative"},
        BadRos2{"    robots: [{id: 1, command_topic: cmd-vel}]\n",
                "may hold only letters, digits and '_'"},
        BadRos2{"    robots: [{id: 1, pose_source: gps}]\n",
                "expected odometry or pose_stamped, got 'gps'"},
        BadRos2{"    robots: [{id: 1, command_sink: wrench}]\n", "expected twist or twist_stamped"},
        BadRos2{"    robots: [{id: 1, frame: {yaw: 1}}]\n",
                "frame.yaw (line 11): unknown key 'yaw'"},
        BadRos2{"    robots: [{id: 1, namespace: /robot2}]\n",
                "robots 1 and 2 share the namespace /robot2"},
        BadRos2{"    domain_id: 233\n",
                "hardware.ros2.domain_id (line 11): must be in [0, 232], got 233"},
        BadRos2{"    pose_timeout_s: 0\n", "hardware.ros2.pose_timeout_s (line 11): must be > 0"},
        BadRos2{"    qos: fast\n", "expected default or sensor_data, got 'fast'"},
        BadRos2{"    robot: []\n", "hardware.ros2.robot (line 11): unknown key 'robot'"}));

}  // namespace
}  // namespace umbra
