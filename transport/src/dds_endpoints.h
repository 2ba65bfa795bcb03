// Fast DDS implementations of Writer<Msg> and Reader<Msg>.
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>

#include <condition_variable>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include "participant_core.h"
#include "umbra/idl/messagesPubSubTypes.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/endpoint.h"
#include "umbra/transport/topics.h"
#include "writer_tracker.h"

namespace umbra::transport::internal {

/// The generated TopicDataType of each message.
template <class Msg>
struct PubSubTypeOf;
template <>
struct PubSubTypeOf<msg::Mission> {
  using type = msg::MissionPubSubType;
};
template <>
struct PubSubTypeOf<msg::AgentState> {
  using type = msg::AgentStatePubSubType;
};
template <>
struct PubSubTypeOf<msg::VelocityCommand> {
  using type = msg::VelocityCommandPubSubType;
};
template <>
struct PubSubTypeOf<msg::Pose> {
  using type = msg::PosePubSubType;
};
template <>
struct PubSubTypeOf<msg::SupervisorCommand> {
  using type = msg::SupervisorCommandPubSubType;
};
template <>
struct PubSubTypeOf<msg::IdClaim> {
  using type = msg::IdClaimPubSubType;
};

/// The topic of Msg on `core`, created on first use.
template <class Msg>
dds::Topic* TopicOf(ParticipantCore& core) {
  return core.GetTopic(std::string(TopicTraits<Msg>::kName),
                       dds::TypeSupport(new typename PubSubTypeOf<Msg>::type()));
}

/// The GUID as Fast DDS's operator<< prints it ("01.0f.…|0.0.1.c1"), without
/// its three string streams: every received sample names its writer this way.
inline std::string GuidString(const eprosima::fastrtps::rtps::GUID_t& guid) {
  if (guid == eprosima::fastrtps::rtps::c_Guid_Unknown) return "|GUID UNKNOWN|";
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(48);
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i) {
    const unsigned byte = guid.guidPrefix.value[i];
    if (i > 0) out += '.';
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
  out += '|';
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::EntityId_t::size; ++i) {
    const unsigned byte = guid.entityId.value[i];
    if (i > 0) out += '.';
    if (byte >= 16) out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
  return out;
}

/// The GUID behind a publication handle, as Fast DDS prints it.
inline std::string WriterGuid(const dds::InstanceHandle_t& handle) {
  return GuidString(eprosima::fastrtps::rtps::iHandle2GUID(handle));
}

/// Counts matches and lets callers wait for a number of them.
class MatchCounter {
 public:
  void Set(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      count_ = count < 0 ? 0 : static_cast<std::size_t>(count);
    }
    changed_.notify_all();
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  bool WaitFor(std::size_t count, std::chrono::milliseconds timeout) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return count_ >= count; });
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::size_t count_ = 0;
};

template <class Msg>
class DdsWriter final : public Writer<Msg>, private dds::DataWriterListener {
 public:
  DdsWriter(std::shared_ptr<ParticipantCore> core, const Partitions& partitions)
      : core_(std::move(core)) {
    dds::Topic* topic = TopicOf<Msg>(*core_);
    created_with_partitions_ = !partitions.empty();
    const Partitions own = WithIdentity(partitions);
    if (!own.empty()) own_publisher_ = core_->CreatePublisher(own);
    writer_ = publisher()->create_datawriter(
        topic,
        MakeWriterQos(TopicTraits<Msg>::kQos, core_->options().liveliness_lease_s,
                      partitions.empty()),
        this, dds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      if (own_publisher_ != nullptr) core_->DeletePublisher(own_publisher_);
      Require(writer_, "data writer on " + std::string(TopicTraits<Msg>::kName));
    }
  }
  ~DdsWriter() override {
    writer_->set_listener(nullptr);
    publisher()->delete_datawriter(writer_);
    if (own_publisher_ != nullptr) core_->DeletePublisher(own_publisher_);
  }

  void SetPartitions(const Partitions& names) override {
    if (!created_with_partitions_) Writer<Msg>::SetPartitions(names);
    internal::SetPartitions(own_publisher_, WithIdentity(names));
  }

  bool Write(const Msg& sample) override {
    // DDS takes a non-const pointer but only reads the sample.
    return writer_->write(const_cast<Msg*>(&sample));
  }
  std::size_t matched_readers() const override { return matched_.count(); }
  bool WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const override {
    return matched_.WaitFor(count, timeout);
  }
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) override {
    const auto ms = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<int32_t>(ms / 1000), static_cast<uint32_t>((ms % 1000) * 1000000))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

 private:
  void on_publication_matched(dds::DataWriter* /*writer*/,
                              const dds::PublicationMatchedStatus& info) override {
    matched_.Set(info.current_count);
  }

  dds::Publisher* publisher() const {
    return own_publisher_ != nullptr ? own_publisher_ : core_->publisher();
  }

  // A secure robot's writers are all in its identity partition as well, so
  // that readers can tell whose samples they are (ParticipantCore::ForeignWriter).
  Partitions WithIdentity(Partitions names) const {
    if (const std::optional<std::string> identity = core_->OwnIdentityPartition())
      names.push_back(*identity);
    return names;
  }

  std::shared_ptr<ParticipantCore> core_;
  bool created_with_partitions_ = false;
  dds::Publisher* own_publisher_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  MatchCounter matched_;
};

template <class Msg>
class DdsReader final : public Reader<Msg>, private dds::DataReaderListener {
 public:
  DdsReader(std::shared_ptr<ParticipantCore> core, ReaderCallbacks<Msg> callbacks,
            const ContentFilter* filter, const Partitions& partitions)
      : core_(std::move(core)), callbacks_(std::move(callbacks)) {
    dds::Topic* topic = TopicOf<Msg>(*core_);
    dds::TopicDescription* description = topic;
    if (filter != nullptr) {
      filtered_ = core_->CreateFilteredTopic(topic, *filter);
      description = filtered_;
    }
    if (!partitions.empty()) own_subscriber_ = core_->CreateSubscriber(partitions);
    reader_ = subscriber()->create_datareader(
        description, MakeReaderQos(TopicTraits<Msg>::kQos, core_->options().liveliness_lease_s),
        this, dds::StatusMask::all());
    if (reader_ == nullptr) {
      if (own_subscriber_ != nullptr) core_->DeleteSubscriber(own_subscriber_);
      if (filtered_ != nullptr) core_->DeleteFilteredTopic(filtered_);
      Require(reader_, "data reader on " + std::string(TopicTraits<Msg>::kName));
    }
  }
  ~DdsReader() override {
    {
      std::lock_guard<std::mutex> lock(callback_mutex_);
      closing_ = true;
    }
    reader_->set_listener(nullptr);
    subscriber()->delete_datareader(reader_);
    if (own_subscriber_ != nullptr) core_->DeleteSubscriber(own_subscriber_);
    if (filtered_ != nullptr) core_->DeleteFilteredTopic(filtered_);
  }

  void SetPartitions(const Partitions& names) override {
    if (own_subscriber_ == nullptr) Reader<Msg>::SetPartitions(names);
    internal::SetPartitions(own_subscriber_, names);
  }

  std::size_t matched_writers() const override { return matched_.count(); }
  bool WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const override {
    return matched_.WaitFor(count, timeout);
  }
  void SetFilterParameters(const std::vector<std::string>& parameters) override {
    if (filtered_ == nullptr) {
      throw std::logic_error("SetFilterParameters: the reader on " +
                             std::string(TopicTraits<Msg>::kName) + " has no content filter");
    }
    if (filtered_->set_expression_parameters(parameters) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw std::invalid_argument("SetFilterParameters: Fast DDS rejected " +
                                  std::to_string(parameters.size()) + " parameters for \"" +
                                  filtered_->get_filter_expression() + "\"");
    }
  }

 private:
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(callback_mutex_);
    if (closing_) return;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      SampleMeta meta;
      meta.writer_guid = WriterGuid(info.publication_handle);
      meta.source_stamp_ns = info.source_timestamp.to_ns();
      meta.reception_stamp_ns = info.reception_timestamp.to_ns();
      std::string why;
      const auto decoded = Decode(sample_, &why);
      if (!decoded) {
        if (callbacks_.on_rejected) callbacks_.on_rejected(why, meta);
        continue;
      }
      if constexpr (TopicTraits<Msg>::kWrittenByItsRobot) {
        if (std::optional<std::string> foreign =
                core_->ForeignWriter(meta.writer_guid, RobotId(sample_.id()))) {
          if (callbacks_.on_rejected) callbacks_.on_rejected(*foreign, meta);
          continue;
        }
      }
      tracker_.OnSample(meta.writer_guid, KeyOf(sample_));
      if (callbacks_.on_data) callbacks_.on_data(*decoded, meta);
    }
  }

  void on_subscription_matched(dds::DataReader* /*reader*/,
                               const dds::SubscriptionMatchedStatus& info) override {
    {
      std::lock_guard<std::mutex> lock(callback_mutex_);
      if (closing_) return;
      const std::string writer = WriterGuid(info.last_publication_handle);
      if (info.current_count_change > 0) {
        tracker_.OnMatched(writer);
      } else if (info.current_count_change < 0) {
        Report(tracker_.OnUnmatched(writer));
      }
    }
    matched_.Set(info.current_count);
  }

  void on_liveliness_changed(dds::DataReader* /*reader*/,
                             const dds::LivelinessChangedStatus& status) override {
    std::lock_guard<std::mutex> lock(callback_mutex_);
    if (closing_) return;
    const std::string writer = WriterGuid(status.last_publication_handle);
    if (status.not_alive_count_change > 0) {
      Report(tracker_.OnLivelinessLost(writer));
    } else if (status.alive_count_change > 0) {
      tracker_.OnLivelinessRegained(writer);
    }
  }

  // Called with callback_mutex_ held.
  void Report(const std::optional<WriterLoss>& loss) {
    if (loss && callbacks_.on_writer_lost) callbacks_.on_writer_lost(*loss);
  }

  dds::Subscriber* subscriber() const {
    return own_subscriber_ != nullptr ? own_subscriber_ : core_->subscriber();
  }

  std::shared_ptr<ParticipantCore> core_;
  ReaderCallbacks<Msg> callbacks_;
  dds::ContentFilteredTopic* filtered_ = nullptr;
  dds::Subscriber* own_subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;

  std::mutex callback_mutex_;  // serialises callbacks; guards the members below
  bool closing_ = false;
  Msg sample_;
  WriterTracker tracker_;
  MatchCounter matched_;
};

}  // namespace umbra::transport::internal
