// How a process chooses its DDS domain, transport profile and profiles file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "umbra/security/identity.h"

namespace umbra::transport {

/// Participant profiles of transport/profiles/umbra_profiles.xml.
inline constexpr const char* kLocalProfile = "umbra_local";      ///< loopback + SHM only
inline constexpr const char* kNetworkProfile = "umbra_network";  ///< UDPv4 on every interface
/// The largest domain id the RTPS port formula allows with default ports.
inline constexpr int kMaxDomainId = 232;

/// Options of a Participant. Empty strings are resolved by the constructor
/// (ResolveProfile, ResolveProfilesFile).
struct ParticipantOptions {
  int domain_id = 0;           ///< [0, kMaxDomainId]
  std::string name = "umbra";  ///< participant name, shown to peers; not empty
  std::string profile;         ///< XML participant profile; empty: ResolveProfile({})
  std::string profiles_file;   ///< XML file; empty: ResolveProfilesFile({})
  /// Lease of AUTOMATIC liveliness on keyed topics, seconds, in (0, 3600]. A
  /// reader reports a dead writer about this long after it stopped. Readers
  /// match only writers whose lease is not longer than theirs.
  double liveliness_lease_s = 1.0;
  /// DDS Security: the keystore or bundle (security/identity.h) and who this
  /// participant is. Unset: a plain participant.
  std::optional<std::filesystem::path> secure_dir;
  security::IdentityName identity;

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The domain id: `flag` if given, else env UMBRA_DOMAIN, else 0. Throws
/// std::invalid_argument unless it is an integer in [0, kMaxDomainId].
int ResolveDomainId(std::optional<int> flag);

/// The pure part of ResolveDomainId, for tests: `env` is UMBRA_DOMAIN's value.
int ResolveDomainId(std::optional<int> flag, const char* env);

/// The participant profile: `flag` if given, else from env UMBRA_TRANSPORT
/// ("local" or unset: kLocalProfile; "network": kNetworkProfile). A flag may
/// name a transport ("local", "network") or any profile of the file. Throws
/// std::invalid_argument for another UMBRA_TRANSPORT value.
std::string ResolveProfile(std::optional<std::string> flag);
std::string ResolveProfile(std::optional<std::string> flag, const char* env);

/// The profiles file: `flag` if given, else env UMBRA_PROFILES, else the first
/// that exists of <executable dir>/umbra_profiles.xml,
/// <executable dir>/../share/umbra/umbra_profiles.xml and the source tree's
/// transport/profiles/umbra_profiles.xml. Throws std::runtime_error when the
/// chosen file does not exist, listing what was tried.
std::filesystem::path ResolveProfilesFile(std::optional<std::string> flag);

}  // namespace umbra::transport
