// OwnSpeedHistory against a bridge that ramps a robot's velocity towards its
// latest command (the acceleration limit of umbra-sim), with commands that
// arrive late, get lost and expire: the top speed it reports for a span is
// never below the speed the robot really reached in it.
#include "umbra/core/own_speed_history.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "test_support.h"
#include "umbra/core/geometry.h"

namespace umbra {
namespace {

constexpr double kValid_s = 0.15;
constexpr double kLatency_s = 0.05;

OwnSpeedHistory MakeHistory() {
  return OwnSpeedHistory({.command_valid_s = kValid_s, .command_latency_s = kLatency_s});
}

TEST(OwnSpeedHistory, KnowsNothingBeforeItHasAMeasurementAndEveryCommandThatCanAct) {
  OwnSpeedHistory history = MakeHistory();
  EXPECT_FALSE(history.TopSpeedOver(1.0, 0.1));
  history.RecordMeasured(0.5, 0.2);
  // No command of this process yet: another one's may still act.
  EXPECT_FALSE(history.TopSpeedOver(1.0, 0.1));
  history.RecordCommand(0.5, 0.0);
  // Commands from before 0.5 could act at a base measured before 0.7.
  EXPECT_FALSE(history.TopSpeedOver(0.6, 0.05));
  history.RecordMeasured(0.8, 0.1);
  EXPECT_EQ(history.TopSpeedOver(1.0, 0.1), 0.1);
  // A span that starts before the first measurement is not covered.
  EXPECT_FALSE(history.TopSpeedOver(1.0, 0.6));
}

TEST(OwnSpeedHistory, TakesTheFastestOfTheBaseMeasurementAndTheCommandsThatCanActSince) {
  OwnSpeedHistory history = MakeHistory();
  history.RecordCommand(0.0, 0.9);  // expired (and arrived) long before the span
  for (int k = 0; k <= 50; ++k) history.RecordMeasured(0.02 * k, 0.05);
  history.RecordCommand(0.4, 0.0);
  history.RecordCommand(0.75, 0.3);  // can still act at 0.9 - valid - latency = 0.7
  history.RecordCommand(0.95, 0.2);
  EXPECT_EQ(history.TopSpeedOver(1.0, 0.1), 0.3);
  EXPECT_EQ(history.TopSpeedOver(1.0, 0.15), 0.3);
  const double windows_s[] = {0.1, 2.0};
  const std::vector<RecentSpeed> bounds = history.Bounds(1.0, windows_s);
  ASSERT_EQ(bounds.size(), 1u);  // 2 s back is before the record
  EXPECT_EQ(bounds[0].window_s, 0.1);
  EXPECT_EQ(bounds[0].top_speed_mps, 0.3);
}

TEST(OwnSpeedHistory, NeverUnderstatesTheSpeedOfARampingBridge) {
  test::Rng rng(7);
  struct InFlight {
    double arrives_s;
    Vec2 velocity_mps;
  };
  constexpr double kStep_s = 0.002, kAccel_mps2 = 10.0, kPeriod_s = 0.1, kPose_s = 0.02;
  OwnSpeedHistory history = MakeHistory();
  std::deque<InFlight> in_flight;
  std::deque<std::pair<double, double>> true_speeds;  // (time, |v|)
  Vec2 velocity = Vec2::Zero(), setpoint = Vec2::Zero();
  double expires_s = 0.0, next_command_s = 0.0, next_pose_s = 0.0;
  int spans = 0;
  for (double t = 0.0; t < 60.0; t += kStep_s) {
    if (t >= next_command_s) {
      next_command_s += kPeriod_s;
      // Often still, sometimes a burst at up to 1 m/s.
      const double speed = test::Uniform(rng, 0, 1) < 0.7 ? 0.0 : test::Uniform(rng, 0, 1);
      const double angle = test::Uniform(rng, 0, 6.283);
      history.RecordCommand(t, speed);
      if (test::Uniform(rng, 0, 1) > 0.1)  // 10% lost
        in_flight.push_back({t + test::Uniform(rng, 0, kLatency_s),
                             speed * Vec2(std::cos(angle), std::sin(angle))});
    }
    while (!in_flight.empty() && in_flight.front().arrives_s <= t) {
      setpoint = in_flight.front().velocity_mps;
      expires_s = in_flight.front().arrives_s + kValid_s;
      in_flight.pop_front();
    }
    const Vec2 target = t > expires_s ? Vec2::Zero() : setpoint;
    Vec2 dv = target - velocity;
    if (dv.norm() > kAccel_mps2 * kStep_s) dv *= kAccel_mps2 * kStep_s / dv.norm();
    velocity += dv;
    true_speeds.emplace_back(t, velocity.norm());
    while (true_speeds.front().first < t - 2.0) true_speeds.pop_front();
    if (t >= next_pose_s) {
      next_pose_s += kPose_s;
      if (test::Uniform(rng, 0, 1) > 0.1) history.RecordMeasured(t, velocity.norm());
    }
    for (double window_s : kRecentSpeedWindows_s) {
      const std::optional<double> top = history.TopSpeedOver(t, window_s);
      if (!top) continue;
      ++spans;
      double reached = 0.0;
      for (const auto& [at_s, speed] : true_speeds)
        if (at_s >= t - window_s) reached = std::max(reached, speed);
      ASSERT_GE(*top, reached - 1e-12) << "at " << t << " s over " << window_s << " s";
    }
  }
  EXPECT_GT(spans, 100000);  // the check ran on nearly every step
}

TEST(OwnSpeedHistoryOptions, RejectsValuesOutOfRangeNamingTheField) {
  try {
    OwnSpeedHistoryOptions{.command_valid_s = 0.0}.Validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("command_valid_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OwnSpeedHistoryOptions{.command_latency_s = -1.0}.Validate(), std::invalid_argument);
  EXPECT_THROW(OwnSpeedHistoryOptions{.keep_s = NAN}.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace umbra
