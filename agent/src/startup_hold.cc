#include "umbra/agent/startup_hold.h"

#include <algorithm>

#include "umbra/core/team_timing.h"

namespace umbra::agent {

void StartupHold::Restart(double now_s, std::size_t robots, double period_s) {
  robots_ = robots;
  wait_s_ =
      configured_wait_s_ >= 0.0 ? configured_wait_s_ : TeamTiming::kAgentStartupWait.For(robots);
  settle_s_ = 2.0 * period_s;
  mission_s_ = now_s;
  start_s_ = kNoStart;
  team_heard_ = false;
  team_heard_at_s_.reset();
}

void StartupHold::NoteHeard(std::size_t heard, double now_s) {
  if (!team_heard_at_s_ && heard >= robots_) team_heard_at_s_ = now_s;
}

bool StartupHold::Released(double now_s) {
  if (!team_heard_) {
    team_heard_ = (team_heard_at_s_ && now_s - *team_heard_at_s_ >= settle_s_) ||
                  now_s - mission_s_ >= wait_s_;
  }
  return team_heard_ && now_s >= start_s_ + settle_s_;
}

double StartupHold::UnheardSince_s() const {
  return start_s_ > kNoStart ? std::min(mission_s_, start_s_) : mission_s_;
}

bool StatePacer::Due(double now_s, bool before_start) {
  if (before_start && now_s - published_s_ < hold_interval_s_) return false;
  published_s_ = now_s;
  return true;
}

}  // namespace umbra::agent
