// The supervisor's verbs of `umbra`: launch, supervise, status, stop. Each
// registers a subcommand whose callback stores the exit code in *exit_code
// (report/exit_codes.h).
#pragma once

#include <CLI/CLI.hpp>

namespace umbra::supervisor {

void AddLaunchCommand(CLI::App& app, int* exit_code);
void AddSuperviseCommand(CLI::App& app, int* exit_code);
void AddStatusCommand(CLI::App& app, int* exit_code);
void AddStopCommand(CLI::App& app, int* exit_code);
/// `umbra dashboard`: a live, read-only page of the team on a domain.
void AddDashboardCommand(CLI::App& app, int* exit_code);

}  // namespace umbra::supervisor
