// The supervisor's verbs of `umbra`, as functions of plain option structs:
// launch, supervise, status, dashboard and stop. The flags that fill the
// structs are registered by the `umbra` program (cli/supervisor_commands.cc).
// Each Run function returns the verb's exit code (report/exit_codes.h) and
// throws std::invalid_argument for bad input, naming it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "umbra/transport/dds_flags.h"

namespace umbra::supervisor {

/// `umbra launch SCENARIO`: umbra-sim (or umbra-ros2-bridge) plus one
/// umbra-agent per robot, supervised until converged or max_time_s.
struct LaunchOptions {
  std::string scenario;
  std::string out;
  transport::DdsFlags dds;
  double hold_s = 2.0;
  double lease_s = 1.0;
  std::string child_log_level = "info";
  bool quiet = false;
  std::vector<std::string> hosts;
  std::string discovery_server;  ///< IP:PORT, empty: none
  bool start_discovery_server = false;
  bool all_states = false;
  bool tile_partitions = true;
  int agent_nice = 0;                   ///< agents run this much nicer than the rest (0..19)
  std::string bridge = "sim";           ///< "sim" (umbra-sim) or "ros2" (umbra-ros2-bridge)
  std::optional<double> start_delay_s;  ///< default: 1 s + 0.02 s per robot
  std::optional<double> restart_silent_after_s;  ///< default: 20 s + 0.2 s per robot
  /// Leave the domain and join again after hearing nothing this long, s
  /// (DeafMonitorRejoiner); default: 15 s + 0.1 s per robot.
  std::optional<double> rejoin_deaf_after_s;
  std::string dashboard;  ///< [ADDR:]PORT, empty: none
};
int RunLaunch(const LaunchOptions& options);

/// `umbra supervise SCENARIO`: publish the mission and watch agents started elsewhere.
struct SuperviseOptions {
  std::string scenario;
  std::string out;
  transport::DdsFlags dds;
  double hold_s = 2.0;
  std::size_t expect = 0;
  std::optional<double> start_delay_s;  ///< default: 1 s + 0.02 s per robot
  bool quiet = false;
  std::string dashboard;  ///< [ADDR:]PORT, empty: none
  bool watch = false;     ///< take the scenario file again when it changes
};
int RunSupervise(const SuperviseOptions& options);

/// `umbra status`: a live table of the agents on the domain.
struct StatusOptions {
  transport::DdsFlags dds;
  bool once = false;
  double window_s = 2.0;
};
int RunStatus(const StatusOptions& options);

/// `umbra dashboard`: a live, read-only page of the team on the domain.
struct DashboardOptions {
  transport::DdsFlags dds;
  std::string listen = "8080";
};
int RunDashboard(const DashboardOptions& options);

/// `umbra stop`: broadcast shutdown to every agent (or one) and the bridge.
struct StopOptions {
  transport::DdsFlags dds;
  int target = 0;  ///< a robot id; 0: every agent
  double wait_s = 3.0;
};
int RunStop(const StopOptions& options);

}  // namespace umbra::supervisor
