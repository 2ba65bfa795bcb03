#include "umbra/agent/id_claim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace umbra::agent {

bool ClaimBeats(const ClaimRecord& a, const ClaimRecord& b, std::int64_t settle_ns) {
  if (a.claimant == b.claimant) return false;
  // A claim older than the window was settled before the other was made.
  if (a.stamp_ns < b.stamp_ns - settle_ns) return true;
  if (b.stamp_ns < a.stamp_ns - settle_ns) return false;
  return a.claimant < b.claimant;
}

IdClaimBook::IdClaimBook(std::string self, double settle_s) : self_(std::move(self)) {
  if (self_.empty()) throw std::invalid_argument("IdClaimBook: the claimant string is empty");
  if (!(settle_s > 0.0) || !std::isfinite(settle_s)) {
    throw std::invalid_argument("IdClaimBook: settle window must be > 0 s, got " +
                                std::to_string(settle_s));
  }
  settle_ns_ = static_cast<std::int64_t>(settle_s * 1e9);
}

bool IdClaimBook::RecordClaim(const std::string& writer, const ClaimRecord& claim) {
  if (claim.claimant == self_) return false;
  const auto it = claims_.find(claim.claimant);
  if (it != claims_.end()) {
    if (claim.stamp_ns < it->second.claim.stamp_ns) return false;
    if (claim.stamp_ns == it->second.claim.stamp_ns && claim.id == it->second.claim.id &&
        writer == it->second.writer) {
      return false;  // a repeat
    }
  }
  claims_[claim.claimant] = HeldClaim{writer, claim};
  return true;
}

bool IdClaimBook::RecordState(const std::string& writer, RobotId id) {
  return states_[writer].insert(id).second;
}

bool IdClaimBook::ForgetWriter(const std::string& writer) {
  bool changed = states_.erase(writer) > 0;
  for (auto it = claims_.begin(); it != claims_.end();) {
    if (it->second.writer == writer) {
      it = claims_.erase(it);
      changed = true;
    } else {
      ++it;
    }
  }
  return changed;
}

std::vector<RobotId> IdClaimBook::FreeIds(const std::vector<RobotId>& robots) const {
  std::set<RobotId> taken;
  for (const auto& [claimant, held] : claims_) taken.insert(held.claim.id);
  for (const auto& [writer, ids] : states_) taken.insert(ids.begin(), ids.end());
  std::set<RobotId> free;
  for (RobotId id : robots) {
    if (!taken.count(id)) free.insert(id);
  }
  return {free.begin(), free.end()};
}

std::optional<std::string> IdClaimBook::FindRival(const ClaimRecord& own) const {
  for (const auto& [writer, ids] : states_) {
    if (ids.count(own.id))
      return "an agent already runs as robot " + own.id.ToString() + " (state writer " + writer +
             ")";
  }
  for (const auto& [claimant, held] : claims_) {
    if (held.claim.id == own.id && ClaimBeats(held.claim, own, settle_ns_)) {
      return "robot " + own.id.ToString() + " is claimed by " + claimant;
    }
  }
  return std::nullopt;
}

}  // namespace umbra::agent
