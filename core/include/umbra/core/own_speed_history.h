// What a robot's own commands say about how fast it can have been moving.
// The bridge only ramps a robot's velocity towards its latest valid command
// (or zero) and clips it at walls and at the speed limit, so over any span
// its speed stays within the largest of its speed measured at the span's
// start and the commands that can have acted during the span. A robot that
// has been told to stand still therefore cannot have drifted as far as its
// acceleration limit alone would allow (contact_safety.h: that bound jams
// agile robots that touch).
#pragma once

#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace umbra {

/// No faster than `top_speed_mps` over the last `window_s` seconds.
struct RecentSpeed {
  double window_s = 0.0;       ///< s (> 0)
  double top_speed_mps = 0.0;  ///< m/s (>= 0)
};

/// The spans an agent bounds its speed over, s: as long as a neighbour's
/// information is old, and longer.
inline constexpr double kRecentSpeedWindows_s[] = {0.05, 0.1, 0.2, 0.4, 0.8, 1.6};

struct OwnSpeedHistoryOptions {
  /// How long a command acts at most after it is received, s (> 0).
  double command_valid_s = 0.125;
  /// How late a command may reach the bridge after it was sent, s (>= 0).
  double command_latency_s = 1.0;
  /// How far back the history is kept, s (> the longest window asked for).
  double keep_s = 3.0;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// Measured speeds and sent commands of one robot, on one monotonic clock.
class OwnSpeedHistory {
 public:
  explicit OwnSpeedHistory(OwnSpeedHistoryOptions options = {});

  /// A speed measured at `measured_s` (a pose's time, not when it arrived).
  void RecordMeasured(double measured_s, double speed_mps);
  /// A command of speed `speed_mps` sent at `sent_s`. The first call starts
  /// the record: commands before it (another process's) are unknown.
  void RecordCommand(double sent_s, double speed_mps);

  /// The top speed over the last `window_s` before `now_s`, if the record
  /// covers it: a measurement at or before the window's start, and every
  /// command that can have acted since then.
  std::optional<double> TopSpeedOver(double now_s, double window_s) const;
  /// TopSpeedOver for each window (ascending), those the record covers.
  std::vector<RecentSpeed> Bounds(double now_s, std::span<const double> windows_s) const;

  const OwnSpeedHistoryOptions& options() const { return options_; }

 private:
  struct Sample {
    double at_s;
    double speed_mps;
  };
  void Forget(double now_s);

  OwnSpeedHistoryOptions options_;
  std::deque<Sample> measured_;
  std::deque<Sample> commands_;
  std::optional<double> commands_since_s_;
};

}  // namespace umbra
