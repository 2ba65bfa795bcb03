// `umbra launch SCENARIO.yaml --out DIR`: the whole distributed run on this host.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include "run_summary.h"
#include "umbra/report/exit_codes.h"
#include "umbra/supervisor/child_process.h"
#include "umbra/supervisor/commands.h"
#include "umbra/supervisor/dds_flags.h"
#include "umbra/supervisor/supervision.h"

namespace umbra::supervisor {
namespace {

struct LaunchOptions {
  std::string scenario;
  std::string out;
  DdsFlags dds;
  double hold_s = 2.0;
  double lease_s = 1.0;
  std::string child_log_level = "info";
  bool quiet = false;
};

struct Children {
  std::unique_ptr<ChildProcess> sim;
  std::map<RobotId, std::unique_ptr<ChildProcess>> agents;
};

std::vector<std::string> CommonArgs(const transport::ParticipantOptions& p, const LaunchOptions& o) {
  return {"--domain", std::to_string(p.domain_id), "--transport", p.profile, "--profiles",
          p.profiles_file, "--log-level", o.child_log_level};
}

Children StartChildren(const Scenario& scenario, const transport::ParticipantOptions& p,
                       const LaunchOptions& o, const std::filesystem::path& logs) {
  const std::string sim_bin = FindProgram("umbra-sim", "UMBRA_SIM_BIN").string();
  const std::string agent_bin = FindProgram("umbra-agent", "UMBRA_AGENT_BIN").string();
  Children children;
  std::vector<std::string> sim_args{sim_bin};
  for (const std::string& a : CommonArgs(p, o)) sim_args.push_back(a);
  children.sim = std::make_unique<ChildProcess>(sim_args, logs / "sim.log");
  for (const RobotSpec& robot : scenario.robots) {
    std::vector<std::string> args{agent_bin, "--id", robot.id.ToString(), "--lease",
                                  std::to_string(o.lease_s), "--stats",
                                  (logs / ("agent-" + robot.id.ToString() + ".stats.json")).string()};
    for (const std::string& a : CommonArgs(p, o)) args.push_back(a);
    children.agents[robot.id] = std::make_unique<ChildProcess>(
        args, logs / ("agent-" + robot.id.ToString() + ".log"));
  }
  return children;
}

// Asks every child to shut down over DDS, then signals the ones that linger.
void StopChildren(TeamMonitor& monitor, Children& children) {
  monitor.SendCommand(msg::COMMAND_SHUTDOWN, 0, std::chrono::seconds(2));
  const auto grace = std::chrono::seconds(3);
  for (auto& [id, agent] : children.agents) {
    if (!agent->WaitFor(grace)) agent->Terminate(std::chrono::seconds(2));
  }
  if (!children.sim->WaitFor(grace)) children.sim->Terminate(std::chrono::seconds(2));
}

// The agents' loop statistics (written by each agent on exit), per agent and overall.
nlohmann::json AggregateAgentStats(const std::filesystem::path& logs, const Scenario& scenario) {
  nlohmann::json per_agent = nlohmann::json::object();
  double worst_p99_ms = 0.0, sum_rate = 0.0, sum_cpu = 0.0, sum_rss = 0.0, sum_samples = 0.0;
  double sum_p50 = 0.0;
  std::uint64_t missed = 0;
  int count = 0;
  for (const RobotSpec& robot : scenario.robots) {
    std::ifstream in(logs / ("agent-" + robot.id.ToString() + ".stats.json"));
    if (!in) continue;
    nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_discarded()) continue;
    per_agent[robot.id.ToString()] = s;
    ++count;
    sum_rate += s.value("rate_hz", 0.0);
    sum_p50 += s.value("latency_p50_ms", 0.0);
    worst_p99_ms = std::max(worst_p99_ms, s.value("latency_p99_ms", 0.0));
    missed += s.value("missed_periods", 0);
    sum_cpu += s.value("cpu_s", 0.0);
    sum_rss += s.value("max_rss_kb", 0.0);
    sum_samples += s.value("samples_per_s", 0.0);
  }
  if (count == 0) return {{"agents_reporting", 0}};
  return {{"agents_reporting", count},
          {"mean_rate_hz", sum_rate / count},
          {"mean_latency_p50_ms", sum_p50 / count},
          {"worst_latency_p99_ms", worst_p99_ms},
          {"missed_periods", missed},
          {"mean_cpu_s", sum_cpu / count},
          {"mean_max_rss_kb", sum_rss / count},
          {"mean_samples_per_s", sum_samples / count},
          {"per_agent", per_agent}};
}

void WatchChildren(Children& children, std::map<RobotId, bool>& reported) {
  for (auto& [id, agent] : children.agents) {
    const std::optional<int> status = agent->Poll();
    if (status && !reported[id]) {
      reported[id] = true;
      spdlog::warn("agent {} (pid {}) exited with status {}", id.value(), agent->pid(), *status);
    }
  }
}

int RunLaunch(const LaunchOptions& o) {
  const Scenario scenario = LoadScenario(o.scenario);
  const std::filesystem::path out = o.out.empty() ? "runs/" + scenario.name : o.out;
  report::RunDirectory run(out);
  std::filesystem::create_directories(out / "logs");
  std::atomic<bool> stop{false};
  StopOnSignals(&stop);
  const transport::ParticipantOptions participant = o.dds.Resolve("umbra-supervisor");
  TeamMonitor monitor(participant);
  const auto version = static_cast<std::uint32_t>(std::time(nullptr));
  monitor.PublishMission(scenario, version);
  Children children = StartChildren(scenario, participant, o, out / "logs");
  SupervisionOptions options;
  options.hold_s = o.hold_s;
  options.max_time_s = scenario.controller.max_time_s;
  options.progress = !o.quiet && ::isatty(STDERR_FILENO);
  std::map<RobotId, bool> reported;
  const SupervisionResult result = Supervise(scenario, version, monitor, &run, options, stop,
                                             [&](double) { WatchChildren(children, reported); });
  StopChildren(monitor, children);
  std::map<RobotId, pid_t> pids;
  for (const auto& [id, agent] : children.agents) pids[id] = agent->pid();
  nlohmann::json summary = RunSummary(scenario, "launch", result, pids);
  summary["domain"] = participant.domain_id;
  summary["runtime"] = AggregateAgentStats(out / "logs", scenario);
  summary["sim_pid"] = children.sim->pid();
  WriteRunOutputs(run, scenario, result, summary);
  std::printf("%s: %s after %.1f s, H %.10g -> %.10g; wrote %s\n", scenario.name.c_str(),
              result.converged ? "converged" : (result.interrupted ? "interrupted" : "not converged"),
              result.time_s, result.h_initial, result.h_final, out.c_str());
  return result.converged ? report::kConverged : report::kNotConverged;
}

}  // namespace

void AddLaunchCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* cmd = app.add_subcommand("launch", "Run the mission: umbra-sim plus one umbra-agent per robot");
  cmd->add_option("scenario", o->scenario, "Scenario YAML")->required();
  cmd->add_option("--out", o->out, "Run directory (default runs/<scenario name>)");
  cmd->add_option("--hold", o->hold_s, "Seconds every agent must stay converged")->check(CLI::PositiveNumber);
  cmd->add_option("--lease", o->lease_s, "Agents' liveliness lease, s")->check(CLI::PositiveNumber);
  cmd->add_option("--child-log-level", o->child_log_level, "Log level of the children")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  cmd->add_flag("--quiet", o->quiet, "No live progress line");
  o->dds.AddTo(*cmd);
  cmd->callback([o, exit_code] {
    try {
      *exit_code = RunLaunch(*o);
    } catch (const std::exception& e) {
      std::cerr << "umbra launch: error: " << e.what() << '\n';
      *exit_code = report::kBadInput;
    }
  });
}

}  // namespace umbra::supervisor
