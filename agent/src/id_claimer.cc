// IdClaimer: the id-claim protocol of id_claim.h over DDS.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "umbra/agent/id_claim.h"
#include "umbra/core/check.h"
#include "umbra/transport/convert.h"

namespace umbra::agent {
namespace {

using Clock = std::chrono::steady_clock;

// How often WaitSettled looks at the number of matched claimers.
constexpr auto kPollPeriod = std::chrono::milliseconds(100);
// However busy discovery is, a wait ends after this many settle windows.
constexpr int kMaxWindowsPerWait = 10;

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string JoinIds(const std::vector<RobotId>& ids) {
  std::string out;
  for (RobotId id : ids) out += (out.empty() ? "" : ", ") + id.ToString();
  return out;
}

}  // namespace

void IdClaimerOptions::Validate() const {
  RequireFinitePositive("--claim-window", settle_s);
  ThrowUnless(max_attempts >= 1, "IdClaimerOptions.max_attempts", ">= 1", max_attempts);
  participant.Validate();
}

IdClaimer::IdClaimer(const IdClaimerOptions& options)
    : options_((options.Validate(), options)),
      participant_(options.participant),
      book_(participant_.guid(), options.settle_s),
      last_change_(Clock::now()),
      random_(std::hash<std::string>{}(participant_.guid())) {
  claim_writer_ = participant_.CreateWriter<msg::IdClaim>();
  transport::ReaderCallbacks<msg::Mission> mission;
  mission.on_data = [this](const transport::MissionSample& m, const transport::SampleMeta&) {
    OnMission(m);
  };
  mission_reader_ = participant_.CreateReader<msg::Mission>(std::move(mission));
  transport::ReaderCallbacks<msg::IdClaim> claims;
  claims.on_data = [this](const transport::IdClaimSample& c, const transport::SampleMeta& meta) {
    OnClaim(c, meta);
  };
  claims.on_writer_lost = [this](const transport::WriterLoss& loss) { OnWriterLost(loss); };
  claim_reader_ = participant_.CreateReader<msg::IdClaim>(std::move(claims));
  transport::ReaderCallbacks<msg::AgentState> states;
  states.on_data = [this](const transport::AgentStateSample& s, const transport::SampleMeta& meta) {
    OnState(s, meta);
  };
  states.on_writer_lost = [this](const transport::WriterLoss& loss) { OnWriterLost(loss); };
  state_reader_ = participant_.CreateReader<msg::AgentState>(std::move(states));
}

void IdClaimer::Cancel() {
  std::lock_guard lock(mutex_);
  cancelled_ = true;
  wake_.notify_all();
}

void IdClaimer::MarkChanged() {
  last_change_ = Clock::now();
  wake_.notify_all();
}

void IdClaimer::OnMission(const transport::MissionSample& mission) {
  std::vector<RobotId> robots;
  for (const RobotSpec& robot : mission.scenario.robots) robots.push_back(robot.id);
  std::lock_guard lock(mutex_);
  if (!robots_.empty() && mission.version <= mission_version_) return;
  robots_ = std::move(robots);
  mission_name_ = mission.scenario.name;
  mission_version_ = mission.version;
  MarkChanged();
}

void IdClaimer::OnClaim(const transport::IdClaimSample& claim, const transport::SampleMeta& meta) {
  std::lock_guard lock(mutex_);
  if (book_.RecordClaim(meta.writer_guid, {claim.id, claim.claimant, claim.stamp_ns})) {
    spdlog::debug("claim of robot {} by {}", claim.id.value(), claim.claimant);
    MarkChanged();
  }
}

void IdClaimer::OnState(const transport::AgentStateSample& state,
                        const transport::SampleMeta& meta) {
  std::lock_guard lock(mutex_);
  if (book_.RecordState(meta.writer_guid, state.id)) MarkChanged();
}

void IdClaimer::OnWriterLost(const transport::WriterLoss& loss) {
  std::lock_guard lock(mutex_);
  if (book_.ForgetWriter(loss.writer_guid)) MarkChanged();
}

std::int64_t IdClaimer::NextStampNs() {
  // Strictly increasing, so that the newest claim of this claimant is the largest.
  last_stamp_ns_ = std::max(transport::NowNs(), last_stamp_ns_ + 1);
  return last_stamp_ns_;
}

void IdClaimer::WaitSettled(std::unique_lock<std::mutex>& lock, Clock::time_point since,
                            const std::function<bool()>& beaten) {
  const Clock::duration window = Seconds(options_.settle_s);
  const Clock::time_point latest = since + kMaxWindowsPerWait * window;
  std::size_t matched = claim_reader_->matched_writers();
  while (!cancelled_ && !(beaten && beaten())) {
    const Clock::time_point now = Clock::now();
    // A claimer discovered late may still be about to deliver its claims.
    if (const std::size_t m = claim_reader_->matched_writers(); m != matched) {
      matched = m;
      last_change_ = now;
    }
    const Clock::time_point settled = std::min(std::max(since, last_change_) + window, latest);
    if (now >= settled) return;
    wake_.wait_until(lock, std::min(settled, now + kPollPeriod));
  }
}

std::string IdClaimer::NoFreeIdMessage() const {
  return "no free robot id: mission '" + mission_name_ + "' (version " +
         std::to_string(mission_version_) + ") lists " + std::to_string(robots_.size()) +
         " robots (" + JoinIds(robots_) +
         ") and every one is claimed by a live agent; start fewer agents or add robots to the "
         "mission";
}

IdClaimResult IdClaimer::Claim() {
  using Status = IdClaimResult::Status;
  std::unique_lock lock(mutex_);
  if (robots_.empty()) spdlog::info("no --id given: waiting for the mission to claim a robot id");
  wake_.wait(lock, [this] { return cancelled_ || !robots_.empty(); });
  // Listen first: the others' claims arrive as transient-local history.
  WaitSettled(lock, Clock::now(), nullptr);
  for (int attempt = 1; attempt <= options_.max_attempts && !cancelled_; ++attempt) {
    const std::vector<RobotId> free = book_.FreeIds(robots_);
    if (free.empty()) return {Status::kNoFreeId, RobotId(), "", 0, NoFreeIdMessage()};
    const ClaimRecord own{free[random_() % free.size()], book_.self(), NextStampNs()};
    const Clock::time_point claimed_at = Clock::now();
    // DDS may deliver our own claim to our own reader on this thread: unlock.
    lock.unlock();
    const bool written = claim_writer_->Write(
        transport::ToMessage(transport::IdClaimSample{own.id, own.claimant, own.stamp_ns}));
    lock.lock();
    if (!written)
      throw std::runtime_error("could not publish the claim of robot " + own.id.ToString());
    spdlog::info("claiming robot {} ({} free: {})", own.id.value(), free.size(), JoinIds(free));
    std::optional<std::string> rival;
    WaitSettled(lock, claimed_at, [&] { return (rival = book_.FindRival(own)).has_value(); });
    if (cancelled_) break;
    if (!rival) {
      return {Status::kClaimed, own.id, own.claimant, own.stamp_ns,
              "claimed robot " + own.id.ToString() + " of mission '" + mission_name_ + "' after " +
                  std::to_string(attempt) + (attempt == 1 ? " attempt" : " attempts")};
    }
    spdlog::info("{}; trying another id", *rival);
  }
  if (cancelled_)
    return {Status::kCancelled, RobotId(), "", 0, "cancelled while claiming a robot id"};
  return {
      Status::kNoFreeId, RobotId(), "", 0,
      "gave up claiming a robot id after " + std::to_string(options_.max_attempts) + " attempts"};
}

}  // namespace umbra::agent
