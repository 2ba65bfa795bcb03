// Rejoins `umbra launch`'s monitor to the domain when it hears nothing.
#pragma once

#include <functional>
#include <optional>

#include "umbra/report/run_directory.h"

namespace umbra::supervisor {

/// A launcher that has heard no pose and no state for `after_s` leaves the
/// domain and joins again as a new participant; after each rejoin the wait
/// doubles, at most `max_rejoins` times. Seen with 100 agents on 2 cores: the
/// Discovery Server dropped the launcher's participant 31 s into a run
/// (its lease ran out while the server starved) and never relayed its
/// endpoints again; the launcher heard nothing, its shutdown went unheard,
/// and the run went on to max_time_s (docs/benchmarks.md). The bridge
/// publishes every robot's pose at its pose rate, so a silence of seconds
/// is deafness, not a quiet team.
class DeafMonitorRejoiner {
 public:
  struct Hooks {
    /// When the monitor last heard anything (its clock), nullopt: never.
    std::function<std::optional<double>()> last_heard_s;
    /// The monitor's clock, s.
    std::function<double()> now_s;
    /// Leave and join again (TeamMonitor::Rejoin).
    std::function<void()> rejoin;
  };

  /// Preconditions: after_s > 0, max_rejoins >= 0, every hook set. The
  /// silence is counted from construction until something is heard.
  DeafMonitorRejoiner(Hooks hooks, report::CsvLog& events, double after_s, int max_rejoins = 3);

  /// Rejoins if due; returns whether it did. t_s (seconds since supervision
  /// started, 0 before) is only the time written to events.csv.
  bool OnTick(double t_s);

  int rejoins() const { return rejoins_; }

 private:
  Hooks hooks_;
  report::CsvLog& events_;
  double after_s_;
  int max_rejoins_;
  int rejoins_ = 0;
  double deaf_since_s_;  ///< the later of the last rejoin and construction
};

}  // namespace umbra::supervisor
