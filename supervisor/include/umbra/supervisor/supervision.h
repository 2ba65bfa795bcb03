// The supervisor's loop, shared by `umbra launch` and `umbra supervise`:
// record, evaluate H, show progress, detect convergence.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "umbra/core/objective.h"
#include "umbra/core/scenario.h"
#include "umbra/report/run_directory.h"
#include "umbra/report/svg_figure.h"
#include "umbra/supervisor/team_monitor.h"

namespace umbra::supervisor {

/// What the loop knows at one tick, for a live view (the dashboard). Valid
/// only during the call.
struct LiveFrame {
  double t_s = 0.0;      ///< since the start of supervision
  double now_s = 0.0;    ///< monitor clock, as AgentRecord::heard_s
  double stale_s = 0.0;  ///< SupervisionOptions::stale_s
  std::uint32_t mission_version = 0;
  std::size_t live = 0;
  std::size_t expected = 0;
  bool team_converged = false;
  const std::map<RobotId, AgentRecord>* agents = nullptr;
  const std::map<RobotId, Vec2>* poses = nullptr;
  /// The robots H is evaluated at, in the order of evaluation->agents.
  std::vector<RobotId> team;
  const Evaluation* evaluation = nullptr;  ///< null before any position
};

/// A mission the team takes during a run.
struct MissionChange {
  Scenario scenario;
  /// 0: a change made here, published as the next version; else the version
  /// already published by someone else (a watching dashboard).
  std::uint32_t heard_version = 0;
};

struct SupervisionOptions {
  /// Every live agent must report converged for this long, s.
  double hold_s = 2.0;
  /// Give up after this long, s (the scenario's controller.max_time_s by default).
  double max_time_s = 300.0;
  /// How often H is evaluated, rows flushed and progress shown, s.
  double tick_s = 0.1;
  /// An agent silent for longer than this is not counted as live, s.
  double stale_s = 1.5;
  /// Live agents required (0: every robot of the mission).
  std::size_t expected_agents = 0;
  bool progress = false;         ///< live progress line on stderr
  std::string label = "launch";  ///< progress line prefix
  /// When set, overrides expected_agents at every tick (a fault schedule
  /// changes how many agents should be live).
  std::function<std::size_t()> expected_now;
  /// Converged needs exactly the expected number of live agents (launch knows
  /// its team; an agent that just died still looks live for a lease).
  bool exact_expected = false;
  /// When set, the run may end on convergence only while this returns true
  /// (faults still to come keep it going).
  std::function<bool()> may_finish;
  /// When set, runs every tick with what the loop knows (after on_tick's data
  /// is computed, before on_tick).
  std::function<void(const LiveFrame&)> on_frame;
  /// When set, polled every tick: a new mission (already validated, its
  /// robots' starts where they are now) that the team takes from here. The
  /// loop records it (missions/), and from then on judges H and convergence
  /// by it; it publishes it as the next version unless it was heard.
  std::function<std::optional<MissionChange>()> next_mission;
  /// When set, runs for every mission version published (the first included).
  std::function<void(const Scenario&, std::uint32_t version, double t_s)> on_mission;
};

/// What the loop passes to its per-tick hook.
struct Tick {
  double t_s = 0.0;             ///< since the start of supervision
  bool team_converged = false;  ///< at this instant (before any hold)
};

struct SupervisionResult {
  bool converged = false;
  bool interrupted = false;
  double time_s = 0.0;
  /// Seconds from the monitor's creation (the supervisor's start) to t = 0 of
  /// the run's files: discovery and the start-up hold.
  double startup_s = 0.0;
  double h_initial = 0.0;
  double h_final = 0.0;
  double j_initial = 0.0;  ///< J = H - k3·Σ φ2(x_i) (H when k3 = 0)
  double j_final = 0.0;
  /// ∫ φ2(x_i(t)) dt over the poses recorded from t = 0, per robot of the
  /// mission (scenario order), φ2 units·s (PathExposure).
  std::vector<double> cumulative_exposure;
  std::map<RobotId, AgentRecord> agents;    ///< last state of every agent heard
  std::map<RobotId, Vec2> final_positions;  ///< last pose of every robot heard
  std::vector<report::RobotTrack> tracks;   ///< recorded poses per robot
  std::vector<ConvexPolygon> final_cells;   ///< of the live team at the end
  /// Every mission version the team ran, with the time it took effect.
  std::vector<std::pair<double, std::uint32_t>> missions;
  std::uint32_t final_version = 0;
  /// Pairs of point robots (radius 0) whose poses met (CoincidentPointRobots):
  /// the run stopped there (outcome "singular").
  std::vector<std::pair<RobotId, RobotId>> coincident;
  std::optional<double> singular_time_s;  ///< when they met (run clock), s
};

/// kConverged, kSingular (point robots met) or kNotConverged.
int RunExitCode(const SupervisionResult& result);

/// When point robots met: says so on stderr ("umbra VERB: singular: robots
/// ... met ...") and returns true.
bool ReportSingular(const char* verb, const SupervisionResult& result);

/// Point robots closer than this fraction of diameter(E) have met. Looser
/// than simulate's 1e-9 (ActiveTolerance): the agents' steps shrink as two
/// robots close in, so a pile-up nears one point without passing through it
/// (random mission 5, 3 robots: 1.8e-9 of the diameter after 300 s).
inline constexpr double kCoincidentFraction = 1e-6;

/// The pairs of point robots of `scenario` whose `poses` lie within
/// kCoincidentFraction·diameter(E) of each other (a pile-up: the paper's flow
/// can bring robots together, Sec. VII), each pair (a, b) with a < b.
std::vector<std::pair<RobotId, RobotId>> CoincidentPointRobots(
    const Scenario& scenario, const std::map<RobotId, Vec2>& poses);

/// Whether a team is converged: every live agent (fresh, alive, on the
/// current mission) reports converged, and at least `expected` are live.
bool TeamConverged(const std::map<RobotId, AgentRecord>& agents, double now_s, double stale_s,
                   std::uint32_t mission_version, std::size_t expected, bool exact = false);

/// Runs until the team has been converged for hold_s, max_time_s passes, or
/// `stop` is set. `on_tick` runs every tick, after the convergence check (the
/// launcher polls its children and injects faults there). `run` may be null.
SupervisionResult Supervise(const Scenario& scenario, std::uint32_t mission_version,
                            TeamMonitor& monitor, report::RunDirectory* run,
                            const SupervisionOptions& options, const std::atomic<bool>& stop,
                            const std::function<void(const Tick&)>& on_tick);

}  // namespace umbra::supervisor
