// `umbra-ros2-bridge`: a drop-in for umbra-sim that drives real ROS 2 robots.
// Umbra's side is unchanged (Mission, VelocityCommand and SupervisorCommand
// in, Pose out); the ROS 2 side reads each robot's Odometry or PoseStamped
// and writes its Twist or TwistStamped (docs/ros2.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "umbra/core/ros2_links.h"
#include "umbra/core/scenario.h"
#include "umbra/ros2/hold_log.h"
#include "umbra/ros2/robot_frames.h"
#include "umbra/sim/bridge_state.h"
#include "umbra/sim/separation_monitor.h"
#include "umbra/transport/participant.h"

namespace umbra::ros2 {

namespace internal {
class RosParticipant;
class RobotEndpoints;
}  // namespace internal

struct Ros2BridgeOptions {
  transport::ParticipantOptions participant;  ///< Umbra's side
  Ros2Links links;                            ///< the scenario's hardware.ros2
  /// The ROS 2 side's participant profile (of participant.profiles_file);
  /// empty: the same as Umbra's side.
  std::string ros_profile;
  /// As umbra-sim's: positions and separations seen, kept across restarts.
  std::filesystem::path state_file;
  std::filesystem::path events_file;  ///< overlaps, CSV unix_s,a,b,gap_m
};

/// Counters for logs and tests.
struct Ros2BridgeCounters {
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_unknown = 0;  ///< for a robot not in the mission, or not finite
  std::uint64_t poses_received = 0;
  std::uint64_t holds = 0;  ///< times a driven robot was stopped (any HoldReason)
};

class Ros2BridgeApp {
 public:
  /// Throws std::runtime_error when a DDS entity cannot be created.
  explicit Ros2BridgeApp(const Ros2BridgeOptions& options);
  ~Ros2BridgeApp();

  /// Runs at hardware.rate_hz until Stop() or a SHUTDOWN command, then sends
  /// every robot a zero Twist and waits (up to 1 s) for them to acknowledge.
  void Run();
  void Stop();

 private:
  struct Robot;
  void OnMission(const transport::MissionSample& mission);
  void OnCommand(const transport::VelocityCommandSample& command);
  void OnSupervisor(const transport::SupervisorCommandSample& command,
                    const std::string& writer_guid);
  void OnPose(RobotId id, const MeasuredPose& measured);
  /// Makes the DDS endpoints of robots new to the mission and drops those of
  /// robots it no longer lists (outside the lock: DDS callbacks take it).
  void SyncRobots();
  void DriveRobots(double now_s);
  void PublishPoses(double now_s);
  void CheckSeparations(double now_s);
  void SaveState() const;
  void StopRobots();
  double NowS() const;

  Ros2BridgeOptions options_;
  transport::Participant participant_;
  std::unique_ptr<internal::RosParticipant> ros_;
  std::unique_ptr<transport::Reader<msg::Mission>> mission_reader_;
  std::unique_ptr<transport::Reader<msg::VelocityCommand>> command_reader_;
  std::unique_ptr<transport::Reader<msg::SupervisorCommand>> supervisor_reader_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};
  std::optional<Scenario> scenario_;  ///< the latest mission
  std::uint32_t mission_version_ = 0;
  std::uint32_t synced_version_ = 0;
  std::map<RobotId, std::unique_ptr<Robot>> robots_;
  sim::SeparationMonitor separations_;
  Ros2BridgeCounters counters_;
  std::uint32_t pose_seq_ = 0;
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
};

}  // namespace umbra::ros2
