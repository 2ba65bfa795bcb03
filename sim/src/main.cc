// umbra-sim: the simulated hardware bridge. main parses flags and signals;
// SimApp owns the DDS entities.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "umbra/app/flags.h"
#include "umbra/sim/sim_app.h"
#include "umbra/transport/stop_signals.h"

int main(int argc, char** argv) {
  CLI::App cli{"umbra-sim: simulated hardware for every robot of the mission"};
  umbra::transport::DdsFlags dds;
  std::uint64_t seed = 1;
  std::string log_level = "info";
  umbra::app::AddDdsFlags(cli, dds);
  cli.add_option("--seed", seed, "Seed of the loss draws");
  std::string state_file;
  cli.add_option("--state-file", state_file,
                 "Keep robot positions (and the separations seen) here across restarts");
  std::string events_file;
  cli.add_option("--events", events_file, "Append overlaps of bodies here (CSV unix_s,a,b,gap_m)");
  umbra::app::AddLogLevelFlag(cli, log_level);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  umbra::app::ApplyLogLevel(log_level);
  spdlog::set_pattern("[%H:%M:%S.%e] [sim] [%l] %v");
  umbra::transport::WatchStopSignals();
  try {
    umbra::sim::SimOptions options;
    options.participant = dds.Resolve("umbra-sim", {umbra::security::Role::kBridge, 0});
    options.seed = seed;
    options.state_file = state_file;
    options.events_file = events_file;
    umbra::sim::SimApp app(options);
    // A signal before the app existed stops it at once.
    const umbra::transport::StopTarget stop_on_signal([&app](int signal) {
      spdlog::info("signal {}: stopping", signal);
      app.Stop();
    });
    app.Run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
