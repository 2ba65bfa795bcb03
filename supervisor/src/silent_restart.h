// Restarts agents `umbra launch` started that are never heard from.
#pragma once

#include <functional>
#include <map>
#include <set>

#include "fleet_control.h"
#include "umbra/core/scenario.h"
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
  /// The robots whose agents the supervisor has heard at least once.
  using Heard = std::function<std::set<RobotId>()>;
  /// A monotonic clock, s.
  using Clock = std::function<double()>;

  /// `clock_s`: the ages' clock, a steady clock by default.
  SilentAgentRestarter(const Scenario& scenario, FleetControl& fleet, Heard heard,
                       report::CsvLog& events, double after_s, int max_restarts = 2,
                       Clock clock_s = {});

  /// Restarts the agents due. t_s (seconds since supervision started, 0
  /// before) is only the time written to events.csv; ages come from clock_s,
  /// counted from this object's construction.
  void OnTick(double t_s);

 private:
  FleetControl& fleet_;
  Heard heard_;
  Clock clock_s_;
  report::CsvLog& events_;
  double after_s_;
  int max_restarts_;
  std::set<RobotId> watched_;
  std::map<RobotId, int> restarts_;
  std::map<RobotId, double> started_s_;  ///< when each watched agent was last (re)started
  double epoch_s_ = 0.0;
};

}  // namespace umbra::supervisor
