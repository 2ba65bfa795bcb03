#include "umbra/agent/spatial_partitions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "umbra/core/check.h"

namespace umbra::agent {

void SpatialPartitionsOptions::Validate() const {
  RequireFiniteNonNegative("SpatialPartitionsOptions.match_latency_s", match_latency_s);
  ThrowUnless(hysteresis_fraction >= 0.0 && hysteresis_fraction <= 0.5,
              "SpatialPartitionsOptions.hysteresis_fraction", "in [0, 0.5]", hysteresis_fraction);
  RequireFiniteNonNegative("SpatialPartitionsOptions.writer_hold_s", writer_hold_s);
  if (max_tiles == 0)
    throw std::invalid_argument("SpatialPartitionsOptions: max_tiles must be >= 1, got 0");
}

SpatialPartitions::SpatialPartitions(const TileGrid& grid, double top_speed_mps,
                                     const SpatialPartitionsOptions& options)
    : grid_(grid), top_speed_mps_(top_speed_mps), options_(options) {
  options_.Validate();
  if (!(grid_.side_m > 0.0) || !std::isfinite(grid_.side_m)) {
    throw std::invalid_argument("SpatialPartitions: tile side must be > 0 m, got " +
                                std::to_string(grid_.side_m));
  }
  if (!(top_speed_mps_ > 0.0) || !std::isfinite(top_speed_mps_)) {
    throw std::invalid_argument("SpatialPartitions: top speed must be > 0 m/s, got " +
                                std::to_string(top_speed_mps_));
  }
  const auto mm = [](double m) { return std::to_string(std::llround(1e3 * m)); };
  prefix_ = "umbra_tile_" + mm(grid_.side_m) + "_" + mm(grid_.origin.x()) + "_" +
            mm(grid_.origin.y()) + "_";
}

std::string SpatialPartitions::Name(const Tile& tile) const {
  // The grid in the name keeps missions with other grids apart.
  return prefix_ + std::to_string(tile.ix) + "_" + std::to_string(tile.iy);
}

double SpatialPartitions::reader_margin_m() const {
  // A writer announces a tile it may have left by the hysteresis, and moves
  // on for a match latency before every reader has heard where it went.
  return options_.hysteresis_fraction * grid_.side_m + top_speed_mps_ * options_.match_latency_s;
}

std::optional<std::string> SpatialPartitions::MoveWriter(const Vec2& position) {
  if (writer_tile_ &&
      Contains(Grown(grid_.Bounds(*writer_tile_), options_.hysteresis_fraction * grid_.side_m),
               position)) {
    return std::nullopt;
  }
  writer_tile_ = grid_.TileOf(position);
  return Name(*writer_tile_);
}

bool SpatialPartitions::Meet(const std::vector<std::string>& reader,
                             const std::vector<std::string>& writer) {
  const auto listed = [&reader](const std::string& name) {
    return std::any_of(reader.begin(), reader.end(), [&name](const std::string& r) {
      return r == name || (r == kEveryTile && !name.empty());
    });
  };
  return writer.empty() ? listed("") : std::any_of(writer.begin(), writer.end(), listed);
}

std::vector<std::string> SpatialPartitions::ReaderPartitions(const Box& box) const {
  const auto tiles = grid_.TilesMeeting(Grown(box, reader_margin_m()), options_.max_tiles);
  if (!tiles) return {"", kEveryTile};
  std::vector<std::string> names{""};
  for (const Tile& tile : *tiles) names.push_back(Name(tile));
  return names;
}

}  // namespace umbra::agent
