// `--dashboard`: the supervisor's side of the live page. Turns each tick of
// the supervision loop into a frame, agents' changes into events, and the
// page's control requests into commands.
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "umbra/core/scenario.h"
#include "umbra/dashboard/server.h"
#include "umbra/supervisor/supervision.h"
#include "umbra/supervisor/team_monitor.h"

namespace umbra::supervisor {

class LiveDashboard {
 public:
  /// Starts the server and prints its URL (with the token) on stderr.
  /// `stop` is set by the page's "stop" action (the run ends as on Ctrl-C).
  /// Throws std::runtime_error when the address cannot be bound.
  /// Without `control` (a dashboard that only watches) the URL is printed
  /// without the token and every control request is refused (403).
  LiveDashboard(const dashboard::ServerOptions& options, TeamMonitor& monitor,
                std::atomic<bool>& stop, bool control = true);
  ~LiveDashboard();

  /// The mission the team now runs (kept and sent to every page).
  void OnMission(const Scenario& scenario, std::uint32_t version, double t_s);
  /// The mission the page published since the last call, validated as a
  /// YAML mission, with every robot starting where it was last seen.
  std::optional<Scenario> TakeMissionChange();
  /// One tick of the supervision loop.
  void OnFrame(const LiveFrame& frame);
  /// A line for the page's event list (faults, restarts).
  void OnEvent(double t_s, const std::string& text);
  /// A row of events.csv (`t,event,target,detail`), as the page's event.
  void OnEventRow(const std::string& csv_row);
  const dashboard::Server& server() const { return *server_; }

 private:
  dashboard::Reply OnControl(std::string_view verb, std::string_view body);
  dashboard::Reply OnCommand(const nlohmann::json& request);
  dashboard::Reply OnMissionEdit(const nlohmann::json& request);
  void NoteChanges(const LiveFrame& frame);
  void KeepHistory(double t_s, double h, double coverage_term, double exposure_term);

  TeamMonitor& monitor_;
  std::atomic<bool>& stop_;
  const bool control_;
  std::mutex mutex_;  ///< guards scenario_ (the server thread reads it)
  std::shared_ptr<const Scenario> scenario_;
  std::map<RobotId, Vec2> seen_at_;  ///< last frame's positions
  std::optional<Scenario> pending_mission_;
  std::map<RobotId, std::string> state_of_;   ///< last state shown per robot
  std::map<RobotId, std::string> writer_of_;  ///< to see restarts
  std::map<RobotId, int> restarts_;
  bool converged_shown_ = false;
  /// H and its terms over the run, for a page opened late: [t, H, coverage, exposure]
  /// rows, halved (every other row dropped) whenever it reaches kHistoryRows.
  std::vector<std::array<double, 4>> history_;
  double history_step_s_ = 0.1;
  double history_kept_at_s_ = -1.0;
  std::unique_ptr<dashboard::Server> server_;  ///< last: stopped first
};

}  // namespace umbra::supervisor
