// Restarts agents `umbra launch` started that are never heard from.
#pragma once

#include <chrono>
#include <map>
#include <set>

#include "fleet.h"
#include "umbra/report/run_directory.h"

namespace umbra::supervisor {

/// An agent whose state the supervisor has not heard `after_s` after the
/// launch is restarted (a new process, a new participant), at most
/// `max_restarts` times. Seen with 100 agents on 2 cores and a Discovery
/// Server: 7 agents created their participants, then never discovered
/// anything. Robots named in the fault schedule are left alone (a pause or
/// a kill silences them on purpose).
class SilentAgentRestarter {
 public:
  SilentAgentRestarter(const Scenario& scenario, Fleet& fleet, TeamMonitor& monitor, report::CsvLog& events,
                       double after_s, int max_restarts = 2);

  /// Restarts the agents due. t_s (seconds since supervision started, 0
  /// before) is only the time written to events.csv; ages come from a
  /// monotonic clock started with this object.
  void OnTick(double t_s);

 private:
  Fleet& fleet_;
  TeamMonitor& monitor_;
  report::CsvLog& events_;
  double after_s_;
  int max_restarts_;
  std::set<RobotId> watched_;
  std::map<RobotId, int> restarts_;
  std::map<RobotId, double> started_s_;  ///< when each watched agent was last (re)started
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
};

}  // namespace umbra::supervisor
