#include "umbra/transport/options.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "umbra/core/check.h"

#ifndef UMBRA_SOURCE_PROFILES_FILE
#error "UMBRA_SOURCE_PROFILES_FILE must name transport/profiles/umbra_profiles.xml"
#endif

namespace umbra::transport {
namespace {

constexpr const char* kProfilesFileName = "umbra_profiles.xml";

// The directory of the running executable, or empty when unknown.
std::filesystem::path ExecutableDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

void ParticipantOptions::Validate() const {
  ThrowUnless(domain_id >= 0 && domain_id <= kMaxDomainId, "ParticipantOptions.domain_id",
              "in [0, " + std::to_string(kMaxDomainId) + "]", domain_id);
  if (name.empty()) throw std::invalid_argument("ParticipantOptions.name must not be empty");
  ThrowUnless(
      std::isfinite(liveliness_lease_s) && liveliness_lease_s > 0.0 && liveliness_lease_s <= 3600.0,
      "ParticipantOptions.liveliness_lease_s", "in (0, 3600]", liveliness_lease_s);
}

int ResolveDomainId(std::optional<int> flag) {
  return ResolveDomainId(flag, std::getenv("UMBRA_DOMAIN"));
}

int ResolveDomainId(std::optional<int> flag, const char* env) {
  int value = 0;
  std::string source = "domain id";
  if (flag) {
    value = *flag;
  } else if (env != nullptr && *env != '\0') {
    source = "UMBRA_DOMAIN";
    const std::string text(env);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
      throw std::invalid_argument("UMBRA_DOMAIN: '" + text + "' is not an integer in [0, " +
                                  std::to_string(kMaxDomainId) + "]");
    }
  }
  if (value < 0 || value > kMaxDomainId) {
    throw std::invalid_argument(source + ": " + std::to_string(value) + " is not in [0, " +
                                std::to_string(kMaxDomainId) + "]");
  }
  return value;
}

std::string ResolveProfile(std::optional<std::string> flag) {
  return ResolveProfile(std::move(flag), std::getenv("UMBRA_TRANSPORT"));
}

std::string ResolveProfile(std::optional<std::string> flag, const char* env) {
  if (flag && !flag->empty()) {
    if (*flag == "local") return kLocalProfile;
    if (*flag == "network") return kNetworkProfile;
    return *flag;
  }
  const std::string transport = env == nullptr ? "" : env;
  if (transport.empty() || transport == "local") return kLocalProfile;
  if (transport == "network") return kNetworkProfile;
  throw std::invalid_argument("UMBRA_TRANSPORT: '" + transport +
                              "' is neither 'local' nor 'network'");
}

std::filesystem::path ResolveProfilesFile(std::optional<std::string> flag) {
  std::vector<std::filesystem::path> candidates;
  if (flag && !flag->empty()) {
    candidates.emplace_back(*flag);
  } else if (const char* env = std::getenv("UMBRA_PROFILES"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  } else {
    if (const std::filesystem::path dir = ExecutableDir(); !dir.empty()) {
      candidates.push_back(dir / kProfilesFileName);
      candidates.push_back(dir / ".." / "share" / "umbra" / kProfilesFileName);
    }
    candidates.emplace_back(UMBRA_SOURCE_PROFILES_FILE);
  }
  std::string tried;
  for (const std::filesystem::path& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw std::runtime_error("no Fast DDS profiles file found (tried " + tried + ")");
}

}  // namespace umbra::transport
