#include "silent_restart.h"

#include <spdlog/spdlog.h>

namespace umbra::supervisor {

SilentAgentRestarter::SilentAgentRestarter(const Scenario& scenario, Fleet& fleet, TeamMonitor& monitor,
                                           report::CsvLog& events, double after_s, int max_restarts)
    : fleet_(fleet), monitor_(monitor), events_(events), after_s_(after_s), max_restarts_(max_restarts) {
  std::set<RobotId> faulted;
  for (const Fault& f : scenario.faults) faulted.insert(f.robot);
  for (const RobotSpec& r : scenario.robots) {
    if (!faulted.contains(r.id)) {
      watched_.insert(r.id);
      started_s_[r.id] = 0.0;
    }
  }
}

void SilentAgentRestarter::OnTick(double t_s) {
  if (watched_.empty()) return;
  const double now_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
  const std::map<RobotId, AgentRecord> heard = monitor_.Agents();
  for (auto it = watched_.begin(); it != watched_.end();) {
    const RobotId id = *it;
    if (heard.contains(id) || restarts_[id] >= max_restarts_) {
      it = watched_.erase(it);  // heard once: from now on faults and staleness are the monitor's
      continue;
    }
    if (now_s - started_s_[id] >= after_s_) {
      ++restarts_[id];
      started_s_[id] = now_s;
      spdlog::warn("agent {} not heard {:.0f} s after its start: restarting it ({} of {})", id.value(), after_s_,
                   restarts_[id], max_restarts_);
      events_.row() << t_s << ",restart_silent," << id.value() << ",not heard " << after_s_ << " s after start\n";
      events_.Flush();
      if (ChildProcess* stuck = fleet_.agent(id)) stuck->Terminate(std::chrono::seconds(1));
      fleet_.StartAgent(id);
    }
    ++it;
  }
}

}  // namespace umbra::supervisor
