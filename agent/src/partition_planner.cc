#include "umbra/agent/partition_planner.h"

#include <algorithm>

namespace umbra::agent {

void PartitionPlanner::MoveWriter(double now_s, const Vec2& position) {
  const double hold_s = partitions_->options().writer_hold_s;
  if (auto tile = partitions_->MoveWriter(position); tile && *tile != writer_tile_) {
    // Leaving "unplaced" needs no hold: every reader starts on every tile, and
    // a hold would end, with a burst of unmatches team-wide, near the start.
    const bool hold = hold_s > 0.0 && writer_tile_ != SpatialPartitions::kUnplaced;
    writer_left_ = hold ? writer_tile_ : std::string();
    writer_tile_ = *tile;
    left_until_s_ = now_s + hold_s;
  } else if (!writer_left_.empty() && now_s >= left_until_s_) {
    writer_left_.clear();
  } else {
    return;  // nothing new to announce
  }
  std::vector<std::string> names{writer_tile_};
  if (!writer_left_.empty()) names.push_back(writer_left_);
  writer_change_ = std::move(names);
}

std::optional<std::vector<std::string>> PartitionPlanner::TakeWriterPartitions() {
  std::optional<std::vector<std::string>> change;
  change.swap(writer_change_);
  return change;
}

std::vector<std::string> PartitionPlanner::ReaderPartitions(
    const Box& box, const std::map<RobotId, std::vector<std::string>>& discovered,
    const std::function<std::optional<Vec2>(RobotId)>& position_of) const {
  std::vector<std::string> names = partitions_->ReaderPartitions(box);
  if (std::find(names.begin(), names.end(), SpatialPartitions::kEveryTile) != names.end())
    return names;
  const auto listed = [&names](const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (const auto& [id, known] : discovered) {
    const std::optional<Vec2> position = position_of(id);
    if (!position || !Contains(box, *position)) continue;
    // The first is the writer's newest tile (the one it left comes second).
    if (known.empty() || std::any_of(known.begin(), known.end(), listed)) continue;
    names.push_back(known.front());
  }
  return names;
}

}  // namespace umbra::agent
