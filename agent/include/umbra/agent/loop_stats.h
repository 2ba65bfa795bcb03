// Timing of an agent's control loop, for logs and benchmarks.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "umbra/agent/peer_table.h"

namespace umbra::agent {

class LoopStats {
 public:
  /// One control step at time now_s (monotonic), `latency_s` after its pose arrived.
  void RecordStep(double now_s, double latency_s, double period_s);
  void RecordSamplesReceived(std::uint64_t count) { samples_received_ += count; }
  /// AgentState samples from peers, the ones the neighbour filter cuts.
  void RecordPeerStateReceived() { ++peer_states_received_; }
  void RecordFilterChange() { ++filter_changes_; }
  /// The AgentState writer moved to another tile, or the reader to other tiles.
  void RecordPartitionChange() { ++partition_changes_; }
  /// A peer inside the box was unmatched (tile partitions): the box reopened.
  void RecordSpuriousUnmatch() { ++spurious_unmatches_; }
  void RecordUncertifiedStep() { ++uncertified_steps_; }
  /// A sample dropped unread: invalid, or (DDS Security) written by another
  /// robot than the one it names.
  void RecordSampleRejected() { ++samples_rejected_; }
  /// A peer's AgentState the peer table refused, by reason (never kNone);
  /// kOwnId only for states from another participant.
  void RecordPeerRejection(PeerRejection reason) {
    ++peer_rejections_[static_cast<std::size_t>(reason)];
  }
  /// When the agent had heard every robot of its mission, s since it started.
  void RecordTeamHeard(double since_start_s) { team_heard_s_ = since_start_s; }
  /// The start-up hold ended at now_s (monotonic): the team runs. Later calls
  /// are ignored. Rates "_running" count from here, without the start-up,
  /// during which every agent hears the whole team.
  void RecordReleased(double now_s);

  std::uint64_t steps() const { return steps_; }
  /// Steps that came more than 1.5 periods after the previous one.
  std::uint64_t missed_periods() const { return missed_; }
  /// {steps, rate_hz, missed_periods, latency_p50_ms, latency_p99_ms,
  /// samples_received, peer_states_per_s, peer_states_per_s_running,
  /// filter_changes, partition_changes, peer_rejections {own_id, out_of_order,
  /// old_mission, not_finite}, ...}
  nlohmann::json ToJson() const;

 private:
  std::uint64_t steps_ = 0;
  std::uint64_t missed_ = 0;
  std::uint64_t samples_received_ = 0;
  std::uint64_t peer_states_received_ = 0;
  std::uint64_t filter_changes_ = 0;
  std::uint64_t partition_changes_ = 0;
  std::uint64_t spurious_unmatches_ = 0;
  std::uint64_t samples_rejected_ = 0;
  std::array<std::uint64_t, 5> peer_rejections_{};  ///< by PeerRejection
  std::uint64_t uncertified_steps_ = 0;
  double team_heard_s_ = -1.0;
  double released_s_ = -1.0;
  std::uint64_t peer_states_at_release_ = 0;
  double first_s_ = 0.0;
  double last_s_ = 0.0;
  std::vector<double> latencies_s_;
};

}  // namespace umbra::agent
