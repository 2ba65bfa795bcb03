// What umbra-ros2-bridge says about a robot it holds at a zero Twist. A robot
// whose hold flips every period would log 50 lines a second, so a change to
// a state logged within the last second is left out; a new state is logged
// at once, and within a second of the last line the current state is, with
// how many changes were left out. Pure bookkeeping, no DDS.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "umbra/core/robot_id.h"

namespace umbra::ros2 {

/// Why a robot is held at a zero Twist, or kNone when it is driven.
enum class HoldReason { kNone, kNoPose, kStalePose, kOutsideRegion, kNoCommand };
const char* ToString(HoldReason reason);

class HoldLog {
 public:
  struct Line {
    HoldReason state = HoldReason::kNone;
    bool news = false;             ///< a stop of a driven robot (a warning)
    int left_out = 0;              ///< changes not logged since the last line
    double left_out_over_s = 0.0;  ///< since that line, s
  };
  /// How long a state's line keeps a change back to it quiet, s.
  static constexpr double kQuiet_s = 1.0;

  /// The hold went from `was` to `now` at `t_s` (s, non-decreasing): the line
  /// to log, if any.
  std::optional<Line> OnChange(HoldReason was, HoldReason now, double t_s);
  /// No change at `t_s`: once a second after changes were left out, the line
  /// that says where they left the robot.
  std::optional<Line> OnSteady(HoldReason current, double t_s);

 private:
  Line Emit(HoldReason state, bool news, double t_s);

  std::map<HoldReason, double> logged_s_;  ///< when each state was last logged
  double line_s_ = -1e300;
  int left_out_ = 0;
};

/// "robot 3: zero Twist: its pose stopped (4 changes in the last 1.0 s not shown)".
std::string FormatHoldLine(RobotId id, const HoldLog::Line& line);

}  // namespace umbra::ros2
