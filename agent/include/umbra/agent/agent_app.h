// `umbra-agent`: one robot, one DDS participant, its own control.
#pragma once

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "umbra/agent/agent_core.h"
#include "umbra/agent/duplicate_id_guard.h"
#include "umbra/agent/loop_stats.h"
#include "umbra/transport/participant.h"

namespace umbra::agent {

struct AgentOptions {
  RobotId id;
  transport::ParticipantOptions participant;
  /// A peer not heard for this long is dropped from the cell computation, s.
  double peer_timeout_s = 1.0;
  /// Without a pose this recent the agent holds (commands nothing), s.
  double pose_timeout_s = 0.5;
  /// Hear only the AgentStates of robots that can change this robot's cell
  /// (a content filter, updated as the robot moves). Off: hear every robot.
  bool neighbour_filter = true;
  /// The AgentState writer announces its tile as a DDS partition and the
  /// filtered reader subscribes to the tiles around its box, so far states
  /// stay off the wire (docs/multihost.md). Needs neighbour_filter.
  bool tile_partitions = true;
  /// Before the team's start time (umbra launch holds the team until every
  /// agent is heard) no robot moves, so the AgentState goes out at most this
  /// often, s (>= 0; 0: every period). Until the start, every agent listens
  /// to every robot: at the full rate that is N² samples a period.
  double hold_state_interval_s = 0.5;
  /// After a new mission, hold until every listed robot is discovered, or
  /// this long, s (negative: 10 s plus 0.3 s per robot).
  double startup_wait_s = -1.0;
  /// With a mission and no pose of this robot for this long, Run() returns
  /// and rejoin_requested() says so, s (negative:
  /// TeamTiming::kPoseSilenceRejoin, or kPoseSilenceRejoinSecure, for the
  /// mission's team; 0: never).
  double rejoin_after_s = -1.0;
  /// Rejoins made before this app: each one doubles the wait (up to 8x), so
  /// that a bridge that is really gone does not make the agent churn.
  int rejoins = 0;
  /// An id claim won by IdClaimer (id_claim.h), kept published while the
  /// agent runs; an empty claimant means none (the id came from --id).
  std::string claimant;
  std::int64_t claim_stamp_ns = 0;
  void Validate() const;
};

/// Owns the DDS entities: reads Mission, its own Pose (content-filtered),
/// its neighbours' AgentStates (content-filtered to a box, see
/// neighbour_filter.h) and SupervisorCommand; writes VelocityCommand and
/// AgentState. Run() controls at controller.rate_hz, each step triggered by
/// the first fresh pose of the period, until Stop() or SHUTDOWN.
class AgentApp {
 public:
  explicit AgentApp(const AgentOptions& options);

  void Run();
  void Stop();
  /// Run() returned because the mission held without a pose for too long
  /// (AgentOptions::rejoin_after_s): the caller should make a new AgentApp,
  /// that is, a new participant.
  bool rejoin_requested() const { return rejoin_; }
  /// A copy taken under the app's lock: the DDS listeners still count
  /// samples after Run() returns, until the app is destroyed.
  LoopStats stats() const;

 private:
  void CreateEndpoints();
  void OnMission(const transport::MissionSample& mission);
  void OnPose(const transport::PoseSample& pose, const transport::SampleMeta& meta);
  void OnPeerState(const transport::AgentStateSample& state, const transport::SampleMeta& meta);
  void OnSupervisor(const transport::SupervisorCommandSample& command,
                    const std::string& writer_guid);
  /// Writes the command and, if `with_state`, the state. Called without the
  /// lock held.
  void Publish(const StepOutput& out, std::uint32_t mission_version, bool running,
               std::int64_t pose_stamp_ns, const Vec2& pose_velocity, bool with_state);

  /// Statistics of certification and discovery. Called with the lock held.
  void RecordCertification(const StepOutput& out);
  /// Moves the AgentState filter and its partitions; returns whether the
  /// partitions changed. Called without the lock held, from Run() only.
  bool ApplyFilter(const Box& box, const transport::Partitions& partitions);
  /// With tile partitions: each peer's AgentState partitions as this
  /// participant's discovery last heard them. Called with the lock held.
  std::map<RobotId, transport::Partitions> DiscoveredPartitions() const;
  double NowS() const;
  void WarnRateLimited(const std::string& what);
  /// Says (rate-limited) which robots the command keeps clear of unheard.
  void ReportUnheard(const StepOutput& out);
  /// Says (rate-limited) that a mission holds for want of a pose. Called with
  /// the lock held.
  void ReportPoseSilence();
  /// AgentOptions::rejoin_after_s for this mission and attempt, s (0: never).
  /// Precondition: a mission.
  double RejoinAfterS() const;

  AgentOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  AgentCore core_;
  bool fresh_pose_ = false;
  std::int64_t pose_received_ns_ = 0;  ///< the fresh pose's source stamp
  std::int64_t pose_stamp_ns_ = 0;     ///< the fresh pose's stamp_ns (when the bridge measured it)
  Vec2 pose_velocity_ = Vec2::Zero();  ///< measured with it, m/s
  double core_radius_m_ = 0.0;         ///< this robot's body, copied for Publish
  std::int64_t mission_start_ns_ = 0;  ///< Mission.start_ns of the current version
  std::string duplicate_writer_;       ///< another live writer of our id
  std::map<RobotId, std::string> peer_writers_;  ///< with tile partitions: each peer's writer GUID
  bool team_heard_logged_ = false;
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<bool> stop_{false};
  bool rejoin_ = false;  ///< set by Run() before it returns
  LoopStats stats_;
  double last_warning_s_ = -1e9;
  double last_unheard_report_s_ = -1e9;
  double last_waiting_log_s_ = -1e9;
  double last_pose_silence_log_s_ = -1e9;
  double mission_heard_s_ = 0.0;  ///< when the current mission arrived (NowS)
  StatePacer state_pacer_;        ///< used under mutex_
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  /// state_reader_'s partitions: written by Run() under the lock, read by
  /// Run() and by the unmatch callback (locked).
  transport::Partitions reader_partitions_;

  // DDS last: destroyed first, so no callback outlives what it uses.
  transport::Participant participant_;
  DuplicateIdGuard duplicate_guard_;  ///< used under mutex_
  std::unique_ptr<transport::Writer<msg::VelocityCommand>> command_writer_;
  std::unique_ptr<transport::Writer<msg::AgentState>> state_writer_;
  std::unique_ptr<transport::Writer<msg::IdClaim>> claim_writer_;
  std::unique_ptr<transport::Reader<msg::Mission>> mission_reader_;
  std::unique_ptr<transport::Reader<msg::Pose>> pose_reader_;
  std::unique_ptr<transport::Reader<msg::AgentState>> state_reader_;
  std::unique_ptr<transport::Reader<msg::SupervisorCommand>> supervisor_reader_;
};

}  // namespace umbra::agent
