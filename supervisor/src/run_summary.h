// summary.json and figure.svg of a distributed run.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "umbra/report/run_summary.h"
#include "umbra/supervisor/supervision.h"

namespace umbra::supervisor {

/// The run's summary from what the supervision saw: contacts by the last
/// poses, each agent's last state, the pids of the agents `umbra launch` ran.
report::RunSummary RunSummary(const Scenario& scenario, const std::string& mode,
                              const SupervisionResult& result,
                              const std::map<RobotId, pid_t>& pids);

/// What the bridge saw of the bodies (its state file and overlap events in
/// `logs`): summary.min_separation_m and .overlaps, and one events.csv
/// row per overlap ("overlap", "A-B", the gap), its time t measured from
/// `supervised_since_unix_s`.
void AddBridgeSeparations(const std::filesystem::path& logs, double supervised_since_unix_s,
                          report::CsvLog& events, report::RunSummary& summary);

/// Writes summary.json (atomically), figure.svg and replay.html.
void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const report::RunSummary& summary);

}  // namespace umbra::supervisor
