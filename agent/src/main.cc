// umbra-agent: one robot's controller. main parses flags and signals;
// AgentApp owns the DDS entities.
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "umbra/agent/agent_app.h"
#include "umbra/agent/id_claim.h"
#include "umbra/app/flags.h"
#include "umbra/security/keystore.h"
#include "umbra/transport/stop_signals.h"

namespace {

std::string HostName() {
  char name[256] = {};
  return ::gethostname(name, sizeof(name) - 1) == 0 ? name : "?";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"umbra-agent: one robot of an Umbra team"};
  std::optional<int> id;
  double claim_window_s = 2.0;
  umbra::transport::DdsFlags dds;
  std::string stats_file;
  std::string log_level = "info";
  double lease_s = 1.0;
  bool all_states = false;
  bool tile_partitions = true;
  double startup_wait_s = -1.0;
  double hold_state_interval_s = umbra::agent::AgentOptions{}.hold_state_interval_s;
  double rejoin_after_s = -1.0;
  cli.add_option("--id", id, "Robot id from the mission's robot list (default: claim a free one)");
  cli.add_option("--claim-window", claim_window_s,
                 "Settle window of the id claim, s (about 2x discovery time)");
  umbra::app::AddDdsFlags(cli, dds);
  cli.add_option("--lease", lease_s, "Liveliness lease of this agent's state, s");
  cli.add_flag(
      "--all-states", all_states,
      "Hear every agent's state, not only the neighbours' (for comparisons; traffic grows with N)");
  auto* tiles = cli.add_flag(
      "--tile-partitions,!--no-tile-partitions", tile_partitions,
      "Sort states into DDS partitions by tile, so far states stay off the wire (default; "
      "--no-tile-partitions: the content filter alone; docs/multihost.md)");
  cli.add_option("--startup-wait", startup_wait_s,
                 "After a mission, hold until every listed robot is discovered, or this long, s "
                 "(default: 10 + 0.3 per robot)");
  cli.add_option("--hold-state-interval", hold_state_interval_s,
                 "Before the team's start time, publish this agent's state at most this often, s "
                 "(nobody moves before it; 0: every period)")
      ->capture_default_str();
  cli.add_option("--rejoin-after", rejoin_after_s,
                 "With a mission and no pose for this long, join again as a new participant, s "
                 "(default: 15 + 0.5 per robot, secure 30 + 1 per robot; doubling per rejoin; 0: "
                 "never)");
  cli.add_option("--stats", stats_file, "Write loop statistics (JSON) here on exit");
  umbra::app::AddLogLevelFlag(cli, log_level);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (all_states && tiles->count() > 0 && tile_partitions) {
    std::cerr << "umbra-agent: --tile-partitions needs the neighbour filter, which --all-states "
                 "turns off\n";
    return 2;
  }
  umbra::app::ApplyLogLevel(log_level);
  spdlog::set_pattern("[%H:%M:%S.%e] [agent " + (id ? std::to_string(*id) : "?") + "] [%l] %v");
  umbra::transport::WatchStopSignals();
  try {
    umbra::agent::AgentOptions options;
    // Secure: the identity is the robot's certificate. Without --id, the
    // bundle's one robot identity names it; with --id, it must exist.
    if (const auto secure_dir = dds.SecureDir(); secure_dir && !id) {
      std::vector<int> robots;
      for (const auto& name : umbra::security::ListIdentities(*secure_dir)) {
        if (name.role == umbra::security::Role::kRobot) robots.push_back(name.robot_id);
      }
      if (robots.size() != 1) {
        spdlog::error("--secure {} holds {} robot identities: give --id", secure_dir->string(),
                      robots.size());
        return 2;
      }
      id = robots.front();
      spdlog::set_pattern("[%H:%M:%S.%e] [agent " + std::to_string(*id) + "] [%l] %v");
    }
    const umbra::security::IdentityName identity{umbra::security::Role::kRobot, id.value_or(0)};
    options.participant = id ? dds.Resolve("umbra-agent", identity)
                             : dds.Resolve("umbra-agent", {umbra::security::Role::kMonitor, 0});
    options.participant.liveliness_lease_s = lease_s;
    options.neighbour_filter = !all_states;
    options.tile_partitions = tile_partitions && !all_states;
    options.startup_wait_s = startup_wait_s;
    options.hold_state_interval_s = hold_state_interval_s;
    options.rejoin_after_s = rejoin_after_s;
    // Without --id, claim one. The claimer's participant goes before the
    // agent's is made (one participant per process); the agent keeps the claim.
    if (!id) {
      umbra::agent::IdClaimerOptions claim_options;
      claim_options.participant = options.participant;
      claim_options.participant.name = "umbra-agent-claim";
      claim_options.settle_s = claim_window_s;
      umbra::agent::IdClaimResult claim;
      {
        umbra::agent::IdClaimer claimer(claim_options);
        const umbra::transport::StopTarget cancel_on_signal([&claimer](int) { claimer.Cancel(); });
        claim = claimer.Claim();
      }
      if (claim.status == umbra::agent::IdClaimResult::Status::kCancelled) return 0;
      if (claim.status == umbra::agent::IdClaimResult::Status::kNoFreeId) {
        spdlog::error("{}", claim.message);
        return 2;
      }
      id = claim.id.value();
      options.claimant = claim.claimant;
      options.claim_stamp_ns = claim.stamp_ns;
      spdlog::set_pattern("[%H:%M:%S.%e] [agent " + std::to_string(*id) + "] [%l] %v");
      spdlog::info("{} on host {}", claim.message, HostName());
    }
    options.id = umbra::RobotId(*id);
    options.participant.name = "umbra-agent-" + std::to_string(*id);
    options.Validate();
    nlohmann::json stats;
    for (;;) {  // a new participant per rejoin (AgentApp::rejoin_requested)
      umbra::agent::AgentApp app(options);
      const umbra::transport::StopTarget stop_on_signal([&app](int) { app.Stop(); });
      app.Run();
      stats = app.stats().ToJson();
      if (!app.rejoin_requested()) break;
      ++options.rejoins;
    }
    stats["rejoins"] = options.rejoins;
    if (!stats_file.empty()) {
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      stats["cpu_s"] = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                       1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      stats["max_rss_kb"] = usage.ru_maxrss;
      std::ofstream(stats_file) << stats.dump(2) << '\n';
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
