// `umbra-sim`: the simulated hardware of every robot of the mission, on DDS.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "umbra/sim/bridge_state.h"
#include "umbra/sim/hardware_model.h"
#include "umbra/transport/participant.h"

namespace umbra::sim {

struct SimOptions {
  transport::ParticipantOptions participant;
  std::uint64_t seed = 1;  ///< fixes the loss draws
  /// Where the robots' positions are kept across a bridge restart (the
  /// physical robots do not move back to their starts). Empty: not kept.
  std::filesystem::path state_file;
  /// Overlaps of bodies are appended here as they happen (CSV
  /// `unix_s,a,b,gap_m`). Empty: only logged.
  std::filesystem::path events_file;
};

/// Owns the DDS entities: reads Mission, VelocityCommand and SupervisorCommand,
/// writes Pose. Run() integrates at hardware.rate_hz until Stop() or a
/// SHUTDOWN command.
class SimApp {
 public:
  explicit SimApp(const SimOptions& options);

  void Run();
  void Stop();

 private:
  void OnMission(const transport::MissionSample& mission);
  void OnCommand(const transport::VelocityCommandSample& command);
  void OnSupervisor(const transport::SupervisorCommandSample& command,
                    const std::string& writer_guid);
  /// Creates a pose writer for each robot of the mission that has none.
  /// Called from Run() without the lock held: DDS entities are not created
  /// under a lock that DDS callbacks take.
  void EnsurePoseWriters();
  void PublishPoses(double now_s);
  void SaveState() const;
  double NowS() const;

  SimOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<HardwareModel> model_;
  std::uint32_t mission_version_ = 0;
  std::uint32_t pose_writers_version_ = 0;  ///< the mission pose_writers_ were made for
  BridgeState restored_;                    ///< read from the state file
  std::uint64_t pose_seq_ = 0;
  std::uint64_t commands_rejected_ = 0;  ///< invalid, or another robot's (DDS Security)
  double last_rejection_log_s_ = -1e9;
  std::atomic<bool> stop_{false};
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();

  // DDS last: destroyed first, so no callback outlives what it uses.
  transport::Participant participant_;
  /// One per robot, in transport::PosePartition(id). Guarded by mutex_.
  std::map<RobotId, std::unique_ptr<transport::Writer<msg::Pose>>> pose_writers_;
  std::unique_ptr<transport::Reader<msg::Mission>> mission_reader_;
  std::unique_ptr<transport::Reader<msg::VelocityCommand>> command_reader_;
  std::unique_ptr<transport::Reader<msg::SupervisorCommand>> supervisor_reader_;
};

}  // namespace umbra::sim
