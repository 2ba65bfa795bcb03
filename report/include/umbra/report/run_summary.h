// summary.json of a run, typed: one struct for `umbra simulate`, `umbra
// launch` and `umbra supervise` (and the Python package), written by
// RunDirectory::WriteSummary. Fields a mode does not know stay unset and are
// left out of the file.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::report {

/// One robot's line of summary.json's "agents".
struct AgentRunSummary {
  RobotId id;
  double radius_m = 0.0;
  Vec2 start = Vec2::Zero();
  std::optional<Vec2> final_position;  ///< "final"; null when never heard
  bool kkt = false;
  std::optional<bool> converged;                   ///< launch: the agent's own verdict
  std::optional<std::vector<int>> active_edges;    ///< unset: the agent was never heard
  std::optional<std::vector<double>> multipliers;  ///< simulate
  std::vector<RobotId> contacts;                   ///< bodies it touches at the end
  std::optional<nlohmann::json> constraints;       ///< simulate (ConstraintsToJson)
  std::optional<double> normalized_direction_m;
  std::optional<double> cumulative_exposure;  ///< ∫ φ2(x_i(t)) dt
  std::optional<std::string> guid;            ///< launch: its AgentState writer
  std::optional<bool> alive;                  ///< launch
  std::optional<std::int64_t> pid;            ///< launch
};

/// A mission version published during a run (the dashboard's edits).
struct MissionVersionRecord {
  double t_s = 0.0;
  std::uint32_t version = 0;  ///< its file is missions/v<version>.yaml
};

struct RunSummary {
  std::string scenario;  ///< the mission's name
  std::string mode;      ///< "simulate", "launch" or "supervise"
  /// "converged", "not_converged" or "singular".
  std::string outcome = "not_converged";
  bool converged = false;
  bool interrupted = false;
  double time_s = 0.0;
  std::uint64_t steps = 0;
  std::optional<double> wall_time_s;  ///< simulate
  std::optional<double> startup_s;    ///< launch, supervise
  double h_initial = 0.0;
  double h_final = 0.0;
  double path_exposure_weight = 0.0;
  double j_initial = 0.0;
  double j_final = 0.0;
  double cumulative_exposure = 0.0;        ///< Σ_i of the agents'
  std::optional<double> min_separation_m;  ///< the smallest r-adjusted gap seen
  std::optional<int> overlaps;
  std::vector<std::pair<RobotId, RobotId>> contacts;  ///< bodies touching at the end
  std::vector<AgentRunSummary> agents;
  std::optional<std::vector<MissionVersionRecord>> missions;  ///< launch, supervise
  /// Outcome "singular": the pairs of point robots that met, and when.
  std::vector<std::pair<RobotId, RobotId>> coincident;
  std::optional<double> singular_time_s;
  /// launch: how the run was set up and what happened around it (the wall-clock
  /// bounds, domain, hosts, discovery, filters, faults, agents' runtime stats).
  nlohmann::json launch = nlohmann::json::object();

  /// The document summary.json holds.
  nlohmann::json ToJson() const;
};

/// Why a run of point robots stopped: "robots 2 and 7, 3 and 4 met on one
/// point at t = 3.10 s (...); give the robots a body ..." (`t_s`: run clock).
std::string SingularMessage(const std::vector<std::pair<RobotId, RobotId>>& pairs, double t_s);

}  // namespace umbra::report
