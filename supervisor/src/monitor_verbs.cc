// `umbra supervise`, `umbra status` and `umbra stop`: verbs for teams started elsewhere.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

#include "live_dashboard.h"
#include "run_summary.h"
#include "scenario_watch.h"
#include "team_start.h"
#include "teardown_watchdog.h"
#include "umbra/report/exit_codes.h"
#include "umbra/supervisor/supervision.h"
#include "umbra/supervisor/verbs.h"
#include "umbra/transport/dds_flags.h"
#include "umbra/transport/stop_signals.h"

namespace umbra::supervisor {

int RunSupervise(const SuperviseOptions& o) {
  TeardownWatchdog watchdog;  // destroyed last: after every DDS entity
  const Scenario scenario = LoadScenario(o.scenario);
  std::optional<ScenarioWatch> watch;  // from here: an edit during the start-up is taken too
  if (o.watch) watch.emplace(o.scenario);
  const std::optional<dashboard::ServerOptions> dashboard_options =
      o.dashboard.empty() ? std::nullopt
                          : std::optional(dashboard::ParseDashboardFlag(o.dashboard));
  std::unique_ptr<report::RunDirectory> run;
  if (!o.out.empty()) run = std::make_unique<report::RunDirectory>(o.out);
  std::atomic<bool> stop{false};
  const transport::StopTarget stop_on_signal([&stop](int) { stop = true; });
  TeamMonitor monitor(o.dds.Resolve("umbra-supervisor", kSupervisorIdentity));
  std::unique_ptr<LiveDashboard> live;
  if (dashboard_options) live = std::make_unique<LiveDashboard>(*dashboard_options, monitor, stop);
  // Like `umbra launch`: hold the team until it is heard, then start it at one instant.
  const auto holding = static_cast<std::uint32_t>(std::time(nullptr));
  HoldTeam(monitor, scenario, holding);
  TeamStartOptions start_options;
  start_options.expected = o.expect;
  start_options.delay_s = o.start_delay_s;
  const std::uint32_t start_version =
      StartTogether(scenario, monitor, holding, start_options, stop).version;
  SupervisionOptions options;
  options.hold_s = o.hold_s;
  options.max_time_s = scenario.controller.max_time_s;
  options.expected_agents = o.expect;
  options.progress = !o.quiet && ::isatty(STDERR_FILENO);
  options.label = "supervise";
  if (live) {
    options.on_frame = [&live](const LiveFrame& frame) { live->OnFrame(frame); };
  }
  Scenario current = scenario;
  options.on_mission = [&](const Scenario& s, std::uint32_t version, double t_s) {
    current = s;
    if (live) live->OnMission(s, version, t_s);
    if (version != start_version)
      std::fprintf(stderr, "\nmission version %u from t = %.1f s\n", version, t_s);
  };
  options.next_mission = [&]() -> std::optional<MissionChange> {
    std::optional<Scenario> change = live ? live->TakeMissionChange() : std::nullopt;
    if (!change && watch) change = watch->Poll(current, monitor.LatestPoses());
    if (change) return MissionChange{std::move(*change)};
    return std::nullopt;
  };
  const SupervisionResult result =
      Supervise(scenario, start_version, monitor, run.get(), options, stop, {});
  const report::RunSummary summary = RunSummary(scenario, "supervise", result, {});
  if (run) WriteRunOutputs(*run, scenario, result, summary);
  const bool singular = ReportSingular("supervise", result);
  std::printf("%s: %s after %.1f s with %zu agents, H %.10g\n", scenario.name.c_str(),
              result.converged ? "converged"
              : singular       ? "singular"
                               : "not converged",
              result.time_s, result.agents.size(), result.h_final);
  return watchdog.Arm(RunExitCode(result), std::chrono::seconds(20));
}

namespace {

void PrintTable(const TeamMonitor& monitor) {
  const double now_s = monitor.NowS();
  std::printf("%6s %10s %10s %10s %10s %6s %12s\n", "id", "x", "y", "|d| m", "converged", "alive",
              "last heard");
  for (const auto& [id, r] : monitor.Agents()) {
    std::printf("%6d %10.4f %10.4f %10.2e %10s %6s %10.1f s\n", id.value(), r.position.x(),
                r.position.y(), r.direction_m, r.converged ? "yes" : "no", r.alive ? "yes" : "no",
                now_s - r.heard_s);
  }
  std::fflush(stdout);
}

}  // namespace

int RunStatus(const StatusOptions& o) {
  TeardownWatchdog watchdog;
  std::atomic<bool> stop{false};
  const transport::StopTarget stop_on_signal([&stop](int) { stop = true; });
  TeamMonitor monitor(o.dds.Resolve("umbra-status", {security::Role::kMonitor, 0}),
                      TeamMonitor::Access::kReadOnly);
  const bool live = !o.once && ::isatty(STDOUT_FILENO);
  auto next = std::chrono::steady_clock::now();
  do {
    next += std::chrono::milliseconds(static_cast<int>(1000 * (o.once ? o.window_s : 1.0)));
    while (!stop && std::chrono::steady_clock::now() < next) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // display refresh, not sync
    }
    if (live) std::printf("\033[H\033[2J");
    PrintTable(monitor);
  } while (!o.once && !stop);
  return watchdog.Arm(monitor.Agents().empty() ? report::kNotConverged : report::kConverged,
                      std::chrono::seconds(20));
}

// `umbra dashboard`: the live page of whatever team runs on the domain, for
// as long as this runs (Ctrl-C ends it). It follows new mission versions.
int RunDashboard(const DashboardOptions& o) {
  TeardownWatchdog watchdog;
  const dashboard::ServerOptions server = dashboard::ParseDashboardFlag(o.listen);
  std::atomic<bool> stop{false};
  const transport::StopTarget stop_on_signal([&stop](int) { stop = true; });
  const transport::ParticipantOptions participant =
      o.dds.Resolve("umbra-dashboard", {security::Role::kMonitor, 0});
  TeamMonitor monitor(participant, TeamMonitor::Access::kReadOnly);
  LiveDashboard live(server, monitor, stop, /*control=*/false);
  std::fprintf(stderr, "watching domain %d; waiting for a mission\n", participant.domain_id);
  std::optional<std::pair<Scenario, std::uint32_t>> mission;
  while (!stop && !(mission = monitor.LatestMission())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // polling a reader, until Ctrl-C
  }
  if (!mission) return watchdog.Arm(report::kConverged, std::chrono::seconds(20));
  std::uint32_t version = mission->second;
  SupervisionOptions options;
  options.hold_s = std::numeric_limits<double>::infinity();
  options.max_time_s = std::numeric_limits<double>::infinity();
  options.label = "dashboard";
  options.on_frame = [&live](const LiveFrame& frame) { live.OnFrame(frame); };
  options.on_mission = [&](const Scenario& s, std::uint32_t v, double t_s) {
    version = v;
    live.OnMission(s, v, t_s);
  };
  options.next_mission = [&]() -> std::optional<MissionChange> {
    auto latest = monitor.LatestMission();
    if (!latest || latest->second <= version) return std::nullopt;
    return MissionChange{std::move(latest->first), latest->second};
  };
  Supervise(mission->first, mission->second, monitor, nullptr, options, stop, {});
  return watchdog.Arm(report::kConverged, std::chrono::seconds(20));
}

int RunStop(const StopOptions& o) {
  TeardownWatchdog watchdog;
  TeamMonitor monitor(o.dds.Resolve("umbra-stop", kSupervisorIdentity));
  const auto wait = std::chrono::milliseconds(static_cast<int>(1000 * o.wait_s));
  if (!monitor.WaitForCommandReaders(1, wait)) {
    std::fprintf(stderr, "umbra stop: no agent or bridge answered within %.1f s\n", o.wait_s);
    return watchdog.Arm(report::kNotConverged, std::chrono::seconds(20));
  }
  // Every agent and bridge matches this writer once its participant has
  // discovered this one, over the next seconds: send for the whole window.
  const std::size_t readers = monitor.SendCommandFor(transport::CommandKind::kShutdown, o.target,
                                                     wait, std::chrono::milliseconds(250));
  std::printf("shutdown sent%s to the %zu agents and bridges matched\n",
              o.target ? (" for robot " + std::to_string(o.target)).c_str() : "", readers);
  return watchdog.Arm(report::kConverged, std::chrono::seconds(20));
}

}  // namespace umbra::supervisor
