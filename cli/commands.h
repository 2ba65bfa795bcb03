// The verbs of `umbra`. Each Add*Command registers a subcommand whose
// callback stores the process exit code in *exit_code.
#pragma once

#include <CLI/CLI.hpp>

#include "umbra/report/exit_codes.h"

namespace umbra::cli {

using report::kBadInput;
using report::kConverged;
using report::kNotConverged;
using report::kSingular;

void AddEvalCommand(CLI::App& app, int* exit_code);
void AddSimulateCommand(CLI::App& app, int* exit_code);
void AddRandomMissionCommand(CLI::App& app, int* exit_code);
/// `umbra keys` (only with the DDS runtime: UMBRA_WITH_SECURITY).
void AddKeysCommand(CLI::App& app, int* exit_code);
/// The supervisor's verbs (only with the DDS runtime: UMBRA_WITH_DDS):
/// launch, supervise, status, stop, dashboard (supervisor/verbs.h).
void AddLaunchCommand(CLI::App& app, int* exit_code);
void AddSuperviseCommand(CLI::App& app, int* exit_code);
void AddStatusCommand(CLI::App& app, int* exit_code);
void AddStopCommand(CLI::App& app, int* exit_code);
void AddDashboardCommand(CLI::App& app, int* exit_code);

}  // namespace umbra::cli
