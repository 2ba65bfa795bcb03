// Internal: strict reading of YAML scalars, points and option sections, with
// errors that name the file, the field path and the line (ScenarioError).
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "umbra/core/geometry.h"
#include "umbra/core/scenario.h"

namespace umbra::internal {

// The range a number must lie in. NaN and ±inf break every bound.
enum class Bound { kAny, kPositive, kNonNegative, kProbability, kOpenUnit };

std::string Format(double value);

// Why `value` breaks `bound` ("must be > 0, got -1"), or nullopt.
std::optional<std::string> CheckBound(double value, Bound bound);

// One numeric key of an option section: its YAML name, bound and struct member.
template <typename T>
struct NumberField {
  const char* key;
  Bound bound;
  double T::*member;
};

// Reads typed values out of YAML nodes; every failure names the file, the
// field path and the node's line.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  static int LineOf(const YAML::Node& node) {
    if (!node.IsDefined()) return -1;
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : -1;
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& problem) const {
    throw ScenarioError(source_, field, LineOf(node), problem);
  }

  // The one place a number is read: a plain scalar, convertible, then bounded.
  double Number(const YAML::Node& node, const std::string& field, Bound bound) const {
    if (!node.IsScalar() || node.Tag() == "!") Fail(node, field, "expected a number");
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value)) {
      Fail(node, field, "expected a number, got '" + node.Scalar() + "'");
    }
    if (auto why = CheckBound(value, bound)) Fail(node, field, *why);
    return value;
  }

  // A decimal integer such as a robot id (yaml-cpp alone would read 010 as 8).
  std::int32_t Integer(const YAML::Node& node, const std::string& field) const {
    const std::string text = node.IsScalar() && node.Tag() != "!" ? node.Scalar() : "";
    std::int32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
      Fail(node, field, "expected an integer" + (text.empty() ? "" : ", got '" + text + "'"));
    }
    return value;
  }

  Vec2 Point(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, field, "expected a point [x, y]");
    return {Number(node[0], field + "[0]", Bound::kAny),
            Number(node[1], field + "[1]", Bound::kAny)};
  }

  // A list, possibly empty.
  void ExpectList(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) Fail(node, field, "expected a list");
  }

  // A mapping whose keys are all in `allowed`, each once.
  void ExpectMap(const YAML::Node& node, const std::string& field,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail(node, field, "expected a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) {
        Fail(entry.first, field.empty() ? "<document>" : field, "keys must be plain names");
      }
      const std::string key = entry.first.Scalar();
      const std::string path = field.empty() ? key : field + "." + key;
      if (!allowed.contains(key)) Fail(entry.first, path, "unknown key '" + key + "'");
      if (!seen.insert(key).second) Fail(entry.first, path, "key given twice");
    }
  }

  template <typename T, std::size_t N>
  T Section(const YAML::Node& root, const std::string& name, const NumberField<T> (&fields)[N],
            std::set<std::string> keys = {}) const {
    T options;
    const YAML::Node node = root[name];
    if (!node) return options;
    for (const auto& f : fields) keys.insert(f.key);
    ExpectMap(node, name, keys);
    for (const auto& f : fields) {
      if (node[f.key]) options.*f.member = Number(node[f.key], name + "." + f.key, f.bound);
    }
    return options;
  }

 private:
  std::string source_;
};

}  // namespace umbra::internal
