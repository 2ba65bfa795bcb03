// How hard the observers see a point of a path, in shades (figure.svg and
// replay.html draw the same ones): φ2 without its floor, in kSeenLevels steps
// of the largest φ2 among the run's points.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "umbra/core/gaussian_mixture.h"

namespace umbra::report::detail {

inline constexpr int kSeenLevels = 8;

class SeenScale {
 public:
  /// Points no observer sees (φ2 below 1e-3 of the observers' peak) leave the
  /// scale empty: nothing is shaded.
  SeenScale(const GaussianMixture& avoid, std::span<const Vec2> points)
      : avoid_(PreparedMixture::From(avoid)) {
    avoid_.floor = 0.0;  // a floor is the same everywhere
    double peak = 0.0;
    for (const GaussianComponent& c : avoid.components) peak = std::max(peak, avoid_.Value(c.mean));
    for (const Vec2& q : points) largest_ = std::max(largest_, avoid_.Value(q));
    if (!(peak > 0.0) || largest_ < 1e-3 * peak) largest_ = 0.0;
  }

  /// Whether anything is shaded.
  bool empty() const { return !(largest_ > 0.0); }
  /// φ2 of the darkest shade.
  double largest() const { return largest_; }
  /// 0 (unseen) to kSeenLevels (the darkest).
  int Level(const Vec2& q) const {
    if (empty()) return 0;
    return std::min(kSeenLevels,
                    static_cast<int>(std::floor(kSeenLevels * avoid_.Value(q) / largest_)));
  }

 private:
  PreparedMixture avoid_;
  double largest_ = 0.0;
};

}  // namespace umbra::report::detail
