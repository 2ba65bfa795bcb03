// summary.json and figure.svg of a distributed run.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "umbra/supervisor/supervision.h"

namespace umbra::supervisor {

/// {"scenario", "mode", "outcome", "converged", "interrupted", "time_s", "steps", "H_initial",
///  "H_final", "contacts": [[id, id], ...] (bodies touching at the end, by the last poses),
///  "agents": [{"id", "radius_m", "start", "final", "kkt", "converged", "active_edges",
///  "contacts", "pid", "guid", "alive"}]}
nlohmann::json RunSummary(const Scenario& scenario, const std::string& mode,
                          const SupervisionResult& result, const std::map<RobotId, pid_t>& pids);

/// What the bridge saw of the bodies (its state file and overlap events in
/// `logs`): summary["min_separation_m"] and ["overlaps"], and one events.csv
/// row per overlap ("overlap", "A-B", the gap), its time t measured from
/// `supervised_since_unix_s`.
void AddBridgeSeparations(const std::filesystem::path& logs, double supervised_since_unix_s,
                          report::CsvLog& events, nlohmann::json& summary);

/// Writes summary.json (atomically), figure.svg and replay.html.
void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const nlohmann::json& summary);

}  // namespace umbra::supervisor
