// What a hardware bridge keeps on disk: the robots' positions and headings and the
// separations seen (its --state-file, read back after a restart and by
// `umbra launch`), and the overlaps as they happen (its --events file).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/sim/separation_monitor.h"

namespace umbra::sim {

struct BridgeState {
  std::map<RobotId, Vec2> positions_m;
  /// Unicycles' headings, rad (a holonomic bridge leaves it empty).
  std::map<RobotId, double> headings_rad;
  std::optional<SeparationRecord> separations;
};

/// Reads `file`; a missing file gives an empty state, an unreadable one an
/// empty state and a warning.
BridgeState LoadBridgeState(const std::filesystem::path& file);

/// Replaces `file` atomically (write, then rename). No-op for an empty path.
void SaveBridgeState(const std::filesystem::path& file, const BridgeState& state);

/// Logs each overlap and appends it to `events_file` (CSV unix_s,a,b,gap_m;
/// empty path: only logged).
void ReportOverlaps(const std::vector<OverlapEvent>& overlaps,
                    const std::filesystem::path& events_file);

}  // namespace umbra::sim
