// `umbra random-mission --seed N [--robots MIN MAX] [--radius MIN MAX] [--unicycle] [--out FILE]`:
// a mission nobody chose, for sweeps (scripts/sweep.sh) and trying things out.
#include <fstream>
#include <iostream>

#include "commands.h"
#include "umbra/core/random_mission.h"

namespace umbra::cli {
namespace {

struct RandomMissionFlags {
  std::uint64_t seed = 1;
  std::vector<int> robots;
  std::vector<double> radius_m;
  std::vector<double> k2;
  double max_time_s = 300.0;
  bool points = false;
  bool unicycle = false;
  std::string out;
};

int RunRandomMission(const RandomMissionFlags& flags) {
  RandomMissionOptions options;
  if (!flags.robots.empty())
    options.min_robots = flags.robots.at(0), options.max_robots = flags.robots.at(1);
  if (!flags.radius_m.empty())
    options.min_radius_m = flags.radius_m.at(0), options.max_radius_m = flags.radius_m.at(1);
  if (!flags.k2.empty()) options.min_k2 = flags.k2.at(0), options.max_k2 = flags.k2.at(1);
  options.max_time_s = flags.max_time_s;
  if (flags.unicycle) options.drive_model = DriveModel::kUnicycle;
  options.Validate();
  Scenario mission = RandomMission(flags.seed, options);
  if (flags.points) {  // the same mission for the paper's point robots
    mission.robot_radius_m = 0.0;
    for (RobotSpec& robot : mission.robots) robot.radius_m.reset();
  }
  const std::string yaml = "# umbra random-mission --seed " + std::to_string(flags.seed) +
                           (flags.points ? " --points" : "") +
                           (flags.unicycle ? " --unicycle" : "") + "\n" + ScenarioToYaml(mission);
  if (flags.out.empty()) {
    std::cout << yaml;
    return kConverged;
  }
  std::ofstream file(flags.out);
  file << yaml;
  if (!file.flush()) throw std::runtime_error("cannot write " + flags.out);
  return kConverged;
}

}  // namespace

void AddRandomMissionCommand(CLI::App& app, int* exit_code) {
  auto flags = std::make_shared<RandomMissionFlags>();
  CLI::App* cmd = app.add_subcommand(
      "random-mission", "Write a random mission (region, densities, robots) from a seed");
  cmd->add_option("--seed", flags->seed, "The seed; the same seed gives the same mission")
      ->required();
  cmd->add_option("--robots", flags->robots, "MIN MAX robots (default 3 12)")->expected(2);
  cmd->add_option("--radius", flags->radius_m,
                  "MIN MAX body radius, m (default 0.1 0.3; 0 0: point robots)")
      ->expected(2);
  cmd->add_option("--k2", flags->k2, "MIN MAX weight of exposure (default 0.5 5)")->expected(2);
  cmd->add_option("--max-time", flags->max_time_s, "controller.max_time_s, s (default 300)");
  cmd->add_flag("--points", flags->points,
                "The same mission with every radius 0 (the paper's point robots)");
  cmd->add_flag("--unicycle", flags->unicycle,
                "Differential-drive robots (hardware.model: unicycle) with random start headings");
  cmd->add_option("--out", flags->out, "Scenario file to write (default: standard output)");
  cmd->callback([flags, exit_code] {
    report::RunVerb("random-mission", exit_code, [&] { return RunRandomMission(*flags); });
  });
}

}  // namespace umbra::cli
