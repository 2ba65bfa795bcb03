#include "umbra/sim/separation_monitor.h"

#include <algorithm>

namespace umbra::sim {

void SeparationMonitor::Check(double now_s, std::span<const BodyAt> bodies, double tolerance_m) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const BodyAt& a = bodies[i];
      const BodyAt& b = bodies[j];
      const double gap = (a.position_m - b.position_m).norm() - a.radius_m - b.radius_m;
      record_.min_separation_m = std::min(record_.min_separation_m, gap);
      const auto pair = std::minmax(a.id, b.id);
      const bool overlapping = a.radius_m + b.radius_m > 0.0 && gap < -tolerance_m;
      if (overlapping && overlapping_.insert(pair).second) {
        ++record_.overlaps;
        new_overlaps_.push_back({now_s, pair.first, pair.second, gap});
      } else if (!overlapping) {
        overlapping_.erase(pair);
      }
    }
  }
}

std::vector<OverlapEvent> SeparationMonitor::Drain() {
  std::vector<OverlapEvent> drained;
  drained.swap(new_overlaps_);
  return drained;
}

}  // namespace umbra::sim
