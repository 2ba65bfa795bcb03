// What an agent knows of the others: their latest positions, as heard.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::agent {

/// What a peer publishes for the joint projection and for keeping clear.
struct PeerMotion {
  Vec2 gradient = Vec2::Zero();  ///< its ∇_iH, gradient units
  double gradient_scale = 0.0;   ///< its 2(k1·A1 + k2·A2)
  double speed_mps = 0.0;        ///< measured with its pose
  /// How old its position was when its state arrived here, s (>= 0).
  double age_when_heard_s = 0.0;
};

/// One peer's latest state.
struct PeerEntry {
  Vec2 position = Vec2::Zero();  ///< m
  std::uint64_t seq = 0;
  std::uint32_t mission_version = 0;
  double heard_s = 0.0;          ///< local monotonic time of reception
  bool converged = false;
  PeerMotion motion;
};

/// Why an update was refused.
enum class PeerRejection { kNone, kOwnId, kOutOfOrder, kOldMission, kNotFinite };

/// Peers keyed by id. Not thread-safe: the agent guards it.
class PeerTable {
 public:
  explicit PeerTable(RobotId self) : self_(self) {}

  /// Records a state. Refuses the agent's own id, a sequence number not newer
  /// than the last one from that peer (unless the peer restarted: seq == 1),
  /// a mission version older than `current_mission`, and non-finite positions.
  PeerRejection Update(RobotId id, const Vec2& position, std::uint64_t seq,
                       std::uint32_t mission_version, std::uint32_t current_mission,
                       bool converged, double now_s, const PeerMotion& motion = {});

  /// Forgets a peer (liveliness lost or writer unmatched).
  void Remove(RobotId id);
  /// Forgets peers not heard for longer than timeout_s. Returns their ids.
  std::vector<RobotId> ExpireOlderThan(double now_s, double timeout_s);

  std::size_t size() const { return peers_.size(); }
  bool Has(RobotId id) const { return peers_.count(id) != 0; }
  const std::map<RobotId, PeerEntry>& entries() const { return peers_; }

 private:
  RobotId self_;
  std::map<RobotId, PeerEntry> peers_;
};

}  // namespace umbra::agent
