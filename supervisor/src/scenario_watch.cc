#include "scenario_watch.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace umbra::supervisor {

Scenario Redeployed(Scenario next, const Scenario& current,
                    const std::map<RobotId, Vec2>& positions) {
  std::string now, then;
  for (const RobotSpec& r : current.robots) now += " " + r.id.ToString();
  for (const RobotSpec& r : next.robots) then += " " + r.id.ToString();
  if (now != then) {
    throw std::invalid_argument("a running team keeps its robots: the mission has robots" + now +
                                ", the new one" + then);
  }
  for (RobotSpec& robot : next.robots) {
    if (const auto at = positions.find(robot.id); at != positions.end()) robot.start = at->second;
  }
  return ParseScenario(ScenarioToYaml(next), "the new mission, from where the robots are");
}

ScenarioWatch::ScenarioWatch(std::filesystem::path file)
    : file_(std::move(file)), seen_(ModifiedAt()) {}

std::optional<std::filesystem::file_time_type> ScenarioWatch::ModifiedAt() const {
  std::error_code error;
  const auto at = std::filesystem::last_write_time(file_, error);
  if (error) return std::nullopt;
  return at;
}

std::optional<Scenario> ScenarioWatch::Poll(const Scenario& current,
                                            const std::map<RobotId, Vec2>& positions) {
  const auto at = ModifiedAt();
  if (!at || at == seen_) return std::nullopt;
  seen_ = at;
  try {
    return Redeployed(LoadScenario(file_), current, positions);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n%s changed but was not taken (the team keeps its mission): %s\n",
                 file_.c_str(), e.what());
    return std::nullopt;
  }
}

}  // namespace umbra::supervisor
