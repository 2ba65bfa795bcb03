// summary.json and figure.svg of a distributed run.
#pragma once

#include <sys/types.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "umbra/supervisor/supervision.h"

namespace umbra::supervisor {

/// {"scenario", "mode", "converged", "interrupted", "time_s", "steps", "H_initial", "H_final",
///  "agents": [{"id", "start", "final", "kkt", "converged", "active_edges", "pid", "guid", "alive"}]}
nlohmann::json RunSummary(const Scenario& scenario, const std::string& mode,
                          const SupervisionResult& result, const std::map<RobotId, pid_t>& pids);

/// Writes summary.json (atomically), figure.svg and replay.html.
void WriteRunOutputs(report::RunDirectory& run, const Scenario& scenario,
                     const SupervisionResult& result, const nlohmann::json& summary);

}  // namespace umbra::supervisor
