#include "umbra/core/path_exposure.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace umbra {

PathExposure::PathExposure(PreparedMixture avoid, std::size_t robots)
    : avoid_(std::move(avoid)), robots_(robots) {}

double PathExposure::Sample(std::size_t index, double t_s, const Vec2& position) {
  const double value = avoid_.Value(position);
  SampleValue(index, t_s, value);
  return value;
}

void PathExposure::SampleValue(std::size_t index, double t_s, double phi2) {
  if (index >= robots_.size()) {
    throw std::out_of_range("PathExposure: robot index " + std::to_string(index) +
                            " of a team of " + std::to_string(robots_.size()));
  }
  Track& track = robots_[index];
  if (track.last_t_s && t_s < *track.last_t_s) return;  // out of order: not integrated
  if (track.last_t_s) track.cumulative += 0.5 * (track.last_value + phi2) * (t_s - *track.last_t_s);
  track.last_t_s = t_s;
  track.last_value = phi2;
}

double PathExposure::team_cumulative() const {
  double total = 0.0;
  for (const Track& track : robots_) total += track.cumulative;
  return total;
}

double PathExposure::rate() const {
  double total = 0.0;
  for (const Track& track : robots_) total += track.last_value;
  return total;
}

}  // namespace umbra
