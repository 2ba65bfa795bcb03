// Executes a scenario's fault schedule during `umbra launch` and measures how
// long the team takes to converge again after each fault.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "fleet_control.h"
#include "umbra/core/fault_schedule.h"
#include "umbra/core/scenario.h"
#include "umbra/report/run_directory.h"

namespace umbra::supervisor {

class FaultInjector {
 public:
  /// Sets the bridge's loss probabilities (cmd_loss, pose_loss) over DDS.
  using SendLoss = std::function<void(double, double)>;

  /// `events` receives one row per fault and per recovery: t,event,target,detail.
  /// A fault counts as recovered once the team has stayed converged for hold_s.
  FaultInjector(const Scenario& scenario, FleetControl& fleet, SendLoss send_loss,
                report::CsvLog& events, double hold_s);

  /// Executes the faults due at t_s and records recoveries.
  void OnTick(double t_s, bool team_converged);
  /// Agents that should be live now: started, not killed, not paused.
  std::size_t expected_agents() const;
  /// Whether the schedule has this robot's agent running now (started, not
  /// killed; a paused agent still runs).
  bool agent_should_run(RobotId id) const { return running_.contains(id); }
  /// Whether the schedule has the bridge running now (not between kill_sim
  /// and restart_sim).
  bool sim_should_run() const { return sim_running_; }
  /// True once every fault ran and every pause ended.
  bool done() const;
  /// [{at_s, kind, target, executed_at_s, recovered_at_s, recovery_s}]
  nlohmann::json Report() const;

 private:
  void Execute(const Fault& fault, double t_s);
  void Log(double t_s, const std::string& event, const std::string& target,
           const std::string& detail);

  std::vector<Fault> faults_;
  FleetControl& fleet_;
  SendLoss send_loss_;
  report::CsvLog& events_;
  double hold_s_;
  double streak_start_s_ = -1.0;  ///< start of the current converged streak
  std::size_t next_ = 0;
  std::set<RobotId> running_;
  std::vector<std::pair<double, RobotId>> resumes_;  ///< pending SIGCONTs
  std::set<RobotId> paused_;
  bool sim_running_ = true;
  struct Outcome {
    double executed_at_s = -1.0;
    double settled_at_s = -1.0;  ///< when the fault's effect ends (pause: SIGCONT)
    double recovered_at_s = -1.0;
  };
  std::vector<Outcome> outcomes_;
};

}  // namespace umbra::supervisor
