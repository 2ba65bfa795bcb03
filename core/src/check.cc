#include "umbra/core/check.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace umbra {

std::string FormatValue(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

void ThrowUnless(bool holds, std::string_view field, std::string_view requirement, double value) {
  if (holds) return;
  std::string message(field);
  message.append(" must be ").append(requirement).append(", got ").append(FormatValue(value));
  throw std::invalid_argument(message);
}

void RequireFinitePositive(std::string_view field, double value) {
  ThrowUnless(std::isfinite(value) && value > 0.0, field, "finite and > 0", value);
}

void RequireFiniteNonNegative(std::string_view field, double value) {
  ThrowUnless(std::isfinite(value) && value >= 0.0, field, "finite and >= 0", value);
}

}  // namespace umbra
