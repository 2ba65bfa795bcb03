// umbra-ros2-bridge: drives ROS 2 robots for an Umbra team. main parses flags
// and signals; Ros2BridgeApp owns the DDS entities.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "umbra/app/flags.h"
#include "umbra/core/scenario.h"
#include "umbra/ros2/ros2_bridge_app.h"
#include "umbra/transport/stop_signals.h"

int main(int argc, char** argv) {
  CLI::App cli{"umbra-ros2-bridge: umbra-sim's place on a ROS 2 fleet (docs/ros2.md)"};
  umbra::transport::DdsFlags dds;
  umbra::app::AddDdsFlags(cli, dds);
  std::string scenario_file;
  cli.add_option("--scenario", scenario_file,
                 "The mission's scenario file, for its hardware.ros2 section (without: every robot "
                 "gets the "
                 "defaults, /robot<id>/odom and /robot<id>/cmd_vel)")
      ->check(CLI::ExistingFile);
  std::string ros_profile;
  cli.add_option("--ros-transport", ros_profile,
                 "Participant profile of the ROS 2 side (default: the Umbra side's --transport)");
  std::string state_file;
  cli.add_option("--state-file", state_file,
                 "Keep the separations seen (and the last positions) here");
  std::string events_file;
  cli.add_option("--events", events_file, "Append overlaps of bodies here (CSV unix_s,a,b,gap_m)");
  std::string log_level = "info";
  umbra::app::AddLogLevelFlag(cli, log_level);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  umbra::app::ApplyLogLevel(log_level);
  spdlog::set_pattern("[%H:%M:%S.%e] [ros2-bridge] [%l] %v");
  umbra::transport::WatchStopSignals();
  try {
    umbra::ros2::Ros2BridgeOptions options;
    if (!scenario_file.empty()) options.links = umbra::LoadScenario(scenario_file).hardware.ros2;
    options.participant = dds.Resolve("umbra-ros2-bridge", {umbra::security::Role::kBridge, 0});
    if (!ros_profile.empty()) options.ros_profile = umbra::transport::ResolveProfile(ros_profile);
    options.state_file = state_file;
    options.events_file = events_file;
    umbra::ros2::Ros2BridgeApp app(options);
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
