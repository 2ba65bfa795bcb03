// The DDS entities one Participant owns, shared with its Writers and Readers
// so that they can outlive the Participant object safely.
#pragma once

#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "umbra/transport/endpoint.h"
#include "umbra/transport/options.h"
#include "umbra/transport/participant.h"
#include "umbra/transport/topics.h"

namespace umbra::transport::internal {

namespace dds = eprosima::fastdds::dds;

/// Keyed readers and writers hold up to this many robots (Fast DDS defaults to 10).
inline constexpr int kMaxInstances = 4096;

/// DataWriter/DataReader QoS for a topic (topics.h) and liveliness lease;
/// `writer_side_filters`: the writer evaluates its readers' content filters.
dds::DataWriterQos MakeWriterQos(const TopicQos& topic, double lease_s,
                                 bool writer_side_filters = true);
dds::DataReaderQos MakeReaderQos(const TopicQos& topic, double lease_s);

class ParticipantCore : private dds::DomainParticipantListener {
 public:
  /// `options` must be resolved (profile and profiles file set) and valid.
  explicit ParticipantCore(const ParticipantOptions& options);
  ~ParticipantCore() override;
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  const ParticipantOptions& options() const { return options_; }
  dds::DomainParticipant* participant() const { return participant_; }
  dds::Publisher* publisher() const { return publisher_; }
  dds::Subscriber* subscriber() const { return subscriber_; }

  /// A publisher or subscriber of its own for one endpoint, in `partitions`
  /// (not empty). Throws std::runtime_error.
  dds::Publisher* CreatePublisher(const Partitions& partitions);
  dds::Subscriber* CreateSubscriber(const Partitions& partitions);
  void DeletePublisher(dds::Publisher* publisher);
  void DeleteSubscriber(dds::Subscriber* subscriber);

  /// The topic `name` of `type`, created (and the type registered) on first use.
  dds::Topic* GetTopic(const std::string& name, dds::TypeSupport type);
  /// A new content filtered topic over `topic`. Throws std::runtime_error.
  dds::ContentFilteredTopic* CreateFilteredTopic(dds::Topic* topic, const ContentFilter& filter);
  void DeleteFilteredTopic(dds::ContentFilteredTopic* topic);

  std::vector<PeerInfo> peers() const;
  /// With DDS Security and a robot's identity, its IdentityPartition: every
  /// writer of this participant is in it. nullopt otherwise.
  std::optional<std::string> OwnIdentityPartition() const;
  /// With DDS Security, why a sample of robot `id` from `writer_guid` must be
  /// dropped: its writer is another robot's, no robot's, or not yet
  /// discovered. nullopt when it may be delivered (and always without
  /// security).
  std::optional<std::string> ForeignWriter(const std::string& writer_guid, RobotId id) const;
  std::optional<Partitions> RemoteWriterPartitions(const std::string& writer_guid) const;
  bool WaitForPeers(std::size_t count, std::chrono::milliseconds timeout) const;

 private:
  void on_participant_discovery(dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void DeleteEntities();
  void on_publisher_discovery(dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

  mutable std::mutex writers_mutex_;
  std::map<std::string, Partitions> writer_partitions_;  // by remote writer GUID
  // The robot of each remote writer's identity partition (0: none), as first
  // discovered: access control checks a writer's partitions when it is
  // discovered, not when they change later (Fast DDS 2.9 only logs that).
  std::map<std::string, int> writer_robot_;

  ParticipantOptions options_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;

  std::mutex entities_mutex_;
  std::map<std::string, dds::Topic*> topics_;
  int filtered_topic_count_ = 0;

  mutable std::mutex peers_mutex_;
  mutable std::condition_variable peers_changed_;
  std::map<std::string, PeerInfo> peers_;
};

/// Moves a publisher or subscriber to `partitions`. Throws
/// std::invalid_argument when Fast DDS refuses them.
void SetPartitions(dds::Publisher* publisher, const Partitions& partitions);
void SetPartitions(dds::Subscriber* subscriber, const Partitions& partitions);

/// "what: Fast DDS returned null" as a std::runtime_error, unless `entity` is set.
template <class T>
T* Require(T* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error("cannot create " + what + " (Fast DDS failed)");
  return entity;
}

}  // namespace umbra::transport::internal
