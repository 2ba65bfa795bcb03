// The supervisor's DDS side: publishes the mission and commands, and hears
// every agent's state and every robot's pose.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <tuple>
#include <vector>

#include "umbra/core/scenario.h"
#include "umbra/transport/participant.h"

namespace umbra::supervisor {

/// The latest state heard from one agent.
struct AgentRecord {
  RobotId id;
  Vec2 position = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();
  double direction_m = 0.0;  ///< |d_i| / scale, metres
  double mass1 = 0.0;
  double mass2 = 0.0;
  bool converged = false;
  bool kkt = false;
  std::vector<int> active_edges;
  std::vector<int> contacts;  ///< ids of the robots it touches
  std::uint32_t mission_version = 0;
  std::uint64_t seq = 0;
  double heard_s = 0.0;  ///< monitor clock (s since the monitor started)
  std::string writer_guid;
  bool alive = true;  ///< false once its writer was lost
};

/// One pose as received.
struct PoseSample {
  double t_s = 0.0;  ///< monitor clock
  RobotId id;
  Vec2 position = Vec2::Zero();
};

/// Who the supervisor's verbs are on a secure team (launch, supervise, stop).
inline const security::IdentityName kSupervisorIdentity{security::Role::kSupervisor, 0};

class TeamMonitor {
 public:
  /// kReadOnly creates no writer (`umbra status`: a monitor identity may not
  /// write); PublishMission and SendCommand then throw std::logic_error.
  enum class Access { kReadWrite, kReadOnly };
  /// Throws std::runtime_error when a DDS entity cannot be created.
  explicit TeamMonitor(const transport::ParticipantOptions& options,
                       Access access = Access::kReadWrite);

  /// Publishes (and keeps, for late joiners) the mission.
  /// start_ns: wall clock at which agents start moving together (0: at once).
  void PublishMission(const Scenario& scenario, std::uint32_t version, std::int64_t start_ns = 0);
  /// Sends a lifecycle command to one robot (id 0: all) and waits up to
  /// `timeout` for the readers matched at that time to acknowledge it.
  void SendCommand(transport::CommandKind kind, std::int32_t target_id,
                   std::chrono::milliseconds timeout, double cmd_loss = 0.0,
                   double pose_loss = 0.0);
  /// Sets the bridge's loss rates (CommandKind::kSetLoss), waiting up to `timeout`
  /// for acknowledgment.
  void SendLoss(double cmd_loss, double pose_loss, std::chrono::milliseconds timeout);
  /// Blocks until `count` command readers match or the timeout passes.
  bool WaitForCommandReaders(std::size_t count, std::chrono::milliseconds timeout) const;
  /// Sends the command every `period` until `window` has passed, so that
  /// every reader that matches within the window gets it: readers match over
  /// seconds, each once its participant has discovered this one (waiting for
  /// the matches to settle first sent a stop to 1 of 5 readers of a loaded
  /// team). For idempotent commands (SHUTDOWN). Returns the most readers
  /// matched at once.
  std::size_t SendCommandFor(transport::CommandKind kind, std::int32_t target_id,
                             std::chrono::milliseconds window, std::chrono::milliseconds period);

  /// Poses received since the last call, in arrival order.
  std::vector<PoseSample> DrainPoses();
  /// States received since the last call, in arrival order.
  std::vector<AgentRecord> DrainStates();
  /// The latest pose of every robot heard.
  std::map<RobotId, Vec2> LatestPoses() const;
  /// The latest state of every agent heard (dead ones flagged).
  std::map<RobotId, AgentRecord> Agents() const;
  /// Read-only monitors only (a supervisor does not listen to itself): the
  /// newest mission version heard on the domain, or none yet.
  std::optional<std::pair<Scenario, std::uint32_t>> LatestMission() const;
  /// Seconds since the monitor started.
  double NowS() const;
  /// When the last pose or state arrived (NowS), or nullopt: nothing yet.
  std::optional<double> LastHeardS() const;
  /// The current participant's GUID (a new one after each Rejoin).
  std::string guid() const;

  /// Leaves the domain and joins it again as a new participant with new
  /// endpoints, and publishes the last mission again (same version: agents
  /// that have it ignore it). What was heard stays. For a monitor that hears
  /// nothing any more: a Discovery Server that dropped this participant
  /// never relays its endpoints again (docs/benchmarks.md). Other threads
  /// may call the other methods meanwhile; they wait for the new endpoints.
  /// Throws std::runtime_error when a DDS entity cannot be created.
  void Rejoin();

 private:
  // The DDS side, replaced by Rejoin. Participant first: destroyed last.
  struct Endpoints {
    explicit Endpoints(const transport::ParticipantOptions& options) : participant(options) {}
    transport::Participant participant;
    std::unique_ptr<transport::Writer<msg::Mission>> mission_writer;
    std::unique_ptr<transport::Writer<msg::SupervisorCommand>> command_writer;
    std::unique_ptr<transport::Reader<msg::Pose>> pose_reader;
    std::unique_ptr<transport::Reader<msg::AgentState>> state_reader;
    std::unique_ptr<transport::Reader<msg::Mission>> mission_reader;
  };
  std::unique_ptr<Endpoints> Join();
  void SendCommandLocked(transport::CommandKind kind, std::int32_t target_id,
                         std::chrono::milliseconds timeout, double cmd_loss, double pose_loss);
  void OnState(const transport::AgentStateSample& s, const transport::SampleMeta& meta);

  const transport::ParticipantOptions options_;
  const Access access_;
  mutable std::mutex mutex_;  // what was heard; taken by the DDS callbacks
  std::vector<PoseSample> pending_poses_;
  std::vector<AgentRecord> pending_states_;
  std::map<RobotId, Vec2> latest_poses_;
  std::map<RobotId, AgentRecord> agents_;
  std::optional<std::pair<Scenario, std::uint32_t>> latest_mission_;
  std::optional<double> last_heard_s_;
  std::atomic<std::uint64_t> command_seq_{0};  // the dashboard sends from its own thread
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();

  // Shared by the calls that use the endpoints, exclusive for Rejoin.
  // Never taken by a DDS callback, so destroying a reader under it cannot
  // wait for a callback that waits for it.
  mutable std::shared_mutex endpoints_mutex_;
  std::optional<std::tuple<Scenario, std::uint32_t, std::int64_t>> published_;
  // DDS last: destroyed first, so no callback outlives what it uses.
  std::unique_ptr<Endpoints> dds_;
};

}  // namespace umbra::supervisor
