// Strongly typed robot identifier.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <string>

namespace umbra {

/// A robot's id as named in the scenario (a positive integer). A distinct type
/// so that an id is never confused with an index or a count.
class RobotId {
 public:
  constexpr RobotId() = default;
  constexpr explicit RobotId(std::int32_t value) : value_(value) {}
  constexpr std::int32_t value() const { return value_; }
  constexpr bool valid() const { return value_ > 0; }
  constexpr auto operator<=>(const RobotId&) const = default;
  std::string ToString() const { return std::to_string(value_); }

 private:
  std::int32_t value_ = 0;
};

}  // namespace umbra

template <>
struct std::hash<umbra::RobotId> {
  std::size_t operator()(const umbra::RobotId& id) const noexcept {
    return std::hash<std::int32_t>{}(id.value());
  }
};
