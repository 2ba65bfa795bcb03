// Spatial DDS partitions for AgentState: a writer announces the tile it is
// in, a reader matches only the writers of the tiles its box meets. Content
// filtering alone cuts samples but not bytes: Fast DDS 2.9 puts the 16-byte
// signature of every filtering reader matched with a writer into each sample
// it writes, so a team of N costs 16 N bytes per sample. With partitions a
// writer is matched only with the readers around it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "umbra/core/neighbourhood.h"

namespace umbra::agent {

struct SpatialPartitionsOptions {
  /// How long a partition change can take to reach every participant (one
  /// discovery round, through the Discovery Server if any), s (>= 0).
  double match_latency_s = 1.0;
  /// A writer keeps its tile until it is this far outside it (so a robot on a
  /// tile border does not flip partitions every step), in tile sides [0, 0.5].
  double hysteresis_fraction = 0.1;
  /// A writer that moves on keeps announcing the tile it left this long, s
  /// (>= 0): discovery can take seconds to tell the other participants
  /// (measured: up to 6 s at a 100-agent start through a Discovery Server),
  /// and until then a reader's partitions are known only from before.
  double writer_hold_s = 10.0;
  /// A box that meets more tiles than this listens to every tile.
  std::size_t max_tiles = 256;
  void Validate() const;
};

/// Names the partitions of one mission. Not thread-safe.
class SpatialPartitions {
 public:
  /// What a writer announces before it knows where it is, and what a reader
  /// of every tile lists: the empty partition (writers outside any tile, e.g.
  /// tools) and the wildcard.
  static constexpr const char* kUnplaced = "umbra_unplaced";
  static constexpr const char* kEveryTile = "*";

  /// `top_speed_mps` (> 0) is the fastest robot of the mission. Names carry
  /// the grid (side and origin, mm), not the mission version: a new version
  /// of the same mission keeps every name, so nothing is rediscovered.
  SpatialPartitions(const TileGrid& grid, double top_speed_mps,
                    const SpatialPartitionsOptions& options = {});

  /// The partition of a writer now at `position`: a new name when it left its
  /// tile (by more than the hysteresis), nullopt when it stays.
  std::optional<std::string> MoveWriter(const Vec2& position);
  /// Whether a reader in `reader` partitions and a writer in `writer` ones
  /// match (DDS: a common name, or the reader's wildcard and a named writer
  /// partition; no partitions is the default partition "").
  static bool Meet(const std::vector<std::string>& reader, const std::vector<std::string>& writer);
  /// The partitions a reader listening to `box` needs: every tile that a
  /// writer able to enter the box within the match latency can announce,
  /// plus the empty partition; the wildcard when there are too many.
  std::vector<std::string> ReaderPartitions(const Box& box) const;

  /// How far outside a reader's box its tiles reach at least, m.
  double reader_margin_m() const;
  const TileGrid& grid() const { return grid_; }
  const SpatialPartitionsOptions& options() const { return options_; }

 private:
  std::string Name(const Tile& tile) const;

  TileGrid grid_;
  std::string prefix_;  ///< "umbra_tile_<side>_<x0>_<y0>_", mm
  double top_speed_mps_;
  SpatialPartitionsOptions options_;
  std::optional<Tile> writer_tile_;
};

}  // namespace umbra::agent
