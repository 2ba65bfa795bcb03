#include "umbra/core/check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>

namespace umbra {
namespace {

TEST(FormatValue, PrintsSmallValuesInsteadOfZeros) {
  EXPECT_EQ(FormatValue(1e-9), "1e-09");
  EXPECT_EQ(FormatValue(0.1), "0.1");
  EXPECT_EQ(FormatValue(-2.0), "-2");
  EXPECT_EQ(FormatValue(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatValue(std::nan("")), "nan");
}

TEST(FormatValue, ReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const double value = mantissa(rng) * std::pow(10.0, exponent(rng));
    EXPECT_EQ(std::strtod(FormatValue(value).c_str(), nullptr), value) << FormatValue(value);
  }
}

TEST(ThrowUnless, NamesTheFieldTheRequirementAndTheExactValue) {
  EXPECT_NO_THROW(ThrowUnless(true, "controller.gain", "> 0", -1.0));
  try {
    ThrowUnless(false, "controller.tolerance", "< 1", 1.5);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "controller.tolerance must be < 1, got 1.5");
  }
}

TEST(RequireFinite, RejectsNanInfinityAndTheWrongSign) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 0.0, -1e-9}) {
    EXPECT_THROW(RequireFinitePositive("gain", bad), std::invalid_argument) << bad;
  }
  for (double bad : {std::nan(""), -std::numeric_limits<double>::infinity(), -1e-9}) {
    EXPECT_THROW(RequireFiniteNonNegative("floor", bad), std::invalid_argument) << bad;
  }
  EXPECT_NO_THROW(RequireFinitePositive("gain", 1e-300));
  EXPECT_NO_THROW(RequireFiniteNonNegative("floor", 0.0));
  try {
    RequireFiniteNonNegative("floor", -1e-9);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "floor must be finite and >= 0, got -1e-09");
  }
}

}  // namespace
}  // namespace umbra
