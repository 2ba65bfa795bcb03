// Which DDS partitions an agent's AgentState writer and filtered reader use,
// with tile partitions (spatial_partitions.h, docs/multihost.md).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "umbra/agent/spatial_partitions.h"
#include "umbra/core/robot_id.h"

namespace umbra::agent {

/// The writer announces the tile its robot is in and, for
/// SpatialPartitionsOptions::writer_hold_s after a move, the tile it left
/// (make before break: a reader whose partitions the writer's participant
/// knows only from before still matches). The reader subscribes to the tiles
/// around its box, plus the partitions its discovery last heard for each
/// neighbour inside the box when none of them is among the tiles. Times are
/// monotonic, s. Not thread-safe.
class PartitionPlanner {
 public:
  /// The grid of a new mission. The writer keeps its tile until it moves.
  void SetGrid(SpatialPartitions partitions) { partitions_.emplace(std::move(partitions)); }

  /// The robot is at `position` at now_s. Precondition: SetGrid was called.
  void MoveWriter(double now_s, const Vec2& position);
  /// The writer's partitions, once after each change (nullopt otherwise).
  std::optional<std::vector<std::string>> TakeWriterPartitions();

  /// The partitions a reader of the AgentStates in `box` subscribes to.
  /// `discovered`: each peer's partitions as this participant's discovery
  /// last heard them; `position_of`: where a peer was last heard (nullopt:
  /// not heard). Discovery data can lag seconds behind a writer, and a reader
  /// that drops the partition it still knows a neighbour by is unmatched
  /// from it. Precondition: SetGrid was called.
  std::vector<std::string> ReaderPartitions(
      const Box& box, const std::map<RobotId, std::vector<std::string>>& discovered,
      const std::function<std::optional<Vec2>(RobotId)>& position_of) const;

 private:
  std::optional<SpatialPartitions> partitions_;
  std::string writer_tile_ = SpatialPartitions::kUnplaced;  ///< the last one announced
  std::string writer_left_;  ///< the tile left, announced until left_until_s_
  double left_until_s_ = 0.0;
  std::optional<std::vector<std::string>> writer_change_;
};

}  // namespace umbra::agent
