#include "ros_side.h"

#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <stdexcept>

#include "umbra/ros2/wire/ros2_wirePubSubTypes.h"

namespace umbra::ros2::internal {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
namespace geo = geometry_msgs::msg::dds_;
namespace nav = nav_msgs::msg::dds_;

template <class T>
T* Require(T* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error("cannot create the ROS 2 side's " + what);
  return entity;
}

builtin_interfaces::msg::dds_::Time_ Now() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(since_epoch);
  builtin_interfaces::msg::dds_::Time_ time;
  time.sec(static_cast<std::int32_t>(s.count()));
  time.nanosec(static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch - s).count()));
  return time;
}

geo::Twist_ ToMessage(const BodyTwist& twist) {
  geo::Twist_ message;
  message.linear().x(twist.linear_x_mps);
  message.linear().y(twist.linear_y_mps);
  message.angular().z(twist.angular_z_rps);
  return message;
}

MeasuredPose FromMessage(const geo::Pose_& pose) {
  MeasuredPose measured;
  measured.base_m = Vec2(pose.position().x(), pose.position().y());
  const geo::Quaternion_& q = pose.orientation();
  measured.yaw_rad = YawOf(q.x(), q.y(), q.z(), q.w());
  return measured;
}

bool Finite(const MeasuredPose& pose) {
  return pose.base_m.allFinite() && std::isfinite(pose.yaw_rad) &&
         std::isfinite(pose.yaw_rate_rps) &&
         (!pose.body_velocity_mps || pose.body_velocity_mps->allFinite());
}

}  // namespace

RosParticipant::RosParticipant(const RosSideOptions& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no participant profile '" + options.profile + "' in " +
                             options.profiles_file);
  }
  qos.name(options.name);
  // What rmw_fastrtps and rmw_cyclonedds announce (ROS 2 Foxy and later).
  const std::string enclave = "enclave=/;";
  qos.user_data().data_vec(
      std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));
  participant_ =
      Require(factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos),
              "participant on domain " + std::to_string(options.domain_id));
  publisher_ = Require(participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT), "publisher");
  subscriber_ = Require(participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT), "subscriber");
}

RosParticipant::~RosParticipant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* RosParticipant::TopicFor(const std::string& name, dds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) type.register_type(participant_);
  dds::Topic* topic =
      Require(participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT), "topic " + name);
  topics_[name] = topic;
  return topic;
}

namespace {

// ROS 2's profile on a writer's or reader's QoS.
template <class EndpointQos>
EndpointQos WithRosQos(EndpointQos q, Ros2Qos qos) {
  const bool sensor = qos == Ros2Qos::kSensorData;
  q.reliability().kind = sensor ? dds::BEST_EFFORT_RELIABILITY_QOS : dds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = sensor ? 5 : 10;
  return q;
}

}  // namespace

dds::DataWriterQos RosWriterQos(Ros2Qos qos) {
  dds::DataWriterQos w = WithRosQos(dds::DATAWRITER_QOS_DEFAULT, qos);
  // Heartbeats every 0.1 s (Fast DDS's default is 3 s), so a robot that
  // missed the zero Twist of a stop asks for it again at once.
  w.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  return w;
}

dds::DataReaderQos RosReaderQos(Ros2Qos qos) {
  return WithRosQos(dds::DATAREADER_QOS_DEFAULT, qos);
}

RobotEndpoints::RobotEndpoints(RosParticipant& ros, const Ros2RobotLink& link, Ros2Qos pose_qos,
                               PoseCallback on_pose)
    : ros_(ros), link_(link), on_pose_(std::move(on_pose)) {
  const bool stamped = link.command_sink == Ros2CommandSink::kTwistStamped;
  dds::Topic* command = ros.TopicFor(link.CommandTopicDds(),
                                     stamped ? dds::TypeSupport(new geo::TwistStamped_PubSubType())
                                             : dds::TypeSupport(new geo::Twist_PubSubType()));
  writer_ = Require(ros.publisher()->create_datawriter(command, RosWriterQos(Ros2Qos::kDefault)),
                    "writer on " + link.CommandTopicDds());
  const bool odometry = link.pose_source == Ros2PoseSource::kOdometry;
  dds::Topic* pose = ros.TopicFor(link.PoseTopicDds(),
                                  odometry ? dds::TypeSupport(new nav::Odometry_PubSubType())
                                           : dds::TypeSupport(new geo::PoseStamped_PubSubType()));
  reader_ = Require(ros.subscriber()->create_datareader(pose, RosReaderQos(pose_qos), this,
                                                        dds::StatusMask::data_available()),
                    "reader on " + link.PoseTopicDds());
}

RobotEndpoints::~RobotEndpoints() {
  // Deleting the reader first ends its callbacks; the topics stay for reuse.
  ros_.subscriber()->delete_datareader(reader_);
  ros_.publisher()->delete_datawriter(writer_);
}

void RobotEndpoints::Write(const BodyTwist& twist) {
  if (link_.command_sink == Ros2CommandSink::kTwist) {
    geo::Twist_ message = ToMessage(twist);
    writer_->write(&message);
    return;
  }
  geo::TwistStamped_ message;
  message.header().stamp(Now());
  message.header().frame_id("base_link");
  message.twist(ToMessage(twist));
  writer_->write(&message);
}

bool RobotEndpoints::WaitForAcknowledgments(double timeout_s) {
  const auto ns = static_cast<std::int64_t>(timeout_s * 1e9);
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<std::int32_t>(ns / 1000000000),
             static_cast<std::uint32_t>(ns % 1000000000))) == ReturnCode_t::RETCODE_OK;
}

void RobotEndpoints::on_data_available(dds::DataReader* reader) {
  dds::SampleInfo info;
  if (link_.pose_source == Ros2PoseSource::kOdometry) {
    nav::Odometry_ odometry;
    while (reader->take_next_sample(&odometry, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      MeasuredPose measured = FromMessage(odometry.pose().pose());
      measured.body_velocity_mps =
          Vec2(odometry.twist().twist().linear().x(), odometry.twist().twist().linear().y());
      measured.yaw_rate_rps = odometry.twist().twist().angular().z();
      if (Finite(measured)) on_pose_(measured);
    }
    return;
  }
  geo::PoseStamped_ stamped;
  while (reader->take_next_sample(&stamped, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const MeasuredPose measured = FromMessage(stamped.pose());
    if (Finite(measured)) on_pose_(measured);
  }
}

}  // namespace umbra::ros2::internal
