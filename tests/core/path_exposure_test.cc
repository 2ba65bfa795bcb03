#include "umbra/core/path_exposure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace umbra {
namespace {

// One isotropic observer of weight w and variance σ² at the origin.
constexpr double kWeight = 3.0;
constexpr double kSigma2_m2 = 0.5;

PreparedMixture Observer(double floor = 0.0) {
  GaussianMixture mixture{floor,
                          {{Vec2::Zero(), kSigma2_m2 * Eigen::Matrix2d::Identity(), kWeight}}};
  return PreparedMixture::From(mixture);
}

// ∫ φ2 dt along x(t) = (v·t, offset), t in [-T, T], in closed form: the
// Gaussian in x integrates to an erf.
double StraightPassExposure(double speed_mps, double offset_m, double half_duration_s) {
  const double sigma_m = std::sqrt(kSigma2_m2);
  const double peak =
      kWeight / (2.0 * M_PI * kSigma2_m2) * std::exp(-0.5 * offset_m * offset_m / kSigma2_m2);
  const double reach = speed_mps * half_duration_s / sigma_m;
  return peak * sigma_m * std::sqrt(2.0 * M_PI) / speed_mps * std::erf(reach / std::sqrt(2.0));
}

TEST(PathExposure, StraightPassPastAnObserverMatchesTheClosedForm) {
  const double speed_mps = 0.4, offset_m = 0.3, half_duration_s = 5.0, dt_s = 1e-3;
  PathExposure exposure(Observer(), 2);
  const int samples = static_cast<int>(std::round(2.0 * half_duration_s / dt_s));
  for (int k = 0; k <= samples; ++k) {
    const double t_s = -half_duration_s + k * dt_s;
    exposure.Sample(0, t_s, Vec2(speed_mps * t_s, offset_m));
    exposure.Sample(1, t_s, Vec2(3.0, 4.0));  // sits in the far tail
  }
  const double exact = StraightPassExposure(speed_mps, offset_m, half_duration_s);
  // The trapezoid rule's error: dt²/12 · ∫|f''| is ~1e-7 relative here.
  EXPECT_NEAR(exposure.cumulative(0), exact, 1e-6 * exact);
  const double still = Observer().Value(Vec2(3.0, 4.0)) * 2.0 * half_duration_s;
  EXPECT_NEAR(exposure.cumulative(1), still, 1e-12 * still);
  EXPECT_NEAR(exposure.team_cumulative(), exact + still, 1e-6 * exact);
}

TEST(PathExposure, RobotStandingStillOnTheFloorAccruesFloorTimesTime) {
  PathExposure exposure(Observer(0.25), 1);
  EXPECT_EQ(exposure.cumulative(0), 0.0);
  const Vec2 far(100.0, 0.0);  // only the floor reaches here
  EXPECT_DOUBLE_EQ(exposure.Sample(0, 2.0, far), 0.25);
  EXPECT_EQ(exposure.cumulative(0), 0.0);  // one sample is no path yet
  exposure.Sample(0, 6.0, far);
  EXPECT_DOUBLE_EQ(exposure.cumulative(0), 0.25 * 4.0);
  EXPECT_DOUBLE_EQ(exposure.rate(), 0.25);
}

TEST(PathExposure, ANewDensityCountsFromTheNextSampleAndKeepsWhatWasAccumulated) {
  PathExposure exposure(Observer(0.25), 1);
  const Vec2 far(100.0, 0.0);
  exposure.Sample(0, 0.0, far);
  exposure.Sample(0, 4.0, far);  // 0.25 for 4 s
  exposure.SetDensity(Observer(1.0));
  EXPECT_DOUBLE_EQ(exposure.Sample(0, 6.0, far), 1.0);  // (0.25 + 1) / 2 for 2 s across the change
  exposure.Sample(0, 10.0, far);                        // 1 for 4 s
  EXPECT_DOUBLE_EQ(exposure.cumulative(0), 1.0 + 1.25 + 4.0);
}

TEST(PathExposure, SampleOlderThanTheLastIsNotIntegrated) {
  PathExposure exposure(Observer(), 1);
  exposure.Sample(0, 0.0, Vec2(1.0, 0.0));
  exposure.Sample(0, 1.0, Vec2(1.0, 0.0));
  const double before = exposure.cumulative(0);
  exposure.Sample(0, 0.5, Vec2::Zero());  // late and at the peak
  EXPECT_EQ(exposure.cumulative(0), before);
  exposure.Sample(0, 2.0, Vec2(1.0, 0.0));
  EXPECT_DOUBLE_EQ(exposure.cumulative(0), 2.0 * before);
}

TEST(PathExposure, UnknownRobotIndexIsRefusedByName) {
  PathExposure exposure(Observer(), 3);
  try {
    exposure.Sample(3, 0.0, Vec2::Zero());
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "PathExposure: robot index 3 of a team of 3");
  }
}

}  // namespace
}  // namespace umbra
