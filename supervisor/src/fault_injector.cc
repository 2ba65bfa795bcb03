#include "fault_injector.h"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>

namespace umbra::supervisor {

FaultInjector::FaultInjector(const Scenario& scenario, FleetControl& fleet, SendLoss send_loss,
                             report::CsvLog& events, double hold_s)
    : faults_(scenario.faults),
      fleet_(fleet),
      send_loss_(std::move(send_loss)),
      events_(events),
      hold_s_(hold_s),
      outcomes_(scenario.faults.size()) {
  for (const RobotSpec& r : scenario.robots) running_.insert(r.id);
}

void FaultInjector::Log(double t_s, const std::string& event, const std::string& target,
                        const std::string& detail) {
  events_.row() << t_s << ',' << event << ',' << target << ',' << detail << '\n';
  events_.Flush();
}

void FaultInjector::Execute(const Fault& f, double t_s) {
  const std::string robot = f.robot.ToString();
  switch (f.kind) {
    case FaultKind::kKill:
      fleet_.SignalAgent(f.robot, SIGKILL);
      running_.erase(f.robot);
      break;
    case FaultKind::kRestart:
      fleet_.StartAgent(f.robot);
      running_.insert(f.robot);
      break;
    case FaultKind::kPause:
      fleet_.SignalAgent(f.robot, SIGSTOP);
      paused_.insert(f.robot);
      resumes_.emplace_back(t_s + f.for_s, f.robot);
      break;
    case FaultKind::kLoss:
      send_loss_(f.cmd_loss, f.pose_loss);
      break;
    case FaultKind::kKillSim:
      fleet_.SignalSim(SIGKILL);
      sim_running_ = false;
      break;
    case FaultKind::kRestartSim:
      fleet_.StartSim();
      sim_running_ = true;
      break;
  }
  spdlog::info("t {:.2f} s: fault {}", t_s, f.Describe());
  Log(t_s, "fault",
      f.kind == FaultKind::kLoss || f.kind == FaultKind::kKillSim ||
              f.kind == FaultKind::kRestartSim
          ? "sim"
          : robot,
      f.Describe());
}

void FaultInjector::OnTick(double t_s, bool team_converged) {
  while (next_ < faults_.size() && faults_[next_].at_s <= t_s) {
    Execute(faults_[next_], t_s);
    outcomes_[next_].executed_at_s = t_s;
    outcomes_[next_].settled_at_s =
        t_s + (faults_[next_].kind == FaultKind::kPause ? faults_[next_].for_s : 0.0);
    ++next_;
  }
  for (auto it = resumes_.begin(); it != resumes_.end();) {
    if (it->first > t_s) {
      ++it;
      continue;
    }
    fleet_.SignalAgent(it->second, SIGCONT);
    paused_.erase(it->second);
    Log(t_s, "resume", it->second.ToString(), "SIGCONT");
    it = resumes_.erase(it);
  }
  if (!team_converged) {
    streak_start_s_ = -1.0;
    return;
  }
  if (streak_start_s_ < 0) streak_start_s_ = t_s;
  if (t_s - streak_start_s_ < hold_s_) return;
  // Converged for hold_s after a fault's end: it recovered at the later of
  // the streak's start and its end (0 s if it never broke the streak).
  for (std::size_t i = 0; i < next_; ++i) {
    Outcome& o = outcomes_[i];
    if (o.recovered_at_s >= 0) continue;
    if (t_s - std::max(streak_start_s_, o.settled_at_s) < hold_s_) continue;
    o.recovered_at_s = std::max(streak_start_s_, o.settled_at_s);
    Log(t_s, "recovered", "team",
        faults_[i].Describe() + " after " + std::to_string(o.recovered_at_s - o.settled_at_s) +
            " s");
  }
}

std::size_t FaultInjector::expected_agents() const {
  std::size_t n = 0;
  for (RobotId id : running_) n += !paused_.contains(id);
  return n;
}

bool FaultInjector::done() const { return next_ == faults_.size() && resumes_.empty(); }

nlohmann::json FaultInjector::Report() const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    const Outcome& o = outcomes_[i];
    nlohmann::json entry = {
        {"at_s", f.at_s}, {"kind", ToString(f.kind)}, {"describe", f.Describe()}};
    entry["executed_at_s"] =
        o.executed_at_s >= 0 ? nlohmann::json(o.executed_at_s) : nlohmann::json(nullptr);
    if (o.recovered_at_s >= 0) {
      entry["recovered_at_s"] = o.recovered_at_s;
      entry["recovery_s"] = o.recovered_at_s - o.settled_at_s;
    } else {
      entry["recovered_at_s"] = nullptr;
      entry["recovery_s"] = nullptr;
    }
    out.push_back(entry);
  }
  return out;
}

}  // namespace umbra::supervisor
