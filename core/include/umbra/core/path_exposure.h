// Cumulative exposure along the way (beyond the paper, its Sec. VIII): H
// rewards where the robots end, this measures what they suffer getting
// there. X_i = ∫ φ2(x_i(t)) dt by the trapezoid rule on the samples of each
// robot's path, and the team's X = Σ_i X_i.
#pragma once

#include <optional>
#include <vector>

#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"

namespace umbra {

class PathExposure {
 public:
  /// `avoid` is φ2; `robots` the team's size (robots are indices 0..robots-1).
  PathExposure(PreparedMixture avoid, std::size_t robots);

  /// Robot `index` was at `position` at `t_s` (s). Samples of one robot come
  /// in time order; one older than its last is ignored. Returns φ2(position).
  /// Throws std::out_of_range naming the index when it is not a robot.
  double Sample(std::size_t index, double t_s, const Vec2& position);
  /// The same for a φ2 value already known (AgentTerms::point_exposure).
  void SampleValue(std::size_t index, double t_s, double phi2);
  /// φ2 is `avoid` from the next sample on (a new mission version during a
  /// run); what was accumulated stays, and the interval across the change
  /// is integrated between the old value and the new.
  void SetDensity(PreparedMixture avoid) { avoid_ = std::move(avoid); }

  /// X_i, φ2 units·s: 0 until the robot's second sample.
  double cumulative(std::size_t index) const { return robots_.at(index).cumulative; }
  /// Σ_i X_i, φ2 units·s.
  double team_cumulative() const;
  /// Σ_i φ2 at each robot's latest sample: the team's exposure rate now.
  double rate() const;

 private:
  struct Track {
    std::optional<double> last_t_s;
    double last_value = 0.0;
    double cumulative = 0.0;
  };
  PreparedMixture avoid_;
  std::vector<Track> robots_;
};

}  // namespace umbra
