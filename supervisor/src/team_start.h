// Starting a team at one instant, however long discovery takes (`umbra
// launch` and `umbra supervise`).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

#include "umbra/core/scenario.h"
#include "umbra/supervisor/team_monitor.h"

namespace umbra::supervisor {

struct TeamStartOptions {
  /// Agents (and poses) to wait for, of the scenario's robots; 0: every robot.
  std::size_t expected = 0;
  /// Start anyway, with a warning, after this long, s (default: 60 s plus
  /// 0.5 s per robot).
  std::optional<double> deadline_s;
  /// The team starts this long after it was heard, s: time for the start to
  /// reach every agent (default: 1 s plus 0.02 s per robot).
  std::optional<double> delay_s;
  /// Runs at every poll (the launcher restarts silent agents there).
  std::function<void()> on_tick;
};

/// The mission version to run and when the team starts, ns since the epoch.
struct TeamStart {
  std::uint32_t version = 0;
  std::int64_t start_ns = 0;
};

/// Publishes `scenario` as mission `version` starting an hour ahead: agents
/// take it, report on it and hold.
void HoldTeam(TeamMonitor& monitor, const Scenario& scenario, std::uint32_t version);

/// Waits until the expected agents are heard on the held mission `holding`
/// and the monitor has recorded their robots' poses (under packet loss it can
/// match the bridge's writers seconds late), or `deadline_s` passes, then
/// publishes the same mission and version again starting `delay_s` later.
/// (A 100-robot team whose agents each started when their own discovery
/// finished took another path than `umbra simulate` and ended in another
/// optimum. A new version instead made every agent hear the whole team
/// again, which took one agent past the start.)
TeamStart StartTogether(const Scenario& scenario, TeamMonitor& monitor, std::uint32_t holding,
                        const TeamStartOptions& options, const std::atomic<bool>& stop);

}  // namespace umbra::supervisor
