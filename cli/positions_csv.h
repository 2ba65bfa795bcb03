// Positions files for `umbra eval --positions`: header `id,x,y`.
#pragma once

#include <filesystem>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::cli {

struct RobotPosition {
  RobotId id;
  Vec2 position;
};

/// Reads an `id,x,y` file. Throws std::runtime_error naming the file, line and
/// problem (bad header, non-numeric or non-finite value, id <= 0, duplicate id).
std::vector<RobotPosition> ReadPositionsCsv(const std::filesystem::path& path);

}  // namespace umbra::cli
