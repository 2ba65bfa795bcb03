// Internal: the bridge's ROS 2 side on Fast DDS, with ROS 2's wire
// conventions (participant USER_DATA "enclave=/;", topics "rt/...", the
// standard type names of ros2_wire.idl, ROS 2's default or sensor-data QoS).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "umbra/core/ros2_links.h"
#include "umbra/ros2/robot_frames.h"

namespace umbra::ros2::internal {

namespace dds = eprosima::fastdds::dds;

struct RosSideOptions {
  int domain_id = 0;
  std::string profile;        ///< a participant profile of profiles_file
  std::string profiles_file;  ///< already loaded by Umbra's own participant
  std::string name = "umbra_ros2_bridge";
};

/// One Fast DDS participant that looks like a ROS 2 context. Thread-safe.
class RosParticipant {
 public:
  explicit RosParticipant(const RosSideOptions& options);  ///< throws std::runtime_error
  ~RosParticipant();
  RosParticipant(const RosParticipant&) = delete;
  RosParticipant& operator=(const RosParticipant&) = delete;

  /// The topic `name` of type `TypeSupport`'s, created on first use.
  dds::Topic* TopicFor(const std::string& name, dds::TypeSupport type);
  dds::Publisher* publisher() { return publisher_; }
  dds::Subscriber* subscriber() { return subscriber_; }

 private:
  std::mutex mutex_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
};

/// ROS 2's QoS: default (reliable, volatile, keep last 10) or sensor data
/// (best effort, volatile, keep last 5).
dds::DataWriterQos RosWriterQos(Ros2Qos qos);
dds::DataReaderQos RosReaderQos(Ros2Qos qos);

/// A robot's pose, decoded from Odometry or PoseStamped.
using PoseCallback = std::function<void(const MeasuredPose&)>;

/// One robot's two ROS 2 endpoints: its pose reader and its command writer.
/// Deleting it deletes both (after the last callback has returned).
class RobotEndpoints : private dds::DataReaderListener {
 public:
  RobotEndpoints(RosParticipant& ros, const Ros2RobotLink& link, Ros2Qos pose_qos,
                 PoseCallback on_pose);
  ~RobotEndpoints() override;
  RobotEndpoints(const RobotEndpoints&) = delete;
  RobotEndpoints& operator=(const RobotEndpoints&) = delete;

  /// Writes Twist or TwistStamped (stamped now, frame_id "base_link").
  void Write(const BodyTwist& twist);
  /// Blocks until every matched robot acknowledged what was written, or the
  /// timeout. True when all did.
  bool WaitForAcknowledgments(double timeout_s);

 private:
  void on_data_available(dds::DataReader* reader) override;

  RosParticipant& ros_;
  Ros2RobotLink link_;
  PoseCallback on_pose_;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

}  // namespace umbra::ros2::internal
