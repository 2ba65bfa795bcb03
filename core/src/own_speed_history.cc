#include "umbra/core/own_speed_history.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace umbra {

void OwnSpeedHistoryOptions::Validate() const {
  const auto require = [](bool ok, const char* field, double value) {
    if (!ok) {
      throw std::invalid_argument(std::string("OwnSpeedHistoryOptions.") + field + " = " +
                                  std::to_string(value) + " is out of range");
    }
  };
  require(std::isfinite(command_valid_s) && command_valid_s > 0.0, "command_valid_s",
          command_valid_s);
  require(std::isfinite(command_latency_s) && command_latency_s >= 0.0, "command_latency_s",
          command_latency_s);
  require(std::isfinite(keep_s) && keep_s > 0.0, "keep_s", keep_s);
}

OwnSpeedHistory::OwnSpeedHistory(OwnSpeedHistoryOptions options) : options_(options) {
  options_.Validate();
}

void OwnSpeedHistory::RecordMeasured(double measured_s, double speed_mps) {
  // Out of order (a late pose): the history stays sorted by time.
  if (!measured_.empty() && measured_s < measured_.back().at_s) return;
  measured_.push_back({measured_s, speed_mps});
  Forget(measured_s);
}

void OwnSpeedHistory::RecordCommand(double sent_s, double speed_mps) {
  if (!commands_since_s_) commands_since_s_ = sent_s;
  commands_.push_back({sent_s, speed_mps});
  Forget(sent_s);
}

void OwnSpeedHistory::Forget(double now_s) {
  const double oldest_s = now_s - options_.keep_s;
  // Keep the last measurement before the horizon: it starts the oldest span.
  while (measured_.size() > 1 && measured_[1].at_s <= oldest_s) measured_.pop_front();
  const double commands_oldest_s = oldest_s - options_.command_valid_s - options_.command_latency_s;
  while (!commands_.empty() && commands_.front().at_s < commands_oldest_s) commands_.pop_front();
}

std::optional<double> OwnSpeedHistory::TopSpeedOver(double now_s, double window_s) const {
  const double start_s = now_s - window_s;
  // The last measurement at or before the start.
  const auto after = std::upper_bound(measured_.begin(), measured_.end(), start_s,
                                      [](double t, const Sample& s) { return t < s.at_s; });
  if (after == measured_.begin()) return std::nullopt;
  const Sample& base = *(after - 1);
  if (base.at_s < now_s - options_.keep_s) return std::nullopt;
  // Commands that were still acting at the base: sent within their validity
  // and the transport's latency before it.
  const double acting_from_s = base.at_s - options_.command_valid_s - options_.command_latency_s;
  if (!commands_since_s_ || *commands_since_s_ > acting_from_s) return std::nullopt;
  double top_mps = base.speed_mps;
  for (const Sample& c : commands_) {
    if (c.at_s >= acting_from_s) top_mps = std::max(top_mps, c.speed_mps);
  }
  return top_mps;
}

std::vector<RecentSpeed> OwnSpeedHistory::Bounds(double now_s,
                                                 std::span<const double> windows_s) const {
  std::vector<RecentSpeed> bounds;
  for (double window_s : windows_s) {
    if (const std::optional<double> top = TopSpeedOver(now_s, window_s))
      bounds.push_back({window_s, *top});
  }
  return bounds;
}

}  // namespace umbra
