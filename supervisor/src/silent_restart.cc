#include "silent_restart.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <utility>

namespace umbra::supervisor {

namespace {

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SilentAgentRestarter::SilentAgentRestarter(const Scenario& scenario, FleetControl& fleet,
                                           Heard heard, report::CsvLog& events, double after_s,
                                           int max_restarts, Clock clock_s)
    : fleet_(fleet),
      heard_(std::move(heard)),
      clock_s_(clock_s ? std::move(clock_s) : Clock(SteadySeconds)),
      events_(events),
      after_s_(after_s),
      max_restarts_(max_restarts),
      epoch_s_(clock_s_()) {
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
  const double now_s = clock_s_() - epoch_s_;
  const std::set<RobotId> heard = heard_();
  for (auto it = watched_.begin(); it != watched_.end();) {
    const RobotId id = *it;
    if (heard.contains(id) || restarts_[id] >= max_restarts_) {
      it = watched_.erase(it);  // heard once: from now on faults and staleness are the monitor's
      continue;
    }
    if (now_s - started_s_[id] >= after_s_) {
      ++restarts_[id];
      started_s_[id] = now_s;
      spdlog::warn("agent {} not heard {:.0f} s after its start: restarting it ({} of {})",
                   id.value(), after_s_, restarts_[id], max_restarts_);
      events_.row() << t_s << ",restart_silent," << id.value() << ",not heard " << after_s_
                    << " s after start\n";
      events_.Flush();
      fleet_.TerminateAgent(id, std::chrono::seconds(1));
      fleet_.StartAgent(id);
    }
    ++it;
  }
}

}  // namespace umbra::supervisor
