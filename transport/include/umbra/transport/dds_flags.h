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

  /// Registers --domain, --transport and --profiles on `command`.
  void AddTo(CLI::App& command);
  /// Resolves them (env UMBRA_DOMAIN, UMBRA_TRANSPORT, UMBRA_PROFILES as
  /// fallbacks). Throws std::invalid_argument or std::runtime_error.
  transport::ParticipantOptions Resolve(const std::string& participant_name) const;
};

/// Blocks SIGINT and SIGTERM in this thread (and the threads it creates
/// afterwards) and calls `on_signal(signal)` from a dedicated thread each
/// time one arrives, so it may do what a signal handler may not (log, lock).
/// Call before creating any DDS entity so that no DDS thread takes them.
void OnStopSignals(std::function<void(int signal)> on_signal);
/// OnStopSignals that sets *stop.
void StopOnSignals(std::atomic<bool>* stop);

}  // namespace umbra::transport
