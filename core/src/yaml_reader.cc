#include "yaml_reader.h"

#include <cmath>

#include "umbra/core/check.h"

namespace umbra::internal {

std::string Format(double value) { return FormatValue(value); }

std::optional<std::string> CheckBound(double value, Bound bound) {
  if (!std::isfinite(value)) return "must be a finite number, got " + Format(value);
  const std::string got = ", got " + Format(value);
  switch (bound) {
    case Bound::kAny:
      return std::nullopt;
    case Bound::kPositive:
      if (value > 0.0) return std::nullopt;
      return "must be > 0" + got;
    case Bound::kNonNegative:
      if (value >= 0.0) return std::nullopt;
      return "must be >= 0" + got;
    case Bound::kProbability:
      if (value >= 0.0 && value < 1.0) return std::nullopt;
      return "must be a probability in [0, 1)" + got;
    case Bound::kOpenUnit:
      if (value > 0.0 && value < 1.0) return std::nullopt;
      return "must be in (0, 1)" + got;
  }
  return std::nullopt;
}

}  // namespace umbra::internal
