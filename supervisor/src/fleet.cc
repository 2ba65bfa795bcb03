#include "fleet.h"

#include <signal.h>

#include <chrono>

namespace umbra::supervisor {

Fleet::Fleet(FleetOptions options)
    : options_(std::move(options)),
      bridge_name_(options_.ros2_scenario.empty() ? "umbra-sim" : "umbra-ros2-bridge"),
      sim_bin_(FindProgram(bridge_name_, options_.ros2_scenario.empty() ? "UMBRA_SIM_BIN"
                                                                        : "UMBRA_ROS2_BRIDGE_BIN")
                   .string()),
      agent_bin_(FindProgram("umbra-agent", "UMBRA_AGENT_BIN").string()) {}

std::vector<std::string> Fleet::CommonArgs() const {
  const transport::ParticipantOptions& p = options_.participant;
  std::vector<std::string> args{"--domain",    std::to_string(p.domain_id),
                                "--transport", p.profile,
                                "--profiles",  p.profiles_file,
                                "--log-level", options_.child_log_level};
  if (p.secure_dir) {
    args.push_back("--secure");
    args.push_back(p.secure_dir->string());
  }
  return args;
}

void Fleet::StartSim() {
  if (sim_) retired_.push_back(std::move(sim_));
  std::vector<std::string> args{sim_bin_, "--state-file",
                                (options_.logs / "sim-state.json").string(), "--events",
                                (options_.logs / "sim-events.csv").string()};
  if (!options_.ros2_scenario.empty()) {
    args.push_back("--scenario");
    args.push_back(options_.ros2_scenario.string());
  }
  for (const std::string& a : CommonArgs()) args.push_back(a);
  const std::string suffix = sim_starts_++ ? "-" + std::to_string(sim_starts_) : "";
  sim_ = std::make_unique<ChildProcess>(args, options_.logs / ("sim" + suffix + ".log"));
}

void Fleet::StartAgent(RobotId id) {
  if (auto it = agents_.find(id); it != agents_.end()) retired_.push_back(std::move(it->second));
  const std::string name = "agent-" + id.ToString();
  const int start = agent_starts_[id]++;
  const std::string suffix = start ? "-" + std::to_string(start + 1) : "";
  std::vector<std::string> args{agent_bin_,
                                "--id",
                                id.ToString(),
                                "--lease",
                                std::to_string(options_.lease_s),
                                "--stats",
                                (options_.logs / (name + suffix + ".stats.json")).string()};
  if (options_.all_states)
    args.push_back("--all-states");
  else
    args.push_back(options_.tile_partitions ? "--tile-partitions" : "--no-tile-partitions");
  for (const std::string& a : CommonArgs()) args.push_back(a);
  if (!agent_host_.contains(id) && !options_.agent_hosts.empty()) {
    agent_host_[id] = options_.agent_hosts[agent_host_.size() % options_.agent_hosts.size()];
  }
  const std::string host = agent_host_.contains(id) ? agent_host_[id] : "";
  agents_[id] = std::make_unique<ChildProcess>(args, options_.logs / (name + suffix + ".log"), host,
                                               options_.agent_nice);
}

void Fleet::StartDiscoveryServer(const std::string& address, int port) {
  const std::filesystem::path server =
      FindProgram("fast-discovery-server", "UMBRA_DISCOVERY_SERVER_BIN", {"/usr/bin"});
  discovery_server_ =
      std::make_unique<ChildProcess>(std::vector<std::string>{server.string(), "-i", "0", "-l",
                                                              address, "-p", std::to_string(port)},
                                     options_.logs / "discovery-server.log");
}

ChildProcess* Fleet::agent(RobotId id) {
  const auto it = agents_.find(id);
  return it == agents_.end() ? nullptr : it->second.get();
}

void Fleet::SignalAgent(RobotId id, int signal) {
  if (ChildProcess* child = agent(id)) child->Signal(signal);
}

void Fleet::TerminateAgent(RobotId id, std::chrono::milliseconds grace) {
  if (ChildProcess* child = agent(id)) child->Terminate(grace);
}

void Fleet::SignalSim(int signal) {
  if (sim_) sim_->Signal(signal);
}

std::map<RobotId, pid_t> Fleet::AgentPids() const {
  std::map<RobotId, pid_t> pids;
  for (const auto& [id, child] : agents_) pids[id] = child->pid();
  return pids;
}

void Fleet::StopAll(TeamMonitor& monitor) {
  monitor.SendCommand(transport::CommandKind::kShutdown, 0, std::chrono::seconds(2));
  const auto grace = std::chrono::seconds(3);
  // One grace period for the whole team: a team that did not hear the
  // shutdown (a deaf supervisor) used to stop one agent per grace period, 5
  // minutes for 100, while the others drove on.
  std::vector<ChildProcess*> agents;
  for (auto& [id, agent] : agents_) agents.push_back(agent.get());
  StopTogether(agents, grace, std::chrono::seconds(2));
  if (sim_ && !sim_->WaitFor(grace)) sim_->Terminate(std::chrono::seconds(2));
  if (discovery_server_) discovery_server_->Terminate(std::chrono::seconds(2));
}

}  // namespace umbra::supervisor
