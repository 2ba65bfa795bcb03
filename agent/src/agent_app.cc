#include "umbra/agent/agent_app.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "umbra/core/check.h"
#include "umbra/core/team_timing.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/topics.h"

namespace umbra::agent {
namespace {

// Warnings about bad samples are logged at most this often, s.
constexpr double kWarningInterval_s = 2.0;
// With tile partitions, how long a box reopened by a peer unmatched inside it
// stays wide, s.
constexpr double kWideHold_s = 5.0;
// How often an agent held at start says whom it still waits for, s.
constexpr double kWaitingLogInterval_s = 5.0;
// With a mission and no pose for this long, the agent says so (and again as
// often), s. A secure start can keep a first pose 5-15 s away.
constexpr double kPoseSilenceLog_s = 10.0;
// For this long after its first state, a duplicate id makes this agent yield, s.
constexpr double kDuplicateYieldWindow_s = 2.0;

template <class Msg>
transport::ReaderCallbacks<Msg> Callbacks(
    std::function<void(const transport::SampleOf<Msg>&, const transport::SampleMeta&)> on_data,
    std::function<void(const std::string&)> on_rejected) {
  transport::ReaderCallbacks<Msg> callbacks;
  callbacks.on_data = std::move(on_data);
  callbacks.on_rejected = [on_rejected](const std::string& why, const transport::SampleMeta&) {
    on_rejected(why);
  };
  return callbacks;
}

// Seconds from now until `start_ns` (ns since the epoch; 0: no start time).
double SecondsUntil(std::int64_t start_ns) {
  return start_ns > 0 ? 1e-9 * static_cast<double>(start_ns - transport::NowNs()) : 0.0;
}

// A writer GUID "prefix|entity" belongs to the participant "prefix|...".
bool FromParticipant(const std::string& writer_guid, const std::string& participant_guid) {
  return writer_guid.substr(0, writer_guid.find('|')) ==
         participant_guid.substr(0, participant_guid.find('|'));
}

}  // namespace

void AgentOptions::Validate() const {
  if (!id.valid())
    throw std::invalid_argument("--id must be a positive integer, got " + id.ToString());
  RequireFinitePositive("AgentOptions.peer_timeout_s", peer_timeout_s);
  RequireFinitePositive("AgentOptions.pose_timeout_s", pose_timeout_s);
  ThrowUnless(std::isfinite(hold_state_interval_s) && hold_state_interval_s >= 0.0,
              "--hold-state-interval", "a finite number >= 0", hold_state_interval_s);
  ThrowUnless(!std::isnan(startup_wait_s), "--startup-wait", "a number", startup_wait_s);
  ThrowUnless(!std::isnan(rejoin_after_s), "--rejoin-after", "a number", rejoin_after_s);
  ThrowUnless(rejoins >= 0, "AgentOptions.rejoins", ">= 0", rejoins);
  if (tile_partitions && !neighbour_filter)
    throw std::invalid_argument("--tile-partitions needs the neighbour filter");
  participant.Validate();
}

AgentApp::AgentApp(const AgentOptions& options)
    : options_(options),
      core_(options.id, options.neighbour_filter, options.startup_wait_s),
      state_pacer_(options.hold_state_interval_s),
      participant_(options.participant),
      duplicate_guard_(participant_.guid(), kDuplicateYieldWindow_s) {
  options_.Validate();
  CreateEndpoints();
  spdlog::info("umbra-agent {} on domain {} as {}", options_.id.value(), participant_.domain_id(),
               participant_.guid());
}

void AgentApp::CreateEndpoints() {
  command_writer_ = participant_.CreateWriter<msg::VelocityCommand>();
  // With tile partitions, in its tile's once it knows where it is
  // (spatial_partitions.h); without, in the default partition, where the
  // writer filters for the readers itself.
  state_writer_ = options_.tile_partitions
                      ? participant_.CreateWriter<msg::AgentState>({SpatialPartitions::kUnplaced})
                      : participant_.CreateWriter<msg::AgentState>();
  const auto warn = [this](const std::string& why) {
    {
      std::lock_guard lock(mutex_);
      stats_.RecordSampleRejected();
    }
    WarnRateLimited(why);
  };
  mission_reader_ = participant_.CreateReader<msg::Mission>(Callbacks<msg::Mission>(
      [this](const transport::MissionSample& m, const transport::SampleMeta&) { OnMission(m); },
      warn));
  // Only this robot's pose: its own partition at the bridge, and a filter
  // that runs on the writer where it can (for bridges without partitions).
  const transport::ContentFilter own_pose{transport::kIdFilterExpression, {options_.id.ToString()}};
  pose_reader_ = participant_.CreateReader<msg::Pose>(
      Callbacks<msg::Pose>([this](const transport::PoseSample& p,
                                  const transport::SampleMeta& meta) { OnPose(p, meta); },
                           warn),
      &own_pose, {"", transport::PosePartition(options_.id)});
  auto state_callbacks = Callbacks<msg::AgentState>(
      [this](const transport::AgentStateSample& s, const transport::SampleMeta& meta) {
        OnPeerState(s, meta);
      },
      warn);
  state_callbacks.on_writer_lost = [this](const transport::WriterLoss& loss) {
    std::lock_guard lock(mutex_);
    const bool unmatched = loss.reason == transport::LossReason::kUnmatched;
    // Unmatched by partitions (not deleted): discovery still has the writer,
    // in partitions this reader no longer lists.
    const auto known = options_.tile_partitions && unmatched
                           ? participant_.RemoteWriterPartitions(loss.writer_guid)
                           : std::nullopt;
    const bool by_partitions = known && !SpatialPartitions::Meet(reader_partitions_, *known);
    for (RobotId id : loss.ids) {
      if (by_partitions && core_.OnPeerUnmatched(id, NowS(), kWideHold_s)) {
        spdlog::warn(
            "peer {} unmatched inside the box (discovery has its writer in [{}]): listening to "
            "every tile "
            "for {:.0f} s",
            id.value(), fmt::join(*known, ", "), kWideHold_s);
        stats_.RecordSpuriousUnmatch();
        continue;
      }
      // Another writer claiming this id (a restart, an impostor) keeps the state it sent.
      if (core_.ForgetPeerWriter(id, loss.writer_guid, NowS())) {
        spdlog::info("peer {} lost ({})", id.value(), unmatched ? "unmatched" : "liveliness");
      }
    }
  };
  // Neighbours only: wide open until the first cell says how far to listen.
  const transport::ContentFilter neighbourhood{NeighbourFilter::kExpression,
                                               NeighbourFilter::Parameters(UnboundedBox())};
  if (options_.neighbour_filter) {
    if (options_.tile_partitions) reader_partitions_ = {"", SpatialPartitions::kEveryTile};
    state_reader_ = participant_.CreateReader<msg::AgentState>(std::move(state_callbacks),
                                                               &neighbourhood, reader_partitions_);
  } else {
    state_reader_ = participant_.CreateReader<msg::AgentState>(std::move(state_callbacks));
  }
  if (!options_.claimant.empty()) {  // the won claim, handed over from IdClaimer
    claim_writer_ = participant_.CreateWriter<msg::IdClaim>();
    claim_writer_->Write(transport::ToMessage(
        transport::IdClaimSample{options_.id, options_.claimant, options_.claim_stamp_ns}));
  }
  supervisor_reader_ =
      participant_.CreateReader<msg::SupervisorCommand>(Callbacks<msg::SupervisorCommand>(
          [this](const transport::SupervisorCommandSample& c, const transport::SampleMeta& meta) {
            OnSupervisor(c, meta.writer_guid);
          },
          warn));
}

double AgentApp::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void AgentApp::ReportUnheard(const StepOutput& out) {
  const double now_s = NowS();
  if (out.unheard.empty() || now_s - last_unheard_report_s_ < kWarningInterval_s) return;
  last_unheard_report_s_ = now_s;
  std::string ids;
  for (RobotId id : out.unheard) ids += " " + id.ToString();
  spdlog::warn("keeping clear of robots not heard (never, or silent since):{}", ids.substr(0, 200));
}

void AgentApp::ReportPoseSilence() {
  if (!core_.has_mission()) return;
  const double now_s = NowS();
  const double silent_s = now_s - std::max(core_.pose_heard_s(), mission_heard_s_);
  const double rejoin_s = RejoinAfterS();
  const bool rejoin = rejoin_s > 0.0 && silent_s >= rejoin_s;
  if (!rejoin &&
      (silent_s < kPoseSilenceLog_s || now_s - last_pose_silence_log_s_ < kPoseSilenceLog_s)) {
    return;
  }
  last_pose_silence_log_s_ = now_s;
  spdlog::warn("no pose of robot {} from the bridge for {:.0f} s ({} pose writers matched): {}",
               options_.id.value(), silent_s, pose_reader_->matched_writers(),
               rejoin ? "leaving the domain to join again as a new participant" : "holding");
  if (rejoin) {
    rejoin_ = true;
    stop_ = true;
  }
}

double AgentApp::RejoinAfterS() const {
  const TeamScaledDuration default_wait = options_.participant.secure_dir
                                              ? TeamTiming::kPoseSilenceRejoinSecure
                                              : TeamTiming::kPoseSilenceRejoin;
  const double base_s = options_.rejoin_after_s >= 0.0
                            ? options_.rejoin_after_s
                            : default_wait.For(core_.scenario()->robots.size());
  return base_s * static_cast<double>(1 << std::min(options_.rejoins, 3));
}

void AgentApp::WarnRateLimited(const std::string& what) {
  const double now_s = NowS();
  if (now_s - last_warning_s_ < kWarningInterval_s) return;
  last_warning_s_ = now_s;
  spdlog::warn("ignoring sample: {}", what);
}

void AgentApp::OnMission(const transport::MissionSample& mission) {
  std::lock_guard lock(mutex_);
  if (core_.SetMission(mission.scenario, mission.version, NowS())) {
    mission_heard_s_ = NowS();
    const double start_in_s = SecondsUntil(mission.start_ns);
    core_.SetStartTime(NowS() + start_in_s);
    spdlog::info("mission '{}' version {}{}", mission.scenario.name, mission.version,
                 start_in_s > 0 ? fmt::format(", starting in {:.1f} s", start_in_s) : "");
  } else if (core_.has_mission() && mission.version == core_.mission_version() &&
             mission.start_ns != mission_start_ns_) {
    // The same mission with a new start time (umbra launch starts the team
    // together once every agent is heard): keep the peers and the box.
    const double start_in_s = SecondsUntil(mission.start_ns);
    core_.SetStartTime(NowS() + start_in_s);
    spdlog::info("mission version {} now starts in {:.1f} s", mission.version, start_in_s);
  } else if (mission.version > core_.mission_version()) {
    spdlog::warn("mission version {} does not list robot {}", mission.version, options_.id.value());
  }
  if (core_.mission_version() == mission.version) mission_start_ns_ = mission.start_ns;
  wake_.notify_all();
}

void AgentApp::OnPose(const transport::PoseSample& pose, const transport::SampleMeta& meta) {
  if (pose.id != options_.id) return;  // in case the filter is not applied
  // How old the measurement is on arrival (wall clocks: the bridge's stamp).
  const double age_s =
      std::max(0.0, 1e-9 * static_cast<double>(transport::NowNs() - pose.stamp_ns));
  std::lock_guard lock(mutex_);
  core_.SetPose(pose.position_m, NowS(), pose.velocity_mps.norm(), age_s);
  pose_stamp_ns_ = pose.stamp_ns;
  pose_velocity_ = pose.velocity_mps;
  fresh_pose_ = true;
  pose_received_ns_ = meta.source_stamp_ns;
  stats_.RecordSamplesReceived(1);
  wake_.notify_all();
}

void AgentApp::OnPeerState(const transport::AgentStateSample& state,
                           const transport::SampleMeta& meta) {
  const std::int64_t measured_ns = state.pose_stamp_ns > 0 ? state.pose_stamp_ns : state.stamp_ns;
  const PeerMotion motion{
      state.gradient, state.gradient_scale, state.pose_velocity_mps.norm(),
      std::max(0.0, 1e-9 * static_cast<double>(transport::NowNs() - measured_ns))};
  std::lock_guard lock(mutex_);
  stats_.RecordSamplesReceived(1);
  if (state.id != options_.id) stats_.RecordPeerStateReceived();
  const PeerSample sample{state.id,  meta.writer_guid,      state.position_m,
                          state.seq, state.mission_version, state.converged,
                          motion};
  const PeerRejection rejection = core_.HearPeer(sample, NowS());
  if (rejection == PeerRejection::kNone && options_.tile_partitions) {
    peer_writers_[state.id] = meta.writer_guid;
  }
  const bool foreign_claim =
      rejection == PeerRejection::kOwnId && !FromParticipant(meta.writer_guid, participant_.guid());
  if (rejection != PeerRejection::kNone && (rejection != PeerRejection::kOwnId || foreign_claim)) {
    stats_.RecordPeerRejection(rejection);
  }
  if (foreign_claim) {
    if (duplicate_guard_.MustYield(state.seq, meta.writer_guid, NowS())) {
      duplicate_writer_ = meta.writer_guid;
      wake_.notify_all();
    } else {
      WarnRateLimited("another agent claims robot " + state.id.ToString() + "; it should yield");
    }
  } else if (rejection == PeerRejection::kOutOfOrder) {
    WarnRateLimited("out-of-order state from robot " + state.id.ToString());
  } else if (rejection == PeerRejection::kOldMission) {
    WarnRateLimited("state of robot " + state.id.ToString() + " is for an old mission");
  }
}

void AgentApp::OnSupervisor(const transport::SupervisorCommandSample& command,
                            const std::string& writer_guid) {
  if (!command.Addresses(options_.id)) return;
  std::lock_guard lock(mutex_);
  switch (command.kind) {
    case transport::CommandKind::kStart:
    case transport::CommandKind::kResume:
      core_.set_mode(RunMode::kRunning);
      break;
    case transport::CommandKind::kPause:
      core_.set_mode(RunMode::kPaused);
      break;
    case transport::CommandKind::kStop:
      core_.set_mode(RunMode::kStopped);
      break;
    case transport::CommandKind::kShutdown:
      // umbra launch quotes this line when it reports why the agent exited.
      spdlog::info("shutdown requested by writer {}", writer_guid);
      stop_ = true;
      wake_.notify_all();
      break;
    case transport::CommandKind::kSetLoss:
      break;  // for the bridge
  }
}

void AgentApp::Publish(const StepOutput& out, std::uint32_t mission_version, bool running,
                       std::int64_t pose_stamp_ns, const Vec2& pose_velocity, bool with_state) {
  const std::int64_t now_ns = transport::NowNs();
  const std::uint64_t seq = ++seq_;
  command_writer_->Write(transport::ToMessage(transport::VelocityCommandSample{
      options_.id, out.velocity_mps, seq, now_ns, out.command_valid_s}));
  if (!with_state) return;
  transport::AgentStateSample state;
  state.id = options_.id;
  state.mission_version = mission_version;
  state.position_m = out.position;
  state.commanded_velocity_mps = out.velocity_mps;
  state.mass1 = out.terms.interest.mass;
  state.mass2 = out.terms.avoid.mass;
  state.direction_m = out.control.normalized_direction_m;
  state.active_edges = out.control.projection.active_edges;
  state.converged = out.control.projection.kkt && out.certified && running;
  state.kkt = out.control.projection.kkt;
  state.seq = seq;
  state.stamp_ns = now_ns;
  state.radius_m = core_radius_m_;
  state.gradient = out.terms.gradient;
  state.gradient_scale = out.control.gradient_scale;
  state.pose_velocity_mps = pose_velocity;
  state.pose_stamp_ns = pose_stamp_ns;
  state.contacts = out.contacts;
  state_writer_->Write(transport::ToMessage(state));
}

std::map<RobotId, transport::Partitions> AgentApp::DiscoveredPartitions() const {
  std::map<RobotId, transport::Partitions> discovered;
  for (const auto& [id, guid] : peer_writers_) {
    if (auto names = participant_.RemoteWriterPartitions(guid))
      discovered.emplace(id, std::move(*names));
  }
  return discovered;
}

bool AgentApp::ApplyFilter(const Box& box, const transport::Partitions& partitions) {
  // Partitions first: a writer newly matched filters with the old box, which
  // the new one is heard through until it settles.
  const bool moved = options_.tile_partitions && partitions != reader_partitions_;
  if (moved) {
    {  // before the move: the unmatches it makes are judged by the new partitions
      std::lock_guard lock(mutex_);
      reader_partitions_ = partitions;
    }
    state_reader_->SetPartitions(partitions);
  }
  const std::vector<std::string> parameters = NeighbourFilter::Parameters(box);
  state_reader_->SetFilterParameters(parameters);
  spdlog::debug("listening to [{}, {}] x [{}, {}] in {} partitions", parameters[0], parameters[1],
                parameters[2], parameters[3], reader_partitions_.size());
  return moved;
}

void AgentApp::RecordCertification(const StepOutput& out) {
  if (!out.certified) stats_.RecordUncertifiedStep();
  if (out.released) stats_.RecordReleased(NowS());
  if (const auto heard_s = core_.team_heard_at_s(); heard_s && !team_heard_logged_) {
    team_heard_logged_ = true;
    stats_.RecordTeamHeard(*heard_s);
    spdlog::info("heard every robot of the mission {:.2f} s after start", *heard_s);
  }
  if (!out.released && NowS() - last_waiting_log_s_ >= kWaitingLogInterval_s) {
    last_waiting_log_s_ = NowS();
    std::string missing;
    std::size_t heard = 0;
    for (const RobotSpec& robot : core_.scenario()->robots) {
      if (robot.id == options_.id) continue;
      if (core_.HeardThisMission(robot.id)) {
        ++heard;
      } else {
        missing += " " + robot.id.ToString();
      }
    }
    spdlog::info("waiting for the team: {} peers heard{}{}", heard,
                 missing.empty() ? "" : "; not heard:", missing.substr(0, 200));
  }
}

void AgentApp::Run() {
  auto next_due = std::chrono::steady_clock::now();
  while (!stop_) {
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, next_due, [this] { return stop_.load() || !duplicate_writer_.empty(); });
    // Each step is triggered by a pose that arrives after it is due.
    fresh_pose_ = false;
    const double period_s = core_.has_mission() ? core_.scenario()->controller.period_s() : 0.05;
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(period_s));
    wake_.wait_for(lock, 2 * period,
                   [this] { return stop_.load() || fresh_pose_ || !duplicate_writer_.empty(); });
    if (!duplicate_writer_.empty()) {
      throw std::runtime_error("another agent already runs as robot " + options_.id.ToString() +
                               " (writer " + duplicate_writer_ + "); refusing to start");
    }
    next_due += period;
    if (stop_) continue;
    if (!fresh_pose_) {  // no new pose: hold, command nothing
      ReportPoseSilence();
      continue;
    }
    const std::optional<StepOutput> out = core_.Step(NowS(), options_.peer_timeout_s);
    if (!out) continue;
    const std::int64_t pose_stamp_ns = pose_received_ns_;
    const std::int64_t pose_measured_ns = pose_stamp_ns_;
    const Vec2 pose_velocity = pose_velocity_;
    core_radius_m_ = core_.radius_m();
    const std::uint32_t mission_version = core_.mission_version();
    const bool running = core_.mode() == RunMode::kRunning;
    const std::optional<Box> filter_change = core_.TakeFilterChange();
    const transport::Partitions reader_partitions =
        filter_change && options_.tile_partitions
            ? core_.ReaderPartitions(*filter_change, DiscoveredPartitions())
            : transport::Partitions{};
    const std::optional<transport::Partitions> writer_partitions = core_.TakeWriterPartitions();
    const bool with_state = state_pacer_.Due(NowS(), core_.BeforeStart(NowS()));
    RecordCertification(*out);
    ReportUnheard(*out);
    // DDS may deliver our own state to our own reader on this thread: unlock first.
    lock.unlock();
    const bool writer_moved = options_.tile_partitions && writer_partitions;
    if (writer_moved) {
      state_writer_->SetPartitions(*writer_partitions);
      spdlog::debug("AgentState writer in [{}]", fmt::join(*writer_partitions, ", "));
    }
    Publish(*out, mission_version, running, pose_measured_ns, pose_velocity, with_state);
    const bool reader_moved = filter_change && ApplyFilter(*filter_change, reader_partitions);
    lock.lock();
    duplicate_guard_.OnPublished(seq_, NowS());
    if (filter_change) stats_.RecordFilterChange();
    if (writer_moved) stats_.RecordPartitionChange();
    if (reader_moved) stats_.RecordPartitionChange();
    stats_.RecordStep(NowS(), 1e-9 * static_cast<double>(transport::NowNs() - pose_stamp_ns),
                      period_s);
    // After a stall, do not try to catch up with a burst of steps.
    const auto now = std::chrono::steady_clock::now();
    if (next_due < now - period) next_due = now;
  }
  // stats(): the listeners still count samples until the endpoints are gone.
  spdlog::info("umbra-agent {} done: {}", options_.id.value(), stats().ToJson().dump());
}

LoopStats AgentApp::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void AgentApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

}  // namespace umbra::agent
