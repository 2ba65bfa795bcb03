// Differential-drive (unicycle) robots driven by a velocity controller: the
// near-identity transform (as the Robotarium uses it). The controller moves
// the point `lookahead_m` ahead of the wheel axis, p = a + l·h(θ); the wheels
// take v = u·h and ω = u·h⊥/l, which makes ṗ = u exactly. Where ω would exceed
// the turn-rate limit both are scaled by one factor, so the point still moves
// along u, only slower: every bound that is linear and homogeneous in the
// velocity (the edges, the closing-speed bounds of contact_safety.h, a joint
// step's linearised contacts) still holds.
#pragma once

#include <span>
#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// The wheel command for one point velocity.
struct UnicycleCommand {
  double forward_mps = 0.0;  ///< v, along the heading
  double turn_rps = 0.0;     ///< ω, counter-clockwise, rad/s
  double scale = 1.0;        ///< in (0, 1]: the fraction of u the point gets
};

/// The unit heading vector h(θ) = (cos θ, sin θ).
Vec2 HeadingVector(double heading_rad);

/// The wheel command that moves the controlled point at `point_velocity_mps`
/// (scaled down uniformly so that |ω| <= max_turn_rate_rps). Preconditions:
/// lookahead_m > 0, max_turn_rate_rps > 0, all finite.
UnicycleCommand ToUnicycle(const Vec2& point_velocity_mps, double heading_rad, double lookahead_m,
                           double max_turn_rate_rps);

/// Unicycles moved together, each commanded a constant point velocity for
/// `duration_s`, integrated in `substeps` equal steps. Robots of one group
/// share each substep's scale (the smallest of the group), so a group's joint
/// displacement stays a fraction of the commanded one.
struct UnicycleGroupMotion {
  std::vector<double> headings_rad;  ///< after the motion
  double fraction = 1.0;             ///< the point moved fraction·u·duration_s
};

/// Integrates one group (headings and commands in the same order).
/// Preconditions: as ToUnicycle; duration_s >= 0; substeps >= 1.
UnicycleGroupMotion AdvanceUnicycleGroup(std::span<const double> headings_rad,
                                         std::span<const Vec2> point_velocities_mps,
                                         double duration_s, int substeps, double lookahead_m,
                                         double max_turn_rate_rps);

}  // namespace umbra
