#include "exit_watch.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <thread>

namespace umbra::supervisor {

std::string ShutdownReason(const std::filesystem::path& log_file) {
  std::ifstream in(log_file);
  std::string line, reason;
  while (std::getline(in, line)) {
    if (const std::size_t at = line.find("shutdown requested by"); at != std::string::npos)
      reason = line.substr(at);
  }
  return reason;
}

std::string ExitWatch::Report(ChildProcess& child, int status, const std::string& name, double t_s,
                              report::CsvLog& events) {
  const std::string reason = ShutdownReason(child.log_file());
  std::string what = name + " (pid " + std::to_string(child.pid()) + ") exited with status " +
                     std::to_string(status);
  if (!reason.empty()) what += " after a " + reason + " (not this launcher)";
  what += "; log " + child.log_file().string();
  spdlog::error("t {:.1f} s: {}", t_s, what);
  std::string detail =
      "status " + std::to_string(status) + (reason.empty() ? "" : " after a " + reason);
  std::replace(detail.begin(), detail.end(), ',', ';');  // one CSV cell
  events.row() << t_s << ",exited," << name << ',' << detail << '\n';
  events.Flush();
  reported_.insert(child.pid());
  return what;
}

std::optional<std::string> ExitWatch::Poll(Fleet& fleet, const FaultInjector& faults, double t_s,
                                           report::CsvLog& events) {
  std::optional<std::string> stop;
  if (ChildProcess* sim = fleet.sim();
      sim && faults.sim_should_run() && !reported_.contains(sim->pid())) {
    if (const std::optional<int> status = sim->Poll()) {
      stop = "the bridge " + Report(*sim, *status, fleet.bridge_name(), t_s, events);
    }
  }
  std::size_t should_run = 0, gone = 0;
  std::string last;
  for (const auto& [id, agent] : fleet.agents()) {
    if (!faults.agent_should_run(id)) continue;
    ++should_run;
    const std::optional<int> status = agent->Poll();
    if (!status) continue;
    ++gone;
    if (!reported_.contains(agent->pid()))
      last = Report(*agent, *status, "agent-" + id.ToString(), t_s, events);
  }
  if (!stop && should_run > 0 && gone == should_run) {
    stop = "every agent exited (" + std::to_string(gone) + ")" +
           (last.empty() ? "" : "; the last: " + last);
  }
  return stop;
}

void ExitWatch::Settle(Fleet& fleet, const FaultInjector& faults, double t_s,
                       report::CsvLog& events, std::chrono::milliseconds grace) {
  const auto deadline = std::chrono::steady_clock::now() + grace;
  const auto all_exited = [&] {
    bool exited = !fleet.sim() || !faults.sim_should_run() || fleet.sim()->Poll().has_value();
    for (const auto& [id, agent] : fleet.agents()) exited = exited && agent->Poll().has_value();
    return exited;
  };
  while (!all_exited() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // waitpid has no timeout
  }
  Poll(fleet, faults, t_s, events);
}

}  // namespace umbra::supervisor
