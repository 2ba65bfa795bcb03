// The launcher's children that exit while the run still needs them (not by a
// fault of the schedule): reported at once, with the reason their log gives
// (an `umbra stop` from another terminal, a crash), and the run stops when it
// cannot go on.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "fault_injector.h"
#include "fleet.h"
#include "umbra/report/run_directory.h"

namespace umbra::supervisor {

/// The last "shutdown requested by ..." line of a child's log, from
/// "shutdown" on; empty when there is none.
std::string ShutdownReason(const std::filesystem::path& log_file);

class ExitWatch {
 public:
  /// Polls the bridge and the agents; logs and records (events.csv: t,exited,
  /// target,detail) each exit the schedule did not cause, once. Returns why
  /// the run cannot go on (the bridge exited, or every agent the schedule
  /// runs did), else nullopt.
  std::optional<std::string> Poll(Fleet& fleet, const FaultInjector& faults, double t_s,
                                  report::CsvLog& events);

  /// After Poll gave a reason: the others exit too, moments apart (a
  /// shutdown reaches each at its own time). Polls until every child has
  /// exited or `grace` passes, so that each exit is reported.
  void Settle(Fleet& fleet, const FaultInjector& faults, double t_s, report::CsvLog& events,
              std::chrono::milliseconds grace);

 private:
  std::string Report(ChildProcess& child, int status, const std::string& name, double t_s,
                     report::CsvLog& events);

  std::set<pid_t> reported_;
};

}  // namespace umbra::supervisor
