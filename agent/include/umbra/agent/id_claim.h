// How an agent started without --id claims a free robot id over DDS.
//
// The protocol, on the umbra_id_claim topic (RELIABLE, TRANSIENT_LOCAL, keyed
// by id, AUTOMATIC liveliness):
//  1. Wait for the mission, then listen until nothing new has been heard for a
//     settle window (claims of the others arrive as transient-local history).
//  2. Pick, pseudo-randomly (seeded by the participant GUID), an id of the
//     mission that no live claimant holds and no live agent publishes a state
//     for, and publish IdClaim{id, claimant = own participant GUID, stamp}.
//  3. Listen again until a settle window has passed since the claim and since
//     the last change. A competing claim on the same id beats ours when it was
//     made more than a settle window earlier (it was settled before we
//     claimed), otherwise when its claimant string is smaller. A live
//     AgentState for the id always beats a claim. Beaten: go back to 2;
//     otherwise the id is ours.
//  4. Keep the claim published while the agent runs: the agent's own
//     participant republishes the same claim (same claimant string and stamp,
//     see AgentOptions::claimant), so others see one claim change writers. A
//     claimant that dies loses liveliness (or is unmatched) and its claim is
//     free again.
// IdClaimBook holds the rules and no DDS; IdClaimer runs them over DDS.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "umbra/core/robot_id.h"
#include "umbra/transport/participant.h"

namespace umbra::agent {

/// One claim as heard on the wire.
struct ClaimRecord {
  RobotId id;
  std::string claimant;       ///< the claiming participant's GUID
  std::int64_t stamp_ns = 0;  ///< the claimant's wall clock at the claim, ns
};

/// True when claim `a` beats claim `b` on the same id: `a` was made more than
/// `settle_ns` before `b`, or, when their stamps are within `settle_ns` of each
/// other, `a`'s claimant string is smaller. Claims by one claimant never beat
/// each other.
bool ClaimBeats(const ClaimRecord& a, const ClaimRecord& b, std::int64_t settle_ns);

/// What one claimer knows of the other claims and of the running agents. Pure
/// bookkeeping, not thread-safe: IdClaimer guards it.
class IdClaimBook {
 public:
  /// `self` is this claimer's claimant string; `settle_s` (> 0) the window of
  /// ClaimBeats. Throws std::invalid_argument for an empty self or settle_s <= 0.
  IdClaimBook(std::string self, double settle_s);

  /// Records a claim published by DataWriter `writer`. A claimant holds one
  /// claim at a time: a newer stamp replaces its previous claim, an older one
  /// is ignored, and so are this claimer's own claims. Returns whether the
  /// book changed.
  bool RecordClaim(const std::string& writer, const ClaimRecord& claim);
  /// Records that DataWriter `writer` publishes the state of robot `id` (an
  /// agent runs as `id`). Returns whether the book changed.
  bool RecordState(const std::string& writer, RobotId id);
  /// Forgets every claim and state of `writer` (its liveliness was lost or it
  /// was unmatched). Returns whether the book changed.
  bool ForgetWriter(const std::string& writer);

  /// The ids of `robots` that no other live claimant holds and no live agent
  /// runs as, ascending and without duplicates.
  std::vector<RobotId> FreeIds(const std::vector<RobotId>& robots) const;
  /// Why `own` (a claim of this claimer) is beaten, e.g. "claimed by X", or
  /// nullopt while it is winning.
  std::optional<std::string> FindRival(const ClaimRecord& own) const;

  const std::string& self() const { return self_; }
  std::size_t claim_count() const { return claims_.size(); }

 private:
  struct HeldClaim {
    std::string writer;
    ClaimRecord claim;
  };
  std::string self_;
  std::int64_t settle_ns_;
  std::map<std::string, HeldClaim> claims_;          ///< by claimant
  std::map<std::string, std::set<RobotId>> states_;  ///< by state writer
};

/// Options of IdClaimer.
struct IdClaimerOptions {
  /// The claimer's own participant; use the agent's domain, profile and lease
  /// so that it matches every other agent's claims and states.
  transport::ParticipantOptions participant;
  /// The settle window, s: about twice the time discovery takes.
  double settle_s = 2.0;
  /// Claims tried before giving up.
  int max_attempts = 64;
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The outcome of IdClaimer::Claim.
struct IdClaimResult {
  enum class Status { kClaimed, kNoFreeId, kCancelled };
  Status status = Status::kCancelled;
  RobotId id;                 ///< valid when kClaimed
  std::string claimant;       ///< the won claim's claimant string, when kClaimed
  std::int64_t stamp_ns = 0;  ///< and its stamp
  std::string message;        ///< what happened, for the log
};

/// Claims a robot id on the domain with its own participant (see the protocol
/// above). Destroy it before the agent creates its participant and let the
/// agent republish the won claim: two participants in one process can deadlock
/// Fast DDS 2.9 (intra-process delivery between their built-in endpoints).
class IdClaimer {
 public:
  /// Creates the participant, the claim writer and readers of Mission, IdClaim
  /// and AgentState. Throws std::invalid_argument for bad options and
  /// std::runtime_error when DDS fails.
  explicit IdClaimer(const IdClaimerOptions& options);
  IdClaimer(const IdClaimer&) = delete;
  IdClaimer& operator=(const IdClaimer&) = delete;

  /// Blocks until an id is won, no id is free, or Cancel(). Call once.
  IdClaimResult Claim();
  /// Makes Claim() return kCancelled soon. Thread-safe.
  void Cancel();
  std::string guid() const { return participant_.guid(); }

 private:
  void OnMission(const transport::MissionSample& mission);
  void OnClaim(const transport::IdClaimSample& claim, const transport::SampleMeta& meta);
  void OnState(const transport::AgentStateSample& state, const transport::SampleMeta& meta);
  void OnWriterLost(const transport::WriterLoss& loss);
  void MarkChanged();
  /// Waits, with the lock held, until cancelled, `beaten()` holds, or the
  /// settle window has passed since `since` and since the last change.
  void WaitSettled(std::unique_lock<std::mutex>& lock, std::chrono::steady_clock::time_point since,
                   const std::function<bool()>& beaten);
  std::int64_t NextStampNs();
  std::string NoFreeIdMessage() const;

  IdClaimerOptions options_;
  transport::Participant participant_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  IdClaimBook book_;
  std::vector<RobotId> robots_;  ///< the latest mission's robot ids
  std::string mission_name_;
  std::uint32_t mission_version_ = 0;
  std::chrono::steady_clock::time_point last_change_;
  bool cancelled_ = false;
  std::int64_t last_stamp_ns_ = 0;
  std::mt19937_64 random_;

  // Endpoints last: destroyed first, so no callback outlives what it uses.
  std::unique_ptr<transport::Writer<msg::IdClaim>> claim_writer_;
  std::unique_ptr<transport::Reader<msg::Mission>> mission_reader_;
  std::unique_ptr<transport::Reader<msg::IdClaim>> claim_reader_;
  std::unique_ptr<transport::Reader<msg::AgentState>> state_reader_;
};

}  // namespace umbra::agent
