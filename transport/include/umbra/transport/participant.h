// One Fast DDS participant per process, with Umbra's topics and QoS.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "umbra/idl/messages.h"
#include "umbra/transport/endpoint.h"
#include "umbra/transport/options.h"
#include "umbra/transport/samples.h"

namespace umbra::transport {

namespace internal {
class ParticipantCore;
}  // namespace internal

/// A participant discovered on the domain.
struct PeerInfo {
  std::string guid;
  std::string name;
  /// Every locator it announces (metatraffic and user data, unicast and
  /// multicast), as Fast DDS prints them, e.g. "UDPv4:[127.0.0.1]:7411".
  std::vector<std::string> locators;
};

/// A DDS participant built from a profile of the shipped XML file, plus the
/// entities Umbra needs (publisher, subscriber, topics).
///
/// The DDS entities live until the Participant and every Writer and Reader it
/// made are destroyed, so destruction order does not matter. All member
/// functions are thread-safe.
class Participant {
 public:
  /// Loads options.profiles_file (once per process), then creates the
  /// participant from options.profile on options.domain_id. Throws
  /// std::invalid_argument for bad options and std::runtime_error when the file
  /// or profile cannot be loaded or a DDS entity cannot be created.
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// This participant's GUID, as Fast DDS prints it.
  std::string guid() const;
  int domain_id() const;
  /// The options after resolution (profile and profiles file filled in).
  const ParticipantOptions& options() const;

  /// Participants discovered so far, and not yet removed.
  std::vector<PeerInfo> peers() const;
  /// Blocks until at least `count` peers are known or `timeout` passes.
  bool WaitForPeers(std::size_t count, std::chrono::milliseconds timeout) const;

  /// The partitions of remote writer `writer_guid` (SampleMeta::writer_guid)
  /// as this participant last heard them in discovery: what its matching uses,
  /// which can lag behind the writer's own by seconds. nullopt for a writer
  /// not (or no longer) discovered.
  std::optional<Partitions> RemoteWriterPartitions(const std::string& writer_guid) const;

  /// A writer on TopicTraits<Msg>::kName with TopicTraits<Msg>::kQos. With
  /// `partitions`, it gets a publisher of its own in those DDS partitions
  /// (Writer::SetPartitions moves it); without, it is in the default
  /// partition. Throws std::runtime_error when DDS fails.
  template <class Msg>
  std::unique_ptr<Writer<Msg>> CreateWriter(const Partitions& partitions = {});

  /// A reader on TopicTraits<Msg>::kName; with `filter`, through a content
  /// filtered topic. With `partitions`, it gets a subscriber of its own in
  /// those; without, it matches writers of every partition. Callbacks may
  /// fire before this returns. Throws std::runtime_error when DDS fails (e.g.
  /// a malformed filter expression).
  template <class Msg>
  std::unique_ptr<Reader<Msg>> CreateReader(ReaderCallbacks<Msg> callbacks,
                                            const ContentFilter* filter = nullptr,
                                            const Partitions& partitions = {});

 private:
  std::shared_ptr<internal::ParticipantCore> core_;
};

// Defined in participant.cc for every type of messages.idl.
#define UMBRA_TRANSPORT_DECLARE_ENDPOINTS(Msg)                                                    \
  extern template std::unique_ptr<Writer<Msg>> Participant::CreateWriter<Msg>(const Partitions&); \
  extern template std::unique_ptr<Reader<Msg>> Participant::CreateReader<Msg>(                    \
      ReaderCallbacks<Msg>, const ContentFilter*, const Partitions&);
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::Mission)
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::AgentState)
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::VelocityCommand)
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::Pose)
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::SupervisorCommand)
UMBRA_TRANSPORT_DECLARE_ENDPOINTS(msg::IdClaim)
#undef UMBRA_TRANSPORT_DECLARE_ENDPOINTS

}  // namespace umbra::transport
