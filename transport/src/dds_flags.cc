#include "umbra/transport/dds_flags.h"

#include <csignal>
#include <thread>

namespace umbra::transport {

void DdsFlags::AddTo(CLI::App& command) {
  command.add_option("--domain", domain, "DDS domain id (default: env UMBRA_DOMAIN, else 0)");
  command.add_option("--transport", transport,
                     "local (loopback + shared memory, default) or network, or a profile name");
  command.add_option("--profiles", profiles, "Fast DDS XML profiles file");
}

ParticipantOptions DdsFlags::Resolve(const std::string& participant_name) const {
  ParticipantOptions options;
  options.domain_id = ResolveDomainId(domain);
  options.name = participant_name;
  options.profile = ResolveProfile(transport);
  options.profiles_file = ResolveProfilesFile(profiles).string();
  return options;
}

void OnStopSignals(std::function<void(int signal)> on_signal) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, on_signal = std::move(on_signal)] {
    int signal = 0;
    while (sigwait(&set, &signal) == 0) on_signal(signal);
  }).detach();
}

void StopOnSignals(std::atomic<bool>* stop) {
  OnStopSignals([stop](int) { *stop = true; });
}

}  // namespace umbra::transport
