// `umbra keys`: a keystore of one CA and the team's identities.
//
// Keys are P-256; private keys are written 0600; CA keys stay in
// DIR/private and are never copied by Export. Governance and permissions are
// S/MIME-signed by the permissions CA (the CA itself unless the keystore was
// made with split CAs; what Fast DDS's Access-Permissions plugin checks);
// a grant is valid exactly as long as its certificate.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "umbra/security/identity.h"

namespace umbra::security {

struct InitOptions {
  int days = 3650;  ///< CA validity, days (>= 1)
  /// Two CAs: the identity CA signs certificates and the CRL, the permissions
  /// CA the governance and every grant, each key in DIR/private. Whoever holds
  /// one key cannot do the other's job (e.g. an identity officer cannot grant
  /// topics). false: one CA does both.
  bool split_ca = false;
  void Validate() const;
};

/// Creates DIR (must not hold a keystore already): CA (or identity and
/// permissions CAs), signed governance, empty CRL.
/// Throws std::runtime_error naming the path on any failure.
void InitKeystore(const std::filesystem::path& dir, const InitOptions& options);

struct IssueOptions {
  int days = 365;  ///< certificate (and grant) validity, days (>= 1)
  /// Start of validity, seconds since the Unix epoch (UTC); nullopt: now.
  /// Identities can be issued ahead of a deployment window (or, for tests,
  /// already expired).
  std::optional<std::int64_t> valid_from_unix_s;
  void Validate() const;
};

/// A date YYYY-MM-DD as seconds since the Unix epoch at 00:00 UTC. Throws
/// std::invalid_argument naming the text when it is not a valid date.
std::int64_t ParseUtcDate(const std::string& text);

/// Issues (or re-issues) `name`: key, certificate, permissions and signature.
/// Re-issuing revokes the identity's earlier certificates (CRL re-signed).
void IssueIdentity(const std::filesystem::path& dir, const IdentityName& name,
                   const IssueOptions& options);

/// Adds `name`'s current certificate to the CRL and re-signs it.
void RevokeIdentity(const std::filesystem::path& dir, const IdentityName& name);

/// Copies `name` and the public part (no CA key) to OUT, the layout --secure reads.
void ExportIdentity(const std::filesystem::path& dir, const IdentityName& name,
                    const std::filesystem::path& out);

/// One finding of CheckIdentity: the file it is about and what is wrong.
struct CheckProblem {
  std::filesystem::path file;
  std::string what;
};

/// Checks `name` under DIR (keystore or bundle): chain to the identity CA, not
/// revoked, the CAs' key usage, both signatures by the permissions CA, grant
/// subject = certificate subject,
/// validity covering [now, now + valid_for_s]. Empty when all is well.
std::vector<CheckProblem> CheckIdentity(const std::filesystem::path& dir, const IdentityName& name,
                                        double valid_for_s = 0.0);

/// The names of the identities issued under DIR.
std::vector<IdentityName> ListIdentities(const std::filesystem::path& dir);

}  // namespace umbra::security
