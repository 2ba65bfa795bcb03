#include "umbra/agent/peer_table.h"

namespace umbra::agent {

PeerRejection PeerTable::Update(RobotId id, const Vec2& position, std::uint64_t seq,
                                std::uint32_t mission_version, std::uint32_t current_mission,
                                bool converged, double now_s, const PeerMotion& motion) {
  if (id == self_) return PeerRejection::kOwnId;
  if (!position.allFinite()) return PeerRejection::kNotFinite;
  if (mission_version < current_mission) return PeerRejection::kOldMission;
  auto it = peers_.find(id);
  if (it != peers_.end() && seq <= it->second.seq && seq != 1) return PeerRejection::kOutOfOrder;
  PeerEntry& entry = peers_[id];
  entry = {position, seq, mission_version, now_s, converged, motion};
  return PeerRejection::kNone;
}

void PeerTable::Remove(RobotId id) { peers_.erase(id); }

std::vector<RobotId> PeerTable::ExpireOlderThan(double now_s, double timeout_s) {
  std::vector<RobotId> expired;
  for (auto it = peers_.begin(); it != peers_.end();) {
    if (now_s - it->second.heard_s > timeout_s) {
      expired.push_back(it->first);
      it = peers_.erase(it);
    } else {
      ++it;
    }
  }
  return expired;
}

}  // namespace umbra::agent
