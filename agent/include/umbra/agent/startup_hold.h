// When an agent that has just received a mission may move.
#pragma once

#include <cstddef>
#include <optional>

namespace umbra::agent {

/// After a mission arrives, the agent holds until it has heard every robot the
/// mission lists and two more control periods have passed, or for a wait at
/// most (a dead robot must not keep the team waiting), and until the team's
/// start time, so that no agent moves on a partial view. Times are monotonic,
/// s. Not thread-safe.
class StartupHold {
 public:
  /// `wait_s` < 0: TeamTiming::kAgentStartupWait for the mission's robots.
  explicit StartupHold(double wait_s = -1.0) : configured_wait_s_(wait_s) {}

  /// A mission of `robots` robots controlled every `period_s` arrived at now_s.
  void Restart(double now_s, std::size_t robots, double period_s);
  /// The team starts moving at start_s (from Mission.start_ns).
  void SetStartTime(double start_s) { start_s_ = start_s; }
  /// `heard` robots of the mission, this one included, are heard at now_s.
  void NoteHeard(std::size_t heard, double now_s);
  /// Whether the hold is over at now_s: the team heard (or waited for) and the
  /// start time passed. Once heard, the team stays heard until Restart.
  bool Released(double now_s);

  /// Whether the team counted as heard at the last Released call.
  bool team_heard() const { return team_heard_; }
  /// When every robot of the mission had been heard (not just waited for).
  std::optional<double> team_heard_at_s() const { return team_heard_at_s_; }
  /// When a robot never heard may have started moving: the earlier of the
  /// mission's arrival and the team's start time (a restarted agent gets the
  /// old start time), or the arrival when no start time is set.
  double UnheardSince_s() const;

 private:
  double configured_wait_s_;
  double wait_s_ = 0.0;
  double settle_s_ = 0.0;
  std::size_t robots_ = 0;
  double mission_s_ = 0.0;
  double start_s_ = kNoStart;
  bool team_heard_ = false;
  std::optional<double> team_heard_at_s_;
  static constexpr double kNoStart = -1e300;
};

}  // namespace umbra::agent
