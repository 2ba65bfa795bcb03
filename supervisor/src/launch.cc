// `umbra launch`: the whole distributed run on this host (verbs.h).
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include "deaf_rejoin.h"
#include "exit_watch.h"
#include "fault_injector.h"
#include "fleet.h"
#include "live_dashboard.h"
#include "run_summary.h"
#include "silent_restart.h"
#include "team_start.h"
#include "teardown_watchdog.h"
#include "umbra/core/team_timing.h"
#include "umbra/report/exit_codes.h"
#include "umbra/security/keystore.h"
#include "umbra/supervisor/child_process.h"
#include "umbra/supervisor/supervision.h"
#include "umbra/supervisor/verbs.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/dds_flags.h"
#include "umbra/transport/shm_cleanup.h"
#include "umbra/transport/stop_signals.h"

namespace umbra::supervisor {
namespace {

// "IP:PORT" of a Discovery Server, split; throws std::invalid_argument.
std::pair<std::string, int> SplitServer(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  int port = 0;
  if (colon == std::string::npos || colon == 0 ||
      std::sscanf(text.c_str() + colon + 1, "%d", &port) != 1 || port <= 0 || port > 65535) {
    throw std::invalid_argument(
        "--discovery-server must be IPV4:PORT (e.g. 10.0.0.1:11811), got '" + text + "'");
  }
  return {text.substr(0, colon), port};
}

// The agents' loop statistics (written by each agent on exit), per agent and overall.
nlohmann::json AggregateAgentStats(const std::filesystem::path& logs, const Scenario& scenario) {
  nlohmann::json per_agent = nlohmann::json::object();
  double worst_p99_ms = 0.0, sum_rate = 0.0, sum_cpu = 0.0, sum_rss = 0.0, sum_samples = 0.0;
  double sum_p50 = 0.0;
  std::uint64_t missed = 0;
  int count = 0;
  for (const RobotSpec& robot : scenario.robots) {
    std::ifstream in(logs / ("agent-" + robot.id.ToString() + ".stats.json"));
    if (!in) continue;
    nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_discarded()) continue;
    per_agent[robot.id.ToString()] = s;
    ++count;
    sum_rate += s.value("rate_hz", 0.0);
    sum_p50 += s.value("latency_p50_ms", 0.0);
    worst_p99_ms = std::max(worst_p99_ms, s.value("latency_p99_ms", 0.0));
    missed += s.value("missed_periods", 0);
    sum_cpu += s.value("cpu_s", 0.0);
    sum_rss += s.value("max_rss_kb", 0.0);
    sum_samples += s.value("samples_per_s", 0.0);
  }
  if (count == 0) return {{"agents_reporting", 0}};
  return {{"agents_reporting", count},
          {"mean_rate_hz", sum_rate / count},
          {"mean_latency_p50_ms", sum_p50 / count},
          {"worst_latency_p99_ms", worst_p99_ms},
          {"missed_periods", missed},
          {"mean_cpu_s", sum_cpu / count},
          {"mean_max_rss_kb", sum_rss / count},
          {"mean_samples_per_s", sum_samples / count},
          {"per_agent", per_agent}};
}

void CheckHosts(const std::vector<std::string>& hosts) {
  for (const std::string& host : hosts) {
    if (!std::filesystem::exists("/run/netns/" + host)) {
      throw std::invalid_argument("--hosts: no network namespace '" + host + "' (/run/netns/" +
                                  host + "; create it with `ip netns add`)");
    }
  }
}

// Before any participant of this process exists: Fast DDS turns every
// simple-discovery participant of this process and of the children (who
// inherit the variable) into a client of server 0.
void UseDiscoveryServer(const LaunchOptions& o, Fleet& fleet) {
  if (o.discovery_server.empty()) return;
  const auto [address, port] = SplitServer(o.discovery_server);
  setenv("ROS_DISCOVERY_SERVER", o.discovery_server.c_str(), 1);
  if (o.start_discovery_server) fleet.StartDiscoveryServer(address, port);
}

// A secure launch issues nothing: every identity the team needs must exist
// and stay valid for the whole run (max_time_s and 10 minutes to start).
void CheckSecureTeam(const LaunchOptions& o, const Scenario& scenario,
                     const std::filesystem::path& dir) {
  if (!o.discovery_server.empty()) {
    throw std::invalid_argument(
        "--secure with --discovery-server: Fast DDS 2.9 cannot secure a Discovery Server "
        "(it needs Fast DDS >= 2.10); use simple discovery (docs/security.md)");
  }
  std::vector<security::IdentityName> needed{kSupervisorIdentity, {security::Role::kBridge, 0}};
  for (const RobotSpec& robot : scenario.robots)
    needed.push_back({security::Role::kRobot, robot.id.value()});
  std::string problems;
  for (const security::IdentityName& name : needed) {
    for (const auto& p :
         security::CheckIdentity(dir, name, scenario.controller.max_time_s + 600.0)) {
      problems += "\n  " + name.ToString() + ": " + p.file.string() + ": " + p.what;
    }
  }
  if (!problems.empty()) {
    throw std::invalid_argument("--secure " + dir.string() +
                                " cannot run this mission (umbra keys issue " + dir.string() +
                                " ...):" + problems);
  }
}

}  // namespace

int RunLaunch(const LaunchOptions& o) {
  TeardownWatchdog watchdog;  // destroyed last: after every DDS entity
  const Scenario scenario = LoadScenario(o.scenario);
  CheckHosts(o.hosts);
  const std::optional<dashboard::ServerOptions> dashboard_options =
      o.dashboard.empty() ? std::nullopt
                          : std::optional(dashboard::ParseDashboardFlag(o.dashboard));
  const std::filesystem::path out = o.out.empty() ? "runs/" + scenario.name : o.out;
  report::RunDirectory run(out);
  const std::filesystem::path logs = out / "logs";
  std::filesystem::create_directories(logs);
  std::filesystem::remove(logs / "sim-state.json");
  std::filesystem::remove(logs / "sim-events.csv");
  report::CsvLog events(out / "events.csv", "t,event,target,detail");
  std::atomic<bool> stop{false};
  const transport::StopTarget stop_on_signal([&stop](int) { stop = true; });
  // Killed runs leave Fast DDS segments in /dev/shm; clear the dead ones first.
  const transport::ShmCleanReport cleaned = transport::CleanZombieShmFiles();
  if (cleaned.segments_removed + cleaned.ports_removed > 0) {
    spdlog::info("removed {} dead shared-memory segments and {} ports", cleaned.segments_removed,
                 cleaned.ports_removed);
  }
  const transport::ParticipantOptions participant =
      o.dds.Resolve("umbra-supervisor", kSupervisorIdentity);
  if (participant.secure_dir) CheckSecureTeam(o, scenario, *participant.secure_dir);
  const bool tile_partitions = o.tile_partitions && !o.all_states;
  Fleet fleet({participant, logs, o.lease_s, o.child_log_level, o.hosts, o.all_states,
               tile_partitions,
               o.bridge == "ros2" ? std::filesystem::path(o.scenario) : std::filesystem::path(),
               o.agent_nice});
  UseDiscoveryServer(o, fleet);
  TeamMonitor monitor(participant);
  std::unique_ptr<LiveDashboard> live;
  if (dashboard_options) {
    live = std::make_unique<LiveDashboard>(*dashboard_options, monitor, stop);
    events.OnRows(
        [&live](const std::string& row) { live->OnEventRow(row); });  // faults, restarts, exits
  }
  const auto holding = static_cast<std::uint32_t>(std::time(nullptr));
  HoldTeam(monitor, scenario, holding);
  fleet.StartSim();
  for (const RobotSpec& robot : scenario.robots) fleet.StartAgent(robot.id);
  FaultInjector faults(
      scenario, fleet,
      [&monitor](double cmd_loss, double pose_loss) {
        monitor.SendLoss(cmd_loss, pose_loss, std::chrono::seconds(1));
      },
      events, o.hold_s);
  // Secure discovery does a handshake per pair: restarting an agent that is
  // still handshaking adds a participant to the storm.
  const double silent_default_s =
      (participant.secure_dir ? TeamTiming::kSilentRestartSecure : TeamTiming::kSilentRestart)
          .For(scenario.robots.size());
  const auto heard = [&monitor] {
    std::set<RobotId> ids;
    for (const auto& [id, record] : monitor.Agents()) ids.insert(id);
    return ids;
  };
  SilentAgentRestarter silent(scenario, fleet, heard, events,
                              o.restart_silent_after_s.value_or(silent_default_s));
  DeafMonitorRejoiner deaf(
      {[&monitor] { return monitor.LastHeardS(); }, [&monitor] { return monitor.NowS(); },
       [&monitor] { monitor.Rejoin(); }},
      events,
      o.rejoin_deaf_after_s.value_or((participant.secure_dir ? TeamTiming::kMonitorDeafRejoinSecure
                                                             : TeamTiming::kMonitorDeafRejoin)
                                         .For(scenario.robots.size())));
  TeamStartOptions start_options;
  start_options.delay_s = o.start_delay_s;
  start_options.on_tick = [&silent, &deaf] {
    silent.OnTick(0.0);
    deaf.OnTick(0.0);
  };
  const TeamStart start = StartTogether(scenario, monitor, holding, start_options, stop);
  SupervisionOptions options;
  options.hold_s = o.hold_s;
  options.max_time_s = scenario.controller.max_time_s;
  options.progress = !o.quiet && ::isatty(STDERR_FILENO);
  options.exact_expected = true;
  options.expected_now = [&] { return faults.expected_agents(); };
  options.may_finish = [&] { return faults.done(); };
  if (live) {
    options.on_frame = [&live](const LiveFrame& frame) { live->OnFrame(frame); };
    options.on_mission = [&live](const Scenario& s, std::uint32_t version, double t_s) {
      live->OnMission(s, version, t_s);
    };
    options.next_mission = [&live]() -> std::optional<MissionChange> {
      if (auto change = live->TakeMissionChange()) return MissionChange{std::move(*change)};
      return std::nullopt;
    };
  }
  SupervisionResult initial;
  run.WriteSummary(RunSummary(scenario, "launch", initial, fleet.AgentPids()));
  ExitWatch exits;
  std::string stopped_because;
  const double supervised_since_unix_s = 1e-9 * static_cast<double>(transport::NowNs());
  const SupervisionResult result =
      Supervise(scenario, start.version, monitor, &run, options, stop, [&](const Tick& tick) {
        if (auto why = exits.Poll(fleet, faults, tick.t_s, events);
            why && stopped_because.empty()) {
          stopped_because = *why;
          stop = true;
        }
        silent.OnTick(tick.t_s);
        deaf.OnTick(tick.t_s);
        faults.OnTick(tick.t_s, tick.team_converged);
      });
  const std::int64_t finished_ns = transport::NowNs();
  if (!stopped_because.empty())
    exits.Settle(fleet, faults, result.time_s, events, std::chrono::seconds(5));
  fleet.StopAll(monitor);
  report::RunSummary summary = RunSummary(scenario, "launch", result, fleet.AgentPids());
  // Wall-clock bounds of the run proper, to cut traffic counters to it.
  summary.launch = {{"started_unix_s", 1e-9 * static_cast<double>(start.start_ns)},
                    {"finished_unix_s", 1e-9 * static_cast<double>(finished_ns)},
                    {"domain", participant.domain_id},
                    {"hosts", o.hosts},
                    {"agent_nice", o.agent_nice},
                    {"discovery_server", o.discovery_server},
                    {"neighbour_filter", !o.all_states},
                    {"tile_partitions", tile_partitions},
                    {"sim_pid", fleet.sim()->pid()},
                    {"faults", faults.Report()},
                    {"runtime", AggregateAgentStats(logs, scenario)}};
  if (!stopped_because.empty()) summary.launch["stopped_because"] = stopped_because;
  AddBridgeSeparations(logs, supervised_since_unix_s, events, summary);
  WriteRunOutputs(run, scenario, result, summary);
  const bool singular = ReportSingular("launch", result);
  const std::string outcome = result.converged           ? "converged"
                              : singular                 ? "singular"
                              : !stopped_because.empty() ? "stopped: " + stopped_because + ";"
                              : result.interrupted       ? "interrupted"
                                                         : "not converged";
  std::printf("%s: %s after %.1f s, H %.10g -> %.10g; wrote %s\n", scenario.name.c_str(),
              outcome.c_str(), result.time_s, result.h_initial, result.h_final, out.c_str());
  return watchdog.Arm(RunExitCode(result), std::chrono::seconds(20));
}

}  // namespace umbra::supervisor
