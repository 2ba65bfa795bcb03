// Who a process is on a secure team: its role, its identity name, and the
// files of a keystore (or of an exported bundle) that prove it.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace umbra::security {

enum class Role { kRobot, kSupervisor, kBridge, kMonitor };

/// An identity: a role, and for robots their id (>= 1).
struct IdentityName {
  Role role = Role::kMonitor;
  int robot_id = 0;  ///< >= 1 for kRobot, 0 otherwise

  /// "robot-3", "supervisor", "bridge", "monitor".
  std::string ToString() const;
  /// The certificate subject, RFC 2253 order: "CN=robot-3,O=Umbra".
  std::string Subject() const;
  /// Parses ToString()'s form. Throws std::invalid_argument naming `text`.
  static IdentityName Parse(const std::string& text);
  bool operator==(const IdentityName&) const = default;
};

/// The DDS partition every writer of robot `robot_id` (>= 1) is in, and the
/// only robot partition its permissions let it publish in: "umbra_identity_robot-3".
/// Access control checks a remote writer's partitions against the grant of
/// the certificate it authenticated with, so a reader can tell from the
/// writer's partitions whose samples they are (a sample carries no partition).
std::string IdentityPartition(int robot_id);
/// The robot of an IdentityPartition name; nullopt for any other name.
std::optional<int> RobotOfIdentityPartition(std::string_view partition);

/// The files of one identity under a keystore or bundle directory:
///   public/ca.cert.pem, public/governance.p7s, public/crl.pem  (shared)
///   public/permissions-ca.cert.pem                             (split CAs only)
///   identities/NAME/cert.pem, key.pem, permissions.p7s         (per identity)
/// A keystore also has private/ (the CA keys: never exported).
struct IdentityFiles {
  std::filesystem::path ca_certificate;  ///< the identity CA
  /// Signs governance and permissions: public/permissions-ca.cert.pem when
  /// the directory has one (split CAs), else the identity CA.
  std::filesystem::path permissions_ca_certificate;
  std::filesystem::path governance;  ///< signed (S/MIME)
  std::filesystem::path crl;
  std::filesystem::path certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions;  ///< signed (S/MIME)

  static IdentityFiles In(const std::filesystem::path& dir, const IdentityName& name);
};

}  // namespace umbra::security
