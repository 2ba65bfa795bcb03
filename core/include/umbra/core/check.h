// One vocabulary for option checks: every Validate() words its errors the
// same way and prints values exactly (in the spirit of Drake's
// DRAKE_THROW_UNLESS and Ceres' option checks).
#pragma once

#include <string>
#include <string_view>

namespace umbra {

/// The shortest text that reads back as the same double ("1e-09", "0.1",
/// "-inf", "nan"); std::to_string would print 1e-9 as 0.000000.
std::string FormatValue(double value);

/// Throws std::invalid_argument("<field> must be <requirement>, got <value>")
/// unless `holds`, e.g. ThrowUnless(v > 0, "controller.gain", "> 0", v).
void ThrowUnless(bool holds, std::string_view field, std::string_view requirement, double value);

/// ThrowUnless(value is finite and > 0, field, "finite and > 0", value).
void RequireFinitePositive(std::string_view field, double value);

/// ThrowUnless(value is finite and >= 0, field, "finite and >= 0", value).
void RequireFiniteNonNegative(std::string_view field, double value);

}  // namespace umbra
