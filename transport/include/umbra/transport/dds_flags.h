// Flags every DDS verb and program shares: domain, transport, profiles file.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "umbra/transport/options.h"

namespace umbra::transport {

struct DdsFlags {
  std::optional<int> domain;
  std::optional<std::string> transport;
  std::optional<std::string> profiles;
  std::optional<std::string> secure;

  /// Registers --domain, --transport, --profiles and --secure on `command`.
  void AddTo(CLI::App& command);
  /// The keystore or bundle of --secure, else env UMBRA_SECURE, else none.
  std::optional<std::filesystem::path> SecureDir() const;
  /// Resolves them (env UMBRA_DOMAIN, UMBRA_TRANSPORT, UMBRA_PROFILES,
  /// UMBRA_SECURE as fallbacks). With --secure, `identity` must be a valid
  /// identity of that directory (security::CheckIdentity). Throws
  /// std::invalid_argument or std::runtime_error naming the faulty file.
  transport::ParticipantOptions Resolve(const std::string& participant_name,
                                        const security::IdentityName& identity) const;
};

/// Blocks SIGINT and SIGTERM in this thread (and the threads it creates
/// afterwards) and calls `on_signal(signal)` from a dedicated thread each
/// time one arrives, so it may do what a signal handler may not (log, lock).
/// Call before creating any DDS entity so that no DDS thread takes them.
void OnStopSignals(std::function<void(int signal)> on_signal);
/// OnStopSignals that sets *stop.
void StopOnSignals(std::atomic<bool>* stop);

}  // namespace umbra::transport
