// `umbra keys init|issue|revoke|check|export`: the keystore of a secure team
// (security/keystore.h). Exit 0 on success, 2 on bad input or a failed check.
#include <ctime>
#include <iostream>
#include <regex>

#include "commands.h"
#include "umbra/security/keystore.h"

namespace umbra::cli {
namespace {

using security::IdentityName;
using security::Role;

struct IssueFlags {
  std::optional<int> robot;
  std::string robots;  ///< "A-B"
  bool supervisor = false, bridge = false, monitor = false;
  int days = 365;
  std::string valid_from;  ///< YYYY-MM-DD, empty: now
};

std::vector<IdentityName> NamesToIssue(const IssueFlags& flags) {
  std::vector<IdentityName> names;
  if (flags.robot) {
    if (*flags.robot < 1)
      throw std::invalid_argument("--robot " + std::to_string(*flags.robot) + ": ids start at 1");
    names.push_back({Role::kRobot, *flags.robot});
  }
  if (!flags.robots.empty()) {
    std::smatch m;
    if (!std::regex_match(flags.robots, m, std::regex(R"((\d{1,6})-(\d{1,6}))")) ||
        std::stoi(m[1]) < 1 || std::stoi(m[1]) > std::stoi(m[2])) {
      throw std::invalid_argument("--robots '" + flags.robots + "': expected A-B with 1 <= A <= B");
    }
    for (int id = std::stoi(m[1]); id <= std::stoi(m[2]); ++id) names.push_back({Role::kRobot, id});
  }
  if (flags.supervisor) names.push_back({Role::kSupervisor, 0});
  if (flags.bridge) names.push_back({Role::kBridge, 0});
  if (flags.monitor) names.push_back({Role::kMonitor, 0});
  if (names.empty())
    throw std::invalid_argument(
        "nothing to issue: give --robot N, --robots A-B, --supervisor, --bridge or --monitor");
  return names;
}

int RunCheck(const std::string& dir, const std::string& name) {
  std::vector<IdentityName> names;
  if (name.empty()) {
    names = security::ListIdentities(dir);
    if (names.empty()) throw std::invalid_argument(dir + " has no identities (umbra keys issue)");
  } else {
    names.push_back(IdentityName::Parse(name));
  }
  int bad = 0;
  for (const IdentityName& n : names) {
    const auto problems = security::CheckIdentity(dir, n);
    for (const auto& p : problems)
      std::cerr << n.ToString() << ": " << p.file.string() << ": " << p.what << '\n';
    if (problems.empty()) std::cout << n.ToString() << ": ok\n";
    bad += problems.empty() ? 0 : 1;
  }
  return bad == 0 ? kConverged : kBadInput;
}

// The callback of `umbra keys VERB`.
template <typename Body>
auto Guarded(const char* verb, int* exit_code, Body body) {
  return [=] { report::RunVerb(std::string("keys ") + verb, exit_code, body); };
}

}  // namespace

void AddKeysCommand(CLI::App& app, int* exit_code) {
  CLI::App* keys =
      app.add_subcommand("keys", "Keystore for a secure team (DDS Security): CA, identities, CRL");
  keys->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();

  auto init_days = std::make_shared<int>(3650);
  CLI::App* init =
      keys->add_subcommand("init", "Create a CA, signed governance and an empty CRL in DIR");
  init->add_option("DIR", *dir, "Keystore directory (must not hold one)")->required();
  init->add_option("--days", *init_days, "CA validity, days");
  auto split_ca = std::make_shared<bool>(false);
  init->add_flag(
      "--split-ca", *split_ca,
      "Two CAs: one for identities (certificates, CRL), one for permissions (governance, grants)");
  init->callback(Guarded("init", exit_code, [=] {
    security::InitKeystore(*dir, {*init_days, *split_ca});
    std::cout << "keystore in " << *dir << " (CA key" << (*split_ca ? "s: " : ": ") << *dir
              << "/private/ca.key.pem"
              << (*split_ca ? " and " + *dir + "/private/permissions-ca.key.pem" : std::string())
              << ", keep " << (*split_ca ? "them" : "it") << " off the robots)\n";
    return kConverged;
  }));

  auto issue = std::make_shared<IssueFlags>();
  CLI::App* issue_cmd =
      keys->add_subcommand("issue", "Issue identities: certificate, key, signed permissions");
  issue_cmd->add_option("DIR", *dir, "Keystore directory")->required();
  issue_cmd->add_option("--robot", issue->robot, "One robot id");
  issue_cmd->add_option("--robots", issue->robots, "A range of robot ids, A-B");
  issue_cmd->add_flag("--supervisor", issue->supervisor,
                      "The supervisor (writes Mission and SupervisorCommand)");
  issue_cmd->add_flag("--bridge", issue->bridge, "The hardware bridge (writes Pose)");
  issue_cmd->add_flag("--monitor", issue->monitor, "A read-only monitor (umbra status)");
  issue_cmd->add_option("--days", issue->days, "Certificate and grant validity, days");
  issue_cmd->add_option(
      "--valid-from", issue->valid_from,
      "First day of validity, YYYY-MM-DD (UTC; default now): issue ahead of a deployment window");
  issue_cmd->callback(Guarded("issue", exit_code, [=] {
    security::IssueOptions options{issue->days, std::nullopt};
    if (!issue->valid_from.empty())
      options.valid_from_unix_s = security::ParseUtcDate(issue->valid_from);
    const bool expired = options.valid_from_unix_s &&
                         *options.valid_from_unix_s + 86400LL * options.days < std::time(nullptr);
    for (const IdentityName& n : NamesToIssue(*issue)) {
      security::IssueIdentity(*dir, n, options);
      std::cout << "issued " << n.ToString()
                << (expired ? " (already expired: every participant will refuse it)" : "") << '\n';
    }
    return kConverged;
  }));

  CLI::App* revoke = keys->add_subcommand("revoke", "Revoke an identity (adds it to the CRL)");
  revoke->add_option("DIR", *dir, "Keystore directory")->required();
  revoke->add_option("NAME", *name, "robot-N, supervisor, bridge or monitor")->required();
  revoke->callback(Guarded("revoke", exit_code, [=] {
    security::RevokeIdentity(*dir, IdentityName::Parse(*name));
    std::cout << "revoked " << *name << "; give every participant the new " << *dir
              << "/public/crl.pem\n";
    return kConverged;
  }));

  CLI::App* check =
      keys->add_subcommand("check", "Check identities: chain, CRL, signatures, subject, validity");
  check->add_option("DIR", *dir, "Keystore or exported bundle")->required();
  check->add_option("NAME", *name, "One identity (default: all)");
  check->callback(Guarded("check", exit_code, [=] { return RunCheck(*dir, *name); }));

  CLI::App* exp = keys->add_subcommand(
      "export", "Copy one identity and the public part (never the CA key) to OUT");
  exp->add_option("DIR", *dir, "Keystore directory")->required();
  exp->add_option("NAME", *name, "robot-N, supervisor, bridge or monitor")->required();
  exp->add_option("OUT", *out, "Bundle directory, for --secure")->required();
  exp->callback(Guarded("export", exit_code, [=] {
    security::ExportIdentity(*dir, IdentityName::Parse(*name), *out);
    std::cout << "exported " << *name << " to " << *out << '\n';
    return kConverged;
  }));
}

}  // namespace umbra::cli
