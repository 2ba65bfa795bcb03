// The ground truth of contacts: the distances between robot bodies, checked
// by a hardware bridge at its own rate (umbra-sim, umbra-ros2-bridge).
#pragma once

#include <cstdint>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::sim {

/// Two bodies found overlapping: |x_a - x_b| < r_a + r_b.
struct OverlapEvent {
  double t_s = 0.0;    ///< the bridge's clock
  RobotId a, b;        ///< a < b
  double gap_m = 0.0;  ///< |x_a - x_b| - r_a - r_b, < 0
};

/// What the bridge saw of the distances between bodies.
struct SeparationRecord {
  /// Smallest |x_i - x_j| - r_i - r_j over every pair and check, m.
  double min_separation_m = 1e300;
  /// Overlap episodes: a pair that starts to overlap counts once until it separates.
  std::uint64_t overlaps = 0;
};

/// A robot's body where the bridge sees it.
struct BodyAt {
  RobotId id;
  Vec2 position_m = Vec2::Zero();
  double radius_m = 0.0;
};

class SeparationMonitor {
 public:
  /// Checks every pair. Gaps above -tolerance_m (round-off of bodies placed
  /// exactly in contact) are not overlaps; point robots never overlap.
  void Check(double now_s, std::span<const BodyAt> bodies, double tolerance_m);
  /// Overlaps found since the last call.
  std::vector<OverlapEvent> Drain();
  const SeparationRecord& record() const { return record_; }
  /// Continues a record kept before a restart.
  void Restore(const SeparationRecord& record) { record_ = record; }

 private:
  SeparationRecord record_;
  std::set<std::pair<RobotId, RobotId>> overlapping_;
  std::vector<OverlapEvent> new_overlaps_;
};

}  // namespace umbra::sim
