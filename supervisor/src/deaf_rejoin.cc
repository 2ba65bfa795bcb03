#include "deaf_rejoin.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace umbra::supervisor {

DeafMonitorRejoiner::DeafMonitorRejoiner(Hooks hooks, report::CsvLog& events, double after_s,
                                         int max_rejoins)
    : hooks_(std::move(hooks)), events_(events), after_s_(after_s), max_rejoins_(max_rejoins) {
  if (!(after_s > 0.0) || !std::isfinite(after_s) || max_rejoins < 0) {
    throw std::invalid_argument("DeafMonitorRejoiner: after_s = " + std::to_string(after_s) +
                                " must be > 0 and max_rejoins = " + std::to_string(max_rejoins) +
                                " >= 0");
  }
  if (!hooks_.last_heard_s || !hooks_.now_s || !hooks_.rejoin)
    throw std::invalid_argument("DeafMonitorRejoiner: every hook must be set");
  deaf_since_s_ = hooks_.now_s();
}

bool DeafMonitorRejoiner::OnTick(double t_s) {
  if (rejoins_ >= max_rejoins_) return false;
  const double now_s = hooks_.now_s();
  const std::optional<double> heard_s = hooks_.last_heard_s();
  const double silent_since_s = std::max(deaf_since_s_, heard_s.value_or(deaf_since_s_));
  const double wait_s = after_s_ * static_cast<double>(1 << rejoins_);
  if (now_s - silent_since_s < wait_s) return false;
  ++rejoins_;
  deaf_since_s_ = now_s;
  spdlog::warn(
      "heard no pose and no state for {:.0f} s: leaving the domain to join again ({} of {})",
      now_s - silent_since_s, rejoins_, max_rejoins_);
  events_.row() << t_s << ",launcher_rejoin,0,heard nothing for "
                << std::lround(now_s - silent_since_s) << " s\n";
  events_.Flush();
  try {
    hooks_.rejoin();
  } catch (const std::exception& e) {  // the run goes on deaf: its records stay
    spdlog::error("could not join the domain again: {}", e.what());
    return false;
  }
  return true;
}

}  // namespace umbra::supervisor
