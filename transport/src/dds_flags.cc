#include "umbra/transport/dds_flags.h"

#include <cstdlib>

#include "umbra/security/keystore.h"

namespace umbra::transport {

std::optional<std::filesystem::path> DdsFlags::SecureDir() const {
  if (secure) return std::filesystem::path(*secure);
  const char* env = std::getenv("UMBRA_SECURE");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  return std::nullopt;
}

ParticipantOptions DdsFlags::Resolve(const std::string& participant_name,
                                     const security::IdentityName& identity) const {
  ParticipantOptions options;
  options.domain_id = ResolveDomainId(domain);
  options.name = participant_name;
  options.profile = ResolveProfile(transport);
  options.profiles_file = ResolveProfilesFile(profiles).string();
  options.secure_dir = SecureDir();
  options.identity = identity;
  if (options.secure_dir) {
    const auto problems = security::CheckIdentity(*options.secure_dir, identity);
    if (!problems.empty()) {
      std::string what = "identity " + identity.ToString() + " in " + options.secure_dir->string() +
                         " is not usable:";
      for (const auto& p : problems) what += "\n  " + p.file.string() + ": " + p.what;
      throw std::runtime_error(what);
    }
  }
  return options;
}

}  // namespace umbra::transport
