#include "umbra/core/unicycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace umbra {

Vec2 HeadingVector(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }

UnicycleCommand ToUnicycle(const Vec2& point_velocity_mps, double heading_rad, double lookahead_m,
                           double max_turn_rate_rps) {
  const Vec2 h = HeadingVector(heading_rad);
  const Vec2 across(-h.y(), h.x());
  UnicycleCommand command{point_velocity_mps.dot(h), point_velocity_mps.dot(across) / lookahead_m,
                          1.0};
  if (std::abs(command.turn_rps) > max_turn_rate_rps) {
    command.scale = max_turn_rate_rps / std::abs(command.turn_rps);
    command.forward_mps *= command.scale;
    command.turn_rps = std::copysign(max_turn_rate_rps, command.turn_rps);
  }
  return command;
}

UnicycleGroupMotion AdvanceUnicycleGroup(std::span<const double> headings_rad,
                                         std::span<const Vec2> point_velocities_mps,
                                         double duration_s, int substeps, double lookahead_m,
                                         double max_turn_rate_rps) {
  UnicycleGroupMotion motion{{headings_rad.begin(), headings_rad.end()}, 0.0};
  const double dt_s = duration_s / substeps;
  std::vector<double> turn_rps(headings_rad.size());
  for (int step = 0; step < substeps; ++step) {
    double scale = 1.0;
    for (std::size_t i = 0; i < turn_rps.size(); ++i) {
      const UnicycleCommand c = ToUnicycle(point_velocities_mps[i], motion.headings_rad[i],
                                           lookahead_m, max_turn_rate_rps);
      scale = std::min(scale, c.scale);
      turn_rps[i] = c.turn_rps / c.scale;  // unscaled: the group's scale applies below
    }
    for (std::size_t i = 0; i < turn_rps.size(); ++i) {
      motion.headings_rad[i] = std::remainder(motion.headings_rad[i] + scale * turn_rps[i] * dt_s,
                                              2.0 * std::numbers::pi);
    }
    motion.fraction += scale / substeps;
  }
  return motion;
}

}  // namespace umbra
