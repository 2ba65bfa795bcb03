// The DDS settings every verb and program takes (their flags: umbra/app/flags.h):
// domain, transport, profiles file, keystore.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "umbra/transport/options.h"

namespace umbra::transport {

struct DdsFlags {
  std::optional<int> domain;
  std::optional<std::string> transport;
  std::optional<std::string> profiles;
  std::optional<std::string> secure;

  /// The keystore or bundle of --secure, else env UMBRA_SECURE, else none.
  std::optional<std::filesystem::path> SecureDir() const;
  /// Resolves them (env UMBRA_DOMAIN, UMBRA_TRANSPORT, UMBRA_PROFILES,
  /// UMBRA_SECURE as fallbacks). With --secure, `identity` must be a valid
  /// identity of that directory (security::CheckIdentity). Throws
  /// std::invalid_argument or std::runtime_error naming the faulty file.
  transport::ParticipantOptions Resolve(const std::string& participant_name,
                                        const security::IdentityName& identity) const;
};

}  // namespace umbra::transport
