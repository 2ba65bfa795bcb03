// The verbs of `umbra`. Each Add*Command registers a subcommand whose
// callback stores the process exit code in *exit_code.
#pragma once

#include <CLI/CLI.hpp>

namespace umbra::cli {

/// Exit codes shared by every verb.
enum ExitCode : int { kConverged = 0, kNotConverged = 1, kBadInput = 2 };

void AddEvalCommand(CLI::App& app, int* exit_code);
void AddSimulateCommand(CLI::App& app, int* exit_code);

}  // namespace umbra::cli
