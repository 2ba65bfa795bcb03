#include "umbra/agent/peer_table.h"

namespace umbra::agent {

PeerRejection PeerTable::Update(const PeerSample& sample, std::uint32_t current_mission,
                                double now_s) {
  if (sample.id == self_) return PeerRejection::kOwnId;
  if (!sample.position.allFinite()) return PeerRejection::kNotFinite;
  if (sample.mission_version < current_mission) return PeerRejection::kOldMission;
  std::map<std::string, std::uint64_t>& writers = last_seq_[sample.id];
  if (const auto it = writers.find(sample.writer);
      it != writers.end() && sample.seq <= it->second) {
    return PeerRejection::kOutOfOrder;
  }
  writers[sample.writer] = sample.seq;
  peers_[sample.id] = {sample.position,  sample.seq,    sample.mission_version, now_s,
                       sample.converged, sample.motion, sample.writer};
  return PeerRejection::kNone;
}

void PeerTable::Remove(RobotId id) {
  peers_.erase(id);
  last_seq_.erase(id);
}

bool PeerTable::ForgetWriter(RobotId id, const std::string& writer) {
  if (const auto seqs = last_seq_.find(id); seqs != last_seq_.end()) seqs->second.erase(writer);
  const auto it = peers_.find(id);
  if (it == peers_.end() || it->second.writer != writer) return false;
  peers_.erase(it);
  return true;
}

std::vector<RobotId> PeerTable::ExpireOlderThan(double now_s, double timeout_s) {
  std::vector<RobotId> expired;
  for (auto it = peers_.begin(); it != peers_.end();) {
    if (now_s - it->second.heard_s > timeout_s) {
      expired.push_back(it->first);
      last_seq_.erase(it->first);
      it = peers_.erase(it);
    } else {
      ++it;
    }
  }
  return expired;
}

}  // namespace umbra::agent
