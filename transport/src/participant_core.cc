#include "participant_core.h"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "field_filter.h"
#include "type_objects.h"

namespace umbra::transport::internal {
namespace {

using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;
using eprosima::fastrtps::types::ReturnCode_t;

template <class T>
std::string ToString(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Loads each profiles file once per process: Fast DDS refuses a second load of
// the same profile names.
void LoadProfilesOnce(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::error_code error;
  const std::string key = std::filesystem::weakly_canonical(file, error).string();
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(key) != 0) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot load the Fast DDS profiles file " + file);
  }
  loaded.insert(key);
}

template <class Qos>
void ApplyTopicQos(const TopicQos& topic, double lease_s, Qos& qos) {
  qos.reliability().kind = topic.reliability == Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = topic.durability == Durability::kTransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = topic.history_depth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = topic.history_depth;
  qos.resource_limits().max_samples = kMaxInstances * topic.history_depth;
  qos.resource_limits().allocated_samples = std::min(64, kMaxInstances * topic.history_depth);
  if (topic.liveliness) {
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = Duration_t(lease_s);
    qos.liveliness().announcement_period = Duration_t(lease_s / 3.0);
  }
  // Data sharing would add /dev/shm segments per writer for the plain types;
  // the SHM transport already keeps local traffic off the network.
  qos.data_sharing().off();
}

template <class Qos>
Qos WithPartitions(Qos qos, const Partitions& partitions) {
  qos.partition().clear();
  for (const std::string& name : partitions) qos.partition().push_back(name.c_str());
  return qos;
}

std::string Joined(const Partitions& partitions) {
  std::string out;
  for (const std::string& name : partitions) out += (out.empty() ? "\"" : ", \"") + name + "\"";
  return "[" + out + "]";
}

template <class Entity>
void SetEntityPartitions(Entity* entity, const Partitions& partitions) {
  if (entity->set_qos(WithPartitions(entity->get_qos(), partitions)) != ReturnCode_t::RETCODE_OK) {
    throw std::invalid_argument("Fast DDS refused the partitions " + Joined(partitions));
  }
}

}  // namespace

void SetPartitions(dds::Publisher* publisher, const Partitions& partitions) {
  SetEntityPartitions(publisher, partitions);
}

void SetPartitions(dds::Subscriber* subscriber, const Partitions& partitions) {
  SetEntityPartitions(subscriber, partitions);
}

// Readers a writer filters for; more are filtered by themselves only.
constexpr std::size_t kMaxWriterSideFilters = 1024;

dds::DataWriterQos MakeWriterQos(const TopicQos& topic, double lease_s, bool writer_side_filters) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  ApplyTopicQos(topic, lease_s, qos);
  // A writer in partitions of its own filters for no reader (Fast DDS 2.9's
  // writer-side filters grow every sample and race with matching); others
  // for up to 1024 readers. Why: transport/README.md, "Topics and QoS".
  qos.writer_resource_limits().reader_filters_allocation.initial = 0;
  qos.writer_resource_limits().reader_filters_allocation.maximum =
      writer_side_filters ? kMaxWriterSideFilters : 0;
  if (topic.reliability == Reliability::kReliable) {
    // A lost reliable sample (the mission, a command) is repaired one
    // heartbeat later: 0.25 s, not the default 3 s (transport/README.md).
    qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 250000000);
  }
  return qos;
}

dds::DataReaderQos MakeReaderQos(const TopicQos& topic, double lease_s) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  ApplyTopicQos(topic, lease_s, qos);
  return qos;
}

namespace {

// The builtin plugins of DDS Security 1.1: PKI-DH, Access-Permissions, AES-GCM-GMAC.
void AddSecurityProperties(const security::IdentityFiles& files, dds::DomainParticipantQos& qos) {
  const auto file = [](const std::filesystem::path& p) {
    return "file://" + std::filesystem::absolute(p).string();
  };
  auto& properties = qos.properties().properties();
  const auto add = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file(files.ca_certificate));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(files.certificate));
  add("dds.sec.auth.builtin.PKI-DH.identity_crl", file(files.crl));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file(files.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca",
      file(files.permissions_ca_certificate));
  add("dds.sec.access.builtin.Access-Permissions.governance", file(files.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file(files.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

ParticipantCore::ParticipantCore(const ParticipantOptions& options) : options_(options) {
  options_.Validate();
  RegisterTypeObjectsOnce();
  LoadProfilesOnce(options_.profiles_file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options_.profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no participant profile '" + options_.profile + "' in " +
                             options_.profiles_file);
  }
  qos.name(options_.name);
  if (options_.secure_dir)
    AddSecurityProperties(security::IdentityFiles::In(*options_.secure_dir, options_.identity),
                          qos);
  participant_ =
      Require(factory->create_participant(static_cast<dds::DomainId_t>(options_.domain_id), qos,
                                          this, dds::StatusMask::none()),
              "participant '" + options_.name + "' on domain " +
                  std::to_string(options_.domain_id) + " with profile '" + options_.profile + "'");
  try {
    // Before any endpoint exists, so every writer can filter for Umbra readers.
    if (participant_->register_content_filter_factory(
            kFieldFilterClass, &FieldFilterFactory::Instance()) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("cannot register the content filter class ") +
                               kFieldFilterClass);
    }
    publisher_ = Require(participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT), "publisher");
    // Readers without partitions of their own hear every writer: those of the
    // default partition ("") and those in any other ("*").
    subscriber_ = Require(
        participant_->create_subscriber(WithPartitions(dds::SUBSCRIBER_QOS_DEFAULT, {"", "*"})),
        "subscriber");
  } catch (...) {
    DeleteEntities();
    throw;
  }
}

ParticipantCore::~ParticipantCore() { DeleteEntities(); }

void ParticipantCore::DeleteEntities() {
  if (participant_ == nullptr) return;
  // Writers and readers are gone (they own a reference to this core); what
  // remains are the publisher, subscriber and topics.
  if (participant_->delete_contained_entities() != ReturnCode_t::RETCODE_OK) {
    std::cerr << "umbra::transport: cannot delete the entities of participant "
              << ToString(participant_->guid()) << "\n";
  }
  participant_->set_listener(nullptr);
  if (dds::DomainParticipantFactory::get_instance()->delete_participant(participant_) !=
      ReturnCode_t::RETCODE_OK) {
    std::cerr << "umbra::transport: cannot delete participant " << options_.name << "\n";
  }
  participant_ = nullptr;
}

dds::Publisher* ParticipantCore::CreatePublisher(const Partitions& partitions) {
  return Require(
      participant_->create_publisher(WithPartitions(dds::PUBLISHER_QOS_DEFAULT, partitions)),
      "publisher in partitions " + Joined(partitions));
}

dds::Subscriber* ParticipantCore::CreateSubscriber(const Partitions& partitions) {
  return Require(
      participant_->create_subscriber(WithPartitions(dds::SUBSCRIBER_QOS_DEFAULT, partitions)),
      "subscriber in partitions " + Joined(partitions));
}

void ParticipantCore::DeletePublisher(dds::Publisher* publisher) {
  if (participant_->delete_publisher(publisher) != ReturnCode_t::RETCODE_OK) {
    std::cerr << "umbra::transport: cannot delete a publisher of participant " << options_.name
              << "\n";
  }
}

void ParticipantCore::DeleteSubscriber(dds::Subscriber* subscriber) {
  if (participant_->delete_subscriber(subscriber) != ReturnCode_t::RETCODE_OK) {
    std::cerr << "umbra::transport: cannot delete a subscriber of participant " << options_.name
              << "\n";
  }
}

dds::Topic* ParticipantCore::GetTopic(const std::string& name, dds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(entities_mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  // Match by type name only; announcing TypeObjects crashes Debian's
  // fast-discovery-server 2.9.1 (types with sequences of structs, Fast-DDS
  // issue 3296). Content filters use the locally registered TypeObjects.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + type.get_type_name());
  }
  dds::Topic* topic =
      Require(participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT),
              "topic " + name);
  topics_.emplace(name, topic);
  return topic;
}

dds::ContentFilteredTopic* ParticipantCore::CreateFilteredTopic(dds::Topic* topic,
                                                                const ContentFilter& filter) {
  std::lock_guard<std::mutex> lock(entities_mutex_);
  const std::string name =
      topic->get_name() + "_filtered_" + std::to_string(++filtered_topic_count_);
  const char* filter_class = IsFieldFilterExpression(filter.expression)
                                 ? kFieldFilterClass
                                 : eprosima::fastdds::dds::sqlfilter_name;
  return Require(participant_->create_contentfilteredtopic(name, topic, filter.expression,
                                                           filter.parameters, filter_class),
                 "content filtered topic " + name + " with filter \"" + filter.expression +
                     "\" and " + std::to_string(filter.parameters.size()) + " parameters");
}

void ParticipantCore::DeleteFilteredTopic(dds::ContentFilteredTopic* topic) {
  std::lock_guard<std::mutex> lock(entities_mutex_);
  if (participant_->delete_contentfilteredtopic(topic) != ReturnCode_t::RETCODE_OK) {
    std::cerr << "umbra::transport: cannot delete content filtered topic " << topic->get_name()
              << "\n";
  }
}

std::vector<PeerInfo> ParticipantCore::peers() const {
  std::lock_guard<std::mutex> lock(peers_mutex_);
  std::vector<PeerInfo> out;
  for (const auto& [guid, peer] : peers_) out.push_back(peer);
  return out;
}

bool ParticipantCore::WaitForPeers(std::size_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(peers_mutex_);
  return peers_changed_.wait_for(lock, timeout, [&] { return peers_.size() >= count; });
}

void ParticipantCore::on_participant_discovery(dds::DomainParticipant* /*participant*/,
                                               ParticipantDiscoveryInfo&& info) {
  const std::string guid = ToString(info.info.m_guid);
  std::lock_guard<std::mutex> lock(peers_mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      PeerInfo peer;
      peer.guid = guid;
      peer.name = info.info.m_participantName.to_string();
      for (const auto* list : {&info.info.metatraffic_locators, &info.info.default_locators}) {
        for (const auto& locator : list->unicast) peer.locators.push_back(ToString(locator));
        for (const auto& locator : list->multicast) peer.locators.push_back(ToString(locator));
      }
      peers_[guid] = std::move(peer);
      break;
    }
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      peers_.erase(guid);
      break;
  }
  peers_changed_.notify_all();
}

void ParticipantCore::on_publisher_discovery(dds::DomainParticipant* /*participant*/,
                                             WriterDiscoveryInfo&& info) {
  const std::string guid = ToString(info.info.guid());
  std::lock_guard<std::mutex> lock(writers_mutex_);
  if (info.status == WriterDiscoveryInfo::REMOVED_WRITER) {
    writer_partitions_.erase(guid);
    writer_robot_.erase(guid);
    return;
  }
  Partitions names;
  for (const auto& name : info.info.m_qos.m_partition.names()) names.push_back(name);
  if (!writer_robot_.count(guid)) {
    int& robot = writer_robot_[guid];
    for (const std::string& name : names) {
      if (const std::optional<int> named = security::RobotOfIdentityPartition(name)) {
        robot = *named;
        break;
      }
    }
  }
  writer_partitions_[guid] = std::move(names);
}

std::optional<std::string> ParticipantCore::OwnIdentityPartition() const {
  if (!options_.secure_dir || options_.identity.role != security::Role::kRobot) return std::nullopt;
  return security::IdentityPartition(options_.identity.robot_id);
}

std::optional<std::string> ParticipantCore::ForeignWriter(const std::string& writer_guid,
                                                          RobotId id) const {
  if (!options_.secure_dir) return std::nullopt;
  std::optional<int> robot;
  {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    if (const auto it = writer_robot_.find(writer_guid); it != writer_robot_.end())
      robot = it->second;
  }
  if (robot == id.value()) return std::nullopt;
  const std::string sample =
      "a sample of robot " + std::to_string(id.value()) + " from writer " + writer_guid;
  if (!robot) return sample + ", not (yet) discovered";
  if (*robot == 0) return sample + ", which is no robot's";
  return sample + " of robot-" + std::to_string(*robot);
}

std::optional<Partitions> ParticipantCore::RemoteWriterPartitions(
    const std::string& writer_guid) const {
  std::lock_guard<std::mutex> lock(writers_mutex_);
  const auto it = writer_partitions_.find(writer_guid);
  if (it == writer_partitions_.end()) return std::nullopt;
  return it->second;
}

}  // namespace umbra::transport::internal
