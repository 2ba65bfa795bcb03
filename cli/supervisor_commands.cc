// The supervisor's verbs (umbra/supervisor/verbs.h) on the command line.
#include <iostream>
#include <memory>

#include "commands.h"
#include "umbra/app/flags.h"
#include "umbra/report/exit_codes.h"
#include "umbra/supervisor/verbs.h"

namespace umbra::cli {
namespace {

using supervisor::DashboardOptions;
using supervisor::LaunchOptions;
using supervisor::StatusOptions;
using supervisor::StopOptions;
using supervisor::SuperviseOptions;

template <class Options, class Fn>
void SetCallback(CLI::App* cmd, const char* verb, std::shared_ptr<Options> o, int* exit_code,
                 Fn run) {
  cmd->callback(
      [o, exit_code, verb, run] { report::RunVerb(verb, exit_code, [&] { return run(*o); }); });
}

}  // namespace

void AddLaunchCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* cmd =
      app.add_subcommand("launch", "Run the mission: umbra-sim plus one umbra-agent per robot");
  cmd->add_option("scenario", o->scenario, "Scenario YAML")->required();
  cmd->add_option("--out", o->out, "Run directory (default runs/<scenario name>)");
  cmd->add_option("--hold", o->hold_s, "Seconds every agent must stay converged")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--lease", o->lease_s, "Agents' liveliness lease, s")->check(CLI::PositiveNumber);
  app::AddLogLevelFlag(*cmd, o->child_log_level, "--child-log-level", "Log level of the children");
  cmd->add_flag("--quiet", o->quiet, "No live progress line");
  cmd->add_option(
         "--hosts", o->hosts,
         "Network namespaces (ip netns) to spread the agents over, round robin: one per host")
      ->delimiter(',');
  cmd->add_option(
      "--discovery-server", o->discovery_server,
      "Discover through the Fast DDS Discovery Server at IPV4:PORT (sets ROS_DISCOVERY_SERVER)");
  cmd->add_flag("--start-discovery-server", o->start_discovery_server,
                "Run fast-discovery-server on the --discovery-server address, beside the launcher")
      ->needs(cmd->get_option("--discovery-server"));
  cmd->add_option("--bridge", o->bridge,
                  "The hardware: sim (umbra-sim, simulated robots) or ros2 (umbra-ros2-bridge, the "
                  "ROS 2 robots "
                  "of the scenario's hardware.ros2; docs/ros2.md)")
      ->check(CLI::IsMember({"sim", "ros2"}));
  cmd->add_option("--dashboard", o->dashboard,
                  "Serve a live page of the run at [ADDR:]PORT (loopback unless ADDR is given; 0: "
                  "any free port); "
                  "the URL with its control token is printed on start");
  cmd->add_flag("--all-states", o->all_states,
                "Agents hear every state, not only their neighbours'");
  auto* tiles = cmd->add_flag(
      "--tile-partitions,!--no-tile-partitions", o->tile_partitions,
      "Agents sort states into DDS partitions by tile (default; --no-tile-partitions: "
      "the content filter alone; docs/multihost.md)");
  cmd->add_option(
         "--agent-nice", o->agent_nice,
         "Run the agents this much nicer (nice(2)) than the bridge, the supervisor and the "
         "Discovery Server, which serve every robot: 0..19")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
  cmd->add_option("--start-delay", o->start_delay_s,
                  "Once every agent is heard, the team starts moving together this much later, s "
                  "(default 1 + 0.02 per robot)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--restart-silent-after", o->restart_silent_after_s,
                  "Restart an agent not heard this long after its start, s (default 20 + 0.2 per "
                  "robot; twice at most)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rejoin-deaf-after", o->rejoin_deaf_after_s,
                  "Leave the domain and join again as a new participant after hearing no pose "
                  "and no state this long, s (default 15 + 0.1 per robot; the wait doubles, 3 "
                  "times at most)")
      ->check(CLI::PositiveNumber);
  app::AddDdsFlags(*cmd, o->dds);
  cmd->callback([o, exit_code, tiles] {
    if (o->all_states && tiles->count() > 0 && o->tile_partitions) {
      std::cerr << "umbra launch: error: --tile-partitions needs the neighbour filter, which "
                   "--all-states turns off\n";
      *exit_code = report::kBadInput;
      return;
    }
    report::RunVerb("launch", exit_code, [&] { return supervisor::RunLaunch(*o); });
  });
}

void AddSuperviseCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<SuperviseOptions>();
  CLI::App* cmd =
      app.add_subcommand("supervise", "Publish the mission and watch agents started elsewhere");
  cmd->add_option("scenario", o->scenario, "Scenario YAML")->required();
  cmd->add_option("--out", o->out, "Run directory to record into (optional)");
  cmd->add_option("--hold", o->hold_s, "Seconds every agent must stay converged")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
      "--expect", o->expect,
      "Live agents required, and waited for before the team starts (default: every robot)");
  cmd->add_option("--start-delay", o->start_delay_s,
                  "Once the expected agents and their poses are heard (or after 60 s + 0.5 s per "
                  "robot), the "
                  "team starts moving together this much later, s (default 1 + 0.02 per robot)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", o->quiet, "No live progress line");
  cmd->add_option("--dashboard", o->dashboard,
                  "Serve a live page of the run at [ADDR:]PORT (loopback unless ADDR is given; 0: "
                  "any free port); "
                  "the URL with its control token is printed on start");
  cmd->add_flag("--watch", o->watch,
                "Take the scenario file again whenever it changes on disk: the team re-deploys "
                "from where it is "
                "(same robots; a file that fails validation is reported and skipped)");
  app::AddDdsFlags(*cmd, o->dds);
  SetCallback(cmd, "supervise", o, exit_code, supervisor::RunSupervise);
}

void AddStatusCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* cmd = app.add_subcommand("status", "Live table of the agents on the domain");
  cmd->add_flag("--once", o->once, "Print one table after --window seconds and exit");
  cmd->add_option("--window", o->window_s, "Listening time for --once, s")
      ->check(CLI::PositiveNumber);
  app::AddDdsFlags(*cmd, o->dds);
  SetCallback(cmd, "status", o, exit_code, supervisor::RunStatus);
}

void AddDashboardCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<DashboardOptions>();
  CLI::App* cmd =
      app.add_subcommand("dashboard", "Serve a live, read-only page of the team on the domain");
  cmd->add_option("--listen", o->listen,
                  "[ADDR:]PORT to serve on (loopback unless ADDR is given; 0: any free port)")
      ->capture_default_str();
  app::AddDdsFlags(*cmd, o->dds);
  SetCallback(cmd, "dashboard", o, exit_code, supervisor::RunDashboard);
}

void AddStopCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StopOptions>();
  CLI::App* cmd = app.add_subcommand("stop", "Broadcast shutdown to every agent and the bridge");
  cmd->add_option("--target", o->target, "Only this robot's agent (default: all)");
  cmd->add_option(
         "--wait", o->wait_s,
         "Seconds to keep sending the shutdown (agents and bridges match over the first seconds)")
      ->check(CLI::PositiveNumber);
  app::AddDdsFlags(*cmd, o->dds);
  SetCallback(cmd, "stop", o, exit_code, supervisor::RunStop);
}

}  // namespace umbra::cli
