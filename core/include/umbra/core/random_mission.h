// Missions nobody chose: random convex regions, densities, robots and starts
// from a seed, for sweeps and property tests (`umbra random-mission`).
#pragma once

#include <cstdint>

#include "umbra/core/scenario.h"

namespace umbra {

struct RandomMissionOptions {
  int min_robots = 3;         ///< >= 1
  int max_robots = 12;        ///< >= min_robots
  double min_radius_m = 0.1;  ///< >= 0; min = max = 0: point robots
  double max_radius_m = 0.3;  ///< >= min_radius_m
  /// Share of robots given a radius of their own (radius_m), the others the
  /// mission's robot_radius_m; both drawn from [min_radius_m, max_radius_m].
  double own_radius_share = 0.3;
  double min_k2 = 0.5;        ///< > 0
  double max_k2 = 5.0;        ///< >= min_k2
  double max_time_s = 300.0;  ///< the controller's budget, > 0
  /// hardware.model. Unicycles get random start headings; their footprints
  /// (body + lookahead) are what is kept inside and apart. Single
  /// integrators draw exactly the missions they drew before this option.
  DriveModel drive_model = DriveModel::kSingleIntegrator;
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// A valid mission drawn from `seed` (the same seed gives the same mission):
/// a convex polygon of 3 to 8 vertices on an ellipse of semi-axes 3 to 6 m;
/// 1 to 5 interest components (σ² 0.2 to 1.5, weight 0.5 to 2) and 1 to 5
/// avoid components (σ² 0.1 to 1, weight 0.3 to 2) with means in the region;
/// k1 = 1 and k2 drawn from the options; robots with bodies inside the region
/// and at least 5 cm apart. Fewer robots than drawn when the region is too
/// small to hold them. Preconditions: options validated.
Scenario RandomMission(std::uint64_t seed, const RandomMissionOptions& options);

}  // namespace umbra
