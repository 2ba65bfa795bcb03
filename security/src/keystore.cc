#include "umbra/security/keystore.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "openssl_util.h"
#include "umbra/core/check.h"
#include "umbra/security/documents.h"

namespace umbra::security {
namespace fs = std::filesystem;
using namespace internal;

namespace {

fs::path CaKeyPath(const fs::path& dir) { return dir / "private/ca.key.pem"; }
fs::path IndexPath(const fs::path& dir) { return dir / "private/index.txt"; }
fs::path CaCertPath(const fs::path& dir) { return dir / "public/ca.cert.pem"; }
fs::path PermissionsCaKeyPath(const fs::path& dir) {
  return dir / "private/permissions-ca.key.pem";
}
fs::path PermissionsCaCertPath(const fs::path& dir) {
  return dir / "public/permissions-ca.cert.pem";
}
bool SplitCa(const fs::path& dir) { return fs::exists(PermissionsCaCertPath(dir)); }

// The CA that signs governance and grants, with its key.
std::pair<Cert, Key> PermissionsSigner(const fs::path& dir) {
  if (SplitCa(dir))
    return {ReadCert(PermissionsCaCertPath(dir)), ReadKey(PermissionsCaKeyPath(dir))};
  return {ReadCert(CaCertPath(dir)), ReadKey(CaKeyPath(dir))};
}

// One line per certificate issued: "NAME SERIAL revoked|valid".
struct IndexEntry {
  std::string name;
  std::uint64_t serial = 0;
  bool revoked = false;
};

std::vector<IndexEntry> ReadIndex(const fs::path& dir) {
  std::ifstream in(IndexPath(dir));
  if (!in)
    throw std::runtime_error(dir.string() + " is not a keystore (no " + IndexPath(dir).string() +
                             "); run `umbra keys init`");
  std::vector<IndexEntry> entries;
  IndexEntry e;
  std::string state;
  while (in >> e.name >> e.serial >> state) {
    e.revoked = state == "revoked";
    entries.push_back(e);
  }
  return entries;
}

void WriteIndex(const fs::path& dir, const std::vector<IndexEntry>& entries) {
  std::ostringstream out;
  for (const IndexEntry& e : entries)
    out << e.name << ' ' << e.serial << ' ' << (e.revoked ? "revoked" : "valid") << '\n';
  WriteText(IndexPath(dir), out.str());
}

void WriteCrlFor(const fs::path& dir, const std::vector<IndexEntry>& entries) {
  std::vector<std::uint64_t> revoked;
  for (const IndexEntry& e : entries) {
    if (e.revoked) revoked.push_back(e.serial);
  }
  const Cert ca = ReadCert(CaCertPath(dir));
  const Key ca_key = ReadKey(CaKeyPath(dir));
  WriteCrl(dir / "public/crl.pem", MakeCrl(ca.get(), ca_key.get(), revoked).get());
}

}  // namespace

std::string IdentityName::ToString() const {
  switch (role) {
    case Role::kRobot:
      return "robot-" + std::to_string(robot_id);
    case Role::kSupervisor:
      return "supervisor";
    case Role::kBridge:
      return "bridge";
    case Role::kMonitor:
      return "monitor";
  }
  return "?";
}

std::string IdentityName::Subject() const { return "CN=" + ToString() + ",O=Umbra"; }

IdentityName IdentityName::Parse(const std::string& text) {
  if (text == "supervisor") return {Role::kSupervisor, 0};
  if (text == "bridge") return {Role::kBridge, 0};
  if (text == "monitor") return {Role::kMonitor, 0};
  if (text.rfind("robot-", 0) == 0 && text.size() > 6 &&
      std::all_of(text.begin() + 6, text.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
      text.size() <= 15) {
    const int id = std::stoi(text.substr(6));
    if (id >= 1) return {Role::kRobot, id};
  }
  throw std::invalid_argument("identity '" + text +
                              "': expected robot-N (N >= 1), supervisor, bridge or monitor");
}

namespace {
constexpr std::string_view kIdentityPartitionPrefix = "umbra_identity_";
}  // namespace

std::string IdentityPartition(int robot_id) {
  return std::string(kIdentityPartitionPrefix) + IdentityName{Role::kRobot, robot_id}.ToString();
}

std::optional<int> RobotOfIdentityPartition(std::string_view partition) {
  if (!partition.starts_with(kIdentityPartitionPrefix)) return std::nullopt;
  try {
    const IdentityName name =
        IdentityName::Parse(std::string(partition.substr(kIdentityPartitionPrefix.size())));
    if (name.role == Role::kRobot) return name.robot_id;
  } catch (const std::invalid_argument&) {
  }
  return std::nullopt;
}

IdentityFiles IdentityFiles::In(const fs::path& dir, const IdentityName& name) {
  const fs::path own = dir / "identities" / name.ToString();
  const fs::path permissions_ca = SplitCa(dir) ? PermissionsCaCertPath(dir) : CaCertPath(dir);
  return {CaCertPath(dir),  permissions_ca,  dir / "public/governance.p7s", dir / "public/crl.pem",
          own / "cert.pem", own / "key.pem", own / "permissions.p7s"};
}

void InitOptions::Validate() const { ThrowUnless(days >= 1, "days", ">= 1", days); }
void IssueOptions::Validate() const { ThrowUnless(days >= 1, "days", ">= 1", days); }

std::int64_t ParseUtcDate(const std::string& text) {
  int y = 0;
  unsigned m = 0, d = 0;
  char tail = 0;
  const bool parsed = std::sscanf(text.c_str(), "%4d-%2u-%2u%c", &y, &m, &d, &tail) == 3;
  const std::chrono::year_month_day date{std::chrono::year(y), std::chrono::month(m),
                                         std::chrono::day(d)};
  if (!parsed || !date.ok() || y < 1970) {
    throw std::invalid_argument("'" + text + "': expected a date YYYY-MM-DD (UTC, 1970 or later)");
  }
  return std::chrono::sys_days(date).time_since_epoch() / std::chrono::seconds(1);
}

void InitKeystore(const fs::path& dir, const InitOptions& options) {
  options.Validate();
  if (fs::exists(IndexPath(dir)))
    throw std::runtime_error(dir.string() + " already holds a keystore; not overwritten");
  fs::create_directories(dir / "public");
  fs::create_directories(dir / "private");
  fs::permissions(dir / "private", fs::perms::owner_all, fs::perm_options::replace);
  const Key ca_key = NewP256Key();
  const std::string ca_name = options.split_ca ? "Umbra identity CA" : "Umbra CA";
  const Cert ca = MakeCertificate({ca_name, 1, options.days, true, std::nullopt}, ca_key.get(),
                                  nullptr, nullptr);
  WriteKey(CaKeyPath(dir), ca_key.get());
  WriteCert(CaCertPath(dir), ca.get());
  if (options.split_ca) {
    const Key key = NewP256Key();
    const Cert cert = MakeCertificate({"Umbra permissions CA", 1, options.days, true, std::nullopt},
                                      key.get(), nullptr, nullptr);
    WriteKey(PermissionsCaKeyPath(dir), key.get());
    WriteCert(PermissionsCaCertPath(dir), cert.get());
  }
  const auto [signer, signer_key] = PermissionsSigner(dir);
  const std::string governance = GovernanceXml();
  WriteText(dir / "public/governance.xml", governance);
  WriteText(dir / "public/governance.p7s", SmimeSign(governance, signer.get(), signer_key.get()));
  WriteIndex(dir, {{"ca", 1, false}});
  WriteCrlFor(dir, {});
}

void IssueIdentity(const fs::path& dir, const IdentityName& name, const IssueOptions& options) {
  options.Validate();
  std::vector<IndexEntry> index = ReadIndex(dir);
  std::uint64_t serial = 1;
  for (const IndexEntry& e : index) serial = std::max(serial, e.serial + 1);
  const Cert ca = ReadCert(CaCertPath(dir));
  const Key ca_key = ReadKey(CaKeyPath(dir));
  const double start_in_s =
      options.valid_from_unix_s
          ? static_cast<double>(*options.valid_from_unix_s - std::time(nullptr))
          : 0.0;
  if (SecondsLeft(ca.get()) < start_in_s + 86400.0 * options.days) {
    throw std::runtime_error("the CA expires on " + NotAfter(ca.get()) + ", before the " +
                             std::to_string(options.days) +
                             " days asked for end; issue for fewer --days");
  }
  const IdentityFiles files = IdentityFiles::In(dir, name);
  fs::create_directories(files.certificate.parent_path());
  const Key key = NewP256Key();
  const Cert cert =
      MakeCertificate({name.ToString(), serial, options.days, false, options.valid_from_unix_s},
                      key.get(), ca.get(), ca_key.get());
  WriteKey(files.private_key, key.get());
  WriteCert(files.certificate, cert.get());
  // The grant lives exactly as long as the certificate.
  const std::string permissions = PermissionsXml(name, NotBefore(cert.get()), NotAfter(cert.get()));
  WriteText(files.permissions.parent_path() / "permissions.xml", permissions);
  const auto [signer, signer_key] = PermissionsSigner(dir);
  WriteText(files.permissions, SmimeSign(permissions, signer.get(), signer_key.get()));
  // Re-issuing rotates: the identity's earlier certificates are revoked, so a
  // lost or replaced key stops working at its next handshake.
  bool revoked_earlier = false;
  for (IndexEntry& e : index) {
    if (e.name == name.ToString() && !e.revoked) revoked_earlier = e.revoked = true;
  }
  index.push_back({name.ToString(), serial, false});
  WriteIndex(dir, index);
  if (revoked_earlier) WriteCrlFor(dir, index);
}

void RevokeIdentity(const fs::path& dir, const IdentityName& name) {
  std::vector<IndexEntry> index = ReadIndex(dir);
  const Cert cert = ReadCert(IdentityFiles::In(dir, name).certificate);
  const std::uint64_t serial = Serial(cert.get());
  auto it = std::find_if(index.begin(), index.end(), [&](const IndexEntry& e) {
    return e.name == name.ToString() && e.serial == serial;
  });
  if (it == index.end())
    throw std::runtime_error(name.ToString() + "'s certificate (serial " + std::to_string(serial) +
                             ") was not issued by this keystore");
  it->revoked = true;
  WriteIndex(dir, index);
  WriteCrlFor(dir, index);
}

void ExportIdentity(const fs::path& dir, const IdentityName& name, const fs::path& out) {
  const IdentityFiles from = IdentityFiles::In(dir, name);
  const IdentityFiles to = IdentityFiles::In(out, name);
  for (const fs::path& file :
       {from.ca_certificate, from.permissions_ca_certificate, from.governance, from.crl,
        from.certificate, from.private_key, from.permissions}) {
    if (!fs::exists(file))
      throw std::runtime_error("cannot export " + name.ToString() + ": " + file.string() +
                               " is missing");
  }
  fs::create_directories(to.ca_certificate.parent_path());
  fs::create_directories(to.certificate.parent_path());
  const auto copy = [](const fs::path& a, const fs::path& b) {
    fs::copy_file(a, b, fs::copy_options::overwrite_existing);
  };
  copy(from.ca_certificate, to.ca_certificate);
  if (SplitCa(dir)) copy(from.permissions_ca_certificate, PermissionsCaCertPath(out));
  copy(from.governance, to.governance);
  copy(from.crl, to.crl);
  copy(from.certificate, to.certificate);
  copy(from.permissions, to.permissions);
  copy(from.private_key, to.private_key);
  fs::permissions(to.private_key, fs::perms::owner_read | fs::perms::owner_write,
                  fs::perm_options::replace);
}

std::vector<IdentityName> ListIdentities(const fs::path& dir) {
  std::vector<IdentityName> names;
  if (!fs::is_directory(dir / "identities")) return names;
  for (const auto& entry : fs::directory_iterator(dir / "identities")) {
    try {
      names.push_back(IdentityName::Parse(entry.path().filename().string()));
    } catch (const std::invalid_argument&) {
      // Not ours: ignored.
    }
  }
  std::sort(names.begin(), names.end(), [](const IdentityName& a, const IdentityName& b) {
    return std::pair(static_cast<int>(a.role), a.robot_id) <
           std::pair(static_cast<int>(b.role), b.robot_id);
  });
  return names;
}

}  // namespace umbra::security
