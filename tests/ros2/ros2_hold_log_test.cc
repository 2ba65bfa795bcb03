// What umbra-ros2-bridge logs of a robot's holds (hold_log.h): every stop of
// a driven robot and every new state at once; a hold that flips every
// period (20 ms) costs a line a second, not fifty, and the line says where
// the flipping left the robot.
#include <gtest/gtest.h>

#include <vector>

#include "umbra/ros2/hold_log.h"

namespace umbra::ros2 {
namespace {

constexpr double kPeriod_s = 0.02;

struct Logged {
  double t_s;
  HoldLog::Line line;
};

// Flips between driven and the watchdog's hold every period for duration_s.
std::vector<Logged> Flap(HoldLog& log, HoldReason& state, double from_s, double duration_s) {
  std::vector<Logged> lines;
  for (double t = from_s; t < from_s + duration_s; t += kPeriod_s) {
    const HoldReason next = state == HoldReason::kNone ? HoldReason::kNoCommand : HoldReason::kNone;
    if (auto line = log.OnChange(state, next, t)) lines.push_back({t, *line});
    state = next;
  }
  return lines;
}

TEST(HoldLog, AHoldFlippingEveryPeriodCostsALineASecondNotFifty) {
  HoldLog log;
  HoldReason state = HoldReason::kNone;
  const std::vector<Logged> lines = Flap(log, state, 0.0, 5.0);  // 250 changes
  // Both states at once, then each again at most once a second.
  ASSERT_GE(lines.size(), 2u);
  EXPECT_LE(lines.size(), 12u);
  EXPECT_EQ(lines[0].line.state, HoldReason::kNoCommand);
  EXPECT_TRUE(lines[0].line.news);
  EXPECT_EQ(lines[1].line.state, HoldReason::kNone);
  int shown_or_left_out = 0;
  for (const Logged& l : lines) shown_or_left_out += 1 + l.line.left_out;
  EXPECT_LE(shown_or_left_out, 250);
  // The rest, at most a second's worth, are still to be told.
  EXPECT_GE(shown_or_left_out, 250 - static_cast<int>(HoldLog::kQuiet_s / kPeriod_s));
}

TEST(HoldLog, ANewStateIsLoggedAtOnceEvenWhileFlipping) {
  HoldLog log;
  HoldReason state = HoldReason::kNone;
  Flap(log, state, 0.0, 0.5);
  const std::optional<HoldLog::Line> stale = log.OnChange(state, HoldReason::kStalePose, 0.5);
  ASSERT_TRUE(stale.has_value());
  EXPECT_EQ(stale->state, HoldReason::kStalePose);
  EXPECT_GT(stale->left_out, 0);
}

TEST(HoldLog, WhereTheFlippingLeftTheRobotIsToldWithinASecond) {
  HoldLog log;
  HoldReason state = HoldReason::kNone;
  Flap(log, state, 0.0, 0.5);
  const double stopped_s = 0.5;
  std::optional<HoldLog::Line> told;
  double told_s = 0.0;
  for (double t = stopped_s; t < stopped_s + 2.0 && !told; t += kPeriod_s) {
    told = log.OnSteady(state, t);
    told_s = t;
  }
  ASSERT_TRUE(told.has_value());
  EXPECT_EQ(told->state, state);
  EXPECT_GT(told->left_out, 0);
  EXPECT_LE(told_s - stopped_s, HoldLog::kQuiet_s + kPeriod_s);
  // Then it is quiet: nothing left to tell.
  EXPECT_FALSE(log.OnSteady(state, told_s + 5.0).has_value());
}

TEST(HoldLog, HoldsBeforeTheFirstCommandAreNotNewsAndTheLineNamesTheReason) {
  HoldLog log;
  const std::optional<HoldLog::Line> pose =
      log.OnChange(HoldReason::kNoPose, HoldReason::kNoCommand, 0.0);
  ASSERT_TRUE(pose.has_value());
  EXPECT_FALSE(pose->news);
  EXPECT_EQ(FormatHoldLine(RobotId(3), *pose), "robot 3: zero Twist: no valid command (watchdog)");
  const HoldLog::Line summary{HoldReason::kStalePose, true, 4, 1.0};
  EXPECT_EQ(FormatHoldLine(RobotId(3), summary),
            "robot 3: zero Twist: its pose stopped (4 changes in the last 1.0 s not shown)");
  EXPECT_EQ(FormatHoldLine(RobotId(2), {HoldReason::kNone, false, 0, 0.0}), "robot 2: driven");
}

}  // namespace
}  // namespace umbra::ros2
