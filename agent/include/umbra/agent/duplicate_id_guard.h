// Two agents that run as one robot: which one keeps the id.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace umbra::agent {

/// During this agent's start-up (until `startup_s` after its first published
/// state), a state of its own id from another participant decides: the agent
/// that has run longer (sent more states; on a tie, the smaller writer GUID)
/// keeps the id, and this one yields. Later, a foreign state is ignored: it
/// comes from a misbehaving peer, or from a newcomer that will yield itself.
/// Not thread-safe.
class DuplicateIdGuard {
 public:
  /// Precondition: startup_s >= 0.
  explicit DuplicateIdGuard(std::string own_writer_guid, double startup_s = 2.0);

  /// This agent published its state number `seq` at monotonic time now_s (s).
  void OnPublished(std::uint64_t seq, double now_s);
  /// Whether a state of this robot's id, number `seq` of writer `writer_guid`
  /// of another participant, arriving at now_s, means this agent must yield.
  bool MustYield(std::uint64_t seq, const std::string& writer_guid, double now_s) const;
  /// Whether this agent is still starting at now_s.
  bool Starting(double now_s) const;

 private:
  std::string own_writer_guid_;
  double startup_s_;
  std::uint64_t published_seq_ = 0;
  std::optional<double> first_published_s_;
};

}  // namespace umbra::agent
