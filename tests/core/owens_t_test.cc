// umbra::internal::OwensT against Boost.Math's owens_t evaluated in long double.
#include "owens_t.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <boost/math/special_functions/owens_t.hpp>

namespace umbra::internal {
namespace {

// Reference: Boost in long double (64-bit mantissa), rounded to double.
double ReferenceT(double h, double a) {
  return static_cast<double>(
      boost::math::owens_t(static_cast<long double>(h), static_cast<long double>(a)));
}

// Right-triangle mass atan(a)/2π - T, in long double.
double ReferenceComplement(double h, double a) {
  const long double a_l = a;
  return static_cast<double>(std::atan(a_l) / (2.0L * M_PIl) -
                             boost::math::owens_t(static_cast<long double>(h), a_l));
}

// h and a on a log grid across every Patefield–Tandy region, and around the
// region boundaries and a = 1, where a method switch could leave a step.
std::vector<double> Arguments() {
  std::vector<double> values = {1e-12, 1e-6, 0.02,    0.06, 0.09,    0.125, 0.26, 0.4,   0.6,  0.67,
                                1.6,   1.7,  2.33,    2.4,  3.36,    3.4,   4.8,  0.025, 0.15, 0.36,
                                0.5,   0.9,  0.99999, 1.0,  1.00001, 8.0,   9.0,  40.0};
  const std::size_t fixed = values.size();
  for (std::size_t i = 0; i < fixed; ++i) {
    values.push_back(std::nextafter(values[i], 0.0));
    values.push_back(std::nextafter(values[i], 1e300));
  }
  for (double e = -8.0; e <= 6.0; e += 0.125) values.push_back(std::pow(10.0, e));
  return values;
}

TEST(OwensT, MatchesBoostInLongDoubleEverywhere) {
  double worst = 0.0;
  for (double h : Arguments()) {
    for (double a : Arguments()) {
      const double error = std::abs(OwensT(h, a) - ReferenceT(h, a));
      worst = std::max(worst, error);
      ASSERT_LE(error, 1e-16) << "h = " << h << ", a = " << a;
    }
  }
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_absolute_error", text.str());
}

// Early stopping of the series must hold everywhere, not only on the grid.
TEST(OwensT, MatchesBoostAtRandomPoints) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> log_h(-4.0, 1.0);
  std::uniform_real_distribution<double> log_a(-5.0, 5.0);
  for (int i = 0; i < 100000; ++i) {
    const double h = std::pow(10.0, log_h(rng));
    const double a = std::pow(10.0, log_a(rng));
    ASSERT_LE(std::abs(OwensT(h, a) - ReferenceT(h, a)), 1e-16) << "h = " << h << ", a = " << a;
  }
}

TEST(OwensT, IsEvenInHAndOddInA) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    const double h = uniform(rng);
    const double a = uniform(rng);
    EXPECT_EQ(OwensT(-h, a), OwensT(h, a));
    EXPECT_EQ(OwensT(h, -a), -OwensT(h, a));
  }
}

TEST(OwensT, HasTheClosedFormsOfOwensPaper) {
  for (double h : {0.0, 0.3, 1.0, 2.5, 7.0}) {
    const double upper = 0.5 * std::erfc(h / std::sqrt(2.0));
    // T(h, 1) = Φ(h)(1 - Φ(h))/2 and T(h, ∞) = (1 - Φ(|h|))/2.
    EXPECT_NEAR(OwensT(h, 1.0), 0.5 * upper * (1.0 - upper), 5e-17) << h;
    EXPECT_NEAR(OwensT(h, INFINITY), 0.5 * upper, 5e-17) << h;
  }
  EXPECT_NEAR(OwensT(0.0, 2.0), std::atan(2.0) / (2.0 * M_PI), 5e-17);
  EXPECT_EQ(OwensT(1.0, 0.0), 0.0);
}

TEST(RightTriangleMass, MatchesAtanMinusTWithTheAtanSplitOff) {
  double worst = 0.0;
  for (double h : Arguments()) {
    for (double a : Arguments()) {
      const RightTriangleMass mass =
          ComputeRightTriangleMass(NormalValues::At(h), NormalValues::At(a * h));
      const double value = mass.angle * std::atan(a) / (2.0 * M_PI) + mass.rest;
      const double error = std::abs(value - ReferenceComplement(h, a));
      worst = std::max(worst, error);
      ASSERT_LE(error, 1e-16) << "h = " << h << ", a = " << a;
    }
  }
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_absolute_error", text.str());
}

}  // namespace
}  // namespace umbra::internal
