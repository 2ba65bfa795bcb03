// Missions that change during a run: `umbra supervise --watch` (the scenario
// file changed on disk) and the dashboard's editor.
#pragma once

#include <filesystem>
#include <map>
#include <optional>

#include "umbra/core/scenario.h"

namespace umbra::supervisor {

/// `next` for a team already running: the same robots (throws
/// std::invalid_argument naming them otherwise), each starting where it is
/// (`positions`, where known), then validated exactly as a YAML mission
/// (ParseScenario of its YAML; throws std::invalid_argument with the reason).
Scenario Redeployed(Scenario next, const Scenario& current,
                    const std::map<RobotId, Vec2>& positions);

/// Watches a scenario file by its modification time.
class ScenarioWatch {
 public:
  explicit ScenarioWatch(std::filesystem::path file);
  /// When the file changed since the last call: its mission, Redeployed. A
  /// file that cannot be read or fails validation is reported on stderr (the
  /// team keeps its mission) and not tried again until it changes again.
  std::optional<Scenario> Poll(const Scenario& current, const std::map<RobotId, Vec2>& positions);

 private:
  std::optional<std::filesystem::file_time_type> ModifiedAt() const;

  std::filesystem::path file_;
  std::optional<std::filesystem::file_time_type> seen_;
};

}  // namespace umbra::supervisor
