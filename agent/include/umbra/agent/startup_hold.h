// When an agent that has just received a mission may move.
#pragma once

#include <cstddef>
#include <optional>

namespace umbra::agent {

/// After a mission arrives, the agent holds until it has heard every robot the
/// mission lists and two more control periods have passed, or for a wait at
/// most (a dead robot must not keep the team waiting), and until two control
/// periods after the team's start time, so that no agent moves on a partial
/// view. (Before the start nobody moves, and agents publish their states
/// seldom: the two periods bring every peer's first state of the run.) Times
/// are monotonic, s. Not thread-safe.
class StartupHold {
 public:
  /// `wait_s` < 0: TeamTiming::kAgentStartupWait for the mission's robots.
  explicit StartupHold(double wait_s = -1.0) : configured_wait_s_(wait_s) {}

  /// A mission of `robots` robots controlled every `period_s` arrived at now_s.
  void Restart(double now_s, std::size_t robots, double period_s);
  /// The team starts moving at start_s (from Mission.start_ns).
  void SetStartTime(double start_s) { start_s_ = start_s; }
  /// `heard` robots of the mission, this one included, have been heard since
  /// it arrived, as of now_s.
  void NoteHeard(std::size_t heard, double now_s);
  /// Whether the hold is over at now_s: the team heard (or waited for) and two
  /// periods since the start time passed. Once heard, the team stays heard
  /// until Restart.
  bool Released(double now_s);
  /// Whether the team has a start time still to come at now_s: until then no
  /// robot of it moves.
  bool BeforeStart(double now_s) const { return now_s < start_s_; }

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

/// How often the agent's state goes out: every control step once the team has
/// started; before its start time, when nobody moves and every agent still
/// listens to every robot, at most once an interval. Times are monotonic, s.
/// Not thread-safe.
class StatePacer {
 public:
  /// Precondition: hold_interval_s >= 0 (0: every step).
  explicit StatePacer(double hold_interval_s) : hold_interval_s_(hold_interval_s) {}
  /// Whether a step at now_s publishes its state (and counts as published).
  bool Due(double now_s, bool before_start);

 private:
  double hold_interval_s_;
  double published_s_ = -1e300;
};

}  // namespace umbra::agent
