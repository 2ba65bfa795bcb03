#include "umbra/agent/loop_stats.h"

#include <algorithm>

namespace umbra::agent {
namespace {

// Latencies kept for percentiles (a run of 10 min at 20 Hz fits).
constexpr std::size_t kMaxLatencySamples = 20000;

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

}  // namespace

void LoopStats::RecordStep(double now_s, double latency_s, double period_s) {
  if (steps_ == 0) first_s_ = now_s;
  if (steps_ > 0 && now_s - last_s_ > 1.5 * period_s) ++missed_;
  last_s_ = now_s;
  ++steps_;
  if (latencies_s_.size() < kMaxLatencySamples) latencies_s_.push_back(latency_s);
}

void LoopStats::RecordReleased(double now_s) {
  if (released_s_ >= 0.0) return;
  released_s_ = now_s;
  peer_states_at_release_ = peer_states_received_;
}

nlohmann::json LoopStats::ToJson() const {
  const double span_s = last_s_ - first_s_;
  const double running_s = released_s_ >= 0.0 ? last_s_ - released_s_ : 0.0;
  return {
      {"steps", steps_},
      {"rate_hz", span_s > 0 ? (steps_ - 1) / span_s : 0.0},
      {"missed_periods", missed_},
      {"latency_p50_ms", 1e3 * Percentile(latencies_s_, 0.5)},
      {"latency_p99_ms", 1e3 * Percentile(latencies_s_, 0.99)},
      {"samples_received", samples_received_},
      {"samples_per_s", span_s > 0 ? samples_received_ / span_s : 0.0},
      {"peer_states_received", peer_states_received_},
      {"peer_states_per_s", span_s > 0 ? peer_states_received_ / span_s : 0.0},
      {"peer_states_per_s_running",
       running_s > 0 ? (peer_states_received_ - peer_states_at_release_) / running_s : 0.0},
      {"filter_changes", filter_changes_},
      {"partition_changes", partition_changes_},
      {"spurious_unmatches", spurious_unmatches_},
      {"uncertified_steps", uncertified_steps_},
      {"samples_rejected", samples_rejected_},
      {"peer_rejections",
       {{"own_id", peer_rejections_[static_cast<std::size_t>(PeerRejection::kOwnId)]},
        {"out_of_order", peer_rejections_[static_cast<std::size_t>(PeerRejection::kOutOfOrder)]},
        {"old_mission", peer_rejections_[static_cast<std::size_t>(PeerRejection::kOldMission)]},
        {"not_finite", peer_rejections_[static_cast<std::size_t>(PeerRejection::kNotFinite)]}}},
      {"team_heard_s",
       team_heard_s_ >= 0 ? nlohmann::json(team_heard_s_) : nlohmann::json(nullptr)}};
}

}  // namespace umbra::agent
