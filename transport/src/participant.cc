#include "umbra/transport/participant.h"

#include <sstream>

#include "dds_endpoints.h"
#include "participant_core.h"

namespace umbra::transport {
namespace {

// Fills in the profile and profiles file when the caller left them empty.
ParticipantOptions Resolve(ParticipantOptions options) {
  options.Validate();
  options.profile = ResolveProfile(
      options.profile.empty() ? std::nullopt : std::optional<std::string>(options.profile));
  options.profiles_file =
      ResolveProfilesFile(options.profiles_file.empty()
                              ? std::nullopt
                              : std::optional<std::string>(options.profiles_file))
          .string();
  return options;
}

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<internal::ParticipantCore>(Resolve(options))) {}

Participant::~Participant() = default;

std::string Participant::guid() const {
  std::ostringstream out;
  out << core_->participant()->guid();
  return out.str();
}

int Participant::domain_id() const { return core_->options().domain_id; }

const ParticipantOptions& Participant::options() const { return core_->options(); }

std::vector<PeerInfo> Participant::peers() const { return core_->peers(); }

bool Participant::WaitForPeers(std::size_t count, std::chrono::milliseconds timeout) const {
  return core_->WaitForPeers(count, timeout);
}

std::optional<Partitions> Participant::RemoteWriterPartitions(
    const std::string& writer_guid) const {
  return core_->RemoteWriterPartitions(writer_guid);
}

template <class Msg>
std::unique_ptr<Writer<Msg>> Participant::CreateWriter(const Partitions& partitions) {
  return std::make_unique<internal::DdsWriter<Msg>>(core_, partitions);
}

template <class Msg>
std::unique_ptr<Reader<Msg>> Participant::CreateReader(ReaderCallbacks<Msg> callbacks,
                                                       const ContentFilter* filter,
                                                       const Partitions& partitions) {
  return std::make_unique<internal::DdsReader<Msg>>(core_, std::move(callbacks), filter,
                                                    partitions);
}

#define UMBRA_TRANSPORT_DEFINE_ENDPOINTS(Msg)                                              \
  template std::unique_ptr<Writer<Msg>> Participant::CreateWriter<Msg>(const Partitions&); \
  template std::unique_ptr<Reader<Msg>> Participant::CreateReader<Msg>(                    \
      ReaderCallbacks<Msg>, const ContentFilter*, const Partitions&);
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::Mission)
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::AgentState)
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::VelocityCommand)
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::Pose)
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::SupervisorCommand)
UMBRA_TRANSPORT_DEFINE_ENDPOINTS(msg::IdClaim)
#undef UMBRA_TRANSPORT_DEFINE_ENDPOINTS

}  // namespace umbra::transport
