#include "umbra/ros2/hold_log.h"

#include <fmt/format.h>

namespace umbra::ros2 {

const char* ToString(HoldReason reason) {
  switch (reason) {
    case HoldReason::kNone:
      return "driven";
    case HoldReason::kNoPose:
      return "no pose received yet";
    case HoldReason::kStalePose:
      return "its pose stopped";
    case HoldReason::kOutsideRegion:
      return "its pose is outside the region";
    case HoldReason::kNoCommand:
      return "no valid command (watchdog)";
  }
  return "?";
}

std::optional<HoldLog::Line> HoldLog::OnChange(HoldReason was, HoldReason now, double t_s) {
  const auto logged = logged_s_.find(now);
  if (logged != logged_s_.end() && t_s - logged->second < kQuiet_s) {
    ++left_out_;
    return std::nullopt;
  }
  // A stop of a driven robot is news; the holds before its first command are not.
  return Emit(now, was == HoldReason::kNone && now != HoldReason::kNone, t_s);
}

std::optional<HoldLog::Line> HoldLog::OnSteady(HoldReason current, double t_s) {
  if (left_out_ == 0 || t_s - line_s_ < kQuiet_s) return std::nullopt;
  return Emit(current, current != HoldReason::kNone, t_s);
}

HoldLog::Line HoldLog::Emit(HoldReason state, bool news, double t_s) {
  const Line line{state, news, left_out_, t_s - line_s_};
  logged_s_[state] = t_s;
  line_s_ = t_s;
  left_out_ = 0;
  return line;
}

std::string FormatHoldLine(RobotId id, const HoldLog::Line& line) {
  std::string text =
      line.state == HoldReason::kNone
          ? fmt::format("robot {}: driven", id.value())
          : fmt::format("robot {}: zero Twist: {}", id.value(), ToString(line.state));
  if (line.left_out > 0)
    text += fmt::format(" ({} changes in the last {:.1f} s not shown)", line.left_out,
                        line.left_out_over_s);
  return text;
}

}  // namespace umbra::ros2
