// `umbra`: evaluate, simulate and (with the runtime) launch and supervise missions.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.h"
#include "umbra/app/flags.h"

int main(int argc, char** argv) {
  CLI::App app{"Umbra: multi-robot coverage while not being covered"};
  app.require_subcommand(1);
  std::string log_level = "info";
  umbra::app::AddLogLevelFlag(app, log_level);
  int exit_code = umbra::cli::kBadInput;
  umbra::cli::AddEvalCommand(app, &exit_code);
  umbra::cli::AddSimulateCommand(app, &exit_code);
  umbra::cli::AddRandomMissionCommand(app, &exit_code);
#ifdef UMBRA_WITH_DDS
  umbra::cli::AddLaunchCommand(app, &exit_code);
  umbra::cli::AddSuperviseCommand(app, &exit_code);
  umbra::cli::AddStatusCommand(app, &exit_code);
  umbra::cli::AddStopCommand(app, &exit_code);
  umbra::cli::AddDashboardCommand(app, &exit_code);
#endif
#ifdef UMBRA_WITH_SECURITY
  umbra::cli::AddKeysCommand(app, &exit_code);
#endif
  app.parse_complete_callback([&] { umbra::app::ApplyLogLevel(log_level); });
  std::string verbs;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    verbs += " " + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "umbra: unknown verb '" << argv[1] << "'; the verbs are:" << verbs << '\n';
    return umbra::cli::kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return umbra::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "umbra: error: " << e.what() << '\n';
    return umbra::cli::kBadInput;
  }
  return exit_code;
}
