// The processes `umbra launch` runs: the bridge and one agent per robot.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fleet_control.h"
#include "umbra/core/scenario.h"
#include "umbra/supervisor/child_process.h"
#include "umbra/supervisor/team_monitor.h"
#include "umbra/transport/options.h"

namespace umbra::supervisor {

struct FleetOptions {
  transport::ParticipantOptions participant;
  std::filesystem::path logs;  ///< per-process logs, stats and the bridge's state file
  double lease_s = 1.0;
  std::string child_log_level = "info";
  /// Network namespaces ("hosts") the agents are spread over, round robin in
  /// robot order; empty: the launcher's own. The bridge runs beside the launcher.
  std::vector<std::string> agent_hosts;
  /// Agents hear every state rather than their neighbourhood (--all-states).
  bool all_states = false;
  /// Agents sort states into tile partitions (--tile-partitions); ignored
  /// with all_states.
  bool tile_partitions = true;
  /// Non-empty: the bridge is umbra-ros2-bridge, reading this scenario's
  /// hardware.ros2; empty: umbra-sim.
  std::filesystem::path ros2_scenario;
  /// Agents run this much nicer than the launcher, the bridge and the
  /// Discovery Server (0..19), which serve every robot (docs/benchmarks.md:
  /// it helped 100 agents on 4 namespace hosts, not 50 on one).
  int agent_nice = 0;
};

class Fleet final : public FleetControl {
 public:
  /// Finds the bridge (umbra-sim or umbra-ros2-bridge) and umbra-agent (see
  /// FindProgram). Throws std::runtime_error.
  explicit Fleet(FleetOptions options);

  void StartSim() override;
  void StartAgent(RobotId id) override;
  void SignalAgent(RobotId id, int signal) override;
  void TerminateAgent(RobotId id, std::chrono::milliseconds grace) override;
  void SignalSim(int signal) override;
  /// Starts `fast-discovery-server` listening on address:port (server 0 of
  /// ROS_DISCOVERY_SERVER), beside the launcher. Throws if it is not installed.
  void StartDiscoveryServer(const std::string& address, int port);
  ChildProcess* sim() { return sim_.get(); }
  /// "umbra-sim" or "umbra-ros2-bridge".
  const std::string& bridge_name() const { return bridge_name_; }
  ChildProcess* agent(RobotId id);
  const std::map<RobotId, std::unique_ptr<ChildProcess>>& agents() const { return agents_; }
  /// pids of the agents started last for each robot.
  std::map<RobotId, pid_t> AgentPids() const;

  /// SHUTDOWN over DDS, then SIGTERM and SIGKILL for children that linger.
  void StopAll(TeamMonitor& monitor);

 private:
  std::vector<std::string> CommonArgs() const;

  FleetOptions options_;
  std::string bridge_name_;
  std::string sim_bin_;
  std::string agent_bin_;
  std::unique_ptr<ChildProcess> sim_;
  std::unique_ptr<ChildProcess> discovery_server_;
  std::map<RobotId, std::string> agent_host_;
  std::map<RobotId, std::unique_ptr<ChildProcess>> agents_;
  std::vector<std::unique_ptr<ChildProcess>> retired_;  ///< killed, kept for reaping
  int sim_starts_ = 0;
  std::map<RobotId, int> agent_starts_;
};

}  // namespace umbra::supervisor
